"""The sweep config (a small YAML file) and the runs it enumerates.

A weight sweep is the study's objective-function search (sections 2.4, 3.1-3.2): the
single criteria alone, then every "CoT + additional criteria" form with each added
weight drawn from a finite set, plus ExpTrack. Each run is a `RunSpec`: a stable,
readable id (``CoT1+MusAct0.25+HeadStab5``), its objective form and its weights.
"""

from __future__ import annotations

import dataclasses
import itertools
import json
import math
from pathlib import Path
from typing import Any

import yaml

from gaitopt.errors import ScenarioError, did_you_mean, is_file
from gaitopt.objectives import CRITERIA

__all__ = ["SweepConfig", "RunSpec", "load_sweep_config", "sweep_config_from_mapping",
           "enumerate_runs", "run_id", "KINDS"]

KINDS = ("single", "combination", "tracking")
MSG_UNKNOWN_KEY = "{where}: {key}: unknown key{hint}"
MSG_EXPECTED = "{where}: {key}: expected {what}, got {value!r}"
MSG_CRITERION = "{where}: {key}: unknown criterion '{name}'{hint}"
MSG_DUPLICATE = "{where}: {key}: '{name}' is listed twice"
PATH_KEYS = ("optimizer.init_file", "evaluation.reference_csv", "model")


@dataclasses.dataclass(frozen=True)
class SweepConfig:
    """A weight sweep. Defaults are the study's (215 CoT-based runs + 4 single + ExpTrack).

    Attributes:
      scenario: default scenario file (absolute, or relative to the sweep file).
      base: the criterion every combination contains, at weight ``base_weight``.
      criteria: the additional criteria combined with ``base``.
      weights: the weight set of each additional criterion.
      single_criteria: also run ``base`` and each additional criterion alone (weight 1).
      exptrack: also run ExpTrack alone (the tracking upper bound).
      set: dotted scenario overrides applied to every run, ``{key: value}``.
      max_parallel_runs: runs whose candidates share one simulation batch.
    """

    scenario: str = "h1922.yaml"
    base: str = "CoT"
    base_weight: float = 1.0
    criteria: tuple[str, ...] = ("MusAct", "HeadStab", "FGImpact")
    weights: tuple[float, ...] = (0.1, 0.25, 1.0, 1.5, 5.0)
    single_criteria: bool = True
    exptrack: bool = True
    set: tuple[tuple[str, Any], ...] = ()
    max_parallel_runs: int = 4

    def overrides(self) -> list[str]:
        """``set`` as `key=value` overrides (values as JSON, which YAML reads back)."""
        return [f"{k}={json.dumps(v, separators=(',', ':'))}" for k, v in self.set]


@dataclasses.dataclass(frozen=True)
class RunSpec:
    """One run of a sweep: id, kind (single/combination/tracking), form and weights."""

    run_id: str
    kind: str
    form: str  # criteria joined by '+', e.g. "CoT+MusAct"
    weights: dict[str, float]


def _fmt(w: float) -> str:
    """A weight as it appears in run ids.

    >>> _fmt(1.0), _fmt(0.25), _fmt(5)
    ('1', '0.25', '5')
    """
    return f"{float(w):g}"


def run_id(weights: dict[str, float]) -> str:
    """Readable, stable id of a weighting, in the given criterion order.

    >>> run_id({'CoT': 1.0, 'MusAct': 0.25, 'HeadStab': 5.0})
    'CoT1+MusAct0.25+HeadStab5'
    """
    return "+".join(f"{c}{_fmt(w)}" for c, w in weights.items())


def enumerate_runs(config: SweepConfig) -> list[RunSpec]:
    """Single criteria, then every "base + additional criteria" weighting, then ExpTrack.

    Combinations come in form order (one added criterion, then two, ...), and within
    a form in the order of the weight set, so ids and order are stable.
    """
    runs: list[RunSpec] = []
    if config.single_criteria:
        for c in (config.base, *config.criteria):
            runs.append(RunSpec(run_id({c: 1.0}), "single", c, {c: 1.0}))
    for n in range(1, len(config.criteria) + 1):
        for combo in itertools.combinations(config.criteria, n):
            form = "+".join((config.base, *combo))
            for ws in itertools.product(config.weights, repeat=n):
                w = {config.base: config.base_weight, **{c: float(x) for c, x in zip(combo, ws)}}
                runs.append(RunSpec(run_id(w), "combination", form, w))
    if config.exptrack:
        runs.append(RunSpec(run_id({"ExpTrack": 1.0}), "tracking", "ExpTrack",
                            {"ExpTrack": 1.0}))
    return runs


def _criterion(name: object, where: str, key: str) -> str:
    if not isinstance(name, str) or name not in CRITERIA or name == "ExpTrack":
        choices = [c for c in CRITERIA if c != "ExpTrack"]
        raise ScenarioError(MSG_CRITERION.format(where=where, key=key, name=name,
                                                 hint=did_you_mean(str(name), choices)))
    return name


def _number(v: object, where: str, key: str, *, positive: bool = True) -> float:
    if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) or (
            positive and v <= 0):
        raise ScenarioError(MSG_EXPECTED.format(where=where, key=key, value=v,
                                                what="a number > 0" if positive else "a number"))
    return float(v)


def _flag(v: object, where: str, key: str) -> bool:
    if not isinstance(v, bool):
        raise ScenarioError(MSG_EXPECTED.format(where=where, key=key, what="true or false",
                                                value=v))
    return v


def _set(v: object, where: str, base_dir: Path) -> tuple[tuple[str, Any], ...]:
    if not isinstance(v, dict):
        raise ScenarioError(MSG_EXPECTED.format(where=where, key="set", value=v,
                                                what="a mapping of dotted scenario keys to values"))
    out = []
    for k, x in v.items():
        if k in PATH_KEYS and isinstance(x, str) and x and not (k == "model" and x == "h1922"):
            x = str((base_dir / x).resolve())  # relative to the sweep file
        out.append((str(k), x))
    return tuple(out)


def _list(v: object, where: str, key: str) -> list:
    if not isinstance(v, list) or not v:
        raise ScenarioError(MSG_EXPECTED.format(where=where, key=key, what="a non-empty list",
                                                value=v))
    return v


def sweep_config_from_mapping(d: dict, *, where: str, base_dir: Path) -> SweepConfig:
    """Validate a sweep mapping; ``where`` names it in errors, paths are relative to base_dir."""
    if not isinstance(d, dict):
        raise ScenarioError(f"{where}: expected a mapping, got {type(d).__name__}")
    fields = [f.name for f in dataclasses.fields(SweepConfig)]
    kw: dict[str, Any] = {}
    for k, v in d.items():
        if k not in fields:
            raise ScenarioError(MSG_UNKNOWN_KEY.format(where=where, key=k,
                                                       hint=did_you_mean(str(k), fields)))
        if k == "scenario":
            if not isinstance(v, str) or not v:
                raise ScenarioError(MSG_EXPECTED.format(where=where, key=k, what="a file name",
                                                        value=v))
            kw[k] = str((base_dir / v).resolve())
        elif k == "base":
            kw[k] = _criterion(v, where, k)
        elif k == "criteria":
            kw[k] = tuple(_criterion(c, where, f"{k}[{i}]")
                          for i, c in enumerate(_list(v, where, k)))
        elif k == "weights":
            kw[k] = tuple(_number(w, where, f"{k}[{i}]") for i, w in enumerate(_list(v, where, k)))
        elif k == "base_weight":
            kw[k] = _number(v, where, k)
        elif k in ("single_criteria", "exptrack"):
            kw[k] = _flag(v, where, k)
        elif k == "set":
            kw[k] = _set(v, where, base_dir)
        elif k == "max_parallel_runs":
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ScenarioError(MSG_EXPECTED.format(where=where, key=k, value=v,
                                                        what="a positive integer"))
            kw[k] = v
    cfg = SweepConfig(**kw)
    if "scenario" not in kw:
        cfg = dataclasses.replace(cfg, scenario=str((base_dir / cfg.scenario).resolve()))
    for key, seq in (("criteria", cfg.criteria), ("weights", cfg.weights)):
        dup = [x for i, x in enumerate(seq) if x in seq[:i]]
        if dup:
            raise ScenarioError(MSG_DUPLICATE.format(where=where, key=key, name=dup[0]))
    if cfg.base in cfg.criteria:
        raise ScenarioError(f"{where}: criteria: '{cfg.base}' is the base criterion; "
                            "list only the additional ones")
    return cfg


def load_sweep_config(path: str | Path | None) -> SweepConfig:
    """Read a sweep YAML; ``None`` gives the study's defaults (scenario h1922.yaml)."""
    if path is None:
        scenarios = Path(__file__).resolve().parents[2] / "scenarios"
        return sweep_config_from_mapping({}, where="<default sweep>", base_dir=scenarios)
    path = Path(path)
    if not is_file(path):
        raise ScenarioError(f"{path}: sweep config not found")
    try:
        d = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        at = f" at line {mark.line + 1}" if mark else ""
        raise ScenarioError(f"{path}: malformed YAML{at}: {getattr(e, 'problem', e)}") from None
    except (UnicodeDecodeError, RecursionError):
        raise ScenarioError(f"{path}: not a readable YAML text file") from None
    return sweep_config_from_mapping(d, where=str(path), base_dir=path.parent)
