"""Named optimisation parameters (`ParamSpec`) and SCONE `.par` files.

A parameter has a SCONE name (`S00011.vasti.KF`, `hip_flexion_r.offset`), an initial
mean and std, and bounds. `ParamSpec` owns the conversion between names and the flat
(P,) vectors CMA-ES sees; world batches are (K x P).
"""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import numpy as np

from gaitopt.errors import ScenarioError, is_file

__all__ = ["Param", "ParamSpec", "parse_param", "read_par", "write_par", "ParFile"]

_SCONE = re.compile(
    r"^\s*(?P<mean>[-+]?[0-9.eE+-]+)?\s*~\s*(?P<std>[0-9.eE+-]+)?\s*"
    r"(?:<\s*(?P<lo>[-+0-9.eE]+)\s*,\s*(?P<hi>[-+0-9.eE]+)\s*>)?\s*$")


@dataclasses.dataclass(frozen=True)
class Param:
    """One free parameter: name, initial mean and std, bounds."""

    name: str
    mean: float
    std: float
    lo: float = -math.inf
    hi: float = math.inf


def parse_param(value: object, name: str, *, where: str, auto_std_factor: float = 0.1,
                auto_std_minimum: float = 0.01) -> Param | float:
    """A scenario value as a fixed number or a free `Param`.

    Forms: a number (fixed); a mapping {mean, std, min, max}; or SCONE's string
    `mean~std<min,max>` / `~mean<min,max>` (std then = max(factor |mean|, minimum)).

    >>> parse_param("~0.78<0,10>", "S11111.tib_ant.KL", where="x", auto_std_factor=0.02)
    Param(name='S11111.tib_ant.KL', mean=0.78, std=0.0156, lo=0.0, hi=10.0)
    """
    if isinstance(value, bool):
        raise ScenarioError(f"{where}: expected a number or a parameter, got {value!r}")
    if isinstance(value, int | float):
        return float(value)
    if isinstance(value, str):
        mt = _SCONE.match(value)
        if not mt or (mt["mean"] is None and mt["std"] is None):
            raise ScenarioError(f"{where}: cannot read parameter {value!r}; expected a number, "
                                "'mean~std<min,max>' or '~mean<min,max>'")
        if mt["mean"] is None:  # SCONE's '~m': the number after ~ is the mean
            mean, std = float(mt["std"]), None
        else:
            mean, std = float(mt["mean"]), float(mt["std"]) if mt["std"] else None
        lo = float(mt["lo"]) if mt["lo"] else -math.inf
        hi = float(mt["hi"]) if mt["hi"] else math.inf
    elif isinstance(value, dict):
        unknown = set(value) - {"mean", "std", "min", "max"}
        if unknown:
            raise ScenarioError(f"{where}.{sorted(unknown)[0]}: unknown key; a parameter has "
                                "mean, std, min, max")
        if "mean" not in value:
            raise ScenarioError(f"{where}: parameter needs a 'mean'")
        try:
            mean = float(value["mean"])
            std = float(value["std"]) if "std" in value else None
            lo, hi = float(value.get("min", -math.inf)), float(value.get("max", math.inf))
        except (TypeError, ValueError):
            raise ScenarioError(f"{where}: parameter values must be numbers, got {value}") from None
    else:
        raise ScenarioError(f"{where}: expected a number or a parameter, got {value!r}")
    if not math.isfinite(mean) or (std is not None and not math.isfinite(std)) or (
            math.isnan(lo) or math.isnan(hi)):
        raise ScenarioError(f"{where}: expected finite numbers, got {value!r}")
    if std is None:
        std = max(auto_std_factor * abs(mean), auto_std_minimum)
    if not std > 0:
        raise ScenarioError(f"{where}: std must be positive, got {std}")
    if not lo <= mean <= hi:
        raise ScenarioError(f"{where}: mean {mean} outside its bounds [{lo}, {hi}]")
    return Param(name, mean, round(std, 12), lo, hi)


@dataclasses.dataclass(frozen=True)
class ParamSpec:
    """An ordered set of parameters; vectors are (P,) or (K x P) in this order."""

    params: tuple[Param, ...]

    def __post_init__(self) -> None:
        seen = set()
        for p in self.params:
            if p.name in seen:
                raise ScenarioError(f"parameter '{p.name}' defined twice")
            seen.add(p.name)

    def __len__(self) -> int:
        return len(self.params)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(p.name for p in self.params)

    @property
    def mean(self) -> np.ndarray:
        return np.array([p.mean for p in self.params])

    @property
    def std(self) -> np.ndarray:
        return np.array([p.std for p in self.params])

    @property
    def lower(self) -> np.ndarray:
        return np.array([p.lo for p in self.params])

    @property
    def upper(self) -> np.ndarray:
        return np.array([p.hi for p in self.params])

    def index(self, name: str) -> int:
        return self.names.index(name)

    def with_init(self, par: ParFile, *, use_best: bool = False, std_factor: float = 1.0,
                  std: str = "par") -> tuple[ParamSpec, list[str]]:
        """Means (and stds) from a .par file; returns the new spec and the skipped names.

        std: 'par' uses the file's std x std_factor; 'scenario' keeps the scenario's.
        """
        values = par.best if use_best else par.mean
        out = []
        for p in self.params:
            if p.name in values:
                mean = float(np.clip(values[p.name], p.lo, p.hi))
                s = par.std[p.name] * std_factor if std == "par" else p.std
                out.append(dataclasses.replace(p, mean=mean, std=max(s, 1e-12)))
            else:
                out.append(p)
        skipped = [n for n in par.names if n not in self.names]
        return ParamSpec(tuple(out)), skipped


@dataclasses.dataclass(frozen=True)
class ParFile:
    """A SCONE .par file: name, best, mean, std per line."""

    names: tuple[str, ...]
    best: dict[str, float]
    mean: dict[str, float]
    std: dict[str, float]


def read_par(path: str | Path) -> ParFile:
    """Read a SCONE .par file (whitespace separated: name best [mean std])."""
    path = Path(path)
    if not is_file(path):
        raise ScenarioError(f"{path}: parameter file not found")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise ScenarioError(f"{path}: not a text .par file (expected lines 'name best mean "
                            "std')") from None
    except OSError as e:
        raise ScenarioError(f"{path}: cannot read ({e.strerror})") from None
    if "\x00" in text:
        raise ScenarioError(f"{path}: not a text .par file (it holds NUL bytes)")
    names, best, mean, std = [], {}, {}, {}
    for i, line in enumerate(text.splitlines(), 1):
        fields = line.split()
        if not fields or fields[0].startswith("#"):
            continue
        try:
            vals = [float(x) for x in fields[1:4]]
        except ValueError:
            raise ScenarioError(f"{path}:{i}: expected 'name best mean std', got {line.strip()!r}"
                                ) from None
        if not vals:
            raise ScenarioError(f"{path}:{i}: parameter '{fields[0]}' has no value")
        n = fields[0]
        if not all(math.isfinite(v) for v in vals):
            raise ScenarioError(f"{path}:{i}: {n}: expected finite numbers, got "
                                f"{' '.join(fields[1:4])}")
        if len(vals) > 2 and vals[2] < 0:
            raise ScenarioError(f"{path}:{i}: {n}: std must be >= 0, got {fields[3]}")
        if n in best:
            raise ScenarioError(f"{path}:{i}: {n}: given twice")
        names.append(n)
        best[n] = vals[0]
        mean[n] = vals[1] if len(vals) > 1 else vals[0]
        std[n] = vals[2] if len(vals) > 2 else 0.0
    return ParFile(tuple(names), best, mean, std)


def write_par(path: str | Path, spec: ParamSpec, best: np.ndarray, *,
              mean: np.ndarray | None = None, std: np.ndarray | None = None) -> None:
    """Write a SCONE .par file (atomically) in the spec's order."""
    path = Path(path)
    mean = best if mean is None else mean
    std = spec.std if std is None else std
    w = max(len(n) for n in spec.names) + 2
    lines = [f"{n:<{w}}\t{b:.17g}\t{m:.17g}\t{s:.10g}"  # 17 digits: exact doubles
             for n, b, m, s in zip(spec.names, best, mean, std)]
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text("\n".join(lines) + "\n")
    tmp.replace(path)
