"""Planar seven-segment, 9-DOF, 16-muscle model (``models/planar7.xml``).

The MJCF is generated from the tables below (docs/facts.md section 6: Winter anthropometrics
as used by gait2d; Hill parameters of Gerritsen 1998 / gait2dc; constant moment arms of
gait2d). The committed ``models/planar7.xml`` equals ``build_mjcf()`` (tested).

Frames: MuJoCo world, x forward, z up; the model walks towards +x in the x-z plane. Coordinates
(``COORD_NAMES``) and their signs:

=============  ==========================================================
hat_x, hat_z   hip-joint centre position [m] (slide joints of the HAT)
hat_tilt       HAT forward lean from vertical [rad] (clockwise seen from -y)
hip_*          hip flexion (thigh forward of the HAT) [rad]
knee_*         knee flexion [rad]
ankle_*        ankle dorsiflexion (0 = foot perpendicular to the shank) [rad]
=============  ==========================================================

Muscle-tendon length is ``L_MT = L0 + ten_length`` with one MuJoCo fixed tendon per muscle whose
joint coefficients are ``-r`` (``r`` the moment arm about the coordinate above), so a tendon
actuator with gear -1 and a non-negative control applies the muscle's joint torques ``r * F``.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import mujoco
import numpy as np

from gaitopt.errors import ModelError
from gaitopt.model.h1922 import GRAVITY

__all__ = [
    "COORD_NAMES",
    "JOINT_NAMES",
    "MUSCLE_GROUPS",
    "MUSCLE_NAMES",
    "DEPENDENT_GROUPS",
    "PlanarModel",
    "build_mjcf",
    "load_model",
    "segment_table",
]

REF_MASS, REF_HEIGHT = 75.0, 1.80

JOINT_NAMES = ("hip_r", "knee_r", "ankle_r", "hip_l", "knee_l", "ankle_l")
COORD_NAMES = ("hat_x", "hat_z", "hat_tilt") + JOINT_NAMES

# Segment table for 75 kg / 1.80 m (docs/facts.md 6.3.2; Winter Table 4.1 fractions). Per segment:
# mass [kg], I_com [kg m^2], com (x, z) in the segment frame [m], length [m] (proximal joint to
# distal joint; the foot's is heel-to-toe). Scaled by mass/75 and height/1.8.
_SEGMENTS = {
    "hat": (50.85, 3.1777, (0.0, 0.3155), 0.504),
    "thigh": (7.5, 0.1522, (0.0, -0.1910), 0.441),
    "shank": (3.4875, 0.0624, (0.0, -0.1917), 0.4428),
    "foot": (1.0875, 0.0184, (0.0768, -0.0351), 0.2736),
}
_HEEL = (-0.06, -0.0702)  # contact points in the foot frame [m] (facts 3.2)
_MTP = (0.1636, -0.0702)

# Per-leg muscle groups in the paper's order. Columns: Fmax gait2dc [N], Fmax Gerritsen [N],
# Lce_opt [m], SE slack [m], width [Lce_opt], PE slack [Lce_opt], L0 [m], moment arms about
# (hip flexion, knee flexion, ankle dorsiflexion) [m] (gait2d d with the knee sign flipped).
MUSCLE_GROUPS = (
    "iliopsoas", "rectus_femoris", "glutei", "hamstrings",
    "vasti", "gastrocnemius", "tibialis_anterior", "soleus",
)
_HILL = {
    "iliopsoas": (1500, 821, 0.102, 0.142, 1.298, 1.2, 0.248, (0.050, 0.0, 0.0)),
    "rectus_femoris": (1200, 663, 0.081, 0.398, 1.443, 1.4, 0.474, (0.034, -0.050, 0.0)),
    "glutei": (3000, 1705, 0.200, 0.157, 0.625, 1.2, 0.271, (-0.062, 0.0, 0.0)),
    "hamstrings": (3000, 1770, 0.104, 0.334, 1.197, 1.2, 0.383, (-0.072, 0.034, 0.0)),
    "vasti": (7000, 7403, 0.093, 0.223, 0.627, 1.4, 0.271, (0.0, -0.042, 0.0)),
    "gastrocnemius": (3000, 1639, 0.055, 0.420, 0.888, 1.2, 0.487, (0.0, 0.020, -0.053)),
    "tibialis_anterior": (2500, 1528, 0.082, 0.317, 0.442, 1.2, 0.381, (0.0, 0.0, 0.037)),
    "soleus": (4000, 3883, 0.055, 0.245, 1.039, 1.2, 0.284, (0.0, 0.0, -0.053)),
}
# One monoarticular muscle per joint whose force is solved from the torque balance (facts 1.4).
DEPENDENT_GROUPS = ("glutei", "vasti", "soleus")
MUSCLE_NAMES = tuple(f"{g}_{s}" for s in ("r", "l") for g in MUSCLE_GROUPS)


def segment_table(*, mass: float = REF_MASS, height: float = REF_HEIGHT) -> dict[str, tuple]:
    """Segment (mass, I_com, (com_x, com_z), length) scaled to ``mass`` [kg] and ``height`` [m]."""
    km, kl = mass / REF_MASS, height / REF_HEIGHT
    return {
        k: (m * km, i * km * kl**2, (c[0] * kl, c[1] * kl), length * kl)
        for k, (m, i, c, length) in _SEGMENTS.items()
    }


def _f(x: float) -> str:
    return f"{x:.6g}"


def build_mjcf(*, mass: float = REF_MASS, height: float = REF_HEIGHT) -> str:
    """MJCF text of the planar model for a body ``mass`` [kg] and ``height`` [m]."""
    seg = segment_table(mass=mass, height=height)
    kl = height / REF_HEIGHT
    heel = (_HEEL[0] * kl, _HEEL[1] * kl)
    mtp = (_MTP[0] * kl, _MTP[1] * kl)

    def inertial(name: str) -> str:
        m, i, c, _ = seg[name]
        # planar model: only Iyy enters the dynamics; Ixx = Izz = Iyy keeps MuJoCo's checks happy
        return (f'<inertial pos="{_f(c[0])} 0 {_f(c[1])}" mass="{_f(m)}" '
                f'diaginertia="{_f(i)} {_f(i)} {_f(i)}"/>')

    def leg(side: str, y: float) -> str:
        lt, ls = seg["thigh"][3], seg["shank"][3]
        return f"""
      <body name="thigh_{side}" pos="0 {y} 0">
        {inertial("thigh")}
        <joint name="hip_{side}" type="hinge" axis="0 -1 0"/>
        <geom name="thigh_{side}" type="capsule" fromto="0 0 0 0 0 {_f(-lt)}" size="0.05"/>
        <site name="hip_{side}" pos="0 0 0"/>
        <body name="shank_{side}" pos="0 0 {_f(-lt)}">
          {inertial("shank")}
          <joint name="knee_{side}" type="hinge" axis="0 1 0"/>
          <geom name="shank_{side}" type="capsule" fromto="0 0 0 0 0 {_f(-ls)}" size="0.04"/>
          <site name="knee_{side}" pos="0 0 0"/>
          <body name="foot_{side}" pos="0 0 {_f(-ls)}">
            {inertial("foot")}
            <joint name="ankle_{side}" type="hinge" axis="0 -1 0"/>
            <geom name="foot_{side}" type="capsule" size="0.02"
                  fromto="{_f(heel[0])} 0 {_f(heel[1])} {_f(mtp[0])} 0 {_f(mtp[1])}"/>
            <site name="ankle_{side}" pos="0 0 0"/>
            <site name="heel_{side}" pos="{_f(heel[0])} 0 {_f(heel[1])}"/>
            <site name="mtp_{side}" pos="{_f(mtp[0])} 0 {_f(mtp[1])}"/>
          </body>
        </body>
      </body>"""

    tendons, actuators, custom = [], [], []
    for name in MUSCLE_NAMES:
        group, side = name.rsplit("_", 1)
        fmax, fmax_g, lopt, lslack, width, peslack, l0, arms = _HILL[group]
        joints = "".join(
            f'<joint joint="{j}_{side}" coef="{_f(-r * kl)}"/>'
            for j, r in zip(("hip", "knee", "ankle"), arms, strict=True) if r != 0.0)
        tendons.append(f'    <fixed name="{name}">{joints}</fixed>')
        actuators.append(f'    <motor name="{name}" tendon="{name}" gear="-1"/>')
        data = " ".join(_f(v) for v in (fmax, fmax_g, lopt * kl, lslack * kl, width, peslack,
                                        l0 * kl))
        custom.append(f'    <numeric name="hill_{name}" data="{data}"/>')
    lh = seg["hat"][3]
    args = f"mass={_f(mass)}, height={_f(height)}"
    return f"""<!-- Generated by gaitopt.usdeid.model.build_mjcf({args}).
     Planar 7-segment, 9-DOF, 16-muscle gait model (Winter anthropometrics, gait2d muscles).
     Hill data per muscle: Fmax_gait2dc Fmax_gerritsen Lce_opt SE_slack width PE_slack L0. -->
<mujoco model="planar7">
  <compiler angle="radian" autolimits="true"/>
  <option gravity="0 0 -{GRAVITY:g}" timestep="0.001">
    <flag contact="disable"/>
  </option>
  <default>
    <geom contype="0" conaffinity="0" mass="0" rgba="0.7 0.6 0.5 1"/>
    <joint damping="0" armature="0" limited="false"/>
  </default>
  <custom>
    <numeric name="body_mass" data="{_f(mass)}"/>
    <numeric name="body_height" data="{_f(height)}"/>
{chr(10).join(custom)}
  </custom>
  <worldbody>
    <geom name="floor" type="plane" size="5 1 0.1" rgba="0.9 0.9 0.9 1"/>
    <body name="hat" pos="0 0 0">
      {inertial("hat")}
      <joint name="hat_x" type="slide" axis="1 0 0"/>
      <joint name="hat_z" type="slide" axis="0 0 1"/>
      <joint name="hat_tilt" type="hinge" axis="0 1 0"/>
      <geom name="hat" type="capsule" fromto="0 0 0 0 0 {_f(lh)}" size="0.08"/>
      {leg("r", -0.1)}
      {leg("l", 0.1)}
    </body>
  </worldbody>
  <tendon>
{chr(10).join(tendons)}
  </tendon>
  <actuator>
{chr(10).join(actuators)}
  </actuator>
</mujoco>
"""


@dataclasses.dataclass(frozen=True)
class PlanarModel:
    """Compiled model plus name->index tables and muscle data, built once.

    Attributes:
        model: the compiled ``mujoco.MjModel`` (nq = nv = 9, 16 tendons and motors).
        qadr: (9) qpos/qvel address of each coordinate in ``COORD_NAMES`` order.
        joint_adr: (6) dof address of each joint in ``JOINT_NAMES`` order.
        moment_arm: (16 x 6) constant moment arms r [m] about ``JOINT_NAMES``.
        l0: (16) muscle-tendon length at zero angles [m].
        fmax, lopt, lslack, width, peslack: (16) Hill parameters [N, m, m, -, -].
        dependent: (6) muscle index solved per joint (``JOINT_NAMES`` order).
        independent: (10) muscle indices carried by Fourier series.
        sites: site id by name (hip/knee/ankle/heel/mtp per side).
        mass, height: body mass [kg] and height [m].
        lengths: segment lengths thigh, shank [m] and the heel and mtp points (x, z) [m].
    """

    model: mujoco.MjModel
    qadr: np.ndarray
    joint_adr: np.ndarray
    moment_arm: np.ndarray
    l0: np.ndarray
    fmax: np.ndarray
    lopt: np.ndarray
    lslack: np.ndarray
    width: np.ndarray
    peslack: np.ndarray
    dependent: np.ndarray
    independent: np.ndarray
    sites: dict
    mass: float
    height: float
    thigh: float
    shank: float
    heel: np.ndarray
    mtp: np.ndarray


def load_model(path: Path | None = None, *, fmax_source: str = "gait2dc",
               dependent: tuple = DEPENDENT_GROUPS) -> PlanarModel:
    """Compile ``path`` (default: ``build_mjcf()``, which ``models/planar7.xml`` equals) and
    build the index tables.

    ``dependent`` names the three muscle groups (one per joint: hip, knee, ankle) whose forces
    are solved from the torque balance on both legs.

    Raises:
        ModelError: missing file, a model without the expected names, or a dependent set whose
            6 x 6 moment-arm block is singular.
    """
    where = "build_mjcf()" if path is None else path
    try:
        m = (mujoco.MjModel.from_xml_string(build_mjcf()) if path is None
             else mujoco.MjModel.from_xml_path(str(path)))
    except (ValueError, FileNotFoundError) as exc:
        raise ModelError(f"{where}: cannot load the planar model: {exc}; "
                         "regenerate it with gaitopt.usdeid.model.build_mjcf()") from exc

    def jid(name: str) -> int:
        i = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
        if i < 0:
            raise ModelError(f"{where}: joint '{name}' missing; expected {COORD_NAMES}")
        return int(m.jnt_dofadr[i])

    qadr = np.array([jid(n) for n in COORD_NAMES])
    joint_adr = qadr[3:]
    n_mus = len(MUSCLE_NAMES)
    arm = np.zeros((n_mus, 6))
    hill = np.zeros((n_mus, 7))
    for k, name in enumerate(MUSCLE_NAMES):
        t = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TENDON, name)
        if t < 0:
            raise ModelError(f"{where}: tendon '{name}' missing; expected {MUSCLE_NAMES}")
        for w in range(m.tendon_adr[t], m.tendon_adr[t] + m.tendon_num[t]):
            dof = int(m.jnt_dofadr[m.wrap_objid[w]])
            arm[k, list(joint_adr).index(dof)] = -m.wrap_prm[w]
        hill[k] = m.numeric(f"hill_{name}").data
    col = {"gait2dc": 0, "gerritsen": 1}[fmax_source]
    sites = {m.site(i).name: i for i in range(m.nsite)}
    shank, thigh = m.body("foot_r").pos, m.body("shank_r").pos
    dep = [MUSCLE_NAMES.index(f"{g}_{s}") for s in ("r", "l") for g in dependent]
    if abs(np.linalg.det(arm[dep])) < 1e-12:
        raise ModelError(f"{where}: dependent muscles {list(dependent)}: their moment arms "
                         "cannot balance every joint torque; choose one hip, one knee and one "
                         "ankle muscle, e.g. ['glutei', 'vasti', 'soleus']")
    return PlanarModel(
        model=m, qadr=qadr, joint_adr=joint_adr, moment_arm=arm, l0=hill[:, 6].copy(),
        fmax=hill[:, col].copy(), lopt=hill[:, 2].copy(), lslack=hill[:, 3].copy(),
        width=hill[:, 4].copy(), peslack=hill[:, 5].copy(), dependent=np.array(dep),
        independent=np.array([k for k in range(n_mus) if k not in dep]), sites=sites,
        mass=float(m.numeric("body_mass").data[0]), height=float(m.numeric("body_height").data[0]),
        thigh=float(-thigh[2]), shank=float(-shank[2]),
        heel=m.site_pos[sites["heel_r"]][[0, 2]].copy(),
        mtp=m.site_pos[sites["mtp_r"]][[0, 2]].copy(),
    )
