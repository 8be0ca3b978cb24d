"""`EvaluationConfig`: the scenario's ``evaluation:`` section, with its defaults."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from gaitopt.config import MSG_EXPECTED, at, setting, split_at, values
from gaitopt.errors import ScenarioError, did_you_mean
from gaitopt.evaluation.reference import PACKAGED_SOURCES
from gaitopt.evaluation.variables import CATEGORIES, EMG_VARIABLES, VARIABLES

__all__ = ["LEGS", "EvaluationConfig"]

LEGS = ("right", "left", "both")

MSG_UNKNOWN_VARIABLE = "{at}: unknown variable '{var}'{hint}"
MSG_NO_SOURCE = ("{at}: reference source '{source}' not found; expected a packaged "
                 "source ({choices}) or an existing .csv path")
_FRACTION = {"gt": 0, "lt": 1, "what": "a number between 0 and 1"}


def _known_variable(var: Any, where: str) -> str:
    known = (*VARIABLES, *EMG_VARIABLES)
    if var not in known:
        raise ScenarioError(MSG_UNKNOWN_VARIABLE.format(at=where, var=var,
                                                        hint=did_you_mean(str(var), known)))
    return var


def _source(source: Any, where: str, base_dir: str | Path | None = None) -> str:
    """A packaged source name, or a .csv path (relative to ``base_dir``) that exists."""
    if not isinstance(source, str):
        raise ScenarioError(MSG_EXPECTED.format(at=where, what="a source name or a .csv path",
                                                value=source))
    if source in PACKAGED_SOURCES:
        return source
    path = Path(source)
    if base_dir is not None and not path.is_absolute():
        path = Path(base_dir) / path
    if path.suffix != ".csv" or not path.is_file():
        raise ScenarioError(MSG_NO_SOURCE.format(at=where, source=source,
                                                 choices=", ".join(PACKAGED_SOURCES)))
    return str(path)


def _source_map(value: Any, where: str) -> tuple[tuple[str, str], ...]:
    """Checked (variable, source) pairs; the sources are looked up by `from_mapping`."""
    if not isinstance(value, Mapping):
        raise ScenarioError(MSG_EXPECTED.format(at=where, what="a mapping variable: source",
                                                value=value))
    return tuple(sorted((_known_variable(var, where), source) for var, source in value.items()))


def _names(choices: tuple[str, ...] | None, what: str, one: str):
    def parse(value: Any, where: str) -> tuple[str, ...]:
        if isinstance(value, str) or not isinstance(value, list | tuple):
            raise ScenarioError(MSG_EXPECTED.format(at=where, what=f"a list of {what}",
                                                    value=value))
        for v in value:
            if choices is None:
                _known_variable(v, where)
            elif v not in choices:
                raise ScenarioError(f"{where}: unknown {one} '{v}'"
                                    f"{did_you_mean(str(v), choices)}")
        return tuple(value)
    return parse


@dataclasses.dataclass(frozen=True)
class EvaluationConfig:
    """How a simulated gait is scored against the reference curves.

    Attributes:
      threshold_bw: heel strike = the foot's vertical GRF crossing this fraction of
        body weight upward [BW].
      min_cycle_s: a strike closer than this to the previous accepted strike of the same
        foot is contact chatter and ignored [s].
      min_swing_s: a strike must follow at least this long an unloaded foot (vertical GRF
        below ``threshold_bw`` throughout); shorter dips are toe-off chatter [s].
      skip_cycles: complete gait cycles dropped at the start (transient).
      average_cycles: the complete cycles after those that are averaged.
      legs: reference leg: "right", "left" or "both" (cycles of both legs pooled; the
        left's frontal and transverse pelvis and GRF signs mirrored).
      sources: per variable, the source of the mean curve: a packaged source name or a
        CSV path, as ((variable, source), ...).
      sd_sources: per variable, the source of the SD, as ((variable, source), ...).
      reference_csv: a user CSV (long format) used for every variable it contains.
      exclude: variables left out of the scores (still reported).
      scored_categories: categories averaged into the overall score.
      emg_onoff_threshold: peak-normalised activation at or above which a muscle counts
        as "on" in the comparison with on/off EMG timing [-].
      exptrack_penalty: ExpTrack cost of a world without enough gait cycles, plus one per
        missing cycle (see `exptrack_cost`).
      exptrack_r_weight: weight of ``1 - overall r`` added to ExpTrack's mean RMSE/SD. 0,
        the default, is the study's ExpTrack (RMSE/SD alone); above 0 ExpTrack also
        tracks the curves' shapes, the measure the overall r scores.
    """

    threshold_bw: float = setting(0.02, **_FRACTION)
    min_cycle_s: float = setting(0.4, gt=0)
    min_swing_s: float = setting(0.15, gt=0)
    skip_cycles: int = setting(2, lo=0)
    average_cycles: int = setting(5, lo=1)
    legs: str = setting("right", choices=LEGS, what="one of " + ", ".join(LEGS))
    sources: tuple[tuple[str, str], ...] = setting((), parse=_source_map)
    sd_sources: tuple[tuple[str, str], ...] = setting((), parse=_source_map)
    reference_csv: str | None = None
    exclude: tuple[str, ...] = setting((), parse=_names(None, "variables", "variable"))
    scored_categories: tuple[str, ...] = setting(
        ("kinematics", "grf", "moments", "powers"),
        parse=_names(tuple(CATEGORIES), "categories", "category"))
    emg_onoff_threshold: float = setting(0.25, **_FRACTION)
    exptrack_penalty: float = setting(20.0, gt=0)
    exptrack_r_weight: float = setting(0.0, lo=0)

    @property
    def needed_cycles(self) -> int:
        """Complete cycles a leg needs: skipped plus averaged."""
        return self.skip_cycles + self.average_cycles

    @property
    def side_list(self) -> tuple[str, ...]:
        return ("right", "left") if self.legs == "both" else (self.legs,)

    @classmethod
    def from_mapping(cls, mapping: Mapping[str, Any] | None, *, where: str,
                     base_dir: str | Path | None = None) -> EvaluationConfig:
        """Build from a scenario section; relative CSV paths resolve against ``base_dir``.

        Raises:
          ScenarioError: ``<where>.<key>: <problem>`` for an unknown key, a wrong type or
            range, an unknown variable or a missing source file.
        """
        loc = split_at(where)
        kw = values(cls, dict(mapping or {}), skip=("reference_csv",), **loc)
        for key in ("sources", "sd_sources"):
            if key in kw:
                kw[key] = tuple(sorted((var, _source(src, at(loc["where"], f"{loc['key']}.{key}"
                                                               f".{var}"), base_dir))
                                       for var, src in kw[key]))
        csv = (mapping or {}).get("reference_csv")
        if csv is not None:
            kw["reference_csv"] = _source(csv, at(loc["where"], f"{loc['key']}.reference_csv"),
                                          base_dir)
        return cls(**kw)

    def to_mapping(self) -> dict[str, Any]:
        """Plain YAML/JSON form (inverse of `from_mapping`)."""
        out = dataclasses.asdict(self)
        out["sources"] = dict(self.sources)
        out["sd_sources"] = dict(self.sd_sources)
        out["exclude"] = list(self.exclude)
        out["scored_categories"] = list(self.scored_categories)
        return out
