"""One `gaitopt run` with its seeds spread over a Dask cluster, in seed groups.

Seeds of a `LockstepCMA` are independent (each has its own RNG and CMA state), so a run
of S seeds can be split into groups (``optimizer.first_seed``/``optimizer.seeds``), each
group optimised by one worker, and the groups' optimisers merged back into one: the
merged run has the same per-seed histories, best seed and summary as the run with all
seeds in lockstep, and its folder is a normal run folder (``gaitopt run --resume`` with
more ``--generations`` continues it).
"""

from __future__ import annotations

import contextlib
import dataclasses
import pickle
from collections.abc import Callable
from pathlib import Path

from gaitopt.optimiser import LockstepCMA
from gaitopt.results import CHECKPOINT, write_run_header, write_text
from gaitopt.scenario import load_scenario

__all__ = ["merge_seed_groups", "run_seed_groups"]


def merge_seed_groups(parts: list[LockstepCMA]) -> LockstepCMA:
    """One optimiser holding the seeds of ``parts`` (disjoint seed sets), in seed order."""
    merged: LockstepCMA = pickle.loads(parts[0].dumps())
    for p in parts[1:]:
        for table in ("es", "history", "best_x", "best_f", "best_extras", "stop_reason"):
            getattr(merged, table).update(getattr(p, table))
        merged.seeds += p.seeds
        merged.failed_total += p.failed_total
        merged.generation = max(merged.generation, p.generation)
    merged.seeds.sort()
    merged.config = dataclasses.replace(merged.config, first_seed=merged.seeds[0],
                                        seeds=len(merged.seeds))
    return merged


def _seed_group_task(path: str, overrides: list[str]) -> bytes:
    """Worker side: optimise one seed group; its LockstepCMA, pickled."""
    from gaitopt.problem import build_problem
    scenario = load_scenario(Path(path), overrides)
    problem = build_problem(scenario)
    spec = problem.params
    opt = LockstepCMA(spec.mean, spec.std, spec.lower, spec.upper, config=scenario.optimizer)
    opt.run(problem.evaluate)
    return opt.dumps()


def run_seed_groups(path: Path, *, overrides: list[str], out_dir: Path, group_size: int,
                    address: str | None = None, log: Callable[[str], None] = lambda m: None
                    ) -> dict:
    """Optimise a scenario with its seeds in groups of ``group_size`` on Dask workers.

    Args:
      path: the scenario file (readable by the workers at the same path).
      overrides: dotted overrides, as for `gaitopt run`.
      out_dir: the run folder (created).
      group_size: seeds per task.
      address: Dask scheduler; None starts a LocalCluster on 127.0.0.1.
      log: progress lines.

    Returns:
      The run's summary (as `gaitopt.run.finish` writes it).
    """
    from dask.distributed import Client

    from gaitopt.problem import build_problem
    from gaitopt.run import finish
    from gaitopt.sweep.distributed import local_cluster
    scenario = load_scenario(path, overrides)
    opt = scenario.optimizer
    firsts = range(opt.first_seed, opt.first_seed + opt.seeds, group_size)
    groups = [[*overrides, f"optimizer.first_seed={f}",
               f"optimizer.seeds={min(group_size, opt.first_seed + opt.seeds - f)}"]
              for f in firsts]
    with contextlib.ExitStack() as stack:
        if address is None:
            address = stack.enter_context(local_cluster())
        client = stack.enter_context(Client(address, timeout="20s"))
        log(f"dask: {opt.seeds} seeds in {len(groups)} groups -> {address}")
        futures = [client.submit(_seed_group_task, str(path), g, pure=False) for g in groups]
        parts = [pickle.loads(f.result()) for f in futures]
    merged = merge_seed_groups(parts)
    out_dir.mkdir(parents=True, exist_ok=True)
    write_run_header(out_dir, scenario.mapping, list(overrides))
    write_text(out_dir / CHECKPOINT, merged.dumps())
    return finish(build_problem(scenario), merged, out_dir)
