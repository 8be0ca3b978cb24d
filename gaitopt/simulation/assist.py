"""Pelvis assistance (`simulation.assist`): a support force on pelvis_ty, a torque on pelvis_list.

A curriculum's help, outside the model: a PD law on two pelvis coordinates, written
into MuJoCo's ``qfrc_applied`` of every world at each control step and held over that
step's physics substeps (as the controls are):

    F    = scale x max(0, kp_height (h* - pelvis_ty) - kd_height d(pelvis_ty)/dt)   [N]
    tau  = scale x (-kp_list pelvis_list - kd_list d(pelvis_list)/dt)              [Nm]

h* is `height` [m], or each world's own pelvis height after ground placement
('initial'); the list target is 0 rad (pelvis level in the frontal plane). The force
only supports (never pulls the pelvis down). Generalised forces on the pelvis DOFs,
not ``xfrc_applied`` on the pelvis body: the pelvis joints are a chain of slides and
hinges at the pelvis origin (models/h1922.xml), so a force on the pelvis_ty slide is a
vertical force through the hip-centre origin and a torque on the pelvis_list hinge
turns about that joint's own axis; neither leaks into the other pelvis DOFs, and the
PD is collocated with the coordinate it holds (docs/physics.md, "Pelvis assistance").
"""

from __future__ import annotations

import dataclasses

import numpy as np

from gaitopt.config import check, number, setting
from gaitopt.errors import ScenarioError

__all__ = ["AssistConfig", "PelvisAssist"]

_HEIGHT_WHAT = "'initial' or a pelvis height in (0, 3] m"


def _height(v: object, where: str) -> float | str:
    """`assist.height`: 'initial' or a number in (0, 3] [m]."""
    if v == "initial":
        return v
    h = number(v, where, what=_HEIGHT_WHAT)
    if not 0.0 < h <= 3.0:
        raise ScenarioError(f"{where}: expected {_HEIGHT_WHAT}, got {v!r}")
    return h


@dataclasses.dataclass(frozen=True)
class AssistConfig:
    """`simulation.assist`: the pelvis support's targets, gains and scale (module docstring)."""

    height: float | str = setting("initial", parse=_height)  # target pelvis_ty [m] or 'initial'
    kp_height: float = setting(5000.0, lo=0.0, hi=1e7)  # [N/m]
    kd_height: float = setting(500.0, lo=0.0, hi=1e6)  # [N s/m]
    kp_list: float = setting(200.0, lo=0.0, hi=1e6)  # [Nm/rad]
    kd_list: float = setting(20.0, lo=0.0, hi=1e5)  # [Nm s/rad]
    scale: float = setting(1.0, lo=0.0, hi=1.0)  # the curriculum's knob; 0: no assistance

    def __post_init__(self) -> None:
        check(self, "simulation.assist", name_types=True)
        _height(self.height, "simulation.assist.height")


class PelvisAssist:
    """The assistance of K worlds: writes ``qfrc_applied`` and keeps each world's mean |F|, |tau|.

    Everything is (K,) arithmetic on the batch's views: a world's force reads only its own
    state, so it does not depend on its batch-mates.
    """

    def __init__(self, config: AssistConfig, b: object, ty: int, lst: int,
                 h0: np.ndarray) -> None:
        self.c = config
        self.qfrc = b.bind("qfrc_applied")  # (K x nv)
        self.ty, self.lst = ty, lst
        K = len(h0)
        self.target = (np.array(h0, float) if config.height == "initial"
                       else np.full(K, float(config.height)))
        self.sum_f, self.sum_tau = np.zeros(K), np.zeros(K)
        self.steps = np.zeros(K, int)

    def forces(self, qpos: np.ndarray, qvel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(F, tau), each (K,): the support force [N] and the list torque [Nm]."""
        c = self.c
        f = c.kp_height * (self.target - qpos[:, self.ty]) - c.kd_height * qvel[:, self.ty]
        tau = -c.kp_list * qpos[:, self.lst] - c.kd_list * qvel[:, self.lst]
        return c.scale * np.maximum(f, 0.0), c.scale * tau

    def apply(self, qpos: np.ndarray, qvel: np.ndarray, alive: np.ndarray) -> None:
        """Write this control step's forces (zero for stopped worlds) and count them."""
        f, tau = self.forces(qpos, qvel)
        f, tau = np.where(alive, f, 0.0), np.where(alive, tau, 0.0)
        self.qfrc[:, self.ty], self.qfrc[:, self.lst] = f, tau
        self.sum_f += np.abs(f)
        self.sum_tau += np.abs(tau)
        self.steps += alive

    def means(self) -> tuple[np.ndarray, np.ndarray]:
        """Each world's mean |F| [N] and |tau| [Nm] over the control steps it was stepped."""
        n = np.maximum(self.steps, 1)
        return self.sum_f / n, self.sum_tau / n
