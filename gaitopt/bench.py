"""`gaitopt bench`: wall time per 10 s of simulated gait, engine limit vs closed loop.

(a) engine limit: the same worlds stepped open loop inside one `Batch.step` call
per measurement (no Python per step); (b) `simulation.simulate` closed loop with a
trivial (constant) controller; (c) the same with the full reflex controller of
`scenarios/h1922_gait.yaml`. Worlds never stop on a fall here (fall_fraction 0),
so every measurement steps every world for the whole time. Figures are per world:
wall seconds x 10 / simulated seconds / K.
"""

from __future__ import annotations

import json
import math
import os
import time
from pathlib import Path

import mujoco
import mujoco.batch
import numpy as np

from gaitopt.errors import DataError
from gaitopt.model import Model, default_init_state, load_model
from gaitopt.simulation import (
    BatchViews,
    ConstantController,
    SimConfig,
    initial_state,
    place_on_ground,
    simulate,
)

__all__ = ["run_bench", "format_bench"]

SCENARIO = Path(__file__).resolve().parents[1] / "scenarios" / "h1922_gait.yaml"


def _engine(model: Model, qpos: np.ndarray, qvel: np.ndarray, seconds: float) -> float:
    """Open-loop wall time: the same start as `simulate`, then all steps in one C call."""
    m = model.mj
    b = mujoco.batch.Batch(m, nsim=len(qpos), nthread=0, persistent=True)
    b.reset()
    bound = BatchViews(b)
    q = qpos.copy()
    q[:, model.dof("pelvis_ty")] = place_on_ground(b, bound, model, q, 1.0)
    bound.qpos[:], bound.qvel[:] = q, qvel
    bound.act[:, m.actuator_actadr[model.muscle_ids]] = 0.01
    bound.ctrl[:, model.muscle_ids] = 0.01
    b.forward()
    n = round(seconds / m.opt.timestep)
    t0 = time.perf_counter()
    b.step(nstep=n)
    return time.perf_counter() - t0


def _closed(model: Model, qpos: np.ndarray, qvel: np.ndarray, seconds: float,
            controller: object) -> float:
    cfg = SimConfig(duration=seconds, fall_fraction=0.0)
    t0 = time.perf_counter()
    simulate(model, controller, qpos, qvel, config=cfg)  # type: ignore[arg-type]
    return time.perf_counter() - t0


def _reflex(K: int):  # noqa: ANN202
    from gaitopt.controller import ReflexController
    from gaitopt.problem import build_problem
    from gaitopt.scenario import load_scenario
    problem = build_problem(load_scenario(SCENARIO))
    theta = np.tile(problem.params.mean, (K, 1))
    q, v = problem.initial_qpos(theta)
    return problem.model, ReflexController(problem.model, problem.table, theta,
                                           control_rate=200.0), q, v


def _read_baseline(path: Path) -> dict[int, dict]:
    """Rows of an earlier `gaitopt bench --json` output, by world count."""
    if not path.is_file():
        raise DataError(f"{path}: baseline file not found")
    try:
        return {r["worlds"]: r for r in json.loads(path.read_text().splitlines()[-1])["rows"]}
    except (ValueError, KeyError, IndexError, TypeError) as e:
        raise DataError(f"{path}: not a `gaitopt bench --json` output ({e})") from None


def run_bench(*, worlds: list[int], seconds: float = 2.0, baseline: str | None = None) -> dict:
    """Measure each world count; returns per-world seconds per 10 s of gait."""
    base = _read_baseline(Path(baseline)) if baseline else {}  # fail before measuring
    model = load_model("h1922")
    pos, vel = default_init_state()
    cores = os.cpu_count() or 1
    rows = []
    for K in worlds:
        q, v = initial_state(model, pos, vel, K)
        scale = 10.0 / seconds / K
        a = _engine(model, q, v, seconds) * scale
        b = _closed(model, q, v, seconds, ConstantController(K, model.nmuscle)) * scale
        c = math.nan
        if SCENARIO.is_file():  # a source checkout: the shipped reflex scenario
            rm, rc, rq, rv = _reflex(K)
            c = _closed(rm, rq, rv, seconds, rc) * scale
        rows.append({"worlds": K, "engine_s_per_10s": a, "closed_loop_s_per_10s": b,
                     "reflex_s_per_10s": c, "ratio_closed_engine": b / a,
                     "ratio_reflex_engine": c / a,
                     "realtime_per_core_closed": 10.0 / (b * cores),
                     "realtime_per_core_reflex": 10.0 / (c * cores)})
    res = {"cores": cores, "timestep": model.mj.opt.timestep, "control_rate": 200.0,
           "simulated_seconds": seconds, "rows": rows, "target": "closed/engine <= 1.3 at K >= 17"}
    for r in rows:
        if r["worlds"] in base:
            r["vs_baseline"] = r["closed_loop_s_per_10s"] / base[r["worlds"]][
                "closed_loop_s_per_10s"]
    return res


def format_bench(res: dict) -> str:
    lines = [f"gaitopt bench: {res['cores']} cores, timestep {res['timestep'] * 1000:g} ms, "
             f"control {res['control_rate']:g} Hz; wall seconds per 10 s of gait, per world",
             "  worlds   engine   closed  reflex   closed/engine  reflex/engine  "
             "x real-time/core (closed, reflex)"]
    for r in res["rows"]:
        base = f"  ({r['vs_baseline']:.2f}x baseline)" if "vs_baseline" in r else ""
        lines.append(f"  {r['worlds']:6d}  {r['engine_s_per_10s']:7.4f}  "
                     f"{r['closed_loop_s_per_10s']:7.4f} {r['reflex_s_per_10s']:7.4f}   "
                     f"{r['ratio_closed_engine']:10.2f}   {r['ratio_reflex_engine']:12.2f}   "
                     f"{r['realtime_per_core_closed']:8.1f}, "
                     f"{r['realtime_per_core_reflex']:.1f}{base}")
    lines.append(f"  target: {res['target']}")
    return "\n".join(lines)
