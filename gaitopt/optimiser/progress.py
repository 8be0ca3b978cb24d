"""The progress reporter of a `LockstepCMA` run: one status line per generation."""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from gaitopt.optimiser import GenerationLog, LockstepCMA
from gaitopt.optimiser.diagnostics import seed_diagnostics

__all__ = ["Progress"]


class Progress:
    """Reporter: one status line per generation to `log` and appended to the file `path`."""

    def __init__(self, opt: LockstepCMA, path: Path, log: Callable[[str], None],
                 sim_seconds: float) -> None:
        self.opt, self.log, self.sim_seconds = opt, log, sim_seconds
        self.file = open(path, "a")  # noqa: SIM115 (closed in close())
        self.t_start = time.perf_counter()
        self.gen0 = opt.generation

    def __call__(self, logs: list[GenerationLog], wall: float) -> None:
        o = self.opt
        best = min(o.best_f.values())
        med = float(np.median([g.median for g in logs]))
        nev = len(logs) * o.lam
        fails = sum(g.failed for g in logs)
        done = o.generation - self.gen0
        per_gen = (time.perf_counter() - self.t_start) / max(done, 1)
        left = (o.config.generations - o.generation) * per_gen
        line = (f"gen {o.generation:5d}/{o.config.generations}  best {best:10.4f}  "
                f"median {med:10.4f}  sigma {np.mean([g.sigma for g in logs]):.3g}  "
                f"seeds {len(o.running):2d}/{len(o.seeds)}  {nev / wall:6.1f} ev/s  "
                f"<= {nev * self.sim_seconds / wall:5.0f}x real-time  "
                f"fail {fails}  left <= {left / 60:.1f} min  "
                f"axes {max(g.axis_ratio for g in logs):.3g}  "
                f"std/|mean| {np.median([g.std_ratio for g in logs]):.2g}  "
                f"shrink {np.median([g.shrink for g in logs]):.2g}  "
                f"fell {np.mean([g.fell for g in logs]):.2f}")
        self._emit(line)

    def verdicts(self) -> None:
        """One line per seed once the run ended: its verdict, stop reason and diagnostics."""
        for s in self.opt.seeds:
            d = seed_diagnostics(self.opt, s)
            line = (f"seed {s}: {d['verdict']} ({d['stop']}) best {d['best']:.6g} after "
                    f"{d['generations']} generations, {d['evaluations']} evaluations")
            if "sigma" in d:
                line += (f"; sigma {d['sigma']:.3g}, axes {d['axis_ratio']:.3g}, std/|mean| "
                         f"{d['std_ratio']:.2g}, shrink {d['shrink']:.2g}, "
                         f"{d['since_best']} since its best")
            self._emit(line)

    def _emit(self, line: str) -> None:
        """A line to the log and to run.log (flushed: run.log is followed while it runs)."""
        self.log(line)
        self.file.write(line + "\n")
        self.file.flush()

    def close(self) -> None:
        self.file.close()
