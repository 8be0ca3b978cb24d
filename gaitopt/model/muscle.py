"""Compliant-tendon Hill muscle (Hyfydy `muscle_force_m2012fast`) inside MuJoCo's step.

Each muscle is a `<general dyntype="user" biastype="user" actdim="2">` actuator with
two states: activation a (act[adr]) and fibre length l_ce [m] (act[adr+1]). Two
numba `@cfunc` callbacks run in C inside `mj_step` / `Batch.step` (no GIL, no
Python per substep):
- `mjcb_act_bias` returns minus the tendon force F_T(l_mt - l_ce cos(alpha)).
- `mjcb_act_dyn` writes act_dot: the activation rate (OpenSim first-order, as the
  rigid muscle) and the fibre velocity of one implicit-Euler step. The new fibre
  length x solves F_T(l_mt + h v_mt - x cos(alpha(x))) = F_M(x, (x - l_ce)/h) cos(alpha(x))
  by safeguarded Newton, so the stiff tendon-fibre system is stable at any timestep
  (MuJoCo then integrates act += h act_dot, which lands on x exactly). With the model
  option slack_speed, a fibre whose tendon stays slack moves towards its path at least at
  that share of v_max (docs/physics.md, "A slack tendon").
Curves and constants: docs/facts.md section 3 (Millard 2012 as Hyfydy writes them;
damping xi = 0.1; constant-width pennation; v_max = 10 l_opt/s).
Actuator parameters live in `dynprm` (see `DYNPRM`); `dynprm[9] == MAGIC` marks a
gaitopt muscle, and the callbacks leave any other user actuator at zero.
A fibre state of exactly 0 means "not initialised": the force is then the static
equilibrium (fibre velocity 0) at the current pose and activation, and the next step
lands the state there. So a simulation that zeroes `act` and sets activations starts
at equilibrium, as SCONE does, with no extra call (`init_fibres` does it explicitly).
"""

from __future__ import annotations

import ctypes
import functools
import math

import mujoco
import numpy as np
from numba import carray, cfunc, njit, types
from numba.core import cgutils
from numba.extending import intrinsic

__all__ = ["DYNPRM", "MAGIC", "TENDON_STRAIN_AT_FMAX", "fl", "fp", "fv", "tendon_force",
           "fl_array", "fv_array", "install", "is_compliant", "params", "equilibrium",
           "muscle_signals", "init_fibres"]

# dynprm slots: Fmax N, l_opt m, l_slack m, pennation rad, v_max l_opt/s, activation
# (slots 5, 6: time constants tau_act, tau_deact [s] of OpenSim's first-order law when
# below 1, else Hyfydy's activation_rate, deactivation_rate [1/s]), fibre damping xi,
# minimum excitation, MAGIC. gainprm slot 1 (the gain, slot 0, is 0): the share of Hyfydy's
# law blended into OpenSim's (model option activation_mix), 0 when unset; slot 2: a slack
# tendon's fibre's least shortening speed towards the path, in v_max (option slack_speed)
DYNPRM = ("fmax", "lopt", "lslack", "pennation", "vmax", "tau_act", "tau_deact", "xi",
          "umin", "magic")
MAGIC = 2012.1922
T1, T2 = 260.972, 7.9706  # tendon F_T/Fmax = T1 e^2 + T2 e
TENDON_STRAIN_AT_FMAX = (-T2 + math.sqrt(T2 * T2 + 4 * T1)) / (2 * T1)  # 0.0485
_MIN_COS = 0.1  # fibre shorter than width/sin(acos 0.1) is held there (Millard's guard)


@njit(cache=True, nogil=True)
def fl(ln: float) -> float:
    """Active force-length f_L(l / l_opt)."""
    if ln <= 0.46899 or ln >= 1.80528:
        return 0.0
    x = ln - 1.0
    return 1.5 * x ** 3 - 2.75 * x * x + 1.0


@njit(cache=True, nogil=True)
def _dfl(ln: float) -> float:
    if ln <= 0.46899 or ln >= 1.80528:
        return 0.0
    x = ln - 1.0
    return 4.5 * x * x - 5.5 * x


@njit(cache=True, nogil=True)
def fp(ln: float) -> float:
    """Passive force-length f_P(l / l_opt)."""
    if ln <= 1.0:
        return 0.0
    x = ln - 1.0
    return 1.08027 * x ** 3 + 1.27368 * x * x


@njit(cache=True, nogil=True)
def _dfp(ln: float) -> float:
    if ln <= 1.0:
        return 0.0
    x = ln - 1.0
    return 3.24081 * x * x + 2.54736 * x


@njit(cache=True, nogil=True)
def fv(vn: float) -> float:
    """Force-velocity f_V(v / v_max), lengthening positive."""
    if vn <= -1.0:
        return 0.0
    if vn < 0.0:
        return 0.227 * (vn + 1.0) / (0.227 - vn)
    return (1.6 * vn + 0.110) / (0.110 + vn)


@njit(cache=True, nogil=True)
def _dfv(vn: float) -> float:
    if vn <= -1.0:
        return 0.0
    if vn < 0.0:
        return 0.227 * 1.227 / (0.227 - vn) ** 2
    return 0.066 / (0.110 + vn) ** 2


@njit(cache=True, nogil=True)
def tendon_force(e: float) -> float:
    """Tendon force / Fmax at strain e (zero when slack)."""
    return T1 * e * e + T2 * e if e > 0.0 else 0.0


@njit(cache=True, nogil=True)
def _fibre_min(lopt: float, w: float) -> float:
    return max(w / math.sqrt(1.0 - _MIN_COS * _MIN_COS), 0.01 * lopt)


@njit(cache=True, nogil=True)
def _tendon(lmt: float, x: float, p: np.ndarray) -> float:
    """Tendon force [N] with fibre length x [m] on a path of length lmt [m]."""
    lopt, ls = p[1], p[2]
    w = lopt * math.sin(p[3])
    if not math.isfinite(x):
        return math.nan  # a broken fibre state shows as a non-finite force (diverged world)
    x = max(x, _fibre_min(lopt, w))
    return p[0] * tendon_force((lmt - math.sqrt(x * x - w * w) - ls) / ls)


@njit(cache=True, nogil=True)
def _solve(lmt: float, a: float, x0: float, guess: float, h: float, p: np.ndarray) -> float:
    """Fibre length x [m] that balances tendon and fibre after a step h from x0.

    h = 0 gives the static equilibrium (fibre velocity 0). Residual R(x) = F_T - F_M cos a
    falls with x; Newton steps stay inside a bracket kept by the sign of R.
    """
    lopt, ls, vmax, xi = p[1], p[2], p[4], p[7]  # forces below are in units of Fmax
    w = lopt * math.sin(p[3])
    lo = _fibre_min(lopt, w)
    hi = max(math.sqrt(max(lmt - ls, 0.0) ** 2 + w * w), x0, lo) + 1e-6 * lopt
    x = min(max(guess, lo), hi)
    vs = 1.0 / (h * vmax * lopt) if h > 0.0 else 0.0
    for _ in range(50):
        pr = math.sqrt(x * x - w * w)
        e = (lmt - pr - ls) / ls
        ft = tendon_force(e)
        dft = -(2.0 * T1 * e + T2) * (x / pr) / ls if e > 0.0 else 0.0
        ln, vn = x / lopt, (x - x0) * vs
        fvv = fv(vn) if h > 0.0 else 1.0
        fm = a * fl(ln) * fvv + fp(ln) + xi * vn
        dfm = (a * _dfl(ln) * fvv + _dfp(ln)) / lopt + (a * fl(ln) * _dfv(vn) + xi) * vs
        g = fm * pr / x
        r = ft - g
        if r > 0.0:
            lo = x
        else:
            hi = x
        dr = dft - (dfm * pr / x + fm * w * w / (pr * x * x))
        step = -r / dr if dr < 0.0 else 0.0
        xn = x + step
        if not (lo < xn < hi) or dr >= 0.0:
            xn = 0.5 * (lo + hi)
        if abs(xn - x) < 1e-10 * lopt or hi - lo < 1e-10 * lopt:
            return xn
        x = xn
    return x


# --- raw access to mjModel / mjData fields inside the cfuncs -------------------------
def _pointer(nbtype):  # noqa: ANN001, ANN202
    """An intrinsic that turns an integer address into a typed pointer."""
    @intrinsic
    def as_pointer(typingctx, addr):  # noqa: ANN001, ANN202
        sig = types.CPointer(nbtype)(types.int64)

        def codegen(context, builder, signature, args):  # noqa: ANN001, ANN202
            return builder.inttoptr(args[0], context.get_value_type(signature.return_type))
        return sig, codegen
    return as_pointer


_f64p, _i32p, _i64p = (_pointer(t) for t in (types.float64, types.int32, types.int64))


@intrinsic
def _addr(typingctx, ptr):
    sig = types.int64(ptr)

    def codegen(context, builder, signature, args):
        return builder.ptrtoint(args[0], cgutils.intp_t)
    return sig, codegen


_MODEL_PTRS = ("actuator_dynprm", "actuator_actadr", "actuator_gainprm")
_DATA_PTRS = ("act", "act_dot", "ctrl", "actuator_length", "actuator_velocity")


def _offsets() -> dict[str, int]:
    """Byte offsets of the needed fields in mjModel/mjData, found on a probe model.

    They change between MuJoCo versions, so they are searched (not hard-coded) and
    checked: a field that is not found stops with an error.
    """
    xml = ('<mujoco><worldbody><body><joint type="slide"/><geom size=".1"/><site name="a"/>'
           '</body><site name="b" pos="1 0 0"/></worldbody><tendon><spatial name="t">'
           '<site site="a"/><site site="b"/></spatial></tendon><actuator><general tendon="t" '
           'dyntype="user" actdim="2" biastype="user"/></actuator></mujoco>')
    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    out = {}

    def find(obj: object, name: str, limit: int) -> int:
        target = getattr(obj, name).ctypes.data
        for off in range(0, limit, 8):
            if ctypes.c_uint64.from_address(obj._address + off).value == target:
                return off
        raise RuntimeError(f"mujoco {mujoco.__version__}: cannot locate {name} in its struct")
    for f in _MODEL_PTRS:
        out["m_" + f] = find(m, f, 65536)
    for f in _DATA_PTRS:
        out["d_" + f] = find(d, f, 1 << 20)
    probe = 0.000123456789
    m.opt.timestep = probe
    for off in range(0, 8192, 8):
        if ctypes.c_double.from_address(m._address + off).value == probe:
            out["m_timestep"] = off
            break
    else:
        raise RuntimeError(f"mujoco {mujoco.__version__}: cannot locate opt.timestep")
    return out


_SIG = types.float64(types.voidptr, types.voidptr, types.int32)
_installed: list = []  # keeps the compiled callbacks alive


def _compile(o: dict[str, int]) -> tuple:
    OD, OA, OT = o["m_actuator_dynprm"], o["m_actuator_actadr"], o["m_timestep"]
    OG = o["m_actuator_gainprm"]
    DA, DD, DC = o["d_act"], o["d_act_dot"], o["d_ctrl"]
    DL, DV = o["d_actuator_length"], o["d_actuator_velocity"]

    @njit(nogil=True)
    def fields(m, d, i):
        mb, db = _addr(m), _addr(d)
        p = carray(_f64p(carray(_i64p(mb + OD), 1)[0] + 80 * i), 10)
        adr = carray(_i32p(carray(_i64p(mb + OA), 1)[0] + 4 * i), 1)[0]
        act = carray(_f64p(carray(_i64p(db + DA), 1)[0] + 8 * adr), 2)
        lmt = carray(_f64p(carray(_i64p(db + DL), 1)[0] + 8 * i), 1)[0]
        return p, adr, act, lmt

    @cfunc(_SIG, nopython=True, nogil=True)
    def bias(m, d, i):
        p, adr, act, lmt = fields(m, d, i)
        if p[9] != MAGIC:
            return 0.0
        x = act[1]
        if x == 0.0:  # not initialised: the static equilibrium at this pose and activation
            x = _solve(lmt, min(max(act[0], 0.0), 1.0), 0.0, p[1], 0.0, p)
        return -_tendon(lmt, x, p)

    @cfunc(_SIG, nopython=True, nogil=True)
    def dyn(m, d, i):
        p, adr, act, lmt = fields(m, d, i)
        db = _addr(d)
        adot = carray(_f64p(carray(_i64p(db + DD), 1)[0] + 8 * adr), 2)
        if p[9] != MAGIC:
            adot[0] = 0.0
            adot[1] = 0.0
            return 0.0
        u = carray(_f64p(carray(_i64p(db + DC), 1)[0] + 8 * i), 1)[0]
        vmt = carray(_f64p(carray(_i64p(db + DV), 1)[0] + 8 * i), 1)[0]
        h = carray(_f64p(_addr(m) + OT), 1)[0]
        u = min(max(u, p[8]), 1.0)
        a = act[0]
        g = carray(_f64p(carray(_i64p(_addr(m) + OG), 1)[0] + 80 * i), 3)
        if p[5] >= 1.0:  # Hyfydy: rates c1 + c2 = activation_rate, c2 = deactivation_rate
            adot[0] = (u - a) * ((p[5] - p[6]) * u + p[6])
        else:  # OpenSim first order, time constants (as MuJoCo's muscle)
            tau = p[5] * (0.5 + 1.5 * a) if u > a else p[6] / (0.5 + 1.5 * a)
            adot[0] = (u - a) / tau
            mix = g[1]
            if mix != 0.0:  # option activation_mix: that share of Hyfydy's law, rates 1/tau
                hy = (u - a) * ((1.0 / p[5] - 1.0 / p[6]) * u + 1.0 / p[6])
                adot[0] = (1.0 - mix) * adot[0] + mix * hy
        x0 = act[1]
        a = min(max(a, 0.0), 1.0)
        if x0 == 0.0:  # not initialised: step onto the static equilibrium
            adot[1] = _solve(lmt, a, 0.0, p[1], 0.0, p) / h
            return 0.0
        if not math.isfinite(x0 + lmt + vmt):
            adot[1] = math.nan
            return 0.0
        x = _solve(lmt + h * vmt, a, x0, x0 + h * adot[1], h, p)
        if g[2] != 0.0:  # option slack_speed: a slack tendon's fibre shortens towards the
            w = p[1] * math.sin(p[3])  # path (xt: the tendon at slack length) at >= g[2] v_max
            xt = max(math.sqrt(max(lmt + h * vmt - p[2], 0.0) ** 2 + w * w), _fibre_min(p[1], w))
            if x > xt:
                x = max(xt, min(x, x0 - h * g[2] * p[4] * p[1]))
        adot[1] = (x - x0) / h
        return 0.0
    return bias, dyn


def install() -> None:
    """Set MuJoCo's act_bias / act_dyn callbacks (process-global; idempotent)."""
    if _installed:
        return
    bias, dyn = _compile(_offsets())
    mujoco.set_mjcb_act_bias(bias.ctypes)
    mujoco.set_mjcb_act_dyn(dyn.ctypes)
    _installed.extend([bias, dyn])


def is_compliant(m: mujoco.MjModel, ids: np.ndarray) -> bool:
    """Whether the actuators `ids` are gaitopt compliant muscles."""
    return bool(len(ids)) and bool(np.all(m.actuator_dynprm[ids, 9] == MAGIC))


def params(m: mujoco.MjModel, ids: np.ndarray) -> np.ndarray:
    """(22 x 10) dynprm rows of the muscles."""
    return np.ascontiguousarray(m.actuator_dynprm[ids])


def fl_array(ln: np.ndarray) -> np.ndarray:
    """f_L over an array (numpy; the same curve as `fl`)."""
    x = np.asarray(ln, float) - 1.0
    inside = (x > 0.46899 - 1.0) & (x < 0.80528)
    return np.where(inside, 1.5 * x ** 3 - 2.75 * x * x + 1.0, 0.0)


def fv_array(vn: np.ndarray) -> np.ndarray:
    """f_V over an array (numpy; the same curve as `fv`)."""
    v = np.asarray(vn, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        short = 0.227 * (v + 1.0) / (0.227 - v)
        long = (1.6 * v + 0.110) / (0.110 + v)
    return np.where(v <= -1.0, 0.0, np.where(v < 0.0, short, long))


@njit(cache=True, nogil=True)
def _equilibria(lmt: np.ndarray, a: np.ndarray, p: np.ndarray) -> np.ndarray:
    out = np.empty(lmt.shape)
    for k in range(lmt.shape[0]):
        for j in range(lmt.shape[1]):
            out[k, j] = _solve(lmt[k, j], a[k, j], 0.0, p[j, 1], 0.0, p[j])
    return out


def equilibrium(p: np.ndarray, lmt: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Static fibre length [m] (K x 22) at path lengths `lmt` and activations `a`."""
    lmt = np.ascontiguousarray(np.atleast_2d(lmt), float)
    a = np.ascontiguousarray(np.broadcast_to(a, lmt.shape), float)
    return _equilibria(lmt, a, np.ascontiguousarray(p, float))


@njit(cache=True, nogil=True)
def _signals(length: np.ndarray, act: np.ndarray, act_dot: np.ndarray, mi: np.ndarray,
             adr: np.ndarray, p: np.ndarray) -> tuple:
    K, n = length.shape[0], len(mi)
    f, ln, vn = np.empty((K, n)), np.empty((K, n)), np.empty((K, n))
    for k in range(K):
        for j in range(n):
            lmt, x, v = length[k, mi[j]], act[k, adr[j] + 1], act_dot[k, adr[j] + 1]
            if x == 0.0:  # not initialised (see the module docstring)
                a = min(max(act[k, adr[j]], 0.0), 1.0)
                x, v = _solve(lmt, a, 0.0, p[j, 1], 0.0, p[j]), 0.0
            ln[k, j], vn[k, j] = x / p[j, 1], v / p[j, 1]
            f[k, j] = _tendon(lmt, x, p[j]) / p[j, 0]
    return ln, vn, f


@functools.lru_cache(maxsize=16)
def _tables(model) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # noqa: ANN001
    mi = np.ascontiguousarray(model.muscle_ids, np.int64)
    return mi, np.ascontiguousarray(model.mj.actuator_actadr[mi], np.int64), params(model.mj, mi)


def muscle_signals(model, act: np.ndarray, act_dot: np.ndarray,  # noqa: ANN001
                   actuator_length: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(fibre length / l_opt, fibre velocity / l_opt [1/s], tendon force / Fmax), K x 22.

    act, act_dot, actuator_length: the batch's (K x na), (K x na), (K x nu) views. The
    fibre velocity is the last substep's implicit-Euler rate, the one that produced
    the current fibre length.
    """
    return _signals(actuator_length, act, act_dot, *_tables(model))


def init_fibres(model, act: np.ndarray, actuator_length: np.ndarray) -> None:
    """Write the static-equilibrium fibre lengths into `act` (K x na) in place.

    Uses the activations already in `act` and the current path lengths; call it
    after the initial pose and activations are set (SCONE equilibrates at the start).
    """
    mi = model.muscle_ids
    adr = model.mj.actuator_actadr[mi]
    act[:, adr + 1] = equilibrium(params(model.mj, mi), actuator_length[:, mi], act[:, adr])

