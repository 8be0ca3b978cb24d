"""Reflex scenario files: YAML -> frozen, validated records.

Top-level sections map onto modules: `model`, `simulation`, `initial_state`,
`controller`, `objective`, `optimizer`, `evaluation`, `stages`. The file is read with
its includes and overrides by gaitopt.config, and each section is built strictly
there (unknown keys name the closest valid one); the rates are checked against the
built-in model's timestep here, so a bad rate fails when the scenario loads.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

from gaitopt.config import apply_overrides, build, check_finite, load_mapping
from gaitopt.controller.params import Param, parse_param
from gaitopt.controller.spec import ControllerSpec
from gaitopt.errors import ScenarioError, did_you_mean
from gaitopt.evaluation import EvaluationConfig
from gaitopt.model import h1922
from gaitopt.optimiser.config import OptimizerConfig
from gaitopt.problem.objectives import ObjectiveConfig
from gaitopt.problem.paths import map_paths, rebase_paths
from gaitopt.problem.stages import Stage, parse_stages
from gaitopt.simulation.config import SimConfig

__all__ = ["Scenario", "InitialState", "load_scenario", "scenario_from_mapping",
           "check_dof_names"]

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
    stages: tuple[Stage, ...] = ()  # a staged run's restarts (gaitopt.runfolder.stages)

    @property
    def name(self) -> str:
        return self.path.stem


def _section(d: dict, key: str, where: str) -> dict:
    v = d.get(key) or {}
    if not isinstance(v, dict):
        raise ScenarioError(f"{where}: {key}: expected a mapping, got {type(v).__name__}")
    return v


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
    if not isinstance(dofs, list) or not all(isinstance(k, str) for k in dofs):
        raise ScenarioError(f"{where}.offset_dofs: expected a list of DOF names, got {dofs!r}")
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
    d = apply_overrides(load_mapping(path, rebase_paths), list(overrides), where=str(path))
    return scenario_from_mapping(d, path=path)


def _model_name(model: object) -> str:
    return str(model.get("name", "h1922")) if isinstance(model, dict) else str(model)


def _resolve_paths(d: dict, base: Path) -> dict:
    """Make the mapping's file references absolute, so a saved copy stands alone (the
    same list of path keys that run folders store relative: gaitopt.runfolder.files)."""
    return map_paths(d, lambda p: str((base / p).resolve()))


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
    sim = build(SimConfig, _section(d, "simulation", w), where=w, key="simulation",
                name_types=True)
    if _model_name(d.get("model", "h1922")) == "h1922" and sim.timestep is None:
        try:  # the rates against the built-in model's timestep, before anything runs
            sim.substeps(h1922.TIMESTEP)
        except ScenarioError as e:
            raise ScenarioError(f"{w}: {e}") from None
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
