"""One `gaitopt run` with its seeds spread over a Dask cluster, in seed groups.

Seeds of a `LockstepCMA` are independent (each has its own RNG and CMA state), so a run
of S seeds can be split into groups (``optimizer.first_seed``/``optimizer.seeds``), each
group optimised by one worker, and the groups' optimisers merged back into one: the
merged run has the same per-seed histories, best seed and summary as the run with all
seeds in lockstep, and its folder is a normal run folder (``gaitopt run --resume`` with
more ``--generations`` continues it). Each group checkpoints like a single run, in
``<out>/groups/``, so the group of a lost worker resumes from its checkpoint.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from pathlib import Path

from gaitopt.errors import Interrupted, ScenarioError, on_fault
from gaitopt.optimiser import LockstepCMA
from gaitopt.optimiser.progress import Progress
from gaitopt.optimiser.state import loads
from gaitopt.problem import build_problem
from gaitopt.problem.scenario import load_scenario
from gaitopt.runfolder import RunFolder
from gaitopt.runfolder.run import finish, open_optimiser
from gaitopt.sweep.distributed import connect
from gaitopt.sweep.engine import RunJob, check_folder

__all__ = ["run_seed_groups"]


def group_folder(out_dir: Path, overrides: list[str]) -> Path:
    """``out_dir/groups/seeds_<first>-<last>``: the run folder of one seed group."""
    last = {o.split("=", 1)[0]: o.split("=", 1)[1] for o in overrides if "=" in o}  # last wins
    first, n = int(last["optimizer.first_seed"]), int(last["optimizer.seeds"])
    return out_dir / "groups" / f"seeds_{first:03d}-{first + n - 1:03d}"


def _seed_group_task(path: str, overrides: list[str], folder: str) -> bytes:
    """Worker side: optimise one seed group in its run folder, from its checkpoint if it
    has one (a lost worker's group resumes there); the final checkpoint's bytes."""
    d = Path(folder)
    scenario = load_scenario(Path(path), overrides)
    check_folder(RunJob(d.name, scenario, tuple(overrides)), d)
    problem = build_problem(scenario)
    rf = RunFolder(d)
    with rf.lock():  # a lost worker's lock goes with its process
        opt, note = open_optimiser(d, scenario, problem, overrides)
        progress = Progress(opt, rf.log_file, lambda m: None, scenario.simulation.duration)
        progress.file.write(note + "\n")
        try:
            opt.run(lambda X: problem.cost(X, generation=opt.generation), on_generation=progress,
                    checkpoint=rf.write_checkpoint)
        finally:
            progress.close()
        return opt.dumps()


@contextlib.contextmanager
def _interrupt_note(out_dir: Path) -> Iterator[None]:
    kept = f"the seed groups keep their checkpoints in {out_dir / 'groups'}"
    try:
        with on_fault(f"{kept}: {{fix}}, then run the same command again"):
            yield
    except KeyboardInterrupt:
        raise Interrupted(f"{kept}: run the same command again to continue") from None


def run_seed_groups(path: Path, *, overrides: list[str], out_dir: Path, group_size: int,
                    address: str | None = None, security: str | Path | None = None,
                    log: Callable[[str], None] = lambda m: None) -> dict:
    """Optimise a scenario with its seeds in groups of ``group_size`` on Dask workers.

    Args:
      path: the scenario file (readable by the workers at the same path).
      overrides: dotted overrides, as for `gaitopt run`.
      out_dir: the run folder (created). Each group checkpoints in its own run folder
        ``out_dir/groups/seeds_<first>-<last>``, which the workers must reach at the
        same path (a shared file system; always so on a LocalCluster): a task that
        Dask reruns after its worker was lost resumes from there, and so does the
        same command run again.
      group_size: seeds per task.
      address: Dask scheduler; None starts a LocalCluster on 127.0.0.1.
      security: YAML of Dask TLS settings for ``address`` (see `distributed.connect`).
      log: progress lines.

    Returns:
      The run's summary (as `gaitopt.runfolder.run.finish` writes it).
    """
    scenario = load_scenario(path, overrides)
    if scenario.stages:
        raise ScenarioError(f"{path}: stages: a staged scenario runs with the local "
                            "executor; --executor dask takes a single-stage scenario")
    opt = scenario.optimizer
    if opt.racing is not None and group_size < opt.seeds:
        raise ScenarioError(f"{path}: optimizer.racing: seed groups on Dask race each group on "
                            "its own, not the run's seeds together; use the local executor, or "
                            f"--seed-group {opt.seeds} (one group)")
    firsts = range(opt.first_seed, opt.first_seed + opt.seeds, group_size)
    groups = [[*overrides, f"optimizer.first_seed={f}",
               f"optimizer.seeds={min(group_size, opt.first_seed + opt.seeds - f)}"]
              for f in firsts]
    with connect(address, security, log) as client, _interrupt_note(out_dir):
        log(f"dask: {opt.seeds} seeds in {len(groups)} groups -> {address or 'local cluster'}")
        folders = [group_folder(out_dir, g) for g in groups]
        futures = [client.submit(_seed_group_task, str(path), g, str(f), pure=False)
                   for g, f in zip(groups, folders)]
        parts = [loads(fut.result(), where=RunFolder(f).checkpoint_file)
                 for fut, f in zip(futures, folders)]
    merged = LockstepCMA.merge(parts)
    rf = RunFolder.open_new(out_dir)
    with rf.lock():
        rf.write_header(scenario.mapping, list(overrides), source=path)
        rf.write_checkpoint(merged)
        return finish(build_problem(scenario), merged, out_dir)
