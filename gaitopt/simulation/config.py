"""The scenario's `simulation` section: durations, rates, threads, engine settings, assistance.

`SimConfig` is checked when it is made (gaitopt.config field ranges, and that the
record rate divides the control rate and the control step is a whole number of
timesteps); `engine_model` applies the optional engine settings to a copy of the model.
"""

from __future__ import annotations

import copy
import dataclasses

import mujoco

from gaitopt.config import check, setting
from gaitopt.errors import ScenarioError
from gaitopt.simulation.assist import AssistConfig

__all__ = ["SimConfig"]

_INTEGRATORS = {"euler": mujoco.mjtIntegrator.mjINT_EULER,
                "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
                "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST}
_CONES = {"pyramidal": mujoco.mjtCone.mjCONE_PYRAMIDAL, "elliptic": mujoco.mjtCone.mjCONE_ELLIPTIC}

_TINY = 1e-12  # "above zero" as a closed bound


@dataclasses.dataclass(frozen=True)
class SimConfig:
    """Simulation settings (scenario section `simulation`), checked when made: the
    ranges below, and that the rates fit the timestep when `timestep` is set (the
    scenario loader checks the H1922 model's own timestep; `build_problem` any other)."""

    duration: float = setting(10.0, lo=_TINY, hi=1e5)  # simulated time [s]
    control_rate: float = setting(200.0, lo=_TINY, hi=1e6)  # controller calls per second [Hz]
    record_rate: float = setting(200.0, lo=_TINY, hi=1e6)  # samples per second; divides the above
    # fallen when COM height < this x initial COM height
    fall_fraction: float = setting(0.85, lo=0.0, hi=1.0)
    initial_load: float = setting(1.0, lo=0.0, hi=10.0)  # ground reaction at the start [BW]
    nthread: int = setting(0, lo=0, hi=4096)  # engine threads; 0: all cores
    # split the worlds into one lockstep group per thread, each its own batch and
    # controller, run side by side (world_groups); False: one batch on a thread pool
    overlap: bool = setting(True)
    # Engine settings over the model's own (None keeps them; docs/performance.md has the
    # cost/error table behind the choices): Newton solver tolerance and iterations,
    # integrator (euler | implicit | implicitfast), friction cone (pyramidal | elliptic)
    # and timestep [s], which must divide the control step.
    solver_tolerance: float | None = setting(None, gt=0, what="a number > 0")
    solver_iterations: int | None = setting(None, lo=1, what="an integer >= 1")
    integrator: str | None = setting(None, choices=_INTEGRATORS, what=", ".join(_INTEGRATORS))
    cone: str | None = setting(None, choices=_CONES, what=", ".join(_CONES))
    timestep: float | None = setting(None, gt=0, what="a number > 0 [s]")
    # pelvis support of a curriculum (gaitopt.simulation.assist); None: none
    assist: AssistConfig | None = None

    def __post_init__(self) -> None:
        check(self, "simulation", name_types=True)
        self.record_every()
        if self.timestep is not None:
            self.substeps(self.timestep)

    def engine_model(self, mj: mujoco.MjModel) -> mujoco.MjModel:
        """`mj` with these engine settings (a copy), or `mj` itself if none is set."""
        if (self.solver_tolerance, self.solver_iterations, self.integrator, self.cone,
                self.timestep) == (None,) * 5:
            return mj
        mj = copy.copy(mj)
        o = mj.opt
        if self.solver_tolerance is not None:
            o.tolerance = self.solver_tolerance
        if self.solver_iterations is not None:
            o.iterations = self.solver_iterations
        if self.integrator is not None:
            o.integrator = _INTEGRATORS[self.integrator]
        if self.cone is not None:
            o.cone = _CONES[self.cone]
        if self.timestep is not None:
            o.timestep = self.timestep
        return mj

    def substeps(self, timestep: float) -> int:
        n = round(1.0 / (self.control_rate * timestep))
        if n < 1 or abs(n * timestep * self.control_rate - 1.0) > 1e-9:
            raise ScenarioError(f"simulation.control_rate: {self.control_rate} Hz is not a "
                               f"whole number of {timestep * 1000:g} ms timesteps")
        return n

    def record_every(self) -> int:
        n = round(self.control_rate / self.record_rate)
        if n < 1 or abs(n * self.record_rate - self.control_rate) > 1e-9:
            raise ScenarioError(f"simulation.record_rate: {self.record_rate} Hz must divide "
                               f"control_rate {self.control_rate} Hz")
        return n
