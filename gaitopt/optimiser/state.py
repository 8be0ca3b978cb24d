"""The optimiser's state in a checkpoint: what a fresh `LockstepCMA` needs, and its restore.

A checkpoint (gaitopt.optimiser.checkpoint) holds an `init` record (settings, initial means, stds
and bounds) and the state. Loading builds a fresh optimiser from `init` in gaitopt's
own code, copies the stored numbers into it, and checks that the result is consistent:
nothing in the file names a class to build or a function to call.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import cma
import numpy as np
from cma.logger import CMADataLogger
from cma.utilities.utils import ElapsedWCTime

from gaitopt.errors import ResumeError, ScenarioError
from gaitopt.optimiser import GenerationLog, LockstepCMA, OptimizerConfig, StopReason
from gaitopt.optimiser import checkpoint as ckpt

__all__ = ["LEGACY_CHECKPOINT", "loads", "load"]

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
    if not isinstance(opt.config, OptimizerConfig) or opt.config != OptimizerConfig.from_mapping(
            init["config"], where="init.config"):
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
    running = [s for s in opt.seeds if opt.stop_reason[s] is StopReason.RUNNING]
    asked = getattr(opt, "asked", None)
    if not isinstance(asked, dict) or not set(asked) <= set(running) or not all(
            isinstance(x, np.ndarray) and x.dtype == float and x.shape == (opt.lam, len(
                init["mean"])) and np.isfinite(x).all() for x in asked.values()):
        raise bad("state.asked: expected finite candidates of running seeds")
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


def _rehash(solutions: object) -> None:
    """Key pycma's archive of asked solutions by this process's hashes.

    pycma finds an asked solution's genotype by `hash(x.tobytes())`, which Python salts
    per process: under the keys a checkpoint stored, a resumed run would miss the
    candidates asked before an interrupt, recompute their genotypes and differ in the
    last bits from the uninterrupted run. The archive holds each phenotype, so its keys
    are recomputed here, in order.
    """
    data = getattr(solutions, "data", None)
    if not isinstance(data, dict):
        return
    solutions.data = {solutions.key(v["pheno"]) if isinstance(v, dict) and "pheno" in v else k: v
                      for k, v in data.items()}
    unhashed = getattr(solutions, "_unhashed_keys", None)
    if isinstance(unhashed, dict):
        solutions._unhashed_keys = {solutions.key(x): x for x in unhashed.values()}
    same = getattr(solutions, "data_with_same_key", None)
    if isinstance(same, dict):  # lists of entries that share a phenotype
        solutions.data_with_same_key = {
            solutions.key(v[0]["pheno"]) if v and isinstance(v[0], dict) and "pheno" in v[0]
            else k: v for k, v in same.items()}


def loads(data: bytes, *, where: str | Path) -> LockstepCMA:
    """An optimiser from checkpoint bytes; ResumeError naming `where` if they are bad."""
    try:
        version, init, state = ckpt.read(data)
        opt = _twin(init, where)
        ckpt.Decoder(data_classes=_DATA_CLASSES, enums=(StopReason,),
                     keep=(cma.CMAOptions, CMADataLogger))(opt, state)
        if version == 1:  # written before ask/tell: always between generations
            opt.asked = {}
        _check_restored(opt, init)
        for es in opt.es.values():
            _rehash(es.sent_solutions)
        opt.config = dataclasses.replace(opt.config, init_file="")  # version 1 kept it
    except ckpt.CheckpointFormatError as e:
        raise ResumeError(f"{where}: unusable checkpoint: {e}") from None
    except RecursionError:
        raise ResumeError(f"{where}: unusable checkpoint: nested too deeply") from None
    return opt


def load(path: Path) -> LockstepCMA:
    """An optimiser from a checkpoint file; a pickle checkpoint is refused unopened."""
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
    return loads(data, where=path)
