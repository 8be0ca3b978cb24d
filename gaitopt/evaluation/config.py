"""`EvaluationConfig`: the scenario's ``evaluation:`` section, with its defaults."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from gaitopt.errors import ScenarioError, did_you_mean
from gaitopt.evaluation.variables import CATEGORIES, EMG_VARIABLES, VARIABLES
from gaitopt.reference import PACKAGED_SOURCES

__all__ = ["LEGS", "EvaluationConfig"]

LEGS = ("right", "left", "both")

MSG_UNKNOWN_KEY = "{where}.{key}: unknown key{hint}"
MSG_EXPECTED = "{where}.{key}: expected {what}, got {value!r}"
MSG_UNKNOWN_VARIABLE = "{where}.{key}: unknown variable '{var}'{hint}"
MSG_NO_SOURCE = ("{where}.{key}: reference source '{source}' not found; expected a packaged "
                 "source ({choices}) or an existing .csv path")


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
    """

    threshold_bw: float = 0.02
    min_cycle_s: float = 0.4
    min_swing_s: float = 0.15
    skip_cycles: int = 2
    average_cycles: int = 5
    legs: str = "right"
    sources: tuple[tuple[str, str], ...] = ()
    sd_sources: tuple[tuple[str, str], ...] = ()
    reference_csv: str | None = None
    exclude: tuple[str, ...] = ()
    scored_categories: tuple[str, ...] = ("kinematics", "grf", "moments", "powers")
    emg_onoff_threshold: float = 0.25
    exptrack_penalty: float = 20.0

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
        mapping = dict(mapping or {})
        names = [f.name for f in dataclasses.fields(cls)]
        for key in mapping:
            if key not in names:
                raise ScenarioError(MSG_UNKNOWN_KEY.format(where=where, key=key,
                                                           hint=did_you_mean(str(key), names)))
        kw: dict[str, Any] = {}
        for key, value in mapping.items():
            kw[key] = _PARSERS[key](value, where=where, key=key, base_dir=base_dir)
        return cls(**kw)

    def to_mapping(self) -> dict[str, Any]:
        """Plain YAML/JSON form (inverse of `from_mapping`)."""
        out = dataclasses.asdict(self)
        out["sources"] = dict(self.sources)
        out["sd_sources"] = dict(self.sd_sources)
        out["exclude"] = list(self.exclude)
        out["scored_categories"] = list(self.scored_categories)
        return out


def _bad(where: str, key: str, what: str, value: Any) -> ScenarioError:
    return ScenarioError(MSG_EXPECTED.format(where=where, key=key, what=what, value=value))


def _positive_float(value: Any, *, where: str, key: str, base_dir: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not value > 0:
        raise _bad(where, key, "a positive number", value)
    return float(value)


def _count(minimum: int):
    def parse(value: Any, *, where: str, key: str, base_dir: Any) -> int:
        if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
            what = "a positive integer" if minimum else "a non-negative integer"
            raise _bad(where, key, what, value)
        return value
    return parse


def _legs(value: Any, *, where: str, key: str, base_dir: Any) -> str:
    if value not in LEGS:
        raise _bad(where, key, "one of " + ", ".join(LEGS), value)
    return value


def _known_variable(var: Any, *, where: str, key: str) -> str:
    known = (*VARIABLES, *EMG_VARIABLES)
    if var not in known:
        raise ScenarioError(MSG_UNKNOWN_VARIABLE.format(where=where, key=key, var=var,
                                                        hint=did_you_mean(str(var), known)))
    return var


def _source(source: Any, *, where: str, key: str, base_dir: Any) -> str:
    if not isinstance(source, str):
        raise _bad(where, key, "a source name or a .csv path", source)
    if source in PACKAGED_SOURCES:
        return source
    path = Path(source)
    if base_dir is not None and not path.is_absolute():
        path = Path(base_dir) / path
    if path.suffix != ".csv" or not path.is_file():
        raise ScenarioError(MSG_NO_SOURCE.format(where=where, key=key, source=source,
                                                 choices=", ".join(PACKAGED_SOURCES)))
    return str(path)


def _source_map(value: Any, *, where: str, key: str, base_dir: Any) -> tuple[tuple[str, str], ...]:
    if not isinstance(value, Mapping):
        raise _bad(where, key, "a mapping variable: source", value)
    out = []
    for var, source in value.items():
        _known_variable(var, where=where, key=key)
        out.append((var, _source(source, where=where, key=f"{key}.{var}", base_dir=base_dir)))
    return tuple(sorted(out))


def _csv(value: Any, *, where: str, key: str, base_dir: Any) -> str | None:
    if value is None:
        return None
    return _source(value, where=where, key=key, base_dir=base_dir)


def _names(choices: tuple[str, ...] | None, what: str, one: str):
    def parse(value: Any, *, where: str, key: str, base_dir: Any) -> tuple[str, ...]:
        if isinstance(value, str) or not isinstance(value, list | tuple):
            raise _bad(where, key, f"a list of {what}", value)
        for v in value:
            if choices is None:
                _known_variable(v, where=where, key=key)
            elif v not in choices:
                raise ScenarioError(f"{where}.{key}: unknown {one} '{v}'"
                                    f"{did_you_mean(str(v), choices)}")
        return tuple(value)
    return parse


def _fraction(value: Any, *, where: str, key: str, base_dir: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not 0 < value < 1:
        raise _bad(where, key, "a number between 0 and 1", value)
    return float(value)


_PARSERS = {
    "threshold_bw": _fraction,
    "min_cycle_s": _positive_float,
    "min_swing_s": _positive_float,
    "skip_cycles": _count(0),
    "average_cycles": _count(1),
    "legs": _legs,
    "sources": _source_map,
    "sd_sources": _source_map,
    "reference_csv": _csv,
    "exclude": _names(None, "variables", "variable"),
    "scored_categories": _names(tuple(CATEGORIES), "categories", "category"),
    "emg_onoff_threshold": _fraction,
    "exptrack_penalty": _positive_float,
}
