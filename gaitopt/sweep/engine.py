"""Shared-batch executor: the CMA-ES of several runs advance in lockstep on one batch.

All runs of a weight sweep share the model, the controller and the parameters; only
``objective.weights`` differ. Each generation, every active run's `LockstepCMA` is
asked for its (S*lambda x P) candidates, they are stacked into one (sum S*lambda x P)
batch and simulated by one `Problem.simulate_draws` call, and each run scores its own
slice with its own objective and tells its optimiser: the same ask, cost and tell as
`gaitopt run`, so a run gives bit-identical results alone or in a batch.

Each run keeps a `gaitopt run` folder (scenario.yaml, overrides.txt, checkpoint.json,
seeds/, run.log and, when finished, summary.json, best.par, trajectory.npz, ...), so
``gaitopt run --resume`` works on it as well. Finished = summary.json exists.
"""

from __future__ import annotations

import collections
import contextlib
import dataclasses
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import yaml

from gaitopt.errors import ScenarioError, on_interrupt
from gaitopt.optimiser import LockstepCMA
from gaitopt.optimiser.progress import Progress
from gaitopt.problem import Problem
from gaitopt.problem.scenario import Scenario
from gaitopt.runfolder import RunFolder
from gaitopt.runfolder.output import write_seed_files
from gaitopt.runfolder.run import finish, open_optimiser
from gaitopt.simulation.trajectory import ARRAY_FIELDS, Trajectory

__all__ = ["RunJob", "OnCheckpoint", "check_folder", "is_finished", "run_group", "slice_worlds",
           "MSG_CHANGED"]

# new draws every generation: the runs of a batch are at different generations
MSG_RESEED = ("{path}: objective.noise.reseed: a sweep simulates its runs' draws together; "
              "use reseed: never")

MSG_CHANGED = ("{folder}: scenario.yaml differs from run {run_id} of this sweep (were the "
               "scenario, `set:` or --set changed?); use another --out, or delete the folder "
               "to rerun it")


@dataclasses.dataclass(frozen=True)
class RunJob:
    """A run to execute: its id, its scenario (with its weights) and its overrides."""

    run_id: str
    scenario: Scenario
    overrides: tuple[str, ...]


# called after a run's checkpoint is written: (job, run folder, generation)
OnCheckpoint = Callable[[RunJob, Path, int], None]


@dataclasses.dataclass
class _Active:
    job: RunJob
    folder: Path
    problem: Problem
    opt: LockstepCMA
    progress: Progress
    hold: contextlib.ExitStack  # the run folder's writer's lock (RunFolder.lock)


def is_finished(folder: Path) -> bool:
    return RunFolder(folder).is_finished()


def slice_worlds(traj: Trajectory, start: int, stop: int) -> Trajectory:
    """Worlds start..stop-1 of a batch, as a batch of their own."""
    return dataclasses.replace(traj, **{f: getattr(traj, f)[start:stop]
                                        for f in ARRAY_FIELDS if f != "time"})


def _same_mapping(folder: Path, mapping: dict) -> bool:
    stored = RunFolder(folder).read_scenario()
    return stored == yaml.safe_load(yaml.safe_dump(mapping, sort_keys=False, width=100))


def check_folder(job: RunJob, folder: Path) -> None:
    """An existing run folder must hold this job's scenario (else ScenarioError)."""
    if RunFolder(folder).scenario_file.is_file() and not _same_mapping(folder,
                                                                        job.scenario.mapping):
        raise ScenarioError(MSG_CHANGED.format(folder=folder, run_id=job.run_id))


def _open(base: Problem, job: RunJob, folder: Path, log: Callable[[str], None]) -> _Active:
    """Resume a run folder from its checkpoint, or start it, holding it as its writer."""
    problem = dataclasses.replace(base, scenario=job.scenario)
    check_folder(job, folder)
    rf = RunFolder(folder)
    hold = contextlib.ExitStack()
    hold.enter_context(rf.lock())
    try:
        return _open_held(problem, job, folder, log, hold)
    except BaseException:
        hold.close()
        raise


def _open_held(problem: Problem, job: RunJob, folder: Path, log: Callable[[str], None],
               hold: contextlib.ExitStack) -> _Active:
    opt, note = open_optimiser(folder, job.scenario, problem, list(job.overrides))
    if note.startswith("resuming"):
        log(f"{job.run_id}: resuming at generation {opt.generation}")
    progress = Progress(opt, RunFolder(folder).log_file, lambda m: None,
                        job.scenario.simulation.duration)
    return _Active(job, folder, problem, opt, progress, hold)


def _generation(base: Problem, active: list[_Active], on_checkpoint: OnCheckpoint
                ) -> tuple[int, float]:
    """One generation of every active run over one simulation batch: (worlds, wall s)."""
    t0 = time.perf_counter()
    xs = [a.opt.ask() for a in active]
    traj = base.simulate_draws(np.concatenate(xs))
    n = base.scenario.objective.draws
    start = 0
    for a, x in zip(active, xs, strict=True):
        part = slice_worlds(traj, start, start + len(x) * n)
        start += len(x) * n
        logs = a.opt.tell(*a.problem.score(part))
        saved = a.opt.generation % a.opt.config.checkpoint_every == 0 or not a.opt.running
        if saved:
            RunFolder(a.folder).write_checkpoint(a.opt)
        a.progress(logs, time.perf_counter() - t0)
        if saved:  # after the generation's run.log line: the folder is whole
            on_checkpoint(a.job, a.folder, a.opt.generation)
    return start, time.perf_counter() - t0


def _close(a: _Active) -> None:
    try:
        write_seed_files(a.folder, a.opt, a.problem.params)
        a.progress.close()
    finally:
        a.hold.close()


def run_group(base: Problem, jobs: list[RunJob], *, root: Path, max_parallel: int,
              log: Callable[[str], None] = lambda m: None,
              on_finished: Callable[[RunJob, Path], None] = lambda j, p: None,
              on_checkpoint: OnCheckpoint = lambda j, p, g: None) -> None:
    """Run jobs into ``root/<run_id>/``, up to ``max_parallel`` sharing each batch.

    A finished run (summary.json) is skipped; an interrupted one resumes from its
    checkpoint. A run that stops makes room for the next pending one, so the batch
    stays full. On Ctrl-C every active run's last complete state is checkpointed.

    Args:
      base: the problem all jobs share (model, controller, parameters, simulation).
      jobs: runs whose scenarios differ from ``base.scenario`` only in ``objective``.
      root: folder of the run folders.
      max_parallel: runs per batch (>= 1).
      log: one line per generation of the batch, and one per started/finished run.
      on_finished: called after a run's folder is complete.
      on_checkpoint: called after each checkpoint of a run (every
        ``optimizer.checkpoint_every`` generations and at its end, not on Ctrl-C) with
        the job, its folder (whole: checkpoint and run.log) and the generation; the Dask
        executor sends the newest state off the worker with it.
    """
    if base.scenario.objective.noise.reseed != "never":  # plan_sweep refuses it first
        raise ScenarioError(MSG_RESEED.format(path=base.scenario.path))
    pending = collections.deque(j for j in jobs if not is_finished(root / j.run_id))
    active: list[_Active] = []

    def save() -> None:  # each run as it is: told, or asked only
        for a in active:
            RunFolder(a.folder).write_checkpoint(a.opt)

    try:
        with on_interrupt(save):
            while pending or active:
                while pending and len(active) < max_parallel:
                    job = pending.popleft()
                    active.append(_open(base, job, root / job.run_id, log))
                running = [a for a in active if a.opt.running]
                if running:
                    k, wall = _generation(base, running, on_checkpoint)
                    best = ", ".join(f"{a.job.run_id} {min(a.opt.best_f.values()):.4g}"
                                     for a in running)
                    log(f"batch: {len(running)} runs, {k} worlds, {wall:.1f} s "
                        f"({k / wall:.0f} ev/s); gen/best: "
                        + ", ".join(f"{a.opt.generation}" for a in running) + f" | {best}")
                for a in [a for a in active if not a.opt.running]:
                    active.remove(a)
                    with a.hold:  # released once its results are written
                        a.progress.close()
                        write_seed_files(a.folder, a.opt, a.problem.params)
                        summary = finish(a.problem, a.opt, a.folder)
                    log(f"{a.job.run_id}: finished, fitness {summary['fitness']:.4f}"
                        f"{' (fell)' if summary['fell'] else ''}")
                    on_finished(a.job, a.folder)
    finally:
        for a in active:
            _close(a)
