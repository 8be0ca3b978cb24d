"""S seeds of CMA-ES (pycma) advancing in lockstep over one batched evaluation.

Each generation asks every running seed for lambda candidates, stacks them into
one (S*lambda x P) array, evaluates it with one call of the `evaluate` callable
passed in (so the optimiser never imports MuJoCo and can be tested on
Rosenbrock), splits the costs and tells each seed. Each seed draws from its own
`np.random.Generator` (pycma's `randn` option), so interleaved seeds give the same
histories as separate runs. The whole state goes into a data-only checkpoint
(`dumps`/`load`, see gaitopt.checkpoint); pickle is used only in memory.
"""

from __future__ import annotations

import dataclasses
import enum
import math
import pickle
import time
from collections.abc import Callable
from pathlib import Path

import cma
import numpy as np
from cma.logger import CMADataLogger
from cma.utilities.utils import ElapsedWCTime

from gaitopt import checkpoint as ckpt
from gaitopt.config import build, check, setting, split_at
from gaitopt.errors import ResumeError, ScenarioError

__all__ = ["OptimizerConfig", "StopReason", "GenerationLog", "LockstepCMA", "Evaluate"]

# evaluate(X (K x P)) -> (cost (K,), failed (K,) bool, extras dict of (K,) arrays)
Evaluate = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray, dict[str, np.ndarray]]]


MAX_SEEDS = 100_000


@dataclasses.dataclass(frozen=True)
class OptimizerConfig:
    """Scenario section `optimizer` (built by gaitopt.config)."""

    seeds: int = setting(30, lo=1)
    first_seed: int = setting(1, lo=0, what=">= 0")  # seeds are first_seed, first_seed + 1, ...
    generations: int = setting(2000, lo=1)
    popsize: int = 0  # 0: 4 + floor(3 ln P)
    sigma: float = 1.0  # multiplies the per-parameter std
    init_file: str = ""  # a SCONE .par: means (and stds) for the parameters
    init_use_best: bool = False  # use the .par's best column instead of its mean
    # 'scenario': keep scenario stds; 'par': .par std x factor
    init_std: str = setting("scenario", choices=("scenario", "par"), what="'scenario' or 'par'")
    init_std_factor: float = setting(1.0, gt=0, what="> 0")
    stop_window: int = setting(500, lo=1)  # generations over which progress is measured
    # stop when relative improvement per generation is below
    min_progress: float = setting(1e-5, lo=0, what=">= 0")
    checkpoint_every: int = setting(10, lo=1)  # generations

    def __post_init__(self) -> None:
        check(self, "optimizer", name_types=True)
        if self.popsize < 0 or self.sigma <= 0:
            raise ScenarioError("optimizer: popsize must be >= 0 and sigma > 0")
        for k, ok, want in (("popsize", self.popsize != 1, "0 (automatic) or >= 2"),
                            ("seeds", self.seeds <= MAX_SEEDS, f"<= {MAX_SEEDS}")):
            if not ok:
                raise ScenarioError(f"optimizer.{k}: expected {want}, got {getattr(self, k)!r}")

    @classmethod
    def from_mapping(cls, d: dict, *, where: str) -> OptimizerConfig:
        return build(cls, d, **split_at(where), name_types=True)

    def lam(self, nparam: int) -> int:
        return self.popsize or 4 + int(math.floor(3 * math.log(nparam)))


class StopReason(enum.Enum):
    RUNNING = "running"
    MAX_GENERATIONS = "max_generations"
    NO_PROGRESS = "no_progress"
    CMA = "cma"  # one of pycma's own termination criteria (tolfun, tolx, ...)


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


class _Randn:
    """pycma `randn` drawing from a seed's own Generator (picklable)."""

    def __init__(self, seed: int) -> None:
        self.rng = np.random.default_rng(seed)

    def __call__(self, *shape: int) -> np.ndarray:
        return self.rng.standard_normal(shape)


def _bounds(v: np.ndarray) -> list[float | None]:
    return [None if not np.isfinite(x) else float(x) for x in v]


LEGACY_CHECKPOINT = "checkpoint.pkl"  # the pickle format of earlier gaitopt versions: refused


# the objects a checkpoint may add (the twin has none there yet): plain records of numbers
_DATA_CLASSES = {GenerationLog: {f.name for f in dataclasses.fields(GenerationLog)},
                 ElapsedWCTime: set(vars(ElapsedWCTime()))}


def _vector(init: dict, key: str, n: int | None, where: str | Path) -> np.ndarray:
    v = init.get(key)
    if not isinstance(v, list) or not all(type(x) in (int, float) for x in v):
        raise ckpt.CheckpointFormatError(f"init.{key}: expected a list of numbers")
    if n is not None and len(v) != n:
        raise ckpt.CheckpointFormatError(f"init.{key}: expected {n} values, got {len(v)}")
    return np.array(v, float)


def _twin(init: dict, where: str | Path) -> LockstepCMA:
    """A fresh optimiser from a checkpoint's validated `init` record."""
    if not isinstance(init.get("config"), dict):
        raise ckpt.CheckpointFormatError("init.config: expected a mapping")
    try:
        config = OptimizerConfig.from_mapping(init["config"], where="init.config")
    except ScenarioError as e:
        raise ckpt.CheckpointFormatError(str(e)) from None
    mean = _vector(init, "mean", None, where)
    n = len(mean)
    if not 1 <= n <= ckpt.MAX_PARAMS:
        raise ckpt.CheckpointFormatError(f"init.mean: {n} parameters")
    std, lower, upper = (_vector(init, k, n, where) for k in ("std", "lower", "upper"))
    if not (np.isfinite(mean).all() and np.isfinite(std).all() and (std > 0).all()
            and (lower <= mean).all() and (mean <= upper).all()):
        raise ckpt.CheckpointFormatError("init: means, stds or bounds out of range")
    return LockstepCMA(mean, std, lower, upper, config=config)


def _check_restored(opt: LockstepCMA, init: dict) -> None:
    """The restored optimiser is one `init` describes, with consistent tables."""
    bad = ckpt.CheckpointFormatError
    if not isinstance(opt.config, OptimizerConfig) or dataclasses.asdict(
            opt.config) != init["config"]:
        raise bad("state.config differs from init.config")
    c = opt.config
    if opt.seeds != list(range(c.first_seed, c.first_seed + c.seeds)):
        raise bad("state.seeds do not match the settings")
    for table in ("es", "history", "best_x", "best_f", "best_extras", "stop_reason"):
        t = getattr(opt, table)
        if not isinstance(t, dict) or sorted(t) != opt.seeds:
            raise bad(f"state.{table}: not one entry per seed")
    if type(opt.generation) is not int or not 0 <= opt.generation:
        raise bad("state.generation: expected a non-negative integer")
    for s in opt.seeds:
        if (not all(isinstance(h, GenerationLog) for h in opt.history[s])
                or not isinstance(opt.stop_reason[s], StopReason)
                or type(opt.best_f[s]) is not float
                or not isinstance(opt.best_x[s], np.ndarray)
                or opt.best_x[s].shape != (len(init["mean"]),)):
            raise bad(f"state: malformed entries of seed {s}")
        es = opt.es[s]  # the numbers that steer the search are finite
        if not (np.isfinite(opt.best_x[s]).all() and np.isfinite(es.mean).all()
                and math.isfinite(es.sigma) and es.sigma > 0
                and np.isfinite(getattr(es.sm, "C", 0.0)).all()):
            raise bad(f"state: non-finite mean, step size or covariance of seed {s}")


class LockstepCMA:
    """pycma ask/tell over several seeds whose candidates are evaluated together."""

    def __init__(self, mean: np.ndarray, std: np.ndarray, lower: np.ndarray, upper: np.ndarray,
                 *, config: OptimizerConfig) -> None:
        self.config = config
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
            self.es[s] = cma.CMAEvolutionStrategy(mean, config.sigma, opts)
        self.generation = 0
        self.history: dict[int, list[GenerationLog]] = {s: [] for s in self.seeds}
        self.best_x = {s: np.array(mean, float) for s in self.seeds}
        self.best_f = {s: math.inf for s in self.seeds}
        self.best_extras: dict[int, dict] = {s: {} for s in self.seeds}
        self.stop_reason = {s: StopReason.RUNNING for s in self.seeds}
        self.failed_total = 0

    @property
    def running(self) -> list[int]:
        return [s for s in self.seeds if self.stop_reason[s] is StopReason.RUNNING]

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

    def step(self, evaluate: Evaluate) -> list[GenerationLog]:
        """One generation of every running seed; returns their logs."""
        run = self.running
        X = {s: np.array(self.es[s].ask()) for s in run}
        cost, failed, extras = evaluate(np.concatenate([X[s] for s in run]))
        cost = np.asarray(cost, float)
        if not np.isfinite(cost).all():
            raise ValueError("evaluate() returned non-finite costs; map failures to a penalty")
        self.generation += 1
        logs = []
        for i, s in enumerate(run):
            sl = slice(i * self.lam, (i + 1) * self.lam)
            f = cost[sl]
            self.es[s].tell(list(X[s]), f.tolist())
            j = int(np.argmin(f))
            if f[j] < self.best_f[s]:
                self.best_f[s], self.best_x[s] = float(f[j]), X[s][j].copy()
                self.best_extras[s] = {k: v[sl][j].item() for k, v in extras.items()}
            nfail = int(np.asarray(failed)[sl].sum())
            self.failed_total += nfail
            log = GenerationLog(seed=s, generation=self.generation, best=float(f[j]),
                                median=float(np.median(f)), best_so_far=self.best_f[s],
                                sigma=float(self.es[s].sigma),
                                evaluations=self.generation * self.lam, failed=nfail)
            self.history[s].append(log)
            logs.append(log)
            self._check_stop(s)
        return logs

    @property
    def best_seed(self) -> int:
        return min(self.seeds, key=lambda s: self.best_f[s])

    def _init_record(self) -> dict:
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

    def dumps(self) -> bytes:
        """The whole state (CMA states and RNGs) as a data-only checkpoint (gaitopt.checkpoint)."""
        return ckpt.encode(self._init_record(), self)

    def snapshot(self) -> bytes:
        """The state as in-memory bytes for `from_snapshot`; never write them to a file."""
        return pickle.dumps(self, protocol=pickle.HIGHEST_PROTOCOL)

    @staticmethod
    def from_snapshot(snap: bytes) -> LockstepCMA:
        """The optimiser a `snapshot()` of this process holds (bytes we made, not a file's)."""
        return pickle.loads(snap)  # noqa: S301 (our own bytes, in memory)

    def copy(self) -> LockstepCMA:
        """An independent copy."""
        return LockstepCMA.from_snapshot(self.snapshot())

    @staticmethod
    def loads(data: bytes, *, where: str | Path) -> LockstepCMA:
        """An optimiser from checkpoint bytes; ResumeError naming `where` if they are bad."""
        try:
            init, state = ckpt.read(data)
            opt = _twin(init, where)
            ckpt.Decoder(data_classes=_DATA_CLASSES, enums=(StopReason,),
                         keep=(cma.CMAOptions, CMADataLogger))(opt, state)
            _check_restored(opt, init)
        except ckpt.CheckpointFormatError as e:
            raise ResumeError(f"{where}: unusable checkpoint: {e}") from None
        except RecursionError:
            raise ResumeError(f"{where}: unusable checkpoint: nested too deeply") from None
        return opt

    @staticmethod
    def load(path: Path) -> LockstepCMA:
        if not path.is_file():
            old = path.with_name(LEGACY_CHECKPOINT)
            if old.is_file():
                raise ResumeError(f"{old}: a pickle checkpoint of an earlier gaitopt, refused: a "
                                  "pickle can run code; if you trust its source, convert it "
                                  f"with `gaitopt convert-checkpoint --trusted {path.parent}`")
            raise ResumeError(f"{path}: no checkpoint to resume from")
        try:
            with open(path, "rb") as f:
                data = f.read(ckpt.MAX_BYTES + 1)
        except OSError as e:
            raise ResumeError(f"{path}: cannot read the checkpoint ({e.strerror})") from None
        return LockstepCMA.loads(data, where=path)

    def run(self, evaluate: Evaluate, *, on_generation: Callable[[list[GenerationLog], float],
                                                                  None] | None = None,
            checkpoint: Callable[[bytes], None] | None = None) -> None:
        """Step until every seed stopped; checkpoint every N generations and on Ctrl-C.

        On an interrupt the checkpoint is the state at the start of the unfinished
        generation, so a resumed run repeats that generation exactly.
        """
        snap = self.snapshot() if checkpoint else b""
        try:
            while self.running:
                t0 = time.perf_counter()
                logs = self.step(evaluate)
                if on_generation:
                    on_generation(logs, time.perf_counter() - t0)
                if checkpoint:
                    if self.generation % self.config.checkpoint_every == 0 or not self.running:
                        checkpoint(self.dumps())
                    snap = self.snapshot()
        except KeyboardInterrupt:
            if checkpoint:
                checkpoint(LockstepCMA.from_snapshot(snap).dumps())
            raise
