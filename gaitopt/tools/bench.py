"""`gaitopt bench`: the cost of simulating walking worlds, engine against closed loop.

Every measurement runs `Problem.simulate` of the shipped scenario on K copies of
the shipped gait (`results/h1922_gait/stage9_10s/best.par`), each with a small
jitter of its parameters, so the worlds walk and stay alive, as the good part of
a CMA-ES population does, recording what the optimiser records. While it runs,
the time inside `Batch.step` (engine), `Batch.forward` (setup: placing the worlds
on the ground) and the controller's `step` is summed; the rest is observation,
recording and the loop. The engine limit is step + setup. CPU use is
(user + sys) / wall of the process.

The measurement uses only the public API (`load_scenario`, `build_problem`,
`Problem.simulate`), so `--baseline DIR` runs the very same code against another
source checkout (e.g. `git archive <commit> | tar -x -C DIR`) in a subprocess,
interleaved with this one: before and after then come from one run. `--baseline
F.json` compares with an earlier `gaitopt bench --json` instead. docs/performance.md
explains how to read the numbers.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

__all__ = ["measure", "run_bench", "format_bench"]

SCENARIO = "scenarios/h1922_rigid.yaml"  # the shipped gait's model
GAIT = "results/h1922_gait/stage9_10s/best.par"
# the models `--muscles` measures: (scenario, its walking gait, overrides)
MODELS = {
    "rigid": (SCENARIO, GAIT, []),
    # the same gait and contact with compliant-tendon muscles (the muscles' own cost)
    "compliant": (SCENARIO, GAIT, ["model={name: h1922, muscles: compliant, contact: mujoco}"]),
    # the default model (compliant + hunt_crossley) on its own 10 s walk
    "default": ("scenarios/h1922.yaml", "results/h1922_compliant/curriculum/03_wide/best.par",
                []),
    # the shipped predictive gait of the study's optimum, and the same with the double-support
    # terms (issue 36): what those terms cost the closed loop
    "predictive": ("scenarios/h1922.yaml", "results/h1922_predictive/best.par", []),
    "predictive_ds": ("scenarios/h1922_predictive_ds.yaml",
                      "results/h1922_predictive_ds/best.par", []),
    # with the knee gate, the 5 deg knee limit and the vasti's slack fibre as well
    "predictive_knee": ("scenarios/h1922_predictive_knee.yaml",
                        "results/h1922_predictive_knee/best.par", []),
}
SHORT = {"compliant": "compl", "default": "dflt", "predictive": "pred", "predictive_ds": "predds",
         "predictive_knee": "predkn"}
METHOD = "walking-worlds-v2"


def checkout(root: Path | None = None) -> Path:
    """`root` or the working directory, which must be a gaitopt checkout: the shipped
    scenario and gait that bench and `model --check` run are not in the installed package."""
    root = Path.cwd() if root is None else Path(root)
    if not (root / SCENARIO).is_file():
        from gaitopt.errors import DataError
        raise DataError(f"{root}: no {SCENARIO} here; run this in a gaitopt checkout (it uses "
                        "the shipped scenarios and results)")
    return root


class _Timer:
    """Wall (and process CPU) seconds summed over calls of the wrapped functions."""

    def __init__(self, cpu_clock=time.thread_time) -> None:  # noqa: ANN001
        self.engine = self.controller = self.setup = 0.0
        self.engine_cpu = self.controller_cpu = self.setup_cpu = 0.0
        self.clock = cpu_clock  # thread_time, unless a thread pool steps the batch

    def wrap(self, fn, field: str):  # noqa: ANN001, ANN202
        def timed(*a, **kw):  # noqa: ANN002, ANN003, ANN202
            t0, c0 = time.perf_counter(), self.clock()
            try:
                return fn(*a, **kw)
            finally:  # summed over the group threads, if several
                setattr(self, field, getattr(self, field) + time.perf_counter() - t0)
                cpu = f"{field}_cpu"
                setattr(self, cpu, getattr(self, cpu) + self.clock() - c0)
        return timed


def measure(K: int, *, seconds: float, nthread: int, overlap: bool = True,
            jitter: float = 1e-3, root: Path | None = None, muscles: str = "rigid",
            **physics: object) -> dict:
    """Simulate K jittered copies of the shipped gait for `seconds`; the timings.

    overlap: world groups side by side (SimConfig.overlap; older checkouts have only a
    thread pool). muscles: which of MODELS (rigid: the shipped gait's; compliant: the same
    with compliant tendons; default: the default model on its own gait; predictive and
    predictive_ds: the predictive gaits without and with the double-support terms;
    predictive_knee: with the knee gate, limit and slack fibre too). physics: SimConfig
    engine settings.
    """
    import mujoco.batch
    import numpy as np

    import gaitopt.controller as ctl
    from gaitopt.controller.params import read_par
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario

    root = checkout(root)
    scenario, gait, over = MODELS[muscles]
    problem = build_problem(load_scenario(root / scenario, over))
    par = read_par(root / gait)
    spec = problem.params
    theta0 = np.array([par.best.get(n, m) for n, m in zip(spec.names, spec.mean)])
    noise = np.random.default_rng(K).standard_normal((K, len(theta0)))
    noise[0] = 0.0  # world 0 is the shipped gait itself
    theta = theta0 + jitter * np.asarray(spec.std) * noise
    sim = problem.scenario.simulation
    if hasattr(sim, "overlap"):
        physics["overlap"] = overlap
    sim = dataclasses.replace(sim, duration=seconds, nthread=nthread, **physics)
    problem = dataclasses.replace(problem, scenario=dataclasses.replace(problem.scenario,
                                                                        simulation=sim))
    cores = nthread or os.cpu_count() or 1
    groups = getattr(sim, "overlap", False) and min(cores, K // 2) > 1
    timer = _Timer()  # thread CPU time: the engine's, unless a thread pool steps it
    saved = mujoco.batch.Batch, ctl.ReflexController.step

    class TimedBatch(saved[0]):
        step = timer.wrap(saved[0].step, "engine")
        forward = timer.wrap(saved[0].forward, "setup")  # placing on the ground, start

    mujoco.batch.Batch = TimedBatch
    ctl.ReflexController.step = timer.wrap(saved[1], "controller")
    try:
        problem.simulate(theta[:1], duration=0.05)  # warm-up (compilation, caches)
        timer.__init__()
        cpu0, t0 = os.times(), time.perf_counter()
        traj = problem.simulate(theta, **_optimiser_recording(problem))
        wall, cpu1 = time.perf_counter() - t0, os.times()
    finally:
        mujoco.batch.Batch, ctl.ReflexController.step = saved
    engine_model = getattr(sim, "engine_model", lambda mj: mj)  # absent in old checkouts
    world_s, sim_dt = K * seconds, engine_model(problem.model.mj).opt.timestep
    # core-seconds of the engine: summed over group threads, or wall x the pool's threads
    engine_core = (timer.engine + timer.setup) * (1 if groups else cores)
    # the engine's CPU time is measurable in the threads that step it: not in a pool's
    engine_cpu = timer.engine_cpu + timer.setup_cpu if groups or cores == 1 else 0.0
    return {"worlds": K, "nthread": nthread, "mode": "groups" if groups else "pool",
            "muscles": muscles, "parameters": len(spec.names),
            "parameters_from_gait": sum(n in par.best for n in spec.names),
            "simulated_s": seconds, "alive": int(traj.alive[:, -1].sum()),
            "engine_s": timer.engine, "controller_s": timer.controller, "setup_s": timer.setup,
            "engine_cpu_s": engine_cpu or math.nan, "controller_cpu_s": timer.controller_cpu,
            "total_s": wall,
            "us_per_world_step_engine_cpu": 1e6 * timer.engine_cpu / world_s * sim_dt,
            "realtime_per_core_engine": world_s / engine_core,
            "realtime_per_core": world_s / (wall * cores),
            "ratio_total_engine": wall * cores / engine_core,
            "cpu_s": (cpu := cpu1.user + cpu1.system - cpu0.user - cpu0.system),
            "realtime_per_cpu_s_engine": world_s / engine_cpu if engine_cpu else math.nan,
            # os.times() counts in clock ticks (10 ms): a short run can read 0
            "realtime_per_cpu_s": world_s / cpu if cpu else math.nan,
            "ratio_cpu_engine": cpu / engine_cpu if engine_cpu else math.nan,
            "cpu_use": cpu / wall,
            "load": os.getloadavg()[0]}


def _optimiser_recording(problem: object) -> dict:
    """Record what the optimiser records (its objective's channels), where supported."""
    import inspect
    try:
        from gaitopt.problem.objectives import fitness_channels
    except ImportError:  # an older checkout records everything, as its optimiser did
        return {}
    if "channels" not in inspect.signature(problem.simulate).parameters:
        return {}
    return {"channels": fitness_channels(problem.scenario.objective)}


def _measure_elsewhere(src: Path, K: int, nthreads: list[int], seconds: float) -> list[dict]:
    """`measure` for each thread count, by this file's code, on the gaitopt package in `src`."""
    code = ("import json, runpy, sys; ns = runpy.run_path(sys.argv[1]); "
            "print(json.dumps([ns['measure'](int(sys.argv[2]), root=ns['Path'].cwd(), "
            "seconds=float(sys.argv[3]), nthread=n) for n in json.loads(sys.argv[4])]))")
    env = {**os.environ, "PYTHONPATH": str(src)}
    out = subprocess.run([sys.executable, "-c", code, __file__, str(K), str(seconds),
                          json.dumps(list(nthreads))],
                         cwd=src, env=env, capture_output=True, text=True, check=False)
    if out.returncode != 0:
        from gaitopt.errors import DataError
        last = (out.stderr.strip().splitlines() or ["no output"])[-1]
        raise DataError(f"{src}: the baseline checkout could not be measured ({last})")
    return json.loads(out.stdout.strip().splitlines()[-1])


def _read_baseline(path: Path) -> dict[tuple[int, int], dict] | Path:
    """A source checkout (to measure) or rows of an earlier `--json` output."""
    from gaitopt.errors import DataError
    if path.is_dir():
        if not any((path / "gaitopt" / f).is_file()
                   for f in ("simulation.py", "simulation/__init__.py")):  # before/after 0.2
            raise DataError(f"{path}: not a gaitopt source checkout (no gaitopt/simulation)")
        return path
    if not path.is_file():
        raise DataError(f"{path}: baseline file not found")
    try:
        res = json.loads(path.read_text().splitlines()[-1])
        if res.get("method") != METHOD:
            raise ValueError(f"method {res.get('method')!r}, expected {METHOD!r}")
        return {(r["worlds"], r["nthread"]): r for r in res["rows"]}
    except (ValueError, KeyError, IndexError, TypeError, AttributeError) as e:
        raise DataError(f"{path}: not a `gaitopt bench --json` output ({e})") from None


def run_bench(*, worlds: list[int], seconds: float = 1.0, nthreads: list[int] = (1, 2),
              baseline: str | None = None, muscles: tuple[str, ...] = ("rigid",)) -> dict:
    """Measure each (world count, thread count); optionally a baseline beside it.

    With more than one thread this checkout is measured twice: world groups side by
    side (its default) and one batch on a thread pool (the baseline's only way).
    Muscle models other than rigid are measured in this checkout only, at 1 thread.
    """
    base = _read_baseline(Path(baseline)) if baseline else {}  # fail before measuring
    rows, base_rows = [], []
    for K in worlds:  # interleaved, so both see about the same machine load
        if isinstance(base, Path):
            base_rows += _measure_elsewhere(base, K, nthreads, seconds)
        for n in nthreads:
            rows.append(measure(K, seconds=seconds, nthread=n, overlap=True))
            if rows[-1]["mode"] == "groups":
                rows.append(measure(K, seconds=seconds, nthread=n, overlap=False))
        rows += [measure(K, seconds=seconds, nthread=1, muscles=m) for m in muscles
                 if m != "rigid"]
    if isinstance(base, dict):
        base_rows = [base[(r["worlds"], r["nthread"])] for r in rows
                     if r["mode"] != "pool" or r["nthread"] == 1
                     if (r["worlds"], r["nthread"]) in base]
    by = {(r["worlds"], r["nthread"]): r for r in base_rows}
    for r in rows:
        b = by.get((r["worlds"], r["nthread"])) if r["muscles"] == "rigid" else None
        if b:
            r["speedup_vs_baseline"] = r["realtime_per_core"] / b["realtime_per_core"]
            r["speedup_vs_baseline_cpu"] = r["realtime_per_cpu_s"] / b["realtime_per_cpu_s"]
    for table in (rows, base_rows):
        one = {r["worlds"]: r for r in table if r["nthread"] == 1
               and r.get("muscles", "rigid") == "rigid"}
        for r in table:
            if r["nthread"] != 1 and r["worlds"] in one:
                r["thread_speedup"] = one[r["worlds"]]["total_s"] / r["total_s"]
    return {"method": METHOD, "cores": os.cpu_count(), "rows": rows, "baseline": base_rows,
            "baseline_source": str(baseline) if baseline else None,
            "bars": "K >= 102: total <= 1.3 x engine; >= 2x the baseline's real time per core"}


def _mode(r: dict) -> str:
    m = r.get("muscles", "rigid")
    return r.get("mode", "pool") if m == "rigid" else SHORT[m]


def _table(rows: list[dict]) -> list[str]:
    out = ["                        --- wall [s] ----------------  --- CPU [s] ----------------"
           "  x real time per core  x real time per CPU-s",
           "  worlds thr mode   alive engine  setup  ctrl  total  engine  ctrl  total  total/eng"
           "  engine  total       engine  total   cpu use  load  thread-speedup  vs baseline"]
    for r in rows:
        sp = f"{r['thread_speedup']:6.2f}" if "thread_speedup" in r else "      "
        vb = (f"{r['speedup_vs_baseline']:.2f}x wall, {r['speedup_vs_baseline_cpu']:.2f}x CPU"
              if "speedup_vs_baseline" in r else "")
        out.append(
            f"  {r['worlds']:6d} {r['nthread']:3d} {_mode(r):6s} {r['alive']:5d}"
            f" {r['engine_s']:6.2f} {r['setup_s']:6.2f} {r['controller_s']:5.2f}"
            f" {r['total_s']:6.2f}  {r['engine_cpu_s']:6.2f} {r['controller_cpu_s']:5.2f}"
            f" {r['cpu_s']:6.2f}  {r['ratio_cpu_engine']:8.2f}"
            f"  {r['realtime_per_core_engine']:6.1f}"
            f" {r['realtime_per_core']:6.1f}       {r['realtime_per_cpu_s_engine']:6.1f}"
            f" {r['realtime_per_cpu_s']:6.1f}   {r['cpu_use']:7.2f} {r['load']:5.2f}  {sp}"
            f"          {vb}")
    return out


def format_bench(res: dict) -> str:
    rows = res["rows"]
    sec = rows[0]["simulated_s"] if rows else 0.0
    lines = [f"gaitopt bench: {res['cores']} cores; K walking worlds (shipped gait, jittered) "
             f"for {sec:g} s simulated; wall seconds per measurement", "this checkout:"]
    lines += _table(rows)
    if res["baseline"]:
        lines += [f"baseline ({res['baseline_source']}):"] + _table(res["baseline"])
    lines.append(f"  bars: {res['bars']}")
    return "\n".join(lines)

