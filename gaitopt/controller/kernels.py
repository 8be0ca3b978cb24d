"""Compiled (numba, nogil) loops of the reflex controller, over K worlds.

Everything that feeds a world's dynamics is computed here, per world, in a fixed
order: no BLAS call (whose kernel, and so whose order of additions, depends on the
CPU and on K) and no numpy SIMD loop (whose transcendental functions round
differently per CPU, and between an array's vector body and its tail). The
transcendental functions are libm's scalar ones, as MuJoCo's. So a world's numbers
depend neither on the other worlds of its batch nor on the CPU's vector units
(docs/reliability.md, "What reproduces"); the shipped gaits are chaotic, and one ulp
would change every later number.
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = ["body_angles", "leg_load", "gait_transition_kernel", "reflex_terms", "sum_into_targets"]

_JIT = {"nogil": True, "cache": True, "error_model": "numpy"}

# GaitState values (controller.GaitState)
_EARLY, _LATE, _LIFTOFF, _SWING, _LANDING = 0, 1, 2, 3, 4


@numba.njit(**_JIT)
def body_angles(quat: np.ndarray, angvel: np.ndarray, ori: np.ndarray,
                omega: np.ndarray) -> None:
    """SCONE's y-z-x Euler angles and the angular velocity of B bodies, in the y-up frame.

    quat (K x B x 4) MuJoCo world quaternions (w, x, y, z), angvel (K x B x 3); ori gets
    the angles (c, a, b) about (x, y, z) of R = Ry(a) Rz(b) Rx(c), omega the angular
    velocity (x, z, -y) of MuJoCo's (x, y, z). The rotation-matrix entries are those of
    Rf = C^T R C (C maps MuJoCo's z-up frame to the facts' y-up frame).
    """
    for k in range(quat.shape[0]):
        for b in range(quat.shape[1]):
            w, x, y, z = quat[k, b, 0], quat[k, b, 1], quat[k, b, 2], quat[k, b, 3]
            r10 = 2 * (x * z - y * w)  # Rf10 = R20
            r20 = -(2 * (x * y + z * w))  # Rf20 = -R10
            r00 = 1 - 2 * (y * y + z * z)  # Rf00 = R00
            r12 = -(2 * (y * z + x * w))  # Rf12 = -R21
            r11 = 1 - 2 * (x * x + y * y)  # Rf11 = R22
            ori[k, b, 0] = math.atan2(-r12, r11)
            ori[k, b, 1] = math.atan2(-r20, r00)
            ori[k, b, 2] = math.asin(min(max(r10, -1.0), 1.0))
            omega[k, b, 0] = angvel[k, b, 0]
            omega[k, b, 1] = angvel[k, b, 2]
            omega[k, b, 2] = -angvel[k, b, 1]


@numba.njit(**_JIT)
def leg_load(grf: np.ndarray, body_weight: float, out: np.ndarray) -> None:
    """|GRF| of each leg in body weights: grf (K x 2 x 3) -> out (K x 2)."""
    for k in range(grf.shape[0]):
        for leg in range(2):
            x, y, z = grf[k, leg, 0], grf[k, leg, 1], grf[k, leg, 2]
            out[k, leg] = math.sqrt(x * x + y * y + z * z) / body_weight


@numba.njit(**_JIT)
def gait_transition_kernel(state: np.ndarray, load: np.ndarray, sag: np.ndarray,
                           st: np.ndarray, sw: np.ndarray, late_stance: float, liftoff: float,
                           landing: float, out: np.ndarray) -> None:
    """SCONE's GaitStateController transitions per leg (see controller.gait_transition)."""
    for k in range(state.shape[0]):
        for leg in range(2):
            o = 1 - leg
            stance_ok, swing_ok = load[k, leg] > st[k], load[k, leg] <= sw[k]
            s_ = sag[k, leg]
            late_ok, liftoff_ok, landing_ok = s_ < late_stance, s_ < liftoff, s_ > landing
            to_liftoff = (load[k, o] > st[k]) and s_ < sag[k, o]
            ahead = s_ > sag[k, o]
            cur = state[k, leg]
            if cur < 0:  # unknown
                if stance_ok:
                    new = _LIFTOFF if to_liftoff else (_LATE if late_ok else _EARLY)
                else:
                    new = _LANDING if landing_ok else _SWING
            elif cur == _EARLY:
                new = _LIFTOFF if to_liftoff else (_LATE if late_ok else _EARLY)
            elif cur == _LATE:
                new = _LIFTOFF if (to_liftoff or liftoff_ok) else _LATE
            elif cur == _LIFTOFF:
                new = _SWING if swing_ok else _LIFTOFF
            elif cur == _SWING:
                if stance_ok and ahead:
                    new = _EARLY
                else:
                    new = _LANDING if (not stance_ok and landing_ok) else _SWING
            else:
                new = _EARLY if stance_ok else _LANDING
            out[k, leg] = new


@numba.njit(**_JIT)
def reflex_terms(buf: np.ndarray, n: int, state: np.ndarray, source: np.ndarray,
                 delay: np.ndarray, mirror: np.ndarray, sign: np.ndarray, clamp: np.ndarray,
                 mask: np.ndarray, leg: np.ndarray, always: np.ndarray, gain: np.ndarray,
                 off: np.ndarray, gate_q: np.ndarray, gate_v: np.ndarray,
                 gate_above: np.ndarray, out: np.ndarray) -> None:
    """The value of every reflex term, out (K x terms), before summing into targets.

    Term i reads signal source[i] delay[i] control steps ago from the ring buffer
    buf (depth x K x nsignal) at step n: gain x clamp(sign x (mirror x s - offset)),
    if its gait-state mask holds the state of its leg (or it is always active), else 0.
    A gated term (gate_q[i] >= 0 and gate_v[i]: the signals of a DOF's position and
    velocity) is also 0 while that DOF, read with the same delay, is above gate_above[i]
    and rising (controller.spec.GateSpec).
    """
    depth = buf.shape[0]
    K, T = gain.shape
    for k in range(K):
        for i in range(T):
            b = (n - delay[i]) % depth
            x = mirror[i] * buf[b, k, source[i]]
            x = sign[i] * (x - off[k, i])
            if clamp[i] and x < 0.0:
                x = 0.0
            s = state[k, leg[i]]
            on = always[i] or (s >= 0 and ((mask[i] >> s) & 1) == 1)
            if gate_q[i] >= 0 and buf[b, k, gate_q[i]] > gate_above[i] \
                    and buf[b, k, gate_v[i]] > 0.0:
                on = False
            out[k, i] = gain[k, i] * x * (1.0 if on else 0.0)


@numba.njit(**_JIT)
def sum_into_targets(y: np.ndarray, target: np.ndarray, out: np.ndarray) -> None:
    """out (K x targets) = the terms y (K x terms) summed into their targets, in term order,
    whatever K (a BLAS `y @ route` adds in the order of the kernel it picks)."""
    for k in range(y.shape[0]):
        for j in range(out.shape[1]):
            out[k, j] = 0.0
        for i in range(y.shape[1]):
            out[k, target[i]] += y[k, i]
