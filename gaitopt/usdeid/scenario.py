"""USDEID scenario schema: frozen dataclasses, read by gaitopt.config (includes, dotted
``a.b[i]=value`` overrides, the strict builder).

Every error is a ``ScenarioError`` worded ``<file>: <dotted.key>: <problem>; <fix>``.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

from gaitopt.config import (
    MSG_EXPECTED,
    MSG_UNKNOWN_VALUE,
    apply_overrides,
    build,
    load_mapping,
    setting,
)
from gaitopt.errors import ScenarioError, did_you_mean
from gaitopt.usdeid.model import MUSCLE_GROUPS

__all__ = [
    "ModelCfg", "TimingCfg", "FourierCfg", "ContactCfg", "ConstraintCfg", "CostCfg",
    "OptimizerCfg", "ValidationCfg", "Scenario", "load_scenario", "scenario_from_mapping",
    "scenario_to_mapping",
]

E_NOT_INSTALLED = ("{file}: optimizer.method: solver 'ipopt' is not installed (needs casadi "
                   "with its IPOPT plugin: pip install casadi); valid: ipopt, slsqp, "
                   "trust-constr, cma")
OVERRIDE_USAGE = "dotted key=value, e.g. optimizer.max_iter=50"
METHODS = ("ipopt", "slsqp", "trust-constr", "cma")
_ROM = {"length": 2, "shape": "[min, max] in deg"}


def _method(v: object, where: str) -> str:
    """optimizer.method; its error always names the solvers."""
    if not isinstance(v, str):
        raise ScenarioError(MSG_EXPECTED.format(at=where, what="a string", value=v))
    if v not in METHODS:
        hint = did_you_mean(str(v), METHODS)
        if "valid" not in hint:
            hint += "; valid: " + ", ".join(METHODS)
        raise ScenarioError(MSG_UNKNOWN_VALUE.format(at=where, value=v, hint=hint))
    return v


@dataclasses.dataclass(frozen=True)
class ModelCfg:
    """Planar model: MJCF path (relative to the repo root or absolute) and muscle strength."""

    path: str = "models/planar7.xml"
    fmax: str = setting("gait2dc", choices=("gait2dc", "gerritsen"))  # facts 4.1
    dependent: tuple[str, ...] = setting(  # solved per node: hip, knee, ankle
        ("glutei", "vasti", "soleus"), choices=MUSCLE_GROUPS, length=3,
        shape="3 muscle groups (hip, knee, ankle)")


@dataclasses.dataclass(frozen=True)
class TimingCfg:
    """Control nodes; the node interval is ``reference_interval * reference_speed / speed``.

    ``T_SSP = ssp_fraction * intervals * interval``. ``speed_rule`` says what the speed fixes:
    ``time_scaling`` (only the time axis, as in the paper; the hip travel follows from the SSP
    end postures) or ``hip_mean`` (an extra equality: mean hip speed over the SSP = speed).
    """

    nodes: int = setting(24, gt=0)
    intervals: int = setting(23, gt=0)  # 24 nodes span 23 intervals (nodes at both SSP ends)
    reference_speed: float = setting(1.55, gt=0)
    reference_interval: float = setting(0.024, gt=0)
    # SSP share of the node span; 0.76 = (50-12)/50: span = a step
    ssp_fraction: float = setting(1.0, gt=0)
    speed_rule: str = setting("time_scaling", choices=("time_scaling", "hip_mean"))


@dataclasses.dataclass(frozen=True)
class FourierCfg:
    """Series per variable: harmonics K, period in SSP durations, coefficient bound."""

    harmonics: int = 5
    window: float = setting(2.0, gt=0)
    bound: float = setting(10.0, gt=0)


@dataclasses.dataclass(frozen=True)
class ContactCfg:
    """Stance-foot contact: Coulomb friction and heel-off time (fraction of the SSP)."""

    friction: float = 1.0
    # Perry's heel rise at 31 % of the cycle, SSP 12-50 %
    heel_off: float = setting(0.5, gt=0, lt=1, what="a fraction in (0, 1)")
    max_pitch_deg: float = 45.0


@dataclasses.dataclass(frozen=True)
class ConstraintCfg:
    """Range of motion [deg], SSP end-posture tolerance [deg], swing clearance [m]."""

    rom_hip: tuple[float, ...] = setting((-30.0, 60.0), **_ROM)
    rom_knee: tuple[float, ...] = setting((0.0, 90.0), **_ROM)
    rom_ankle: tuple[float, ...] = setting((-40.0, 30.0), **_ROM)
    rom_hat: tuple[float, ...] = setting((-10.0, 25.0), **_ROM)
    posture_tol_deg: float = 5.0
    clearance: float = 0.01
    swing_contact_at_ends: bool = True
    min_dependent_force: float = 0.001  # [Fmax]; > 0 keeps the bound off the SE kink at F = 0


@dataclasses.dataclass(frozen=True)
class CostCfg:
    """``fatigue``: mean over the SSP of sum |a|^exponent; ``energy``: CE work + heat [J/kg]."""

    kind: str = setting("fatigue", choices=("fatigue", "energy"))
    exponent: float = setting(3.0, gt=0)


@dataclasses.dataclass(frozen=True)
class OptimizerCfg:
    """Solver and its limits.

    ``continuation`` starts each speed from the previous speed's solution (the same normalised
    coefficients: the previous gait, time-scaled). A start that ends infeasible
    (``feasibility_tol``) is retried through intermediate speeds, halving the step up to
    ``ladder_depth`` times, and finally with the ``fallback`` solver.
    """

    # ipopt (CasADi, exact derivatives) | slsqp | trust-constr | cma
    method: str = setting("ipopt", parse=_method)
    max_iter: int = setting(300, gt=0)
    tol: float = setting(1e-6, gt=0)
    # ipopt: "Solved To Acceptable Level" after 15 such iterations
    acceptable_tol: float = setting(1e-4, gt=0)
    hessian: str = setting("exact", choices=("exact", "limited-memory"))  # ipopt
    feasibility_phase: bool = True  # ipopt: first find a feasible point (no cost), see ipopt.py
    fd_step: float = setting(1e-6, gt=0)
    continuation: bool = True
    ladder_depth: int = 2
    feasibility_tol: float = setting(1e-3, gt=0)
    fallback: str = setting("trust-constr", choices=("trust-constr", "none"))
    fallback_iter: int = setting(100, gt=0)
    cma_sigma: float = setting(0.02, gt=0)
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
    # range: mean err^2 / range^2 | relative: sum err^2 / sum ref^2
    mse: str = setting("range", choices=("relative", "range"))


@dataclasses.dataclass(frozen=True)
class Scenario:
    """A USDEID scenario (``method: usdeid``)."""

    method: str = setting("usdeid", choices=("usdeid",))
    name: str = "ssp2d_usdeid"
    speeds: tuple[float, ...] = setting((1.55, 2.07, 3.10, 4.07), gt=0, shape="a list of numbers")
    model: ModelCfg = ModelCfg()
    timing: TimingCfg = TimingCfg()
    fourier: FourierCfg = FourierCfg()
    contact: ContactCfg = ContactCfg()
    constraints: ConstraintCfg = ConstraintCfg()
    cost: CostCfg = CostCfg()
    optimizer: OptimizerCfg = OptimizerCfg()
    validation: ValidationCfg = ValidationCfg()


def scenario_from_mapping(mapping: dict, *, file: str) -> Scenario:
    """Strictly build a ``Scenario``; unknown keys, bad types and bad choices raise."""
    sc = build(Scenario, mapping, where=file)
    for i, lo_hi in enumerate((sc.constraints.rom_hip, sc.constraints.rom_knee,
                               sc.constraints.rom_ankle, sc.constraints.rom_hat)):
        if lo_hi[0] >= lo_hi[1]:
            key = ("rom_hip", "rom_knee", "rom_ankle", "rom_hat")[i]
            raise ScenarioError(f"{file}: constraints.{key}: min must be below max, got "
                                f"{list(lo_hi)}")
    if sc.timing.intervals not in (sc.timing.nodes - 1, sc.timing.nodes):
        raise ScenarioError(f"{file}: timing.intervals: expected nodes-1 or nodes "
                            f"({sc.timing.nodes - 1} or {sc.timing.nodes}), got "
                            f"{sc.timing.intervals}")
    if 2 * sc.fourier.harmonics + 1 > sc.timing.nodes:
        raise ScenarioError(f"{file}: fourier.harmonics: 2K+1 must not exceed timing.nodes "
                            f"({sc.timing.nodes}), got K={sc.fourier.harmonics}")
    return sc


def load_scenario(path: Path, *, overrides: list[str] = ()) -> tuple[Scenario, dict]:
    """Read ``path`` with its includes, apply overrides, validate; returns the scenario and
    the resolved mapping."""
    file = str(path)
    mapping = apply_overrides(load_mapping(path), overrides, where=file, usage=OVERRIDE_USAGE)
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
