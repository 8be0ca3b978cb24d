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

from gaitopt.config import MSG_EXPECTED, at, load_yaml, setting, values
from gaitopt.errors import ScenarioError, did_you_mean
from gaitopt.problem.objectives import CRITERIA

__all__ = ["SweepConfig", "RunSpec", "load_sweep_config", "sweep_config_from_mapping",
           "enumerate_runs", "run_id", "KINDS"]

KINDS = ("single", "combination", "tracking")
MSG_CRITERION = "{at}: unknown criterion '{name}'{hint}"
MSG_DUPLICATE = "{at}: '{name}' is listed twice"
PATH_KEYS = ("optimizer.init_file", "evaluation.reference_csv", "model")


def _file_name(v: object, where: str) -> str:
    if not isinstance(v, str) or not v:
        raise ScenarioError(MSG_EXPECTED.format(at=where, what="a file name", value=v))
    return v


def _criterion(name: object, where: str) -> str:
    if not isinstance(name, str) or name not in CRITERIA or name == "ExpTrack":
        choices = [c for c in CRITERIA if c != "ExpTrack"]
        raise ScenarioError(MSG_CRITERION.format(at=where, name=name,
                                                 hint=did_you_mean(str(name), choices)))
    return name


def _criteria(v: object, where: str) -> tuple[str, ...]:
    if not isinstance(v, list) or not v:
        raise ScenarioError(MSG_EXPECTED.format(at=where, what="a non-empty list", value=v))
    return tuple(_criterion(c, f"{where}[{i}]") for i, c in enumerate(v))


def _weightings(v: object, where: str) -> tuple[tuple[tuple[str, float], ...], ...]:
    if not isinstance(v, list):
        raise ScenarioError(MSG_EXPECTED.format(at=where, value=v,
                                                what="a list of {criterion: weight} mappings"))
    out = []
    for i, w in enumerate(v):
        if not isinstance(w, dict) or not w:
            raise ScenarioError(MSG_EXPECTED.format(at=f"{where}[{i}]", value=w,
                                                    what="a mapping {criterion: weight}"))
        for c, x in w.items():
            _criterion(c, f"{where}[{i}]")
            if (isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x)
                    or not x > 0):
                raise ScenarioError(MSG_EXPECTED.format(at=f"{where}[{i}].{c}", value=x,
                                                        what="a finite number > 0"))
        out.append(tuple((str(c), float(x)) for c, x in w.items()))
    return tuple(out)


def _set(v: object, where: str) -> tuple[tuple[str, Any], ...]:
    if not isinstance(v, dict):
        raise ScenarioError(MSG_EXPECTED.format(at=where, value=v,
                                                what="a mapping of dotted scenario keys to values"))
    return tuple((str(k), x) for k, x in v.items())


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
      grid_up_to: forms of at most this many additional criteria get the whole weight
        grid; larger forms only those in ``weightings`` (None: every form, the study).
      weightings: further weightings of the additional criteria, ``[{MusAct: 1.5, ...}]``, each
        run with ``base`` at ``base_weight`` (after the grid and ExpTrack; repeats dropped).
      set: dotted scenario overrides applied to every run, ``{key: value}``.
      max_parallel_runs: runs whose candidates share one simulation batch.
    """

    scenario: str = setting("h1922.yaml", parse=_file_name)
    base: str = setting("CoT", parse=_criterion)
    base_weight: float = setting(1.0, gt=0, what="a number > 0")
    criteria: tuple[str, ...] = setting(("MusAct", "HeadStab", "FGImpact"), parse=_criteria)
    weights: tuple[float, ...] = setting((0.1, 0.25, 1.0, 1.5, 5.0), gt=0, what="a number > 0")
    single_criteria: bool = True
    exptrack: bool = True
    grid_up_to: int | None = setting(None, lo=0)
    weightings: tuple[tuple[tuple[str, float], ...], ...] = setting((), parse=_weightings)
    set: tuple[tuple[str, Any], ...] = setting((), parse=_set)
    max_parallel_runs: int = setting(4, lo=1)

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
    """Single criteria, every "base + additional criteria" weighting, ExpTrack, then
    `weightings`.

    Combinations come in form order (one added criterion, then two, ...), and within
    a form in the order of the weight set, so ids and order are stable.
    """
    runs: list[RunSpec] = []
    if config.single_criteria:
        for c in (config.base, *config.criteria):
            runs.append(RunSpec(run_id({c: 1.0}), "single", c, {c: 1.0}))
    up_to = len(config.criteria) if config.grid_up_to is None else config.grid_up_to
    for n in range(1, min(up_to, len(config.criteria)) + 1):
        for combo in itertools.combinations(config.criteria, n):
            form = "+".join((config.base, *combo))
            for ws in itertools.product(config.weights, repeat=n):
                w = {config.base: config.base_weight, **{c: float(x) for c, x in zip(combo, ws)}}
                runs.append(RunSpec(run_id(w), "combination", form, w))
    if config.exptrack:
        runs.append(RunSpec(run_id({"ExpTrack": 1.0}), "tracking", "ExpTrack",
                            {"ExpTrack": 1.0}))
    for added in config.weightings:  # in the criteria's order, so ids match the grid's
        order = [c for c in config.criteria if c in dict(added)]
        w = {config.base: config.base_weight, **{c: dict(added)[c] for c in order}}
        if w not in [r.weights for r in runs]:  # a grid run listed again is run once
            runs.append(RunSpec(run_id(w), "combination", "+".join((config.base, *order)), w))
    ids = [r.run_id for r in runs]
    same = [i for k, i in enumerate(ids) if i in ids[:k]]
    if same:  # ids print weights to 6 digits
        raise ScenarioError(f"sweep: two weightings share the run id '{same[0]}': make "
                            "their weights differ in the first 6 digits")
    return runs


def sweep_config_from_mapping(d: dict, *, where: str, base_dir: Path) -> SweepConfig:
    """Validate a sweep mapping; ``where`` names it in errors, paths are relative to base_dir."""
    if not isinstance(d, dict):
        raise ScenarioError(f"{where}: expected a mapping, got {type(d).__name__}")
    kw = values(SweepConfig, d, where=where)
    if "scenario" in kw:
        kw["scenario"] = str((base_dir / kw["scenario"]).resolve())
    kw["set"] = tuple((k, str((base_dir / x).resolve())
                       if k in PATH_KEYS and isinstance(x, str) and x
                       and not (k == "model" and x == "h1922") else x)  # relative to the file
                      for k, x in kw.get("set", ()))
    cfg = SweepConfig(**kw)
    if "scenario" not in kw:
        cfg = dataclasses.replace(cfg, scenario=str((base_dir / cfg.scenario).resolve()))
    for key, seq in (("criteria", cfg.criteria), ("weights", cfg.weights)):
        dup = [x for i, x in enumerate(seq) if x in seq[:i]]
        if dup:
            raise ScenarioError(MSG_DUPLICATE.format(at=at(where, key), name=dup[0]))
    for i, added in enumerate(cfg.weightings):
        other = [c for c, _ in added if c not in cfg.criteria]
        if cfg.base in other:
            raise ScenarioError(f"{at(where, f'weightings[{i}]')}: '{cfg.base}' is the base "
                                "criterion (added at base_weight); list only the added ones")
        if other:
            raise ScenarioError(f"{at(where, f'weightings[{i}]')}: '{other[0]}' is not one of "
                                f"criteria {list(cfg.criteria)}")
    if cfg.base in cfg.criteria:
        raise ScenarioError(f"{where}: criteria: '{cfg.base}' is the base criterion; "
                            "list only the additional ones")
    return cfg


def load_sweep_config(path: str | Path | None) -> SweepConfig:
    """Read a sweep YAML; ``None`` gives the study's defaults, with the scenario
    ``scenarios/h1922.yaml`` of the working directory (a checkout's root)."""
    if path is None:
        return sweep_config_from_mapping({}, where="<default sweep>", base_dir=Path("scenarios"))
    path = Path(path)
    d = load_yaml(path, "sweep config") or {}
    return sweep_config_from_mapping(d, where=str(path), base_dir=path.parent)
