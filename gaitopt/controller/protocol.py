"""What a controller is to the simulation: the `Observation` it reads at each control step
and the `Controller` protocol it implements, for K worlds at once; and the simplest one."""

from __future__ import annotations

import dataclasses
from typing import Protocol

import numpy as np

__all__ = ["Observation", "Controller", "ConstantController"]


@dataclasses.dataclass(frozen=True)
class Observation:
    """What the controller sees at one control step, for all K worlds.

    qpos, qvel (K x 19); force (K x 22) normalised F/Fmax; fiber_length (K x 22)
    in l_opt; fiber_velocity (K x 22) in l_opt/s; grf (K x 2 x 3) [N] (right, left
    foot, world frame); sensordata (K x nsensordata), named by `Model.sensor`.
    """

    time: float
    qpos: np.ndarray
    qvel: np.ndarray
    force: np.ndarray
    fiber_length: np.ndarray
    fiber_velocity: np.ndarray
    grf: np.ndarray
    sensordata: np.ndarray


class Controller(Protocol):
    """A vectorised controller: one call computes the inputs of all K worlds."""

    def reset(self, obs: Observation) -> tuple[np.ndarray, np.ndarray]:
        """Start a simulation; return (excitation (K x 22), lumbar torque (K x 3))."""
        ...

    def step(self, obs: Observation) -> tuple[np.ndarray, np.ndarray]:
        """One control step; return (excitation (K x 22), lumbar torque (K x 3))."""
        ...

    @property
    def gait_state(self) -> np.ndarray | None:
        """Current gait state per leg (K x 2), or None if the controller has none."""
        ...

    # Optional: `select(keep)` goes on with the worlds `keep` (indices into the current
    # ones) only; `simulate` then stops computing the controller of fallen worlds.


class ConstantController:
    """Fixed excitations and no lumbar torque (benchmarks, tests)."""

    def __init__(self, nworld: int, nmuscle: int, excitation: float = 0.01) -> None:
        self._u = np.full((nworld, nmuscle), excitation)
        self._tau = np.zeros((nworld, 3))

    def reset(self, obs: Observation) -> tuple[np.ndarray, np.ndarray]:
        return self._u, self._tau

    def step(self, obs: Observation) -> tuple[np.ndarray, np.ndarray]:
        return self._u, self._tau

    def select(self, keep: np.ndarray) -> None:
        self._u, self._tau = self._u[keep], self._tau[keep]

    @property
    def gait_state(self) -> None:
        return None
