"""Measured checks of the compliant muscle and the Hunt-Crossley-like contact.

`gaitopt model --check` prints them (`check_report`); tests/test_muscle.py and
tests/test_contact.py assert on the same functions. Every muscle check runs one
actuator in MuJoCo (a path from a world site to a body on a slide joint) with the
real callbacks, and compares with an independent analytic solution (scipy's brentq
on the force balance written out here, not the muscle module's Newton solver).
"""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
from scipy.optimize import brentq

from gaitopt.model import contact
from gaitopt.model import muscle as hill

__all__ = ["muscle_xml", "static_force", "isometric", "isokinetic", "quick_release",
           "contact_checks", "check_report", "initial_equilibrium", "timestep_accuracy",
           "check_model", "run_check"]

# a test muscle: Fmax N, l_opt, l_slack m, pennation rad (H1922 soleus-like)
TEST_MUSCLE = (3549.0, 0.044, 0.248, 0.4939)


def muscle_xml(fmax: float, lopt: float, lslack: float, pen: float, *, length: float,
               mass: float = 1e9, timestep: float = 0.0025) -> str:
    """One compliant muscle from the origin to a body on an x slide at `length` [m]."""
    prm = (fmax, lopt, lslack, pen, 10.0, 0.01, 0.04, 0.1, 0.01, hill.MAGIC)
    return f"""<mujoco><option timestep="{timestep}" integrator="implicitfast" gravity="0 0 0"/>
<worldbody><site name="o"/><body pos="{length} 0 0"><joint type="slide" axis="1 0 0"/>
<geom size="0.01" mass="{mass}"/><site name="a"/></body></worldbody>
<tendon><spatial name="t"><site site="o"/><site site="a"/></spatial></tendon>
<actuator><general tendon="t" dyntype="user" actdim="2" gaintype="fixed" gainprm="0"
biastype="user" ctrlrange="0.01 1" dynprm="{' '.join(f'{x:.10g}' for x in prm)}"/>
</actuator></mujoco>"""


def _fibre_force(a: float, ln: float, vn: float) -> float:
    """Fibre force / Fmax along the fibre (facts section 3), written out independently."""
    x = ln - 1.0
    f_l = 1.5 * x ** 3 - 2.75 * x ** 2 + 1.0 if 0.46899 < ln < 1.80528 else 0.0
    f_p = 1.08027 * x ** 3 + 1.27368 * x ** 2 if ln > 1.0 else 0.0
    if vn <= -1.0:
        f_v = 0.0
    elif vn < 0.0:
        f_v = 0.227 * (vn + 1.0) / (0.227 - vn)
    else:
        f_v = (1.6 * vn + 0.110) / (0.110 + vn)
    return a * f_l * f_v + f_p + 0.1 * vn


def _strain(f: float) -> float:
    """Tendon strain at force f [Fmax] (the quadratic inverted)."""
    return (-7.9706 + math.sqrt(7.9706 ** 2 + 4 * 260.972 * f)) / (2 * 260.972)


def static_force(lmt: float, a: float, muscle: tuple = TEST_MUSCLE) -> tuple[float, float]:
    """(tendon force [N], fibre length [m]) at static equilibrium, by brentq."""
    fmax, lopt, ls, pen = muscle
    w = lopt * math.sin(pen)

    def residual(x: float) -> float:
        p = math.sqrt(x * x - w * w)
        e = max((lmt - p - ls) / ls, 0.0)
        return 260.972 * e * e + 7.9706 * e - _fibre_force(a, x / lopt, 0.0) * p / x
    x = brentq(residual, w * 1.0001 + 1e-9, math.hypot(max(lmt - ls, 0.0), w) + 1e-9,
               xtol=1e-13)
    p = math.sqrt(x * x - w * w)
    e = max((lmt - p - ls) / ls, 0.0)
    return fmax * (260.972 * e * e + 7.9706 * e), x


def _run(m: mujoco.MjModel, d: mujoco.MjData, seconds: float, a: float = 1.0) -> None:
    d.ctrl[0] = a
    for _ in range(round(seconds / m.opt.timestep)):
        mujoco.mj_step(m, d)


def isometric(lengths_norm: tuple = (0.8, 1.0, 1.2, 1.4), a: float = 1.0,
              muscle: tuple = TEST_MUSCLE, timestep: float = 0.0025) -> np.ndarray:
    """Rows (fibre length at static eq. / l_opt, simulated F_T, analytic F_T, tendon strain).

    Each row holds the path length at which the analytic fibre length is the given value,
    runs 0.5 s from a fibre state of 0 (the callbacks' equilibrium start), then compares.
    """
    hill.install()
    fmax, lopt, ls, pen = muscle
    w = lopt * math.sin(pen)
    rows = []
    for ln in lengths_norm:
        x = ln * lopt
        fib = _fibre_force(a, ln, 0.0) * math.sqrt(x * x - w * w) / x
        e = _strain(fib)
        lmt = ls * (1 + e) + math.sqrt(x * x - w * w)
        m = mujoco.MjModel.from_xml_string(muscle_xml(*muscle, length=lmt, timestep=timestep))
        d = mujoco.MjData(m)
        d.act[0] = a
        _run(m, d, 0.5, a)
        mujoco.mj_forward(m, d)
        f_ref, _ = static_force(lmt, a, muscle)
        strain = (lmt - math.sqrt(d.act[1] ** 2 - w * w) - ls) / ls
        rows.append((d.act[1] / lopt, -d.actuator_force[0], f_ref, strain))
    return np.array(rows)


def isokinetic(speeds_norm: tuple = (-0.6, -0.3, -0.1, 0.1, 0.3),
               muscle: tuple = TEST_MUSCLE) -> np.ndarray:
    """Rows (path speed / (v_max l_opt), v_ce / v_max, F_T / Fmax sim, analytic) at a = 1.

    The path moves at constant speed (a 1e9 kg slider) from a fibre 0.2 l_opt away from
    l_opt; read as the fibre passes l_opt. The analytic force is the fibre force at the
    measured fibre length and velocity, projected on the tendon: the force-velocity shape.
    """
    hill.install()
    fmax, lopt, ls, pen = muscle
    w = lopt * math.sin(pen)
    rows = []
    for vn in speeds_norm:
        x0 = (1.0 - 0.2 * np.sign(vn)) * lopt
        f0 = _fibre_force(1.0, x0 / lopt, 0.0) * math.sqrt(x0 * x0 - w * w) / x0
        e0 = _strain(f0)
        lmt = ls * (1 + e0) + math.sqrt(x0 * x0 - w * w)
        m = mujoco.MjModel.from_xml_string(muscle_xml(*muscle, length=lmt))
        d = mujoco.MjData(m)
        d.act[:] = (1.0, x0)
        d.ctrl[0] = 1.0
        d.qvel[0] = vn * 10.0 * lopt
        while (d.act[1] - lopt) * (x0 - lopt) > 0 and d.time < 2.0:
            mujoco.mj_step(m, d)
        x, v = d.act[1], d.act_dot[1] / (10.0 * lopt)  # the step's rate (x0 -> x)
        mujoco.mj_forward(m, d)  # the force at the new state
        cos_a = math.sqrt(x * x - w * w) / x
        rows.append((vn, v, -d.actuator_force[0] / fmax, _fibre_force(1.0, x / lopt, v) * cos_a))
    return np.array(rows)


def quick_release(loads: tuple = (0.2, 0.5, 0.8),
                  muscle: tuple = (2000.0, 0.1, 0.2, 0.0)) -> np.ndarray:
    """Rows (load / Fmax, F_T / Fmax, v_ce / v_max sim, analytic) at a = 1.

    The muscle holds 1.1 l_opt isometrically, then its end (a 10 kg body) is released to
    a constant load and the fibre shortens. Read as the fibre passes 0.95 l_opt; the
    analytic velocity is the one at which the fibre force equals the measured tendon
    force at the measured length (the force-velocity curve inverted).
    """
    hill.install()
    fmax, lopt, ls, pen = muscle
    rows = []
    for load in loads:
        f0 = _fibre_force(1.0, 1.1, 0.0)
        e = _strain(f0)
        lmt = ls * (1 + e) + 1.1 * lopt
        m = mujoco.MjModel.from_xml_string(muscle_xml(*muscle, length=lmt, mass=10.0))
        d = mujoco.MjData(m)
        d.act[:] = (1.0, 1.1 * lopt)
        d.ctrl[0] = 1.0
        d.xfrc_applied[1, 0] = load * fmax
        while d.act[1] > 0.95 * lopt and d.time < 1.0:
            mujoco.mj_step(m, d)
        v = d.act_dot[1] / (10.0 * lopt)  # the step's rate, before forward recomputes it
        mujoco.mj_forward(m, d)
        ft, ln = -d.actuator_force[0] / fmax, d.act[1] / lopt
        ref = brentq(lambda vn, ln=ln, ft=ft: _fibre_force(1.0, ln, vn) - ft, -1.5, 1.0)
        rows.append((load, ft, v, ref))
    return np.array(rows)


def contact_checks() -> dict[str, object]:
    """Sphere-on-plane load, drop and slip tests of the hunt_crossley contact option."""
    from gaitopt.model.h1922 import HC_CONTACT as c
    m = mujoco.MjModel.from_xml_string(contact.sphere_xml(
        c["solref"], c["solimp"], c["friction"], c["solreffriction"]))
    pen, fn = contact.load_test(m)
    drops = [(v0, *contact.drop_test(m, v0), *contact.hc_drop(v0)) for v0 in (0.25, 0.5, 1.0)]
    slips = [(t, contact.slip_test(m, t), contact.hollars_slip_speed(t))
             for t in (0.1, 0.3, 0.5, 0.7)]
    return {"penetration": pen, "normal_force": fn,
            "hc_penetration": contact.hc_static_penetration(), "drops": drops, "slips": slips}


def check_report() -> list[str]:
    """The lines `gaitopt model --check` prints."""
    lines = ["compliant muscle (soleus-like test muscle, a = 1):",
             f"  tendon strain at Fmax: analytic {hill.TENDON_STRAIN_AT_FMAX * 100:.2f} %"]
    iso = isometric()
    lines.append("  isometric: l_ce/l_opt  F_T sim [N]  F_T analytic [N]  tendon strain [%]")
    lines += [f"    {r[0]:.3f}  {r[1]:9.2f}  {r[2]:9.2f}  {100 * r[3]:.2f}" for r in iso]
    iso0 = isometric((1.0,), muscle=(2000.0, 0.1, 0.2, 0.0))[0]
    lines.append(f"  strain at Fmax (no pennation, l_ce = l_opt): {100 * iso0[3]:.3f} %"
                 f" (F_T = {iso0[1]:.1f} N of 2000)")
    lines.append("  isokinetic through l_opt: path speed  v_ce/v_max  F_T/Fmax sim  analytic")
    lines += [f"    {r[0]:+.2f}  {r[1]:+.4f}  {r[2]:.4f}  {r[3]:.4f}" for r in isokinetic()]
    lines.append("  quick release to a load: load/Fmax  F_T/Fmax  v_ce/v_max sim  analytic")
    lines += [f"    {r[0]:.2f}  {r[1]:.4f}  {r[2]:+.4f}  {r[3]:+.4f}" for r in quick_release()]
    c = contact_checks()
    lines += ["hunt_crossley contact (sphere r 3 cm carrying half body weight):",
              f"  rest penetration {1000 * c['penetration']:.2f} mm (Hunt-Crossley "
              f"{1000 * c['hc_penetration']:.2f} mm), normal force {c['normal_force']:.1f} N",
              "  drop: v0 [m/s]  restitution sim / HC  peak penetration [mm] sim / HC"]
    lines += [f"    {v0:.2f}  {e:.3f} / {eh:.3f}  {1000 * p:.1f} / {1000 * ph:.1f}"
              for v0, e, p, eh, ph in c["drops"]]
    lines.append("  slip: traction F_t/F_n  slip speed [m/s] sim / Hollars")
    lines += [f"    {t:.2f}  {v:.4f} / {vh:.4f}" for t, v, vh in c["slips"]]
    return lines


COMPLIANT = {"name": "h1922", "muscles": "compliant", "contact": "hunt_crossley"}
SCONE_PAR = "scenarios/init/H1922GaitRS2Hfd5.par"


def _scone_problem(root: Path, model: dict | str = COMPLIANT):  # noqa: ANN202
    import dataclasses

    from gaitopt.controller.params import read_par
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    scn = load_scenario(root / "scenarios" / "h1922.yaml")
    problem = build_problem(dataclasses.replace(scn, model=model))
    par = read_par(root / SCONE_PAR)
    theta = np.array([par.best.get(n, m) for n, m in zip(problem.params.names,
                                                           problem.params.mean)])
    return problem, theta


def initial_equilibrium(root: Path) -> list[tuple]:
    """Per muscle at SCONE's initial pose (its .par offsets) and first activations:
    (name, a, l_ce / l_opt compliant, rigid-tendon (l_mt - l_s) / l_opt, strain, F_T [N])."""
    problem, theta = _scone_problem(root)
    model = problem.model
    traj = problem.simulate(theta[None], duration=0.005)
    d = mujoco.MjData(model.mj)
    d.qpos[:] = problem.initial_qpos(theta[None])[0][0]
    mujoco.mj_forward(model.mj, d)
    lmt = d.actuator_length[model.muscle_ids]
    a = traj.activation[0, 0]
    p = hill.params(model.mj, model.muscle_ids)
    lce = hill.equilibrium(p, lmt[None], a[None])[0]
    w = model.lopt * np.sin(model.pennation)
    strain = (lmt - np.sqrt(lce ** 2 - w ** 2) - model.lslack) / model.lslack
    force = model.fmax * np.array([hill.tendon_force(e) for e in strain])
    return [(n, a[j], lce[j] / model.lopt[j], (lmt[j] - model.lslack[j]) / model.lopt[j],
             strain[j], force[j]) for j, n in enumerate(model.muscle_names)]


def timestep_accuracy(root: Path, seconds: float = 1.0) -> dict[str, float]:
    """Max leg joint-angle error [rad] of SCONE's parameters, closed loop, 2.5 ms vs 0.25 ms."""
    runs = {}
    for dt in (0.0025, 0.00025):
        problem, theta = _scone_problem(root)
        problem.model.mj.opt.timestep = dt
        runs[dt] = problem.simulate(theta[None], duration=seconds)
    a, b = runs[0.0025], runs[0.00025]
    legs = [i for i, n in enumerate(problem.model.dof_names)
            if n.split("_")[0] in ("hip", "knee", "ankle")]
    alive = a.alive[0] & b.alive[0]
    err = np.abs(a.qpos[0][:, legs] - b.qpos[0][:, legs])[alive]
    return {"max_rad": float(err.max()), "rms_rad": float(np.sqrt((err ** 2).mean())),
            "seconds": float(a.time[alive][-1]), "walked_2.5ms": float(a.end_time[0]),
            "walked_0.25ms": float(b.end_time[0])}


def check_model(root: Path) -> list[str]:
    """`gaitopt model --check`: single-muscle and contact checks, then the closed-loop ones."""
    lines = check_report()
    lines += ["equilibrium at SCONE's initial pose (its offsets, first activations; "
              "compliant + hunt_crossley):",
              "  muscle         a      l_ce/l_opt  rigid (l_mt-l_s)/l_opt  strain[%]  F_T[N]"]
    lines += [f"  {n:<14}{a:.3f}  {lc:9.3f}  {lr:12.3f}  {100 * e:12.2f}  {f:8.1f}"
              for n, a, lc, lr, e, f in initial_equilibrium(root)]
    acc = timestep_accuracy(root)
    lines.append(f"timestep: 1 s closed loop (SCONE .par), 2.5 ms vs 0.25 ms: max leg joint-angle "
                 f"error {acc['max_rad']:.4f} rad, rms {acc['rms_rad']:.4f} rad over "
                 f"{acc['seconds']:.2f} s")
    return lines


def run_check(args: object, emit: object) -> int:
    """The CLI's `model --check` (emit: commands.emit, which also handles --json)."""
    from gaitopt.tools.bench import checkout
    lines = check_model(checkout())
    emit(args, "\n".join(lines), {"check": lines})
    return 0
