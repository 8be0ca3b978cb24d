"""Hyfydy's contact law and the sphere-on-plane tests that calibrate MuJoCo's to it.

Hyfydy (docs/facts.md section 1.5): Hunt-Crossley normal force
F_n = (k d)^1.5 (1 + 1.5 c d'), k = 5503.2 (two default materials), c = 1 s/m, with
the Simbody/Hollars friction mu(v) = min(v/v_t, 1) (mu_d + 2 (mu_s - mu_d) / (1 + (v/v_t)^2)),
mu_s 0.9, mu_d 0.6, v_t 0.15 m/s. A loaded foot therefore creeps at a slip speed set by
its traction ratio F_t/F_n.

MuJoCo's contacts are soft constraints, not springs (mujoco-notes.md section 3.1):
at rest a contact's penetration depends on the unconstrained acceleration at the
contact, not on the load as such. The tests here use one sphere (r 3 cm) on a body of
half the H1922 body weight, so the load is the one Hyfydy's numbers are quoted for
and the unconstrained acceleration is g, as for a body standing at rest.
`gaitopt.model.h1922.HC_CONTACT` holds the fitted parameters (docs/physics.md "Contact").
"""

from __future__ import annotations

import mujoco
import numpy as np

from gaitopt.model.h1922 import GRAVITY as G

__all__ = ["K_HC", "C_HC", "MU_S", "MU_D", "V_T", "hc_force", "hollars_mu", "hc_drop",
           "hollars_slip_speed", "hc_static_penetration", "sphere_xml", "load_test", "drop_test",
           "slip_test"]

K_HC, C_HC = 5503.2, 1.0  # N^(2/3)/m, s/m
MU_S, MU_D, V_T = 0.9, 0.6, 0.15
RADIUS = 0.03
HALF_BW_MASS = 74.53 / 2  # kg: half the H1922 body mass


def hc_force(d: float | np.ndarray, ddot: float | np.ndarray = 0.0) -> np.ndarray:
    """Hunt-Crossley normal force [N] at penetration d [m] and penetration rate [m/s]."""
    d = np.maximum(d, 0.0)
    return np.maximum((K_HC * d) ** 1.5 * (1.0 + 1.5 * C_HC * np.asarray(ddot)), 0.0)


def hollars_mu(v: float | np.ndarray) -> np.ndarray:
    """Friction coefficient of the Hollars law at slip speed v [m/s]."""
    x = np.abs(v) / V_T
    return np.minimum(x, 1.0) * (MU_D + 2.0 * (MU_S - MU_D) / (1.0 + x * x))


def hollars_slip_speed(traction: float) -> float:
    """Steady slip speed [m/s] at traction ratio F_t/F_n < mu_s (the slow branch)."""
    lo, hi = 0.0, V_T
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if hollars_mu(mid) < traction else (lo, mid)
    return 0.5 * (lo + hi)


def hc_drop(v0: float, mass: float = HALF_BW_MASS, dt: float = 1e-5) -> tuple[float, float]:
    """(restitution, peak penetration [m]) of a Hunt-Crossley impact at speed v0, no gravity."""
    d, v, peak = 0.0, v0, 0.0  # v: penetration rate
    while True:
        # semi-implicit Euler at 10 us is converged for these time scales (~10 ms)
        v -= dt * hc_force(d, v) / mass
        d += dt * v
        peak = max(peak, d)
        if d <= 0.0:
            return -v / v0, peak


def sphere_xml(solref: str, solimp: str, friction: str, solreffriction: str | None = None,
               timestep: float = 0.0025, mass: float = HALF_BW_MASS) -> str:
    """One sphere on three slide joints (x, y, z) over a plane, contact by an explicit pair."""
    srf = f' solreffriction="{solreffriction}"' if solreffriction else ""
    return f"""<mujoco><option timestep="{timestep}" integrator="implicitfast" cone="elliptic"/>
<worldbody><geom name="ground" type="plane" size="0 0 1" contype="0" conaffinity="0"/>
<body name="ball" pos="0 0 {RADIUS}"><joint name="x" type="slide" axis="1 0 0"/>
<joint name="y" type="slide" axis="0 1 0"/><joint name="z" type="slide" axis="0 0 1"/>
<geom name="ball" type="sphere" size="{RADIUS}" mass="{mass}" contype="0" conaffinity="0"/>
</body></worldbody><contact><pair geom1="ground" geom2="ball" condim="3" friction="{friction}"
solref="{solref}" solimp="{solimp}"{srf}/></contact></mujoco>"""


def _settle(m: mujoco.MjModel, seconds: float = 1.0) -> mujoco.MjData:
    d = mujoco.MjData(m)
    for _ in range(round(seconds / m.opt.timestep)):
        mujoco.mj_step(m, d)
    return d


def load_test(m: mujoco.MjModel) -> tuple[float, float]:
    """(rest penetration [m], normal force [N]) of the sphere carrying its own weight."""
    d = _settle(m)
    f = np.zeros(6)
    mujoco.mj_contactForce(m, d, 0, f)
    return float(-d.qpos[2]), float(f[0])


def drop_test(m: mujoco.MjModel, v0: float) -> tuple[float, float]:
    """(restitution, peak penetration [m]) of an impact at v0 [m/s], gravity off."""
    m.opt.gravity[:] = 0.0
    try:
        d = mujoco.MjData(m)
        d.qpos[2] = 0.0005  # just above the plane
        d.qvel[2] = -v0
        peak, touched = 0.0, False
        for _ in range(round(0.5 / m.opt.timestep)):
            mujoco.mj_step(m, d)
            pen = -d.qpos[2]
            touched |= pen > 0.0
            peak = max(peak, pen)
            if touched and pen < 0.0:
                break
        return float(d.qvel[2] / v0), float(peak)
    finally:
        m.opt.gravity[:] = (0.0, 0.0, -G)


def slip_test(m: mujoco.MjModel, traction: float, seconds: float = 0.5) -> float:
    """Mean slip speed [m/s] over the last half of `seconds` under F_t = traction x weight."""
    d = _settle(m, 0.5)
    w = -m.opt.gravity[2] * m.body_mass.sum()
    d.xfrc_applied[1, 0] = traction * w
    n = round(seconds / m.opt.timestep)
    x0 = None
    for i in range(n):
        mujoco.mj_step(m, d)
        if i == n // 2:
            x0, t0 = d.qpos[0], d.time
    return float((d.qpos[0] - x0) / (d.time - t0))


def hc_static_penetration(load: float = HALF_BW_MASS * G) -> float:
    """Hunt-Crossley penetration [m] at a static load [N]: 9.3 mm at half body weight."""
    return load ** (2.0 / 3.0) / K_HC

