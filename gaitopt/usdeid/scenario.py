"""USDEID scenario schema (frozen dataclasses), strict YAML loading and dotted overrides.

Every error is a ``ScenarioError`` worded ``<file>: <dotted.key>: <problem>; <fix>``.
"""

from __future__ import annotations

import dataclasses
import typing
from pathlib import Path

import yaml

from gaitopt.errors import ScenarioError, did_you_mean
from gaitopt.usdeid.ipopt import installed
from gaitopt.usdeid.model import MUSCLE_GROUPS

__all__ = [
    "ModelCfg", "TimingCfg", "FourierCfg", "ContactCfg", "ConstraintCfg", "CostCfg",
    "OptimizerCfg", "ValidationCfg", "Scenario", "load_scenario", "apply_overrides",
    "scenario_from_mapping", "scenario_to_mapping",
]

E_UNKNOWN = "{file}: {key}: unknown key{hint}"
E_TYPE = "{file}: {key}: expected {what}, got {got!r}"
E_CHOICE = "{file}: {key}: unknown value {got!r}{hint}"
E_NOT_INSTALLED = ("{file}: optimizer.method: solver 'ipopt' is not installed (needs casadi "
                   "with its IPOPT plugin: pip install casadi); valid: ipopt, slsqp, "
                   "trust-constr, cma")
E_OVERRIDE = "{file}: override {text!r}: expected dotted key=value, e.g. optimizer.max_iter=50"


@dataclasses.dataclass(frozen=True)
class ModelCfg:
    """Planar model: MJCF path (relative to the repo root or absolute) and muscle strength."""

    path: str = "models/planar7.xml"
    fmax: str = "gait2dc"  # gait2dc | gerritsen (facts 4.1)
    dependent: tuple = ("glutei", "vasti", "soleus")  # solved per node: hip, knee, ankle


@dataclasses.dataclass(frozen=True)
class TimingCfg:
    """Control nodes; the node interval is ``reference_interval * reference_speed / speed``.

    ``T_SSP = ssp_fraction * intervals * interval``. ``speed_rule`` says what the speed fixes:
    ``time_scaling`` (only the time axis, as in the paper; the hip travel follows from the SSP
    end postures) or ``hip_mean`` (an extra equality: mean hip speed over the SSP = speed).
    """

    nodes: int = 24
    intervals: int = 23  # 24 nodes span 23 intervals (nodes at both SSP ends)
    reference_speed: float = 1.55
    reference_interval: float = 0.024
    ssp_fraction: float = 1.0  # SSP share of the node span; 0.76 = (50-12)/50: span = a step
    speed_rule: str = "time_scaling"  # time_scaling | hip_mean


@dataclasses.dataclass(frozen=True)
class FourierCfg:
    """Series per variable: harmonics K, period in SSP durations, coefficient bound."""

    harmonics: int = 5
    window: float = 2.0
    bound: float = 10.0


@dataclasses.dataclass(frozen=True)
class ContactCfg:
    """Stance-foot contact: Coulomb friction and heel-off time (fraction of the SSP)."""

    friction: float = 1.0
    heel_off: float = 0.5  # Perry's heel rise at 31 % of the cycle, SSP 12-50 %
    max_pitch_deg: float = 45.0


@dataclasses.dataclass(frozen=True)
class ConstraintCfg:
    """Range of motion [deg], SSP end-posture tolerance [deg], swing clearance [m]."""

    rom_hip: tuple = (-30.0, 60.0)
    rom_knee: tuple = (0.0, 90.0)
    rom_ankle: tuple = (-40.0, 30.0)
    rom_hat: tuple = (-10.0, 25.0)
    posture_tol_deg: float = 5.0
    clearance: float = 0.01
    swing_contact_at_ends: bool = True
    min_dependent_force: float = 0.001  # [Fmax]; > 0 keeps the bound off the SE kink at F = 0


@dataclasses.dataclass(frozen=True)
class CostCfg:
    """``fatigue``: mean over the SSP of sum |a|^exponent; ``energy``: CE work + heat [J/kg]."""

    kind: str = "fatigue"
    exponent: float = 3.0


@dataclasses.dataclass(frozen=True)
class OptimizerCfg:
    """Solver and its limits.

    ``continuation`` starts each speed from the previous speed's solution (the same normalised
    coefficients: the previous gait, time-scaled). A start that ends infeasible
    (``feasibility_tol``) is retried through intermediate speeds, halving the step up to
    ``ladder_depth`` times, and finally with the ``fallback`` solver.
    """

    method: str = "ipopt"  # ipopt (CasADi, exact derivatives) | slsqp | trust-constr | cma
    max_iter: int = 300
    tol: float = 1e-6
    acceptable_tol: float = 1e-4  # ipopt: "Solved To Acceptable Level" after 15 such iterations
    hessian: str = "exact"  # ipopt: exact | limited-memory
    feasibility_phase: bool = True  # ipopt: first find a feasible point (no cost), see ipopt.py
    fd_step: float = 1e-6
    continuation: bool = True
    ladder_depth: int = 2
    feasibility_tol: float = 1e-3
    fallback: str = "trust-constr"  # trust-constr | none
    fallback_iter: int = 100
    cma_sigma: float = 0.02
    cma_popsize: int = 0  # 0: pycma's default
    penalty: float = 1000.0  # cma only: weight of squared constraint violations
    seed: int = 1
    restore_iter: int = 60  # feasibility-restoration steps before the solver (0: none)
    restore_tol: float = 1e-3


@dataclasses.dataclass(frozen=True)
class ValidationCfg:
    """Reference SSP window in % of the gait cycle and the activation on-threshold [peak]."""

    ssp_start_percent: float = 12.0
    ssp_end_percent: float = 50.0
    emg_on_threshold: float = 0.2
    mse: str = "range"  # range: mean err^2 / range^2 | relative: sum err^2 / sum ref^2


@dataclasses.dataclass(frozen=True)
class Scenario:
    """A USDEID scenario (``method: usdeid``)."""

    method: str = "usdeid"
    name: str = "ssp2d_usdeid"
    speeds: tuple = (1.55, 2.07, 3.10, 4.07)
    model: ModelCfg = ModelCfg()
    timing: TimingCfg = TimingCfg()
    fourier: FourierCfg = FourierCfg()
    contact: ContactCfg = ContactCfg()
    constraints: ConstraintCfg = ConstraintCfg()
    cost: CostCfg = CostCfg()
    optimizer: OptimizerCfg = OptimizerCfg()
    validation: ValidationCfg = ValidationCfg()


_CHOICES = {
    "model.fmax": ("gait2dc", "gerritsen"),
    "cost.kind": ("fatigue", "energy"),
    "optimizer.method": ("ipopt", "slsqp", "trust-constr", "cma"),
    "optimizer.hessian": ("exact", "limited-memory"),
    "method": ("usdeid",),
    "timing.speed_rule": ("time_scaling", "hip_mean"),
    "validation.mse": ("relative", "range"),
    "optimizer.fallback": ("trust-constr", "none"),
}
_POSITIVE = {"speeds", "timing.nodes", "timing.intervals", "timing.reference_speed",
             "timing.reference_interval", "timing.ssp_fraction", "fourier.window",
             "fourier.bound", "cost.exponent",
             "optimizer.max_iter", "optimizer.tol", "optimizer.feasibility_tol",
             "optimizer.acceptable_tol",
             "optimizer.fallback_iter", "optimizer.fd_step", "optimizer.cma_sigma"}


def _number(file: str, key: str, value: object, kind: type) -> float | int:
    ok = isinstance(value, (int, float)) and not isinstance(value, bool)
    if kind is int:
        ok = ok and float(value).is_integer()
    positive = key.split("[")[0] in _POSITIVE
    what = ("a positive " if positive else "a ") + ("integer" if kind is int else "number")
    if not ok or (positive and value <= 0):
        raise ScenarioError(E_TYPE.format(file=file, key=key, what=what, got=value))
    return kind(value)


def _field(file: str, key: str, value: object, default: object) -> object:
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ScenarioError(E_TYPE.format(file=file, key=key, what="true or false",
                                              got=value))
        return value
    if isinstance(default, (int, float)):
        return _number(file, key, value, type(default))
    if isinstance(default, str):
        if not isinstance(value, str):
            raise ScenarioError(E_TYPE.format(file=file, key=key, what="a string", got=value))
        if key in _CHOICES and value not in _CHOICES[key]:
            hint = did_you_mean(value, _CHOICES[key])
            if key == "optimizer.method" and "valid" not in hint:  # always name the solvers
                hint += "; valid: " + ", ".join(_CHOICES[key])
            raise ScenarioError(E_CHOICE.format(file=file, key=key, got=value, hint=hint))
        return value
    if key == "model.dependent":
        if not isinstance(value, (list, tuple)) or len(value) != 3:
            raise ScenarioError(E_TYPE.format(file=file, key=key, what="3 muscle groups "
                                              "(hip, knee, ankle)", got=value))
        for i, v in enumerate(value):
            if v not in MUSCLE_GROUPS:
                raise ScenarioError(E_CHOICE.format(file=file, key=f"{key}[{i}]", got=v,
                                                    hint=did_you_mean(str(v), MUSCLE_GROUPS)))
        return tuple(value)
    if isinstance(default, tuple):
        if not isinstance(value, (list, tuple)) or not value:
            raise ScenarioError(E_TYPE.format(file=file, key=key, what="a list of numbers",
                                              got=value))
        if key.startswith("constraints.rom_") and len(value) != 2:
            raise ScenarioError(E_TYPE.format(file=file, key=key, what="[min, max] in deg",
                                              got=value))
        return tuple(_number(file, f"{key}[{i}]", v, float) for i, v in enumerate(value))
    raise AssertionError(key)  # pragma: no cover


def _build(cls: type, mapping: object, file: str, prefix: str) -> object:
    if not isinstance(mapping, dict):
        raise ScenarioError(E_TYPE.format(file=file, key=prefix or "<top>", what="a mapping",
                                          got=mapping))
    names = [f.name for f in dataclasses.fields(cls)]
    for k in mapping:
        if k not in names:
            key = f"{prefix}.{k}" if prefix else str(k)
            raise ScenarioError(E_UNKNOWN.format(file=file, key=key,
                                                 hint=did_you_mean(str(k), names)))
    hints = typing.get_type_hints(cls)
    values = {}
    for f in dataclasses.fields(cls):
        if f.name not in mapping:
            continue
        key = f"{prefix}.{f.name}" if prefix else f.name
        if dataclasses.is_dataclass(hints[f.name]):
            values[f.name] = _build(hints[f.name], mapping[f.name], file, key)
        else:
            values[f.name] = _field(file, key, mapping[f.name], f.default)
    return cls(**values)


def scenario_from_mapping(mapping: dict, *, file: str) -> Scenario:
    """Strictly build a ``Scenario``; unknown keys, bad types and bad choices raise."""
    sc = _build(Scenario, mapping, file, "")
    for i, lo_hi in enumerate((sc.constraints.rom_hip, sc.constraints.rom_knee,
                               sc.constraints.rom_ankle, sc.constraints.rom_hat)):
        if lo_hi[0] >= lo_hi[1]:
            key = ("rom_hip", "rom_knee", "rom_ankle", "rom_hat")[i]
            raise ScenarioError(f"{file}: constraints.{key}: min must be below max, got "
                                f"{list(lo_hi)}")
    if not 0.0 < sc.contact.heel_off < 1.0:
        raise ScenarioError(f"{file}: contact.heel_off: expected a fraction in (0, 1), got "
                            f"{sc.contact.heel_off}")
    if sc.timing.intervals not in (sc.timing.nodes - 1, sc.timing.nodes):
        raise ScenarioError(f"{file}: timing.intervals: expected nodes-1 or nodes "
                            f"({sc.timing.nodes - 1} or {sc.timing.nodes}), got "
                            f"{sc.timing.intervals}")
    if sc.optimizer.method == "ipopt" and not installed():
        raise ScenarioError(E_NOT_INSTALLED.format(file=file))
    if 2 * sc.fourier.harmonics + 1 > sc.timing.nodes:
        raise ScenarioError(f"{file}: fourier.harmonics: 2K+1 must not exceed timing.nodes "
                            f"({sc.timing.nodes}), got K={sc.fourier.harmonics}")
    return sc


def apply_overrides(mapping: dict, overrides: list[str], *, file: str) -> dict:
    """Copy of ``mapping`` with dotted ``key=value`` overrides (values via yaml.safe_load)."""
    out = yaml.safe_load(yaml.safe_dump(mapping))
    for text in overrides:
        key, sep, raw = text.partition("=")
        if not sep or not key.strip():
            raise ScenarioError(E_OVERRIDE.format(file=file, text=text))
        node = out
        parts = key.strip().split(".")
        for p in parts[:-1]:
            node = node.setdefault(p, {})
            if not isinstance(node, dict):
                raise ScenarioError(E_TYPE.format(file=file, key=key, what="a mapping above it",
                                                  got=node))
        node[parts[-1]] = yaml.safe_load(raw)
    return out


def load_scenario(path: Path, *, overrides: list[str] = ()) -> tuple[Scenario, dict]:
    """Read ``path``, apply overrides, validate; returns the scenario and the resolved mapping."""
    path = Path(path)
    file = str(path)
    try:
        mapping = yaml.safe_load(path.read_text()) or {}
    except (OSError, yaml.YAMLError) as exc:
        raise ScenarioError(f"{file}: <top>: cannot read the scenario: {exc}; "
                            "check the path and YAML syntax") from exc
    mapping = apply_overrides(mapping, list(overrides), file=file)
    sc = scenario_from_mapping(mapping, file=file)
    return sc, scenario_to_mapping(sc)


def scenario_to_mapping(sc: Scenario) -> dict:
    """Plain (YAML-safe) mapping of a scenario, all defaults filled in."""

    def plain(v: object) -> object:
        if isinstance(v, tuple):
            return [plain(x) for x in v]
        if isinstance(v, dict):
            return {k: plain(x) for k, x in v.items()}
        return v

    return plain(dataclasses.asdict(sc))
