"""S seeds of CMA-ES (pycma) advancing in lockstep over one batched evaluation.

`ask` gives the candidates of every running seed stacked into one (S*lambda x P)
array; the caller evaluates them (the optimiser never imports MuJoCo and can be
tested on Rosenbrock) and gives the costs to `tell`, which splits them and tells
each seed; `step(cost)` is `tell(*cost(ask()))`. Each seed draws from its own
`np.random.Generator` (pycma's `randn` option), so interleaved seeds give the same
histories as separate runs. The whole state goes into a data-only checkpoint
(`dumps`/`load`: gaitopt.optimiser.state, gaitopt.optimiser.checkpoint).
"""

from __future__ import annotations

import copy
import dataclasses
import enum
import math
import time
from collections.abc import Callable

import cma
import numpy as np
from cma.logger import CMADataLogger

from gaitopt.errors import on_interrupt
from gaitopt.optimiser import checkpoint as ckpt
from gaitopt.optimiser.config import OptimizerConfig, RacingConfig
from gaitopt.optimiser.held import BLAS, interrupts_held

__all__ = ["OptimizerConfig", "RacingConfig", "StopReason", "GenerationLog", "LockstepCMA",
           "SeedState", "Cost"]  # the two configs live in gaitopt.optimiser.config

# cost(X (K x P)) -> (cost (K,), failed (K,) bool, extras dict of (K,) arrays)
Cost = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, dict[str, np.ndarray]]]




class StopReason(enum.Enum):
    RUNNING = "running"
    MAX_GENERATIONS = "max_generations"
    NO_PROGRESS = "no_progress"
    CMA = "cma"  # one of pycma's own termination criteria (tolfun, tolx, ...)
    RACED = "raced"  # ranked out by optimizer.racing


@dataclasses.dataclass(frozen=True)
class GenerationLog:
    """One generation of one seed."""

    seed: int
    generation: int
    best: float  # best of this generation
    median: float
    best_so_far: float
    sigma: float
    evaluations: int
    failed: int  # failed simulations in this generation
    # convergence diagnostics (-1: not recorded, in checkpoints of gaitopt < 0.2)
    axis_ratio: float = -1.0  # the covariance's longest / shortest axis (sqrt of its cond.)
    std_ratio: float = -1.0  # median over parameters of std / |mean|
    fell: float = -1.0  # fraction of the candidates that fell
    since_best: int = -1  # generations since best_so_far last improved
    shrink: float = -1.0  # median over parameters of std / its initial std


@dataclasses.dataclass(frozen=True)
class SeedState:
    """One seed of a `LockstepCMA`: what the rest of gaitopt reads of it."""

    seed: int
    best_f: float  # best fitness so far
    best_x: np.ndarray  # its parameters
    mean: np.ndarray  # the CMA-ES mean (pycma's xfavorite)
    stds: np.ndarray  # the coordinate standard deviations
    sigma: float
    stop: StopReason
    history: tuple[GenerationLog, ...]
    extras: dict[str, float]  # the best candidate's extras (noise seed, ...)
    evaluations: int


class _Randn:
    """pycma `randn` drawing from a seed's own Generator (picklable)."""

    def __init__(self, seed: int) -> None:
        self.rng = np.random.default_rng(seed)

    def __call__(self, *shape: int) -> np.ndarray:
        return self.rng.standard_normal(shape)


def _bounds(v: np.ndarray) -> list[float | None]:
    return [None if not np.isfinite(x) else float(x) for x in v]


class LockstepCMA:
    """pycma ask/tell over several seeds whose candidates are evaluated together.

    The loop, with the evaluation outside (as `step` runs it)::

        while opt.running:
            logs = opt.tell(*cost(opt.ask()))
    """

    def __init__(self, mean: np.ndarray, std: np.ndarray, lower: np.ndarray, upper: np.ndarray,
                 *, config: OptimizerConfig) -> None:
        # init_file only set `mean` and `std` (a path of this machine): not kept, not stored
        self.config = config = dataclasses.replace(config, init_file="")
        P = len(mean)
        self.lam = config.lam(P)
        self.seeds = list(range(config.first_seed, config.first_seed + config.seeds))
        bounded = np.isfinite(lower).any() or np.isfinite(upper).any()
        self.es = {}
        for s in self.seeds:
            opts = {"seed": np.nan, "randn": _Randn(s), "popsize": self.lam, "CMA_stds": std,
                    "verbose": -9, "maxiter": config.generations, "tolflatfitness": 10**9,
                    "verb_log": 0, "verb_disp": 0}
            if bounded:
                opts["bounds"] = [_bounds(lower), _bounds(upper)]
            with BLAS.limit(limits=1, user_api="blas"):
                self.es[s] = cma.CMAEvolutionStrategy(mean, config.sigma, opts)
        self.generation = 0
        self.history: dict[int, list[GenerationLog]] = {s: [] for s in self.seeds}
        self.best_x = {s: np.array(mean, float) for s in self.seeds}
        self.best_f = {s: math.inf for s in self.seeds}
        self.best_extras: dict[int, dict] = {s: {} for s in self.seeds}
        self.stop_reason = {s: StopReason.RUNNING for s in self.seeds}
        self.failed_total = 0
        self.asked: dict[int, np.ndarray] = {}  # per seed: candidates asked, not yet told

    @property
    def running(self) -> list[int]:
        return [s for s in self.seeds if self.stop_reason[s] is StopReason.RUNNING]

    @property
    def best_seed(self) -> int:
        return min(self.seeds, key=lambda s: self.best_f[s])

    def ask(self) -> np.ndarray:
        """This generation's candidates of every running seed, seed-major: (S*lambda x P).

        Until `tell`, asking again gives the same candidates; a checkpoint written
        between the two holds them, so a resumed run evaluates them again.
        """
        if not self.running:
            raise RuntimeError("ask(): every seed has stopped")
        with interrupts_held():
            for s in self.running:
                if s not in self.asked:
                    self.asked[s] = np.array(self.es[s].ask())
        return np.concatenate([self.asked[s] for s in self.seeds if s in self.asked])

    def tell(self, cost: np.ndarray, failed: np.ndarray, extras: dict[str, np.ndarray]
             ) -> list[GenerationLog]:
        """Finish the generation with what `ask`'s candidates scored, in its order.

        cost (K,) finite (map failures to a penalty first), failed (K,) bool, extras:
        (K,) arrays; the best candidate's extras are kept with each seed's best.
        Returns the log of each seed told.
        """
        run = [s for s in self.seeds if s in self.asked]
        if not run:
            raise RuntimeError("tell(): nothing was asked")
        cost = np.asarray(cost, float)
        if cost.shape != (len(run) * self.lam,):
            raise ValueError(f"tell(): expected {len(run) * self.lam} costs (the candidates "
                             f"of the last ask), got shape {cost.shape}")
        if not np.isfinite(cost).all():
            raise ValueError("tell(): non-finite costs; map failures to a penalty")
        with interrupts_held():
            self.generation += 1
            logs = [self._tell_seed(s, slice(i * self.lam, (i + 1) * self.lam), cost,
                                    np.asarray(failed), extras) for i, s in enumerate(run)]
            self.asked = {}
            self._race()
        return logs

    def _race(self) -> None:
        """optimizer.racing: at its generations, the worst running seeds stop (ties by seed)."""
        r = self.config.racing
        if r is None or self.generation not in r.at:
            return
        running = self.running
        n = max(r.min_seeds, math.ceil(r.keep * len(running)))
        for s in sorted(running, key=lambda s: (self._race_score(s), s))[n:]:
            self.stop_reason[s] = StopReason.RACED

    def _race_score(self, s: int) -> float:
        """Seed s's rank value under optimizer.racing.rank (lower is better)."""
        r, h = self.config.racing, self.history[s]
        if r is None or r.rank == "best":
            return self.best_f[s]
        return float(np.mean([g.best for g in h[-r.window:]])) if h else math.inf

    def _tell_seed(self, s: int, sl: slice, cost: np.ndarray, failed: np.ndarray,
                   extras: dict[str, np.ndarray]) -> GenerationLog:
        X, f = self.asked[s], cost[sl]
        self.es[s].tell(list(X), f.tolist())
        j = int(np.argmin(f))
        if f[j] < self.best_f[s]:
            self.best_f[s], self.best_x[s] = float(f[j]), X[j].copy()
            self.best_extras[s] = {k: v[sl][j].item() for k, v in extras.items()}
        nfail = int(failed[sl].sum())
        self.failed_total += nfail
        es, h = self.es[s], self.history[s]
        improved = not h or self.best_f[s] < h[-1].best_so_far
        D = np.asarray(es.sm.D, float)
        stds = es.stds
        std_ratio = np.median(stds / np.maximum(np.abs(es.mean), 1e-12))
        shrink = np.median(stds / (es.sigma0 * np.asarray(es.opts["CMA_stds"], float)))
        fell = np.asarray(extras["fell"][sl], float).mean() if "fell" in extras else -1.0
        log = GenerationLog(seed=s, generation=self.generation, best=float(f[j]),
                            median=float(np.median(f)), best_so_far=self.best_f[s],
                            sigma=float(es.sigma), evaluations=self.generation * self.lam,
                            failed=nfail, axis_ratio=float(D.max() / D.min()),
                            std_ratio=float(std_ratio), fell=float(fell),
                            since_best=0 if improved else h[-1].since_best + 1,
                            shrink=float(shrink))
        self.history[s].append(log)
        self._check_stop(s)
        return log

    def _check_stop(self, s: int) -> None:
        c, h = self.config, self.history[s]
        if self.generation >= c.generations:
            self.stop_reason[s] = StopReason.MAX_GENERATIONS
        elif len(h) > c.stop_window:
            old, new = h[-1 - c.stop_window].best_so_far, h[-1].best_so_far
            if (old - new) / max(abs(new), 1e-12) / c.stop_window < c.min_progress:
                self.stop_reason[s] = StopReason.NO_PROGRESS
        elif self.es[s].stop() and "maxiter" not in self.es[s].stop():
            self.stop_reason[s] = StopReason.CMA

    def step(self, cost: Cost) -> list[GenerationLog]:
        """One generation of every running seed: `tell(*cost(ask()))`."""
        return self.tell(*cost(self.ask()))

    def extend(self, generations: int) -> None:
        """A new generation limit: seeds stopped only by the old one run on; seeds at or
        past the new one stop."""
        self.config = dataclasses.replace(self.config, generations=generations)
        for s in self.seeds:
            self.es[s].opts["maxiter"] = generations
            reason = self.stop_reason[s]
            if reason is StopReason.MAX_GENERATIONS and self.generation < generations:
                self.stop_reason[s] = StopReason.RUNNING
            elif reason is StopReason.RUNNING and self.generation >= generations:
                self.stop_reason[s] = StopReason.MAX_GENERATIONS
                self.asked.pop(s, None)

    @staticmethod
    def merge(parts: list[LockstepCMA]) -> LockstepCMA:
        """One optimiser holding the seeds of `parts`, in seed order (it takes over their
        states): seed groups of one run (the same settings but for `seeds` and
        `first_seed`) whose seeds together are contiguous, none between ask and tell."""
        seeds = sorted(s for p in parts for s in p.seeds)
        base = dataclasses.replace(parts[0].config, seeds=1, first_seed=0)
        if any(dataclasses.replace(p.config, seeds=1, first_seed=0) != base for p in parts):
            raise ValueError("merge(): the parts have different settings")
        if seeds != list(range(seeds[0], seeds[0] + len(seeds))):
            raise ValueError(f"merge(): seeds {seeds} overlap or leave gaps")
        if any(p.asked for p in parts):
            raise ValueError("merge(): a part is between ask and tell")
        out = copy.copy(parts[0])
        out.seeds = seeds
        out.config = dataclasses.replace(base, first_seed=seeds[0], seeds=len(seeds))
        owner = {s: p for p in parts for s in p.seeds}
        for table in ("es", "history", "best_x", "best_f", "best_extras", "stop_reason"):
            setattr(out, table, {s: getattr(owner[s], table)[s] for s in seeds})
        out.failed_total = sum(p.failed_total for p in parts)
        out.generation = max(p.generation for p in parts)
        out.asked = {}
        return out

    def run(self, cost: Cost, *, on_generation: Callable[[list[GenerationLog], float], None]
            | None = None, checkpoint: Callable[[bytes], None] | None = None) -> None:
        """Step until every seed stopped; checkpoint every N generations and on Ctrl-C.

        An interrupted run checkpoints its state as it is (`ask` and `tell` finish
        first): its candidates asked and not told are evaluated again on resume, so
        the resumed run ends as an uninterrupted one.
        """
        def save() -> None:
            if checkpoint:
                checkpoint(self.dumps())

        with on_interrupt(save):
            while self.running:
                t0 = time.perf_counter()
                logs = self.step(cost)
                if on_generation:
                    on_generation(logs, time.perf_counter() - t0)
                if checkpoint and (self.generation % self.config.checkpoint_every == 0
                                   or not self.running):
                    checkpoint(self.dumps())

    def dumps(self) -> bytes:
        """The whole state (CMA states and RNGs) as a data-only checkpoint
        (gaitopt.optimiser.checkpoint; read back by gaitopt.optimiser.state.load)."""
        return ckpt.encode(self.init_record(), self, unstored=(CMADataLogger,))

    def init_record(self) -> dict:
        """What __init__ needs, as data: settings, initial means, stds and bounds."""
        args = self.es[self.seeds[0]].inputargs
        mean = np.asarray(args["x0"], float)
        opts = args["inopts"]
        lower, upper = np.full(len(mean), -np.inf), np.full(len(mean), np.inf)
        if "bounds" in opts:
            lower = np.array([-np.inf if b is None else b for b in opts["bounds"][0]], float)
            upper = np.array([np.inf if b is None else b for b in opts["bounds"][1]], float)
        return {"config": dataclasses.asdict(self.config), "mean": mean.tolist(),
                "std": np.asarray(opts["CMA_stds"], float).tolist(),
                "lower": lower.tolist(), "upper": upper.tolist()}

    def seed_state(self, s: int) -> SeedState:
        """Seed s as a record (pycma's `es.result`, as gaitopt reads it)."""
        es = self.es[s]
        return SeedState(seed=s, best_f=self.best_f[s], best_x=self.best_x[s].copy(),
                         mean=np.asarray(es.result.xfavorite, float),
                         stds=np.asarray(es.result.stds, float), sigma=float(es.sigma),
                         stop=self.stop_reason[s], history=tuple(self.history[s]),
                         extras=dict(self.best_extras[s]), evaluations=len(self.history[s]) *
                         self.lam)
