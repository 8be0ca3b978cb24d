"""Scenario files: YAML -> frozen, validated records; includes; dotted overrides.

Top-level sections map onto modules: `model`, `simulation`, `initial_state`,
`controller`, `objective`, `optimizer`, `evaluation`. Unknown keys are errors that
name the file and the dotted key and suggest the closest valid name. `include:`
lists files (relative to the including file) merged underneath this one.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import re
from pathlib import Path

import yaml

from gaitopt.controller_spec import ControllerSpec
from gaitopt.errors import ScenarioError, did_you_mean, is_file
from gaitopt.evaluation import EvaluationConfig
from gaitopt.objectives import ObjectiveConfig
from gaitopt.optimiser import OptimizerConfig
from gaitopt.params import Param, parse_param
from gaitopt.simulation import SimConfig
from gaitopt.stages import Stage, parse_stages

__all__ = ["Scenario", "InitialState", "load_scenario", "load_mapping", "apply_overrides",
           "scenario_from_mapping", "check_dof_names"]

SECTIONS = ("include", "method", "model", "simulation", "initial_state", "controller",
            "objective", "optimizer", "evaluation", "stages")
TRANSLATIONS = ("pelvis_tx", "pelvis_ty", "pelvis_tz")


@dataclasses.dataclass(frozen=True)
class InitialState:
    """Initial pose and velocities (SCONE names) and the optimisable offsets."""

    positions: dict[str, float]
    velocities: dict[str, float]
    offsets: dict[str, Param | float]  # per DOF: '<dof>.offset'


@dataclasses.dataclass(frozen=True)
class Scenario:
    """A validated scenario. `mapping` is the resolved YAML (saved with results)."""

    path: Path
    mapping: dict
    model: str | dict  # a name/path, or {name: h1922, <option>: <value>} (gaitopt.model)
    simulation: SimConfig
    initial_state: InitialState
    controller: ControllerSpec
    objective: ObjectiveConfig
    optimizer: OptimizerConfig
    evaluation: EvaluationConfig
    stages: tuple[Stage, ...] = ()  # a staged run's restarts (gaitopt.stages)

    @property
    def name(self) -> str:
        return self.path.stem


def _merge(base: dict, top: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in top.items():
        out[k] = _merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def load_mapping(path: str | Path, _seen: tuple[Path, ...] = ()) -> dict:
    """Read a YAML scenario with its includes merged (this file wins)."""
    path = Path(path)
    if not is_file(path):
        raise ScenarioError(f"{path}: scenario file not found")
    if path.resolve() in _seen:
        raise ScenarioError(f"{path}: include cycle")
    try:
        d = yaml.safe_load(path.read_text())
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        at = f" at line {mark.line + 1}" if mark else ""
        raise ScenarioError(f"{path}: malformed YAML{at}: {getattr(e, 'problem', e)}") from None
    except UnicodeDecodeError:
        raise ScenarioError(f"{path}: not a text file (a YAML scenario is UTF-8 text)") from None
    except RecursionError:
        raise ScenarioError(f"{path}: malformed YAML: nested too deeply") from None
    except OSError as e:
        raise ScenarioError(f"{path}: cannot read ({e.strerror})") from None
    if not isinstance(d, dict):
        raise ScenarioError(f"{path}: expected a mapping of sections, got {type(d).__name__}")
    inc = d.pop("include", [])
    inc = [inc] if isinstance(inc, str) else inc
    if not isinstance(inc, list) or not all(isinstance(f, str) and f for f in inc):
        raise ScenarioError(f"{path}: include: expected a file name or a list of file names, "
                            f"got {inc!r}")
    base: dict = {}
    for f in inc:
        base = _merge(base, load_mapping(path.parent / f, _seen + (path.resolve(),)))
    return _merge(base, d)


_KEY = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def apply_overrides(d: dict, overrides: list[str], *, where: str) -> dict:
    """Apply `a.b[2].c=value` overrides (values parsed as YAML)."""
    d = copy.deepcopy(d)
    for o in overrides:
        if "=" not in o:
            raise ScenarioError(f"{where}: override '{o}': expected key=value")
        key, val = o.split("=", 1)
        parts = [m[0] or int(m[1]) for m in _KEY.findall(key)]
        if not parts or "".join(str(p) for p in parts) != re.sub(r"[.\[\]]", "", key):
            raise ScenarioError(f"{where}: override '{o}': expected key=value with a dotted "
                                "key such as optimizer.sigma or controller.reflexes[2].delay")
        try:
            value = yaml.safe_load(val)
        except yaml.YAMLError as e:
            raise ScenarioError(f"{where}: override '{key}': cannot read the value {val!r} "
                                f"({getattr(e, 'problem', None) or 'malformed YAML'})") from None
        node = d
        for i, p in enumerate(parts):
            last = i == len(parts) - 1
            if isinstance(p, int) or (isinstance(node, list) and p.isdigit()):
                p = int(p)
                if not isinstance(node, list) or p >= len(node):
                    raise ScenarioError(f"{where}: override '{key}': no item [{p}]")
            elif not isinstance(node, dict):
                raise ScenarioError(f"{where}: override '{key}': '{p}' is not a section")
            if last:
                node[p] = value
            else:
                if isinstance(node, dict) and p not in node:
                    node[p] = {}
                node = node[p]
    return d


def _section(d: dict, key: str, where: str) -> dict:
    v = d.get(key) or {}
    if not isinstance(v, dict):
        raise ScenarioError(f"{where}: {key}: expected a mapping, got {type(v).__name__}")
    return v


def _strict(cls: type, d: dict, where: str, ranges: dict[str, tuple[float, float]]) -> object:
    """A dataclass of numbers from a mapping: each of the right type (an int field takes
    only an int) and finite, within its closed range `ranges[key]` = (lo, hi)."""
    fields = {f.name: f for f in dataclasses.fields(cls)}
    kw = {}
    for k, v in d.items():
        if k not in fields:
            raise ScenarioError(f"{where}.{k}: unknown key{did_you_mean(str(k), list(fields))}")
        default = fields[k].default
        if isinstance(default, bool) != isinstance(v, bool) or (
                isinstance(default, int | float) and not isinstance(v, int | float)) or (
                type(default) is int and type(v) is not int):
            raise ScenarioError(f"{where}.{k}: expected {type(default).__name__}, got {v!r}")
        lo, hi = ranges.get(k, (-math.inf, math.inf))
        if isinstance(v, int | float) and not (math.isfinite(v) and lo <= v <= hi):
            raise ScenarioError(f"{where}.{k}: expected a number in [{lo:g}, {hi:g}], got {v!r}")
        kw[k] = float(v) if type(default) is float else v
    try:
        return cls(**kw)
    except ScenarioError as e:  # the class's own checks: name the file too
        raise ScenarioError(f"{where.rsplit(': ', 1)[0]}: {e}") from None


_TINY = 1e-12  # "above zero" as a closed range
SIM_RANGES = {"duration": (_TINY, 1e5), "control_rate": (_TINY, 1e6), "record_rate": (_TINY, 1e6),
              "fall_fraction": (0.0, 1.0), "initial_load": (0.0, 10.0), "nthread": (0, 4096)}


def check_finite(d: object, where: str, key: str = "") -> None:
    """Every number in a scenario mapping is finite: NaN or inf is never a setting.

    >>> check_finite({"optimizer": {"sigma": float("nan")}}, where="s.yaml")
    Traceback (most recent call last):
    gaitopt.errors.ScenarioError: s.yaml: optimizer.sigma: expected a finite number, got nan
    """
    if isinstance(d, float) and not math.isfinite(d):
        raise ScenarioError(f"{where}: {key}: expected a finite number, got {d}")
    if isinstance(d, dict):
        for k, v in d.items():
            check_finite(v, where, f"{key}.{k}" if key else str(k))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            check_finite(v, where, f"{key}[{i}]")


def _initial_state(d: dict, where: str) -> InitialState:
    for k in d:
        if k not in ("positions", "velocities", "offset", "offset_dofs"):
            raise ScenarioError(f"{where}.{k}: unknown key"
                                f"{did_you_mean(k, ['positions', 'velocities', 'offset'])}")
    pos, vel = d.get("positions", {}), d.get("velocities", {})
    for name, vals in (("positions", pos), ("velocities", vel)):
        if not isinstance(vals, dict) or not all(
                isinstance(v, int | float) and not isinstance(v, bool) for v in vals.values()):
            raise ScenarioError(f"{where}.{name}: expected a mapping of DOF names to numbers")
    dofs = d.get("offset_dofs", [k for k in pos if k not in TRANSLATIONS])
    off = d.get("offset", 0.0)
    offsets = {k: parse_param(off, f"{k}.offset", where=f"{where}.offset") for k in dofs}
    return InitialState({k: float(v) for k, v in pos.items()},
                        {k: float(v) for k, v in vel.items()}, offsets)


def check_dof_names(scn: Scenario, dof_names: tuple[str, ...]) -> None:
    """Check the initial state's DOF names against the model's."""
    ist = scn.initial_state
    for sec, names in (("positions", ist.positions), ("velocities", ist.velocities),
                       ("offset_dofs", ist.offsets)):
        for k in names:
            if k not in dof_names:
                raise ScenarioError(f"{scn.path}: initial_state.{sec}.{k}: unknown DOF"
                                    f"{did_you_mean(k, dof_names)}")


def load_scenario(path: str | Path, overrides: list[str] = ()) -> Scenario:
    """Load, merge includes, apply overrides and validate a scenario file."""
    path = Path(path)
    d = apply_overrides(load_mapping(path), list(overrides), where=str(path))
    return scenario_from_mapping(d, path=path)


def _resolve_paths(d: dict, base: Path) -> dict:
    """Make the mapping's file references absolute, so a saved copy stands alone."""
    d = copy.deepcopy(d)
    model = d.get("model", "h1922")
    if isinstance(model, dict):  # {name: h1922, muscles: ..., contact: ...} (gaitopt.model)
        if str(model.get("name", "h1922")) != "h1922":
            model["name"] = str((base / str(model["name"])).resolve())
    elif model != "h1922":
        d["model"] = str((base / str(d["model"])).resolve())
    opt = d.get("optimizer")
    if isinstance(opt, dict) and opt.get("init_file"):
        opt["init_file"] = str((base / str(opt["init_file"])).resolve())
    ev = d.get("evaluation")
    if isinstance(ev, dict) and isinstance(ev.get("reference_csv"), str):
        ev["reference_csv"] = str((base / ev["reference_csv"]).resolve())
    return d


def scenario_from_mapping(d: dict, *, path: Path) -> Scenario:
    """Validate a merged scenario mapping; `path` names it in errors and saved results."""
    for k in d:
        if k not in SECTIONS:
            raise ScenarioError(f"{path}: {k}: unknown section{did_you_mean(str(k), SECTIONS)}")
    check_finite(d, str(path))
    if d.get("method", "reflex") != "reflex":
        raise ScenarioError(f"{path}: method: '{d['method']}' scenarios run through their own "
                            "loader (expected 'reflex' here)")
    d = _resolve_paths(d, path.parent)
    w = str(path)
    sim = _strict(SimConfig, _section(d, "simulation", w), f"{w}: simulation", SIM_RANGES)
    return Scenario(
        path=path, mapping=d, model=d.get("model", "h1922"), simulation=sim,
        initial_state=_initial_state(_section(d, "initial_state", w), f"{w}: initial_state"),
        controller=ControllerSpec.from_mapping(_section(d, "controller", w),
                                               where=f"{w}: controller"),
        objective=ObjectiveConfig.from_mapping(_section(d, "objective", w),
                                               where=f"{w}: objective"),
        optimizer=OptimizerConfig.from_mapping(_section(d, "optimizer", w),
                                               where=f"{w}: optimizer"),
        evaluation=EvaluationConfig.from_mapping(_section(d, "evaluation", w),
                                                 where=f"{w}: evaluation", base_dir=path.parent),
        stages=parse_stages(d.get("stages"), where=f"{w}: stages"),
    )
