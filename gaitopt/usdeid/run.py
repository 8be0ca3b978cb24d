"""Run a USDEID scenario: solve every speed, write a self-contained result folder."""

from __future__ import annotations

import dataclasses
import os
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from gaitopt.errors import ScenarioError
from gaitopt.runfolder import RunFolder
from gaitopt.runfolder.files import versions
from gaitopt.usdeid.ipopt import installed
from gaitopt.usdeid.model import JOINT_NAMES, MUSCLE_GROUPS, MUSCLE_NAMES, PlanarModel, load_model
from gaitopt.usdeid.problem import Problem, node_interval, violation
from gaitopt.usdeid.reference import emg_on_off, mse_percent
from gaitopt.usdeid.scenario import E_NOT_INSTALLED, Scenario, load_scenario
from gaitopt.usdeid.solve import SolveResult, solve

__all__ = ["run", "solve_speed", "speed_metrics"]


def _versions() -> dict:
    """The run folder's package versions, plus the solvers USDEID uses."""
    import casadi
    import scipy

    return {**versions(), "scipy": scipy.__version__, "casadi": casadi.__version__}


def speed_metrics(problem: Problem, res: SolveResult, *, emg_threshold: float) -> dict:
    """Table row for one speed: convergence, torques, GRF, swing heights, MSE, EMG timing.

    MSE [%] against Winter over the SSP nodes uses ``validation.mse``
    (``reference.mse_percent``); the other definition is reported under ``mse_alt``.
    """
    ev = res.evaluation
    kin, bw = ev.kin, problem.weight
    tau = kin.skel.torque
    grf = kin.skel.grf / bw
    fz = grf[:, 1] + grf[:, 2]
    sites = kin.skel.sites
    mid = int(np.argmin(np.abs(problem.s - 0.5)))
    ang = np.degrees(kin.q[:, 3:])
    kind = problem.sc.validation.mse
    alt_kind = "range" if kind == "relative" else "relative"

    def mses(k: str) -> dict:
        out = {j: mse_percent(ang[:, i], problem.ref[j], k) for i, j in enumerate(JOINT_NAMES)}
        out["overall"] = float(np.mean(list(out.values())))
        out["grf_ap"] = mse_percent(grf[:, 0], problem.ref["grf_ap"], k)
        out["grf_vertical"] = mse_percent(fz, problem.ref["grf_vertical"], k)
        return out

    main, alt = mses(kind), mses(alt_kind)
    mse = {j: main[j] for j in JOINT_NAMES}
    act = ev.mus.activation
    agree = {}
    for k, name in enumerate(MUSCLE_NAMES):
        group, side = name.rsplit("_", 1)
        on = act[:, k] > emg_threshold * max(act[:, k].max(), 1e-9)
        ref = emg_on_off(problem.s, group, side=side, start=problem.sc.validation.ssp_start_percent,
                         end=problem.sc.validation.ssp_end_percent)
        agree[name] = float(100.0 * np.mean(on == ref))
    return {
        "speed": problem.speed, "ssp_duration_s": problem.duration,
        "node_interval_s": node_interval(problem.sc, problem.speed),
        "stop": res.stop.value, "message": res.message, "iterations": res.iterations,
        "kkt": res.kkt,
        "evaluations": res.evaluations, "seconds": round(res.seconds, 2),
        "cost": ev.cost, "max_violation": float(max(problem.violations(ev).values())),
        "violations": problem.violations(ev),
        "sum_sq_torque_Nm2": float(np.sum(tau**2)),
        "mean_sq_torque_Nm2": {j: float(np.mean(tau[:, i] ** 2))
                               for i, j in enumerate(JOINT_NAMES)},
        "peak_abs_torque_Nm": {j: float(np.abs(tau[:, i]).max())
                               for i, j in enumerate(JOINT_NAMES)},
        "grf_ap_min_bw": float(grf[:, 0].min()), "grf_ap_max_bw": float(grf[:, 0].max()),
        "grf_vertical_max_bw": float(fz.max()), "grf_vertical_mid_bw": float(fz[mid]),
        "swing_ankle_max_z_m": float(sites[:, 2, 1].max()),
        "swing_knee_max_z_m": float(sites[:, 1, 1].max()),
        "swing_hip_max_z_m": float(sites[:, 0, 1].max()),
        "swing_ankle_mean_z_m": float(sites[:, 2, 1].mean()),
        "swing_hip_mean_z_m": float(sites[:, 0, 1].mean()),
        "cog_z_range_m": float(np.ptp(kin.skel.com[:, 1])),
        "cog_z_mean_m": float(kin.skel.com[:, 1].mean()),
        "mean_speed_m_s": float((kin.q[-1, 0] - kin.q[0, 0]) / problem.duration),
        "mse_angle_pct": mse, "mse_angle_overall_pct": main["overall"],
        "mse_grf_ap_pct": main["grf_ap"], "mse_grf_vertical_pct": main["grf_vertical"],
        "mse_definition": kind, "mse_alt": {"definition": alt_kind, **alt},
        "emg_timing_agreement_pct": agree,
        "emg_timing_agreement_stance_pct": float(np.mean(
            [agree[f"{g}_r"] for g in MUSCLE_GROUPS])),
    }


def _save_speed(out: Path, problem: Problem, res: SolveResult) -> str:
    ev = res.evaluation
    name = f"speed_{problem.speed:.2f}.npz"
    np.savez_compressed(
        out / name, x=res.x, s=problem.s, time=problem.s * problem.duration, q=ev.kin.q,
        qd=ev.kin.qd, qdd=ev.kin.qdd, pitch=ev.kin.pitch, grf=ev.kin.skel.grf,
        torque=ev.kin.skel.torque, qfrc=ev.kin.skel.qfrc, sites=ev.kin.skel.sites,
        com=ev.kin.skel.com, force=ev.force, activation=ev.mus.activation,
        tau_passive=ev.tau_passive, trace=np.array([(t.iteration, t.cost, t.violation)
                                                    for t in res.trace]),
        speed=problem.speed, weight=problem.weight,
        **{f"ref_{k}": v for k, v in problem.ref.items()})
    return name


def _attempt(pm: PlanarModel, sc: Scenario, speed: float, x0: np.ndarray | None,
             log: Callable[[str], None], tag: str = "") -> tuple[Problem, SolveResult]:
    problem = Problem(pm, sc, speed=speed)
    label = f"v={speed:.2f}{tag}"
    start = "initial guess (Winter)" if x0 is None else "previous solution, time-scaled"
    log(f"{label} m/s: T_SSP {problem.duration:.3f} s, {problem.n_params} parameters, "
        f"solver {sc.optimizer.method}, start: {start}")
    res = solve(problem, problem.initial_guess() if x0 is None else x0, log=log, label=label)
    log(f"{label} done: {res.stop.value} after {res.iterations} iterations, cost "
        f"{res.evaluation.cost:.5g}, max violation {violation(res.evaluation):.2e}, "
        f"{res.seconds:.1f} s")
    return problem, res


def solve_speed(pm: PlanarModel, sc: Scenario, speed: float, start: tuple | None,
                log: Callable[[str], None]) -> tuple[Problem, SolveResult, list[str]]:
    """Solve one speed; ``start`` is ``(previous speed, its solution)`` or None (cold start).

    Continuation ladder: a warm start that ends infeasible is retried from intermediate speeds
    (bisection, ``optimizer.ladder_depth`` levels), then with the fallback solver from the
    least infeasible point. Returns the problem, the result and the path taken (for the log).
    """
    opt = sc.optimizer

    def feasible(r: SolveResult) -> bool:
        return violation(r.evaluation) <= opt.feasibility_tol

    x0 = None if start is None else start[1]
    problem, res = _attempt(pm, sc, speed, x0, log)
    path = ["cold" if start is None else f"from {start[0]:.2f}"]
    best = (problem, res)
    if not feasible(res) and start is not None and opt.ladder_depth > 0:
        v_prev, x_prev = start
        for depth in range(opt.ladder_depth):
            steps = 2 ** (depth + 1)
            x, ok = x_prev, True
            for k in range(1, steps):
                v_mid = v_prev + (speed - v_prev) * k / steps
                _, r_mid = _attempt(pm, sc, v_mid, x, log, tag=" (ladder)")
                ok = feasible(r_mid)
                path.append(f"ladder {v_mid:.3f}{'' if ok else ' (infeasible)'}")
                x = r_mid.x
                if not ok:
                    break
            if ok:
                problem, res = _attempt(pm, sc, speed, x, log)
                path.append(f"retry from {v_mid:.3f}")
                if violation(res.evaluation) < violation(best[1].evaluation):
                    best = (problem, res)
                if feasible(res):
                    break
    problem, res = best
    if not feasible(res) and opt.fallback != "none":
        alt = dataclasses.replace(sc, optimizer=dataclasses.replace(
            opt, method=opt.fallback, max_iter=opt.fallback_iter))
        problem2, res2 = _attempt(pm, alt, speed, res.x, log, tag=f" ({opt.fallback})")
        path.append(f"fallback {opt.fallback}")
        if violation(res2.evaluation) < violation(res.evaluation):
            problem, res = problem2, res2
    return problem, res, path


def run(path: Path, *, overrides: list[str], out_dir: Path | None,
        log: Callable[[str], None]) -> dict:
    """Load, validate and solve a ``method: usdeid`` scenario; write and return the summary.

    The run folder (`gaitopt.runfolder`; default ``runs/<scenario stem>/<YYMMDD.HHMMSS>/``)
    holds ``scenario.yaml`` (resolved), ``source.txt``, ``overrides.txt``, ``versions.json``,
    ``speed_<v>.npz`` per speed and ``summary.json`` (``method: usdeid``).
    """
    path = Path(path)
    sc, resolved = load_scenario(path, overrides=overrides)
    if sc.optimizer.method == "ipopt" and not installed():  # the solver, probed at run time
        raise ScenarioError(E_NOT_INSTALLED.format(file=path))
    model_path = Path(sc.model.path)  # a relative path: in the working directory
    if not model_path.exists():
        raise ScenarioError(f"{path}: model.path: file {sc.model.path!r} not found; "
                            "use models/planar7.xml")
    pm = load_model(model_path, fmax_source=sc.model.fmax, dependent=sc.model.dependent)
    if out_dir is None:  # in the working directory
        rf = RunFolder.create(Path("runs"), path.stem)  # runs/ is git-ignored
    else:
        rf = RunFolder(out_dir)
        if rf.path.exists() and any(rf.path.iterdir()):
            raise ScenarioError(f"{path}: out_dir: {rf.path} exists and is not empty; "
                                "choose a new folder")
        rf.path.mkdir(parents=True, exist_ok=True)
    out = rf.path
    rf.write_header(resolved, list(overrides), source=path)
    t0, cpu0 = time.perf_counter(), time.process_time()
    rows, files, start = [], [], None
    for speed in sc.speeds:
        t_speed = time.perf_counter()
        problem, res, route = solve_speed(pm, sc, speed, start, log)
        row = speed_metrics(problem, res, emg_threshold=sc.validation.emg_on_threshold)
        row["feasible"] = bool(row["max_violation"] <= sc.optimizer.feasibility_tol)
        row["route"] = route
        row["speed_seconds"] = round(time.perf_counter() - t_speed, 1)
        state = "feasible" if row["feasible"] else "INFEASIBLE"
        log(f"v={speed:.2f} result: {row['stop']}, {state}"
            f" (max violation {row['max_violation']:.2e}), route: {' -> '.join(route)}")
        rows.append(row)
        files.append(_save_speed(out, problem, res))
        if sc.optimizer.continuation and row["feasible"]:
            start = (speed, res.x)
    summary = {
        "scenario": str(path), "name": sc.name, "out_dir": str(out),
        "model": str(sc.model.path), "body_mass_kg": pm.mass, "body_height_m": pm.height,
        "ssp_window_percent": [sc.validation.ssp_start_percent, sc.validation.ssp_end_percent],
        "run_seconds": round(time.perf_counter() - t0, 1),
        "run_cpu_seconds": round(time.process_time() - cpu0, 1),
        "load_average": [round(x, 2) for x in os.getloadavg()], "versions": _versions(),
        "speeds": rows, "files": files,
    }
    return rf.write_summary(summary, method="usdeid")
