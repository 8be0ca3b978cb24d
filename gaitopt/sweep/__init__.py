"""`gaitopt sweep weights`: the study's objective-function search, resumable and batched.

The sweep config (`SweepConfig`, see scenarios/sweep_weights.yaml) enumerates the runs
(`enumerate_runs`): the single criteria, every "CoT + additional criteria" weighting
and ExpTrack. Each run is a `gaitopt run` optimisation of the scenario with that
run's ``objective.weights``, in ``<out>/runs/<run_id>/``, followed by the evaluation
(``evaluation.json``). The sweep table (``sweep.csv``, ``sweep.md``) and the selection
(``selection.json``) are rebuilt from the run folders after every finished run, so a
stopped sweep loses nothing: started again, it skips finished runs and resumes
interrupted ones from their checkpoints.

Executors: ``local`` runs up to ``max_parallel_runs`` runs in lockstep over shared
simulation batches (`engine.run_group`); ``dask`` sends groups of runs to the workers
of a Dask distributed cluster (`distributed.run_on_dask`). Both give the same table.
`run_seed_groups` spreads the seeds of one run over a Dask cluster instead.
"""

from __future__ import annotations

import argparse
import copy
import dataclasses
import json
import os
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from gaitopt.config import apply_overrides, load_mapping
from gaitopt.errors import GaitoptError, Interrupted, ScenarioError, on_fault
from gaitopt.problem.paths import stored_overrides
from gaitopt.problem.scenario import Scenario, scenario_from_mapping
from gaitopt.runfolder import RunFolder
from gaitopt.runfolder.files import write_text
from gaitopt.sweep.config import (
    RunSpec,
    SweepConfig,
    enumerate_runs,
    load_sweep_config,
    run_id,
    sweep_config_from_mapping,
)
from gaitopt.sweep.engine import MSG_RESEED, RunJob, check_folder, is_finished, run_group
from gaitopt.sweep.seeds import run_seed_groups
from gaitopt.sweep.table import format_table, select, table_rows, write_table

__all__ = ["SweepConfig", "RunSpec", "SweepPlan", "load_sweep_config",
           "sweep_config_from_mapping", "enumerate_runs", "run_id", "plan_sweep", "run_sweep",
           "rebuild_table", "cli_sweep", "run_seed_groups", "EXECUTORS"]

EXECUTORS = ("local", "dask")


@dataclasses.dataclass(frozen=True)
class SweepPlan:
    """A sweep ready to run: its config, scenario, overrides and runs."""

    config: SweepConfig
    scenario_path: Path
    overrides: tuple[str, ...]  # applied to every run (config `set:` first, then --set)
    base_mapping: dict  # the scenario with includes and overrides merged
    base: Scenario  # the scenario as given (its own weights), validated
    runs: tuple[RunSpec, ...]

    def scenario(self, spec: RunSpec) -> Scenario:
        """The run's scenario: the base mapping with ``objective.weights`` replaced."""
        m = copy.deepcopy(self.base_mapping)
        m["objective"] = {**(m.get("objective") or {}), "weights": dict(spec.weights)}
        return scenario_from_mapping(m, path=self.scenario_path)

    def job(self, spec: RunSpec) -> RunJob:
        w = json.dumps(spec.weights, separators=(",", ":"))
        return RunJob(spec.run_id, self.scenario(spec), (*self.overrides, f"objective.weights={w}"))


def plan_sweep(config: SweepConfig, *, scenario: str | Path | None = None,
               overrides: list[str] = ()) -> SweepPlan:
    """Validate the scenario with the sweep's overrides and enumerate the runs."""
    path = Path(scenario or config.scenario)
    ov = (*config.overrides(), *overrides)
    mapping = apply_overrides(load_mapping(path), list(ov), where=str(path))
    base = scenario_from_mapping(mapping, path=path)
    if base.objective.noise.reseed != "never":
        raise ScenarioError(MSG_RESEED.format(path=path))
    if base.stages:
        raise ScenarioError(f"{path}: stages: a sweep run is a single stage; sweep a "
                            "scenario without a stage list")
    return SweepPlan(config, path, ov, mapping, base, tuple(enumerate_runs(config)))


def rebuild_table(plan: SweepPlan, out_dir: Path) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """Rows and selection from the run folders; writes sweep.csv, sweep.md, selection.json."""
    rows = table_rows(list(plan.runs), out_dir / "runs", plan.base.evaluation)
    sel = select(rows)
    write_table(out_dir, rows, sel)
    return rows, sel


def _write_plan(plan: SweepPlan, out_dir: Path) -> None:
    c = plan.config
    d = {"scenario": os.path.relpath(plan.scenario_path.resolve(), out_dir.resolve()),
         "overrides": stored_overrides(list(plan.overrides), plan.scenario_path),
         "base": c.base, "base_weight": c.base_weight, "criteria": list(c.criteria),
         "weights": list(c.weights), "single_criteria": c.single_criteria,
         "exptrack": c.exptrack, "grid_up_to": c.grid_up_to,
         "weightings": [dict(w) for w in c.weightings], "max_parallel_runs": c.max_parallel_runs,
         "runs": [s.run_id for s in plan.runs]}
    write_text(out_dir / "sweep.yaml", yaml.safe_dump(d, sort_keys=False, width=100))


def run_sweep(plan: SweepPlan, *, out_dir: Path, executor: str = "local",
              scheduler: str | None = None, security: str | Path | None = None,
              workers: int | None = None,
              log: Callable[[str], None] = lambda m: None) -> dict[str, Any]:
    """Run (or finish) every run of the plan into ``out_dir``; returns table and selection.

    Args:
      plan: from `plan_sweep`.
      out_dir: the sweep folder (created; reused to resume).
      executor: "local" (shared batches of ``max_parallel_runs`` runs) or "dask".
      scheduler: Dask scheduler address for "dask"; None starts a LocalCluster on
        127.0.0.1.
      security: YAML of Dask TLS settings for ``scheduler`` (docs/reliability.md).
      workers: worker processes of the LocalCluster started for "dask" without
        ``scheduler`` (default 1).
      log: progress lines.
    """
    if executor not in EXECUTORS:
        raise ScenarioError(f"--executor: expected one of {', '.join(EXECUTORS)}, got {executor!r}")
    again = (f"finished runs are kept and interrupted ones resume from their checkpoints: "
             f"{{fix}}, then run the same command again ({out_dir})")
    with on_fault(again), RunFolder(out_dir).lock():  # one writer (each run holds its own too)
        return _run_sweep(plan, out_dir, executor, scheduler, security, workers, log)


def _run_sweep(plan: SweepPlan, out_dir: Path, executor: str, scheduler: str | None,
               security: str | Path | None, workers: int | None,
               log: Callable[[str], None]) -> dict[str, Any]:
    runs_dir = out_dir / "runs"
    runs_dir.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    for s in plan.runs:  # finished runs too: the table must not mix settings
        if (runs_dir / s.run_id).is_dir():
            check_folder(plan.job(s), runs_dir / s.run_id)
    _write_plan(plan, out_dir)  # once the folder's runs agree with it
    rebuild_table(plan, out_dir)
    todo = [s for s in plan.runs if not is_finished(runs_dir / s.run_id)]
    log(f"sweep: {len(plan.runs)} runs, {len(plan.runs) - len(todo)} done, {len(todo)} to run "
        f"-> {out_dir}")
    n = plan.config.max_parallel_runs
    jobs = [plan.job(s) for s in todo]

    def finished(job: RunJob, folder: Path) -> None:
        rows, sel = rebuild_table(plan, out_dir)
        log(f"sweep: {sel['done']}/{sel['total']} runs done")

    try:
        if jobs and executor == "local":
            from gaitopt.problem import build_problem
            run_group(build_problem(jobs[0].scenario), jobs, root=runs_dir, max_parallel=n,
                      log=log, on_finished=finished)
        elif jobs:
            from gaitopt.sweep.distributed import run_on_dask
            groups = [jobs[i:i + n] for i in range(0, len(jobs), n)]
            run_on_dask(groups, runs_dir=runs_dir, address=scheduler, max_parallel=n,
                        security=security, workers=workers, log=log, on_finished=finished)
    except KeyboardInterrupt:
        raise Interrupted(f"finished runs are kept and interrupted ones resume from their "
                          f"checkpoints: run the same command again ({out_dir})") from None
    finally:  # also on Ctrl-C: the table shows what is done and what was interrupted
        rows, sel = rebuild_table(plan, out_dir)
    return {"out_dir": str(out_dir), "executor": executor, "wall_s": time.perf_counter() - t0,
            "runs": len(rows), "done": sel["done"], "table": rows, "selection": sel}


def _dry_run(plan: SweepPlan) -> tuple[dict[str, Any], str]:
    counts = {k: sum(s.kind == k for s in plan.runs) for k in ("single", "combination",
                                                                "tracking")}
    runs = [{"run_id": s.run_id, "kind": s.kind, "form": s.form, "weights": s.weights}
            for s in plan.runs]
    opt = plan.base.optimizer
    lines = [f"{i + 1:4d}  {s.kind:<12} {s.run_id}" for i, s in enumerate(plan.runs)]
    lines.append(f"{len(plan.runs)} runs ({counts['single']} single-criterion, "
                 f"{counts['combination']} {plan.config.base}-based, {counts['tracking']} "
                 f"ExpTrack) of {plan.scenario_path}: {opt.seeds} seeds x up to "
                 f"{opt.generations} generations, {plan.base.simulation.duration:g} s simulations")
    return {"dry_run": True, "count": len(plan.runs), "counts": counts,
            "scenario": str(plan.scenario_path), "overrides": list(plan.overrides),
            "runs": runs}, "\n".join(lines)


def cli_sweep(args: argparse.Namespace, *, log: Callable[[str], None]
              ) -> tuple[dict[str, Any], str]:
    """`gaitopt sweep weights`: (JSON-ready result, human-readable text)."""
    if args.what != "weights":
        raise ScenarioError(f"gaitopt sweep: unknown sweep '{args.what}' (valid: weights)")
    if args.scheduler and args.executor != "dask":
        raise ScenarioError("--scheduler: only with --executor dask")
    security = getattr(args, "security", None)
    if security and not args.scheduler:
        raise ScenarioError("--security: only with --scheduler")
    workers = getattr(args, "workers", None)
    if workers is not None and args.executor != "dask":
        raise GaitoptError("--workers: only with --executor dask")
    if workers is not None and args.scheduler:
        from gaitopt.sweep.distributed import MSG_WORKERS
        raise GaitoptError(MSG_WORKERS)
    config = load_sweep_config(args.config)
    plan = plan_sweep(config, scenario=args.scenario, overrides=list(args.set or []))
    if args.dry_run:
        return _dry_run(plan)
    name = Path(args.config).stem if args.config else "sweep_weights"
    out = Path(args.out) if args.out else Path("runs") / "sweeps" / name  # git-ignored
    res = run_sweep(plan, out_dir=out, executor=args.executor, scheduler=args.scheduler,
                    security=security, workers=workers, log=log)
    human = format_table(res["table"], res["selection"])
    return res, human + (f"\nsweep folder {out} ({res['wall_s']:.0f} s)\n"
                         f"next: gaitopt report {out}")
