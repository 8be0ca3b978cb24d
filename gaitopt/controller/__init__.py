"""Geyer-Herr reflexes in a gait state machine, vectorised over K worlds.

The reflex list of a scenario (`ControllerSpec`) is compiled once into flat term
arrays (`ReflexTable`): per term a source signal, delay, sign, offset, gain, clamp
rule, gait-state mask and target. A control step is then a few numpy operations on
(K x terms) arrays: no Python loop over worlds or reflexes (SCONE's
GaitStateController, MuscleReflex, DofReflex and BodyOrientationReflex; facts in
docs/facts.md section 2).
"""

from __future__ import annotations

import dataclasses
import enum

import numpy as np

from gaitopt.controller.kernels import (
    body_angles,
    gait_transition_kernel,
    leg_load,
    reflex_terms,
    sum_into_targets,
)
from gaitopt.controller.params import Param, ParamSpec
from gaitopt.controller.protocol import Observation
from gaitopt.controller.spec import ControllerSpec, ReflexSpec
from gaitopt.errors import ScenarioError
from gaitopt.model import SIDES, Model

__all__ = ["GaitState", "ReflexTable", "ReflexController", "build_table", "gait_transition",
           "body_euler", "signal_layout"]


class GaitState(enum.IntEnum):
    EARLY_STANCE = 0
    LATE_STANCE = 1
    LIFTOFF = 2
    SWING = 3
    LANDING = 4


UNKNOWN = -1
_ALWAYS = -1  # leg index of terms active in every state (trunk)
BODIES = ("torso", "femur_r", "femur_l")


def signal_layout(nmuscle: int, nv: int) -> dict[str, slice]:
    """The controller's sensor row, block by block: muscle force, fibre length and velocity,
    qpos, qvel, body orientation and angular velocity (torso, femurs; 3 each), the COM's
    velocity, its position relative to the left and the right calcaneus, then 1."""
    sizes = {"F": nmuscle, "L": nmuscle, "V": nmuscle, "P": nv, "D": nv, "ori": 9,
             "angvel": 9, "com_vel": 3, "com_rel": 6, "one": 1}
    edges = np.cumsum([0, *sizes.values()])
    return {k: slice(int(a), int(b)) for k, a, b in zip(sizes, edges[:-1], edges[1:])}


def gait_transition(state: np.ndarray, load: np.ndarray, sag: np.ndarray, *,
                    stance_threshold: np.ndarray, swing_threshold: np.ndarray,
                    late_stance: float, liftoff: float, landing: float) -> np.ndarray:
    """Next gait state per leg (K x 2) from leg load [BW] and sagittal foot position.

    sag: foot COM minus pelvis COM along x, in leg lengths (K x 2). Thresholds on
    load are per world (K,); position thresholds are in leg lengths.
    """
    out = np.empty_like(state, dtype=np.int8)
    gait_transition_kernel(state, load, sag, np.asarray(stance_threshold, float),
                           np.asarray(swing_threshold, float), float(late_stance),
                           float(liftoff), float(landing), out)
    return out


def body_euler(quat: np.ndarray, angvel: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Global orientation and angular velocity about the facts' (x, y, z) axes.

    quat: (K x B x 4) MuJoCo world quaternions (w, x, y, z); angvel (K x B x 3).
    Orientation is SCONE's y-z-x Euler angles of R = Ry(a) Rz(b) Rx(c) in the y-up
    frame: returns (K x B x 3) angles (c, a, b) about (x, y, z), and the angular
    velocity in the y-up frame (K x B x 3).
    """
    ori, omega = np.empty(quat.shape[:2] + (3,)), np.empty(quat.shape[:2] + (3,))
    body_angles(np.ascontiguousarray(quat, float), np.ascontiguousarray(angvel, float),
                ori, omega)
    return ori, omega


def to_facts(v: np.ndarray) -> np.ndarray:
    """MuJoCo's z-up (x, y, z) as the facts' y-up (x, z, -y), exactly (no matmul)."""
    return np.stack([v[..., 0], v[..., 2], -v[..., 1]], -1)


@dataclasses.dataclass(frozen=True)
class ReflexTable:
    """A compiled reflex list: one entry per term (gain x bracket)."""

    params: ParamSpec
    nsignal: int
    source: np.ndarray  # signal index per term
    delay: np.ndarray  # delay per term [control steps]
    mirror: np.ndarray  # +-1 applied to the signal (left-side mirroring)
    sign: np.ndarray  # +1: signal - offset (muscle); -1: offset - signal (P/D)
    clamp: np.ndarray  # bracket clamped at >= 0
    gain: tuple[int | float, ...]  # parameter index (int) or fixed value (float)
    offset: tuple[int | float, ...]
    mask: np.ndarray  # 5-bit gait-state mask
    leg: np.ndarray  # 0 right, 1 left, -1 always active
    target: np.ndarray  # column in [muscles (22) | lumbar (3)]
    gate_q: np.ndarray  # signal of the gating DOF's position per term, or -1 (spec.GateSpec)
    gate_v: np.ndarray  # ... and of its velocity
    gate_above: np.ndarray  # the gate's threshold [rad]
    offset_params: tuple[int, ...]  # index of each DOF's initial offset param, or -1
    stance_threshold: int | float
    spec: ControllerSpec


class _Builder:
    """Accumulates terms and parameters while compiling a ControllerSpec."""

    def __init__(self, model: Model, spec: ControllerSpec, control_rate: float) -> None:
        self.model, self.spec, self.rate = model, spec, control_rate
        nm, nv = model.nmuscle, model.mj.nv
        self.sig = {k: b.start for k, b in signal_layout(nm, nv).items()}
        self.one = self.sig["one"]
        self.params: list[Param] = []
        self.index: dict[str, int] = {}
        self.owner: dict[str, ReflexSpec | None] = {}  # the reflex that named a parameter
        self.cols = {k: [] for k in ("source", "delay", "mirror", "sign", "clamp", "gain",
                                     "offset", "mask", "leg", "target", "gate_q", "gate_v",
                                     "gate_above")}

    def value(self, v: Param | float, name: str, owner: ReflexSpec | None = None
              ) -> int | float:
        if isinstance(v, Param):
            if name not in self.index:  # symmetric legs share one parameter
                self.index[name] = len(self.params)
                self.params.append(dataclasses.replace(v, name=name))
                self.owner[name] = owner
            elif self.owner[name] is not owner:
                raise ScenarioError(f"controller: two reflexes define the parameter '{name}'; "
                                    "give one of them its own `scope:`")
            return self.index[name]
        return float(v)

    def term(self, *, source: int, delay: int, mirror: float, sign: float, clamp: bool,
             gain: int | float, offset: int | float, mask: int, leg: int, target: int,
             gate_q: int = -1, gate_v: int = -1, gate_above: float = 0.0) -> None:
        for k, v in locals().items():
            if k != "self":
                self.cols[k].append(v)


def _prefix(r: ReflexSpec, side: str | None, symmetric: bool) -> str:
    tgt = r.target if (symmetric or side is None) else f"{r.target}_{side}"
    src = "" if r.source in (None, r.target) else f"-{r.source}"
    return f"{r.scope}.{tgt}{src}"


def _add_reflex(bld: _Builder, r: ReflexSpec, side: str | None, leg: int) -> None:
    model, spec = bld.model, bld.spec
    name = _prefix(r, side, spec.symmetric)
    delay = round(r.delay * bld.rate)
    nm = model.nmuscle
    if side is None:
        target = nm + list(model.lumbar_dofs).index(model.dof(r.target))
    else:
        target = model.muscle(f"{r.target}_{side}")
    base = dict(delay=delay, mask=r.mask, leg=leg, target=target)
    gains = {k: bld.value(v, f"{name}.{k}", r) for k, v in r.gains.items()}
    offs = {k: bld.value(v, f"{name}.{k}", r) for k, v in r.offsets.items()}
    if "C0" in gains:
        bld.term(source=bld.one, mirror=1.0, sign=1.0, clamp=False, gain=gains["C0"],
                 offset=0.0, **base)
    if r.kind == "muscle":
        src = model.muscle(f"{r.source or r.target}_{side}")
        gate = next((g for g in spec.gates if (g.target, g.source)
                     == (r.target, r.source or r.target)), None)
        if gate is not None:
            j = model.dof(f"{gate.dof}_{side}")
            base |= dict(gate_q=bld.sig["P"] + j, gate_v=bld.sig["D"] + j,
                         gate_above=gate.above)
        for g, ch, o in (("KF", "F", "F0"), ("KL", "L", "L0"), ("KV", "V", "V0")):
            if g in gains:
                bld.term(source=bld.sig[ch] + src, mirror=1.0, sign=1.0,
                         clamp=not r.allow_neg[ch], gain=gains[g], offset=offs[o], **base)
        return
    if r.kind == "dof":
        dof = r.source if r.source in model.dof_names else f"{r.source}_{side}"
        j = model.dof(dof)
        mirror = -1.0 if (r.mirror_left and side == "l") else 1.0
        chans = (("KP", bld.sig["P"] + j, "P0"), ("KV", bld.sig["D"] + j, "V0"))
    elif r.kind == "com":  # the body's COM relative to the other (stance) foot, its velocity
        axis = "xyz".index(r.axis)
        mirror = -1.0 if (side == "l" and axis == 2) else 1.0
        chans = (("KP", bld.sig["com_rel"] + 3 * leg + axis, "P0"),
                 ("KV", bld.sig["com_vel"] + axis, "V0"))
    else:  # body orientation
        body = r.source
        if body.endswith("_o"):
            body = f"{body[:-2]}_{'l' if side == 'r' else 'r'}"
        elif body not in BODIES:
            body = f"{body}_{side}"
        is_left = body.endswith("_l") or (body == "torso" and side == "l")
        axis = "xyz".index(r.axis)
        mirror = -1.0 if (is_left and axis in (0, 1)) else 1.0
        b = BODIES.index(body)
        chans = (("KP", bld.sig["ori"] + 3 * b + axis, "P0"),
                 ("KV", bld.sig["angvel"] + 3 * b + axis, "V0"))
    for g, src, o in chans:
        if g in gains:
            bld.term(source=src, mirror=mirror, sign=-1.0, clamp=False, gain=gains[g],
                     offset=offs[o], **base)


def build_table(model: Model, spec: ControllerSpec, *, control_rate: float,
                initial_offsets: dict[str, Param | float]) -> ReflexTable:
    """Compile the scenario's controller and initial offsets into a ReflexTable.

    Parameter order: initial-state offsets, the stance load threshold, then the
    reflexes in scenario order (SCONE's .par order).
    """
    bld = _Builder(model, spec, control_rate)
    offset_params = [-1] * model.mj.nv
    for dof, v in initial_offsets.items():
        ix = bld.value(v, f"{dof}.offset")
        offset_params[model.dof(dof)] = ix if isinstance(ix, int) else -1
    thr = bld.value(spec.stance_load_threshold, "stance_load_threshold")
    for r in spec.reflexes:
        legs = [(None, _ALWAYS)] if r.target in model.dof_names else list(zip(SIDES, (0, 1)))
        for side, leg in legs:
            _add_reflex(bld, r, side, leg)
    c = bld.cols
    arr = {k: np.asarray(c[k], dtype=float if k in ("mirror", "sign", "gate_above") else int)
           for k in ("source", "delay", "mirror", "sign", "mask", "leg", "target", "gate_q",
                     "gate_v", "gate_above")}
    return ReflexTable(params=ParamSpec(tuple(bld.params)), nsignal=bld.one + 1,
                       clamp=np.asarray(c["clamp"], bool), gain=tuple(c["gain"]),
                       offset=tuple(c["offset"]), offset_params=tuple(offset_params),
                       stance_threshold=thr, spec=spec, **arr)


def _resolve(values: tuple[int | float, ...], theta: np.ndarray) -> np.ndarray:
    """(K x n) per-world values of parameter indices or fixed numbers."""
    out = np.empty((theta.shape[0], len(values)))
    for i, v in enumerate(values):  # once per simulation, not per step
        out[:, i] = theta[:, v] if isinstance(v, int) else v
    return out


class ReflexController:
    """The compiled reflex controller for K worlds with parameters theta (K x P)."""

    def __init__(self, model: Model, table: ReflexTable, theta: np.ndarray, *,
                 control_rate: float) -> None:
        theta = np.atleast_2d(np.asarray(theta, float))
        if theta.shape[1] != len(table.params):
            raise ValueError(f"ReflexController(): theta: trailing dimension must be "
                             f"{len(table.params)}, got {theta.shape[1]}")
        self.model, self.t = model, table
        K = theta.shape[0]
        self.gain, self.off = _resolve(table.gain, theta), _resolve(table.offset, theta)
        self.stance_thr = _resolve((table.stance_threshold,), theta)[:, 0]
        spec = table.spec
        self.swing_thr = (self.stance_thr if spec.swing_load_threshold is None
                          else np.full(K, spec.swing_load_threshold))
        self.depth = int(table.delay.max(initial=0)) + 1
        self.buf = np.zeros((self.depth, K, table.nsignal))
        self.n = 0
        self.state = np.full((K, 2), UNKNOWN, np.int8)
        self.always = table.leg < 0
        self.leg = np.where(self.always, 0, table.leg)
        s, adr = model.sensor, np.arange(model.mj.nsensordata)
        self._quat = np.concatenate([adr[s[f"{b}_quat"]] for b in BODIES])
        self._angvel = np.concatenate([adr[s[f"{b}_angvel"]] for b in BODIES])
        nm, nv = model.nmuscle, model.mj.nv
        self._rows = signal_layout(nm, nv)
        com = np.r_[self._rows["com_vel"].start:self._rows["com_rel"].stop]
        self._com = bool(np.isin(table.source, com).any())  # read only if a reflex needs it

    @property
    def gait_state(self) -> np.ndarray:
        return self.state

    def read_sensors(self, obs: Observation, row: np.ndarray) -> None:
        """The controller's one sensor read: write the signal row (K x nsignal) of `obs`.

        Layout: `signal_layout`; the COM signals are in the facts frame, and the right
        leg's terms read the COM relative to the left foot.
        """
        sd, s = obs.sensordata, self.model.sensor
        K = sd.shape[0]
        ori, omega = body_euler(sd[:, self._quat].reshape(K, 3, 4),
                                sd[:, self._angvel].reshape(K, 3, 3))
        parts = {"F": obs.force, "L": obs.fiber_length, "V": obs.fiber_velocity, "P": obs.qpos,
                 "D": obs.qvel, "ori": ori.reshape(K, 9), "angvel": omega.reshape(K, 9),
                 "one": 1.0}
        if self._com:  # otherwise those signals stay 0: no term reads them
            com = sd[:, s["com_pos"]]
            rel = np.stack([com - sd[:, s["calcn_l_pos"]], com - sd[:, s["calcn_r_pos"]]], 1)
            parts["com_vel"] = to_facts(sd[:, s["com_vel"]])
            parts["com_rel"] = to_facts(rel).reshape(K, 6)
        for k, x in parts.items():
            row[:, self._rows[k]] = x

    def _update_state(self, obs: Observation) -> None:
        m, s, sd = self.model, self.model.sensor, obs.sensordata
        load = np.empty(obs.grf.shape[:2])
        leg_load(np.ascontiguousarray(obs.grf, float), float(m.body_weight), load)
        pelvis_x = sd[:, s["pelvis_pos"]][:, 0]
        sag = np.stack([sd[:, s["calcn_r_pos"]][:, 0], sd[:, s["calcn_l_pos"]][:, 0]], 1)
        sag = (sag - pelvis_x[:, None]) / m.leg_length
        sp = self.t.spec
        self.state = gait_transition(self.state, load, sag, stance_threshold=self.stance_thr,
                                     swing_threshold=self.swing_thr,
                                     late_stance=sp.late_stance_threshold,
                                     liftoff=sp.liftoff_threshold, landing=sp.landing_threshold)

    def _output(self) -> tuple[np.ndarray, np.ndarray]:
        t = self.t
        y = np.empty(self.gain.shape)
        reflex_terms(self.buf, self.n, self.state, t.source, t.delay, t.mirror, t.sign,
                     t.clamp, t.mask, self.leg, self.always, self.gain, self.off, t.gate_q,
                     t.gate_v, t.gate_above, y)
        out = np.empty((len(y), self.model.nmuscle + 3))
        sum_into_targets(y, t.target, out)
        nm = self.model.nmuscle
        return np.clip(out[:, :nm], 0.01, 1.0), np.clip(out[:, nm:], -1000.0, 1000.0)

    def select(self, keep: np.ndarray) -> None:
        """Go on with the worlds `keep` (indices into the current ones) only."""
        self.gain, self.off = self.gain[keep], self.off[keep]
        self.stance_thr, self.swing_thr = self.stance_thr[keep], self.swing_thr[keep]
        self.buf, self.state = np.ascontiguousarray(self.buf[:, keep]), self.state[keep]

    def reset(self, obs: Observation) -> tuple[np.ndarray, np.ndarray]:
        self.read_sensors(obs, self.buf[0])
        self.buf[1:] = self.buf[0]
        self.n = 0
        self.state[:] = UNKNOWN
        self._update_state(obs)
        return self._output()

    def step(self, obs: Observation) -> tuple[np.ndarray, np.ndarray]:
        self.n += 1
        self.read_sensors(obs, self.buf[self.n % self.depth])
        self._update_state(obs)
        return self._output()
