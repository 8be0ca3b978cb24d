"""Lockstep simulation of K worlds of one model under a vectorised controller.

The only module that steps MuJoCo. `simulate` puts every world on the ground (the
pelvis height at which the feet carry body weight, as SCONE's `initial_load = 1`),
then alternates one vectorised controller call for all worlds with `nsub` physics
substeps of `mujoco.batch.Batch` in C. Worlds that fall (COM below
`fall_fraction` x its initial height) or diverge stop being stepped; their
recorded samples repeat the last values with `alive` False. With `config.assist`, a
pelvis support (gaitopt.simulation.assist) is written with the controls at each control
step and held over its substeps.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable, Collection
from typing import TypeVar

import mujoco
import mujoco.batch
import numpy as np

from gaitopt.controller.protocol import Controller, Observation
from gaitopt.errors import GaitoptError
from gaitopt.model import Model
from gaitopt.simulation.assist import PelvisAssist
from gaitopt.simulation.config import SimConfig
from gaitopt.simulation.recorder import Recorder
from gaitopt.simulation.trajectory import Trajectory

__all__ = ["simulate",
           "initial_state", "BatchViews", "place_on_ground", "world_groups", "run_groups"]

T = TypeVar("T")
_VEL = mujoco.mjtStage.mjSTAGE_VEL.value
_ACC = mujoco.mjtStage.mjSTAGE_ACC.value


def world_groups(nworld: int, config: SimConfig) -> list[np.ndarray]:
    """The world indices of each lockstep group that `run_groups` runs side by side.

    With `config.overlap`, one contiguous group per thread (nthread 0: every core), so
    the Python part of one group's control step overlaps the physics of the others and
    both cores stay busy. A world's numbers do not depend on its group
    (gaitopt/controller/kernels.py), so the grouping is free.
    """
    threads = config.nthread or os.cpu_count() or 1
    n = min(threads, nworld) if config.overlap else 1
    return np.array_split(np.arange(nworld), max(n, 1))


def run_groups(fn: Callable[[np.ndarray], T], groups: list[np.ndarray]) -> list[T]:
    """fn(rows) for every group: the first in this thread, the others in daemon threads
    (so that Ctrl-C or SIGTERM, raised in this thread, stops at once)."""
    out: list = [None] * len(groups)
    errors: list[BaseException] = []

    def work(i: int) -> None:
        try:
            out[i] = fn(groups[i])
        except BaseException as e:  # re-raised in the calling thread
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,), daemon=True)
               for i in range(1, len(groups))]
    for t in threads:
        t.start()
    out[0] = fn(groups[0])
    for t in threads:
        t.join()
    if errors:
        raise errors[0]
    return out


def initial_state(model: Model, positions: dict[str, float], velocities: dict[str, float],
                  nworld: int, offsets: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Per-world (qpos, qvel), each (K x nv), from named values plus per-world offsets.

    offsets: (K x nv) added to qpos (e.g. the optimised `<dof>.offset` parameters).
    """
    q0, v0 = np.zeros(model.mj.nq), np.zeros(model.mj.nv)
    for k, v in positions.items():
        q0[model.dof(k)] = v
    for k, v in velocities.items():
        v0[model.dof(k)] = v
    qpos, qvel = np.tile(q0, (nworld, 1)), np.tile(v0, (nworld, 1))
    if offsets is not None:
        qpos += offsets
    return qpos, qvel


class BatchViews:
    """Live (K x ...) views of the batch's fields that the loop reads."""

    def __init__(self, b: mujoco.batch.Batch) -> None:
        for f in ("qpos", "qvel", "act", "act_dot", "ctrl", "actuator_length", "actuator_velocity",
                  "actuator_force", "sensordata", "geom_xpos", "qfrc_actuator", "qfrc_spring",
                  "qfrc_damper"):
            setattr(self, f, b.bind(f))


def _grf(model: Model, bound: BatchViews) -> np.ndarray:  # (place_on_ground)
    """Ground reaction force on each foot (K x 2 x 3) [N]."""
    s = model.sensor
    return np.stack([bound.sensordata[:, s["grf_r"]], bound.sensordata[:, s["grf_l"]]], axis=1)


def place_on_ground(b: mujoco.batch.Batch, bound: BatchViews, model: Model, qpos: np.ndarray,
                     load: float) -> np.ndarray:
    """Pelvis heights (K,) at which the static vertical GRF is `load` body weights.

    MuJoCo's soft contacts scale their force with the effective mass at the contact,
    so the search holds the body rigid (a huge armature on every rotational DOF):
    the feet then carry the whole body as SCONE's penalty contact does, whatever
    the pose. The armature is restored afterwards.
    """
    ty = model.dof("pelvis_ty")
    bound.qpos[:], bound.qvel[:] = qpos, 0.0
    b.forward(stage=mujoco.mjtStage.mjSTAGE_POS.value)
    m = model.mj
    feet = np.flatnonzero(np.isin(m.geom_bodyid, model.foot_bodies) & (m.geom_contype > 0))
    bottom = (bound.geom_xpos[:, feet, 2] - m.geom_size[feet, 0]).min(axis=1)
    touch = qpos[:, ty] - bottom  # pelvis height at which the lowest sphere touches
    lo, hi = touch - 0.05, touch + 0.001
    target = load * model.body_weight
    armature = b.expand("dof_armature")
    saved = armature.copy()
    rigid = np.array([m.jnt_type[m.dof_jntid[j]] == mujoco.mjtJoint.mjJNT_HINGE
                      for j in range(m.nv)])
    armature[:, rigid] = 1e6
    for _ in range(40):  # bisection, vectorised over worlds: 0.3 m / 2^40
        mid = 0.5 * (lo + hi)
        bound.qpos[:] = qpos
        bound.qpos[:, ty] = mid
        b.forward(stage=_ACC)
        fz = _grf(model, bound)[:, :, 2].sum(axis=1)
        too_low = fz > target  # pushed into the ground: raise
        lo = np.where(too_low, mid, lo)
        hi = np.where(too_low, hi, mid)
    armature[:] = saved
    return 0.5 * (lo + hi)


def _observe(model: Model, bound: BatchViews, t: float,
             rows: np.ndarray | None = None) -> Observation:
    """What the controller sees, of all worlds or of `rows`."""
    mi = model.muscle_ids
    at = (lambda x: x) if rows is None else (lambda x: x[rows])  # noqa: E731
    sd = at(bound.sensordata)
    s = model.sensor
    if model.compliant:  # the fibre state of gaitopt.model.muscle (docs/physics.md)
        from gaitopt.model.muscle import muscle_signals
        ln, vn, f = muscle_signals(model, at(bound.act), at(bound.act_dot),
                                   at(bound.actuator_length))
    else:
        f = -at(bound.actuator_force)[:, mi] / model.fmax
        ln = (at(bound.actuator_length)[:, mi] - model.lslack) / model.lopt
        vn = at(bound.actuator_velocity)[:, mi] / model.lopt
    return Observation(
        time=t, qpos=at(bound.qpos), qvel=at(bound.qvel), force=f, fiber_length=ln,
        fiber_velocity=vn,
        grf=np.stack([sd[:, s["grf_r"]], sd[:, s["grf_l"]]], axis=1), sensordata=sd)


class _Active:
    """The worlds whose controller still runs: all of them until at most half are
    alive, then the alive ones, if the controller can `select` (a lone survivor's
    numbers are those it has among others: gaitopt/controller/kernels.py).
    Outputs are scattered into (K x ...) arrays, which is what the batch reads.
    """

    def __init__(self, controller: Controller, u: np.ndarray, tau: np.ndarray) -> None:
        self.rows: np.ndarray | None = None  # None: all worlds
        self.can = hasattr(controller, "select")
        self.u, self.tau = np.array(u), np.array(tau)
        state = controller.gait_state
        self.state = None if state is None else np.array(state)

    def update(self, alive: np.ndarray, controller: Controller) -> None:
        rows = np.arange(len(alive)) if self.rows is None else self.rows
        if not self.can or not alive.any() or 2 * alive.sum() > len(rows):
            return
        keep = np.flatnonzero(alive)
        controller.select(np.searchsorted(rows, keep))
        self.rows = keep

    def outputs(self, u: np.ndarray, tau: np.ndarray, controller: Controller) -> None:
        r = slice(None) if self.rows is None else self.rows
        self.u[r], self.tau[r] = u, tau
        if self.state is not None:
            self.state[r] = controller.gait_state


QVEL_LIMIT = 1e3  # |qvel| [rad/s or m/s] above which a world counts as diverged


def _warning_count(b: mujoco.batch.Batch) -> np.ndarray:
    """Warnings raised so far per world (K,).

    `Batch.warning` is (K x mjNWARNING x 2) of mjWarningStat (lastinfo, number):
    column 0 is the index the last warning named (DOF 0 or actuator 0 reads 0),
    column 1 is the count.
    """
    return b.warning[:, :, 1].sum(axis=1)


def simulate(model: Model, controller: Controller, qpos: np.ndarray, qvel: np.ndarray, *,
             config: SimConfig | None = None, channels: Collection[str] | None = None
             ) -> Trajectory:
    """Simulate K worlds in lockstep and record them.

    Args:
      model: the compiled model.
      controller: vectorised over the K worlds.
      qpos: initial coordinates (K x nv); pelvis_ty is replaced by the height at
        which the feet carry `config.initial_load` body weights.
      qvel: initial velocities (K x nv).
      config: durations and rates (default: SimConfig()).
      channels: the `Trajectory` channels to record (recorder.CHANNELS); None: all.
        The others have no samples, (K x 0 x ...).

    Returns:
      The recorded `Trajectory` (K x T x ...), T = duration x record_rate + 1.
    """
    config = config or SimConfig()
    m = config.engine_model(model.mj)
    qpos, qvel = np.ascontiguousarray(qpos, float), np.ascontiguousarray(qvel, float)
    if qpos.ndim != 2 or qpos.shape[1] != m.nq or qvel.shape != (qpos.shape[0], m.nv):
        raise GaitoptError(f"simulate(): qpos and qvel must be (K x {m.nq}), got "
                           f"{qpos.shape} and {qvel.shape}")
    K = qpos.shape[0]
    nsub, every = config.substeps(m.opt.timestep), config.record_every()
    nctrl = round(config.duration * config.control_rate)
    dt_ctrl = 1.0 / config.control_rate
    b = mujoco.batch.Batch(m, nsim=K, nthread=config.nthread, persistent=True)
    bound = BatchViews(b)
    b.reset(stage=mujoco.mjtStage.mjSTAGE_NONE.value)
    warnings0 = _warning_count(b)
    qpos = qpos.copy()
    ty = model.dof("pelvis_ty")
    qpos[:, ty] = place_on_ground(b, bound, model, qpos, config.initial_load)
    support = config.assist  # None or scale 0: qfrc_applied is never written
    assist = (PelvisAssist(support, b, ty, model.dof("pelvis_list"), qpos[:, ty])
              if support is not None and support.scale > 0 else None)
    bound.qpos[:], bound.qvel[:], bound.act[:] = qpos, qvel, 0.0
    b.forward(stage=_ACC)
    obs = _observe(model, bound, 0.0)
    u, tau = controller.reset(obs)
    # activations start at the controller's first excitations (SCONE)
    bound.act[:, m.actuator_actadr[model.muscle_ids]] = np.clip(u, 0.01, 1.0)
    b.forward(stage=_ACC)
    com0 = bound.sensordata[:, model.sensor["com_pos"]][:, 2].copy()
    rec = Recorder(model, bound, K, nctrl // every + 1, channels)
    alive = np.ones(K, bool)
    fell, diverged = np.zeros(K, bool), np.zeros(K, bool)
    end_time = np.full(K, nctrl * dt_ctrl)
    rec.record(0, alive, u, controller.gait_state, grf=obs.grf)
    act = _Active(controller, u, tau)
    for n in range(1, nctrl + 1):
        bound.ctrl[:, model.muscle_ids] = act.u
        bound.ctrl[:, model.lumbar_ids] = act.tau
        if assist is not None:
            assist.apply(bound.qpos, bound.qvel, alive)
        ids = np.flatnonzero(alive)
        try:
            b.step(ids=ids, nstep=nsub, stage=_VEL)
        except mujoco.batch.SimulationError:
            diverged[ids[b.status[ids] != 0]] = True
        t = n * dt_ctrl
        # MuJoCo resets a world that blows up (and zeroes bad controls), so a finite state
        # alone proves nothing: any new warning counts, and so does a runaway speed
        ok = (np.isfinite(bound.qpos).all(axis=1)
              & (np.abs(bound.qvel) < QVEL_LIMIT).all(axis=1)  # False for NaN too
              & (_warning_count(b) == warnings0))
        diverged |= alive & ~ok
        com_z = bound.sensordata[:, model.sensor["com_pos"]][:, 2]
        fell |= alive & ok & (com_z < config.fall_fraction * com0)
        stopped = alive & (fell | diverged)
        end_time[stopped] = t
        alive &= ~stopped
        act.update(alive, controller)
        u, tau = controller.step(_observe(model, bound, t, act.rows))
        act.outputs(u, tau, controller)
        if n % every == 0 and alive.any():
            rec.record(n // every, alive, act.u, act.state)
        if not alive.any():
            break
    time = np.arange(nctrl // every + 1) * every * dt_ctrl
    mean_f, mean_tau = assist.means() if assist is not None else (np.zeros(K), np.zeros(K))
    return Trajectory(dof_names=model.dof_names, muscle_names=model.muscle_names,
                      body_mass=model.body_mass, time=time, fell=fell, diverged=diverged,
                      end_time=end_time, assist_force=mean_f, assist_moment=mean_tau,
                      **rec.trajectory_channels())
