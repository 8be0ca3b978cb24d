"""The stance knee's moment by source, and step width, from the recorded states.

Each recorded sample's state is rebuilt in MuJoCo (qpos, qvel; activation and, for the
compliant muscles, fibre length from the recorded channels; the lumbar motors' torques
from `actuator_moment`) and `mj_forward` evaluated there. The knee row of the equation
of motion then gives two exact balances of the internal knee moment (muscles + passive,
what `knee_flexion_moment` reports):

  sources:  sum_m r_m F_m (each muscle) + limit spring + joint damping/stiffness
  loads:    [M qacc + velocity terms] + gravity - contact (J^T f of the ground)

Every part is in the report's sign (flexion positive) per body mass [Nm/kg]; a load part
is the internal moment that load demands. The recorded channel is the force of the last
physics substep, 2.5 ms before its sample (gaitopt/simulation/recorder.py); the rebuilt
net is at the sample itself, so the two differ where the moment changes within 2.5 ms.
"""

from __future__ import annotations

import copy
import dataclasses
import math
from typing import Any

import mujoco
import numpy as np

from gaitopt.evaluation.cycles import normalise_cycles
from gaitopt.evaluation.scoring import json_number
from gaitopt.model import Model
from gaitopt.simulation.trajectory import Trajectory

__all__ = ["KNEE_SIGN", "LOADS", "KneeMoments", "balance_engine", "knee_moment_samples",
           "knee_moments", "set_recorded_state", "source_names", "step_width"]

KNEE_SIGN = -1.0  # knee_flexion_moment = -(knee_angle generalised force) (variables.py)
LIMIT, PASSIVE = "limit spring", "joint damping/stiffness"
INERTIA, GRAVITY, CONTACT = "inertia and velocity terms", "gravity", "ground contact"
_SUFFIX = {"right": "r", "left": "l"}
_MOMENT_ARM_EPS = 1e-9  # m: a muscle with a smaller knee moment arm throughout does not cross it


def balance_engine(model: Model) -> mujoco.MjModel:
    """The model with a tight constraint solve, so that the loads balance to ~1e-9 Nm."""
    mj = copy.copy(model.mj)
    mj.opt.tolerance, mj.opt.iterations, mj.opt.ls_iterations = 1e-12, 1000, 100
    return mj


def set_recorded_state(model: Model, d: mujoco.MjData, traj: Trajectory, i: int) -> None:
    """World 0's recorded state at sample i in ``d``: positions, velocities, muscle states,
    excitations and the lumbar motors' torques (mj_forward then rebuilds the rest)."""
    mi = model.muscle_ids
    adr, num = model.mj.actuator_actadr[mi], model.mj.actuator_actnum[mi]
    d.qpos[:], d.qvel[:] = traj.qpos[0, i], traj.qvel[0, i]
    d.act[adr] = traj.activation[0, i]
    fibre = num == 2  # compliant: the fibre length [m] is the second state
    d.act[adr[fibre] + 1] = traj.fiber_length[0, i, fibre] * model.lopt[fibre]
    d.ctrl[mi] = traj.excitation[0, i]
    d.ctrl[model.lumbar_ids] = traj.actuator_moment[0, i, model.lumbar_dofs]


def knee_moment_samples(model: Model, traj: Trajectory, *, side: str,
                        samples: np.ndarray | None = None, joint: str = "knee_angle",
                        sign: float = KNEE_SIGN) -> dict[str, np.ndarray]:
    """Per-sample parts of one knee's moment, world 0, in Nm/kg, flexion positive.

    Returns {"muscle:<name>": ..., LIMIT, PASSIVE, INERTIA, GRAVITY, CONTACT, "net",
    "recorded"}, each (S,) for the S ``samples`` (default: all). "net" is MuJoCo's own
    qfrc_actuator + qfrc_passive on the knee; "recorded" the trajectory's channel. Another
    leg coordinate's row, in the report's sign of its moment: ``joint`` ("hip_adduction")
    and ``sign`` (+1: the moment acts in the coordinate's positive direction).
    """
    mj = balance_engine(model)
    d, d0 = mujoco.MjData(mj), mujoco.MjData(mj)
    k = model.dof(f"{joint}_{_SUFFIX[side]}")
    idx = np.arange(traj.time.size) if samples is None else np.asarray(samples, int)
    lim = model.limit_ids[model.limit_dofs == k]
    mi = model.muscle_ids
    cols = {n: np.empty(idx.size) for n in ("net", LIMIT, PASSIVE, INERTIA, GRAVITY, CONTACT)}
    arm = np.empty((idx.size, len(mi)))
    force = np.empty((idx.size, len(mi)))
    dense, macc, grav = np.zeros((mj.nu, mj.nv)), np.zeros(mj.nv), np.zeros(mj.nv)
    for j, i in enumerate(idx):
        set_recorded_state(model, d, traj, i)
        mujoco.mj_forward(mj, d)
        mujoco.mju_sparse2dense(dense, d.actuator_moment, d.moment_rownnz, d.moment_rowadr,
                                d.moment_colind)
        arm[j], force[j] = dense[mi, k], d.actuator_force[mi]
        cols["net"][j] = d.qfrc_actuator[k] + d.qfrc_passive[k]
        cols[LIMIT][j] = dense[lim, k] @ d.actuator_force[lim]
        cols[PASSIVE][j] = d.qfrc_passive[k]
        mujoco.mj_mulM(mj, d, macc, d.qacc)
        d0.qpos[:], d0.qvel[:] = d.qpos, 0.0  # gravity alone: the bias at rest
        mujoco.mj_kinematics(mj, d0)
        mujoco.mj_comPos(mj, d0)
        mujoco.mj_comVel(mj, d0)
        mujoco.mj_rne(mj, d0, 0, grav)
        cols[GRAVITY][j] = grav[k]
        cols[INERTIA][j] = macc[k] + d.qfrc_bias[k] - grav[k]
        cols[CONTACT][j] = -d.qfrc_constraint[k]
    scale = sign / model.body_mass
    out = {n: scale * v for n, v in cols.items()}
    crosses = np.abs(arm).max(axis=0) > _MOMENT_ARM_EPS
    for m in np.flatnonzero(crosses):
        out[f"muscle:{model.muscle_names[m]}"] = scale * arm[:, m] * force[:, m]
    rec = traj.actuator_moment[0, idx, k] + traj.passive_moment[0, idx, k]
    out["recorded"] = scale * rec
    return out


LOADS = (INERTIA, GRAVITY, CONTACT)


def source_names(parts: dict[str, Any]) -> list[str]:
    """The sources among ``parts``: each muscle crossing the knee, limit spring, passive."""
    return [n for n in parts if n.startswith("muscle:")] + [LIMIT, PASSIVE]


@dataclasses.dataclass(frozen=True)
class KneeMoments:
    """Cycle-averaged parts of the knee moment over 0-``upto`` % (Nm/kg, flexion +)."""

    side: str
    upto: int
    curves: dict[str, np.ndarray]  # name -> (upto + 1,)
    residual_sources: float  # max |net - sum of sources| over the samples [Nm/kg]
    residual_loads: float  # max |net - sum of loads| over the samples [Nm/kg]

    def means(self) -> dict[str, float]:
        return {n: float(c.mean()) for n, c in self.curves.items()}

    def to_dict(self, *, curves: bool = True) -> dict[str, Any]:
        out: dict[str, Any] = {
            "side": self.side, "window_percent": [0, self.upto], "unit": "Nm/kg",
            "sign": "internal moment, flexion positive; a load part is the internal moment "
                    "that load demands",
            "mean": {n: json_number(v) for n, v in self.means().items()},
            "sources": source_names(self.curves), "loads": list(LOADS),
            "residual_sources": json_number(self.residual_sources),
            "residual_loads": json_number(self.residual_loads)}
        if curves:
            out["curves"] = {n: [json_number(x) for x in c] for n, c in self.curves.items()}
        return out


def knee_moments(model: Model, traj: Trajectory, strikes: np.ndarray, *, side: str,
                 upto: int = 50) -> KneeMoments:
    """The parts averaged over the cycles bounded by ``strikes`` (C + 1 times) [s]."""
    t = traj.time
    lo = max(int(np.searchsorted(t, strikes[0])) - 1, 0)
    hi = min(int(np.searchsorted(t, strikes[-1])) + 1, t.size - 1)
    idx = np.arange(lo, hi + 1)
    parts = knee_moment_samples(model, traj, side=side, samples=idx)
    names = list(parts)
    values = np.stack([parts[n] for n in names], axis=-1)
    avg = normalise_cycles(t[idx], values, strikes).mean(axis=0)[:upto + 1]
    net = parts["net"]
    res_s = np.abs(net - sum(parts[n] for n in source_names(parts))).max()
    res_l = np.abs(net - sum(parts[n] for n in LOADS)).max()
    return KneeMoments(side=side, upto=upto, curves={n: avg[:, i] for i, n in enumerate(names)},
                       residual_sources=float(res_s), residual_loads=float(res_l))


def step_width(model: Model, traj: Trajectory, strikes: dict[str, np.ndarray],
               span: tuple[float, float]) -> float:
    """Mean heel-to-heel distance across the direction of walking at each heel strike [m].

    At every strike of either foot within ``span`` [s], the distance between the two
    calcn origins, perpendicular to the COM's horizontal displacement over the span.
    """
    t = traj.time
    com = np.array([[np.interp(s, t, traj.com_pos[0, :, a]) for a in (0, 1)] for s in span])
    heading = (com[1] - com[0]) / np.linalg.norm(com[1] - com[0])
    across = np.array([-heading[1], heading[0]])
    mj = model.mj
    d = mujoco.MjData(mj)
    feet = model.foot_bodies
    widths = []
    for side in ("right", "left"):
        for s in strikes[side]:
            if not span[0] <= s <= span[1]:
                continue
            d.qpos[:] = [np.interp(s, t, traj.qpos[0, :, j]) for j in range(mj.nq)]
            mujoco.mj_kinematics(mj, d)
            widths.append(abs(across @ (d.xpos[feet[0], :2] - d.xpos[feet[1], :2])))
    return float(np.mean(widths)) if widths else math.nan
