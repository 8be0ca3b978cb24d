"""Recorded simulation channels for K worlds: the `Trajectory` record.

Every per-world array has the world axis K first and the sample axis T second,
``(K x T x ...)``. Frames and units (MuJoCo world frame: x forward, y left, z up):

=================  ==================  ==========================================
field              shape               meaning [unit]
=================  ==================  ==========================================
time               (T)                 sample time [s]
qpos, qvel         (K x T x 19)        generalised coordinates and velocities in
                                       SCONE order and sign (``dof_names``) [rad,
                                       m; rad/s, m/s]
excitation         (K x T x 22)        muscle excitation (controller output) [-]
activation         (K x T x 22)        muscle activation [-]
force              (K x T x 22)        muscle-tendon force, pulling positive [N]
fiber_length       (K x T x 22)        fibre length / optimal fibre length [-]
fiber_velocity     (K x T x 22)        fibre velocity, lengthening positive
                                       [optimal fibre lengths/s]
grf                (K x T x 2 x 3)     ground reaction force on the right (0) and
                                       left (1) foot, world frame [N]
head_acc           (K x T x 3)         head-centre linear acceleration, gravity
                                       excluded, world frame [m/s^2]
com_pos, com_vel   (K x T x 3)         whole-body centre of mass [m, m/s]
actuator_moment    (K x T x 19)        generalised force of muscles and lumbar
                                       motors on each DOF [Nm or N]
passive_moment     (K x T x 19)        joint-limit springs, the hip-rotation
                                       spring and joint damping [Nm or N]
gait_state         (K x T x 2)         gait state per leg (right, left), see
                                       controller.GaitState; -1 where unknown
alive              (K x T)             world still simulated at that sample
=================  ==================  ==========================================

Per world (K): ``fell`` (COM dropped below the fall height), ``diverged``
(non-finite state or an engine warning), ``end_time`` [s], the time at which
the world stopped (the duration if it ran to the end), and the help it got from
``simulation.assist`` (gaitopt.simulation.assist), zero without it: ``assist_force``,
the mean |pelvis support force| [N], and ``assist_moment``, the mean |pelvis list
torque| [Nm], over the control steps it was stepped. Files written before these two
existed read as zero. Samples after a world
stopped repeat its last values and have ``alive`` False. A channel that was not
recorded (``simulate(channels=...)``, as the optimiser records only what its
objective reads) has no samples: (K x 0 x ...).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from gaitopt.errors import DataError
from gaitopt.model.h1922 import GRAVITY

__all__ = ["Trajectory", "ARRAY_FIELDS"]

ARRAY_FIELDS = (
    "time", "qpos", "qvel", "excitation", "activation", "force", "fiber_length",
    "fiber_velocity", "grf", "head_acc", "com_pos", "com_vel", "actuator_moment",
    "passive_moment", "gait_state", "alive", "fell", "diverged", "end_time",
    "assist_force", "assist_moment",
)
_OPTIONAL = ("assist_force", "assist_moment")  # zero where absent (earlier files, tests)


@dataclasses.dataclass(frozen=True)
class Trajectory:
    """Recorded channels of K worlds; see the module docstring for the fields."""

    dof_names: tuple[str, ...]
    muscle_names: tuple[str, ...]
    body_mass: float
    time: np.ndarray
    qpos: np.ndarray
    qvel: np.ndarray
    excitation: np.ndarray
    activation: np.ndarray
    force: np.ndarray
    fiber_length: np.ndarray
    fiber_velocity: np.ndarray
    grf: np.ndarray
    head_acc: np.ndarray
    com_pos: np.ndarray
    com_vel: np.ndarray
    actuator_moment: np.ndarray
    passive_moment: np.ndarray
    gait_state: np.ndarray
    alive: np.ndarray
    fell: np.ndarray
    diverged: np.ndarray
    end_time: np.ndarray
    assist_force: np.ndarray | None = None  # (K,) [N]; None: zeros
    assist_moment: np.ndarray | None = None  # (K,) [Nm]; None: zeros

    def __post_init__(self) -> None:
        for f in _OPTIONAL:
            if getattr(self, f) is None:
                object.__setattr__(self, f, np.zeros(len(self.end_time)))

    @property
    def nworld(self) -> int:
        return self.qpos.shape[0]

    @property
    def body_weight(self) -> float:
        """Body weight [N] (mass times g)."""
        return self.body_mass * GRAVITY

    def dof(self, name: str) -> np.ndarray:
        """Coordinate ``name`` for all worlds, (K x T)."""
        return self.qpos[:, :, self.dof_names.index(name)]

    def world(self, k: int) -> Trajectory:
        """World ``k`` alone, as a batch of one."""
        per_world = {f: getattr(self, f)[k:k + 1] for f in ARRAY_FIELDS if f != "time"}
        return dataclasses.replace(self, **per_world)

    @classmethod
    def concat(cls, parts: list[Trajectory]) -> Trajectory:
        """The worlds of several trajectories of the same times, in order."""
        if len(parts) == 1:
            return parts[0]
        per_world = {f: np.concatenate([getattr(p, f) for p in parts])
                     for f in ARRAY_FIELDS if f != "time"}
        return dataclasses.replace(parts[0], **per_world)

    def save(self, path: str | Path) -> None:
        """Write to a compressed ``.npz`` file."""
        arrays = {f: getattr(self, f) for f in ARRAY_FIELDS}
        np.savez_compressed(
            path, dof_names=np.array(self.dof_names), muscle_names=np.array(self.muscle_names),
            body_mass=np.array(self.body_mass), **arrays)

    @classmethod
    def load(cls, path: str | Path) -> Trajectory:
        """Read a file written by `save`."""
        path = Path(path)
        if not path.is_file():
            raise DataError(f"{path}: trajectory file not found")
        try:
            with np.load(path) as z:
                kw = {f: z[f] for f in ARRAY_FIELDS if f not in _OPTIONAL or f in z}
                return cls(dof_names=tuple(str(s) for s in z["dof_names"]),
                           muscle_names=tuple(str(s) for s in z["muscle_names"]),
                           body_mass=float(z["body_mass"]), **kw)
        except (KeyError, ValueError, OSError) as e:
            raise DataError(f"{path}: not a gaitopt trajectory file ({e})") from None
