"""Compiled (numba, nogil) loops of the reflex controller, over K worlds.

Each kernel does exactly the arithmetic of the numpy expressions it replaced, in
the same order, so the numbers are bit-identical (checked against the numpy
forms in tests/test_controller.py). The transcendental functions stay in numpy:
numpy's SIMD arcsin/arctan2 differ from libm's in the last bit, and the shipped
gait is chaotic, so one ulp would change every later number.
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["rotation_terms", "gait_transition_kernel", "reflex_terms", "sum_into_targets"]

_JIT = {"nogil": True, "cache": True, "error_model": "numpy"}

# GaitState values (controller.GaitState)
_EARLY, _LATE, _LIFTOFF, _SWING, _LANDING = 0, 1, 2, 3, 4


@numba.njit(**_JIT)
def rotation_terms(sd: np.ndarray, quat_adr: np.ndarray, out: np.ndarray) -> None:
    """Rotation-matrix entries that SCONE's y-z-x Euler angles need, in the y-up frame.

    sd (K x nsensordata) holds the (w, x, y, z) quaternion of body b at quat_adr[b];
    out (5 x K x B) gets Rf[1,0], Rf[2,0], Rf[0,0], Rf[1,2], Rf[1,1] of
    Rf = C^T R C (C maps MuJoCo's z-up frame to the facts' y-up frame).
    """
    for k in range(sd.shape[0]):
        for b in range(quat_adr.shape[0]):
            j = quat_adr[b]
            w, x, y, z = sd[k, j], sd[k, j + 1], sd[k, j + 2], sd[k, j + 3]
            out[0, k, b] = 2 * (x * z - y * w)  # Rf10 = R20
            out[1, k, b] = -(2 * (x * y + z * w))  # Rf20 = -R10
            out[2, k, b] = 1 - 2 * (y * y + z * z)  # Rf00 = R00
            out[3, k, b] = -(2 * (y * z + x * w))  # Rf12 = -R21
            out[4, k, b] = 1 - 2 * (x * x + y * y)  # Rf11 = R22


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
                 off: np.ndarray, out: np.ndarray) -> None:
    """The value of every reflex term, out (K x terms), before summing into targets.

    Term i reads signal source[i] delay[i] control steps ago from the ring buffer
    buf (depth x K x nsignal) at step n: gain x clamp(sign x (mirror x s - offset)),
    if its gait-state mask holds the state of its leg (or it is always active), else 0.
    """
    depth = buf.shape[0]
    K, T = gain.shape
    for k in range(K):
        for i in range(T):
            x = mirror[i] * buf[(n - delay[i]) % depth, k, source[i]]
            x = sign[i] * (x - off[k, i])
            if clamp[i] and x < 0.0:
                x = 0.0
            s = state[k, leg[i]]
            on = always[i] or (s >= 0 and ((mask[i] >> s) & 1) == 1)
            out[k, i] = gain[k, i] * x * (1.0 if on else 0.0)


@numba.njit(**_JIT)
def sum_into_targets(y: np.ndarray, target: np.ndarray, out: np.ndarray) -> None:
    """out (K x targets) = the terms y (K x terms) summed into their targets, in term order.

    This is the order of numpy's `y @ route` for K >= 2 (OpenBLAS gemm; checked in
    tests/test_controller.py), without BLAS's threads spinning beside the engine. For
    K = 1 numpy calls gemv, which adds in another order: the caller keeps numpy there.
    """
    for k in range(y.shape[0]):
        for j in range(out.shape[1]):
            out[k, j] = 0.0
        for i in range(y.shape[1]):
            out[k, target[i]] += y[k, i]
