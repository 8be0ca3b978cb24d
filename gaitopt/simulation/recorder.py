"""The samples `simulation.simulate` keeps: (K x T x ...) channels of a `Trajectory`.

Only the channels asked for are computed (the optimiser asks for what its
objective reads, `objectives.fitness_channels`); the others come back with no
samples, (K x 0 x ...). Only worlds still alive are sampled; once a world stops,
its last sample is copied over the rest of its row once, at the end.
"""

from __future__ import annotations

from collections.abc import Callable, Collection

import numpy as np

from gaitopt.errors import GaitoptError
from gaitopt.model import Model
from gaitopt.model.h1922 import GRAVITY

__all__ = ["CHANNELS", "Recorder"]

_G = np.array([0.0, 0.0, GRAVITY])


def _shapes(model: Model) -> dict[str, tuple[int, ...]]:
    nv, nm = model.mj.nv, model.nmuscle
    return {"qpos": (nv,), "qvel": (nv,), "excitation": (nm,), "activation": (nm,),
            "force": (nm,), "fiber_length": (nm,), "fiber_velocity": (nm,), "grf": (2, 3),
            "head_acc": (3,), "com_pos": (3,), "com_vel": (3,), "actuator_moment": (nv,),
            "passive_moment": (nv,), "gait_state": (2,)}


CHANNELS = (
    "qpos", "qvel", "excitation", "activation", "force", "fiber_length", "fiber_velocity",
    "grf", "head_acc", "com_pos", "com_vel", "actuator_moment", "passive_moment", "gait_state")


class Recorder:
    """Preallocated channels of K worlds and T samples, filled from the batch's views."""

    def __init__(self, model: Model, bound: object, nworld: int, nsample: int,
                 channels: Collection[str] | None = None) -> None:
        shapes = _shapes(model)
        keep = CHANNELS if channels is None else tuple(channels)
        for c in keep:
            if c not in shapes:
                raise GaitoptError(f"simulate(): unknown channel '{c}'; choose from "
                                   f"{', '.join(CHANNELS)}")
        K, T = nworld, nsample
        self.ch = {k: np.zeros((K, T if k in keep else 0) + s,
                               dtype=np.int8 if k == "gait_state" else float)
                   for k, s in shapes.items()}
        self.ch["gait_state"][:] = -1
        self.ch["alive"] = np.zeros((K, T), dtype=bool)
        self.last = np.zeros(K, int)  # last sample taken while alive
        self._get = {k: v for k, v in self._getters(model, bound).items() if k in keep}

    @staticmethod
    def _getters(model: Model, b: object) -> dict[str, Callable]:
        """Per channel: rows -> values (rows x ...), arguments (rows, u, state)."""
        s, mi, m = model.sensor, model.muscle_ids, model.mj
        adr = m.actuator_actadr[mi]
        damping, lim, lim_dofs = m.dof_damping.copy(), model.limit_ids, model.limit_dofs

        def limit_moment(r):  # noqa: ANN001, ANN202 (a scatter, not a BLAS matmul)
            out = np.zeros((len(b.qvel[r]), m.nv))
            np.add.at(out, (slice(None), lim_dofs), b.actuator_force[r][:, lim])
            return out

        def fibre(r):  # noqa: ANN001, ANN202 (compliant muscles: gaitopt.model.muscle's state)
            from gaitopt.model.muscle import muscle_signals
            return muscle_signals(model, b.act[r], b.act_dot[r], b.actuator_length[r])

        def passive(r, u, st):  # noqa: ANN001, ANN202
            lim_f, joint_damping = limit_moment(r), -damping * b.qvel[r]
            return lim_f + b.qfrc_spring[r] + joint_damping

        def actuated(r, u, st):  # noqa: ANN001, ANN202
            lim_f, joint_damping = limit_moment(r), -damping * b.qvel[r]
            return b.qfrc_actuator[r] - lim_f + b.qfrc_damper[r] - joint_damping

        return {
            "qpos": lambda r, u, st: b.qpos[r], "qvel": lambda r, u, st: b.qvel[r],
            "excitation": lambda r, u, st: u[r],
            "activation": lambda r, u, st: b.act[r][:, adr],
            "force": lambda r, u, st: -b.actuator_force[r][:, mi],
            "fiber_length": lambda r, u, st: fibre(r)[0] if model.compliant else
            (b.actuator_length[r][:, mi] - model.lslack) / model.lopt,
            "fiber_velocity": lambda r, u, st: fibre(r)[1] if model.compliant else
            b.actuator_velocity[r][:, mi] / model.lopt,
            "grf": lambda r, u, st: np.stack([b.sensordata[r][:, s["grf_r"]],
                                              b.sensordata[r][:, s["grf_l"]]], axis=1),
            "head_acc": lambda r, u, st: b.sensordata[r][:, s["head_acc"]] - _G,
            "com_pos": lambda r, u, st: b.sensordata[r][:, s["com_pos"]],
            "com_vel": lambda r, u, st: b.sensordata[r][:, s["com_vel"]],
            "passive_moment": passive, "actuator_moment": actuated,
            "gait_state": lambda r, u, st: -1 if st is None else st[r],
        }

    def record(self, i: int, alive: np.ndarray, u: np.ndarray, state: np.ndarray | None,
               grf: np.ndarray | None = None) -> None:
        """Sample i of the worlds alive now; u (K x nmuscle) the controller's excitations.

        grf (K x 2 x 3), if given, replaces the batch's: sample 0 keeps the ground
        reaction from before the initial activations were set, as it always has (the
        shipped results' objective values include it).
        """
        rows = slice(None) if alive.all() else np.flatnonzero(alive)
        for k, get in self._get.items():
            self.ch[k][rows, i] = get(rows, u, state)
        if grf is not None and "grf" in self._get:
            self.ch["grf"][rows, i] = grf[rows]
        self.last[rows] = i

    def trajectory_channels(self) -> dict[str, np.ndarray]:
        """The channels, each stopped world's last sample repeated to the end of its row."""
        T = self.ch["alive"].shape[1]
        for k in np.flatnonzero(self.last < T - 1):
            j = self.last[k]
            for name in self._get:
                self.ch[name][k, j + 1:] = self.ch[name][k, j]
        self.ch["alive"][:] = np.arange(T)[None, :] <= self.last[:, None]
        return self.ch
