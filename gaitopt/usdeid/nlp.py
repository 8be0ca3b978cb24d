"""The USDEID NLP of one speed as CasADi expressions of the decision vector (for IPOPT).

``build_nlp(problem)`` writes the cost and constraints of ``Problem.evaluate`` as one CasADi SX
graph: the Fourier series and heel-off pitch (linear in ``x``), the skeleton of ``symbolic.py``
at every node, the passive moments, the dependent-force solve (a constant 6 x 6 inverse), the
node rate of the dependent forces (``np.gradient`` as a constant N x N matrix) and the inverse
contraction dynamics of ``muscle.py``. Kinks of the numpy model (``max``, ``where``) are kept as
``fmax`` / ``if_else``, so both paths compute the same function; a test checks cost and every
constraint against ``Problem.evaluate`` at random points.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import casadi as ca
import numpy as np

from gaitopt.usdeid.dynamics import _PASSIVE_RANGE
from gaitopt.usdeid.model import PlanarModel
from gaitopt.usdeid.symbolic import skeleton_function

if TYPE_CHECKING:  # problem.py does not import this module; the hint only
    from gaitopt.usdeid.problem import Problem

__all__ = ["SymbolicNLP", "build_nlp", "parameters"]


@dataclasses.dataclass(frozen=True)
class SymbolicNLP:
    """The NLP as CasADi expressions of ``x`` (P).

    The speed enters only through the parameters ``p = [cost weight, T_SSP, speed]``
    (``parameters``), so one IPOPT instance serves every speed and both phases.

    Attributes:
        x: decision symbols (P); p: parameters (3); cost: scalar (weighted by ``p[0]``);
        g: constraints ``[ineq; eq]`` (M);
        lbg, ubg: (M) bounds (``0 <= ineq``, ``eq = 0``);
        blocks: (name, size, kind) per constraint block, in ``Problem.blocks`` order;
        nodes: Function ``(x, p) -> (q, grf, torque, force, activation)``, each (N x .).
    """

    x: ca.SX
    p: ca.SX
    cost: ca.SX
    g: ca.SX
    lbg: np.ndarray
    ubg: np.ndarray
    blocks: tuple
    nodes: ca.Function


def parameters(problem: Problem, *, weight: float = 1.0) -> np.ndarray:
    """Parameter vector (3) of ``SymbolicNLP``: cost weight, T_SSP [s], speed [m/s]."""
    return np.array([weight, problem.duration, problem.speed])


def _rows(v: np.ndarray, n: int) -> ca.DM:
    return ca.repmat(ca.DM(np.asarray(v, float)).T, n, 1)


def _flat(mat: ca.SX) -> ca.SX:
    """Row-major flattening (numpy ``ravel``) of an SX matrix."""
    return ca.vec(mat.T)


def _skeleton_nodes(problem: Problem, x: ca.SX, dur: ca.SX) -> dict:
    """Joint series, heel-off pitch and the per-node skeleton, stacked to (N x .) matrices."""
    sc, bs, n = problem.sc, problem.basis, len(problem.s)
    c = bs.n_coef
    coef = ca.reshape(x[: 6 * c], c, 6)  # column j = coefficients of joint j
    qj, dqj, ddqj = bs.b0 @ coef, bs.b1 @ coef / dur, bs.b2 @ coef / dur**2
    span = 1.0 - sc.contact.heel_off
    u = np.clip((problem.s - sc.contact.heel_off) / span, 0.0, None)
    c1, c2 = x[6 * c], x[6 * c + 1]
    phi = c1 * u**3 + c2 * u**4
    dphi = (3 * c1 * u**2 + 4 * c2 * u**3) / (span * dur)
    ddphi = (6 * c1 * u + 12 * c2 * u**2) / (span * dur) ** 2
    skel = skeleton_function(problem.pm)
    rows = [skel(qj[k, :].T, dqj[k, :].T, ddqj[k, :].T, ca.vertcat(phi[k], dphi[k], ddphi[k]))
            for k in range(n)]
    out = {name: ca.horzcat(*[r[i] for r in rows]).T for i, name in enumerate(skel.name_out())}
    out["phi"] = phi
    return out


def _activation(pm: PlanarModel, hill, force: ca.SX, dforce: ca.SX, lmt: ca.SX,
                dlmt: ca.SX) -> tuple[ca.SX, ...]:
    """``muscle.invert_activation`` on (N x 16) matrices: activation, lce, vce, CE force."""
    n = force.shape[0]
    fmax, lslack, lopt = _rows(pm.fmax, n), _rows(pm.lslack, n), _rows(pm.lopt, n)
    fn, dfn = force / fmax, dforce / fmax
    k = 1.0 / (hill.umax * lslack) ** 2
    xse = (-hill.k_lin + ca.sqrt(hill.k_lin**2 + 4.0 * k * ca.fmax(fn, 0.0))) / (2.0 * k)
    kx = hill.k_lin + 2.0 * k * xse
    floor = 2.0 * np.sqrt(hill.se_floor_force) / (hill.umax * lslack)
    d = hill.se_floor_width * floor
    kx = 0.5 * (kx + floor + ca.sqrt((kx - floor) ** 2 + d * d))  # muscle.smooth_floor
    lt = (lmt - lslack - xse) / lopt
    v = (dlmt - dfn / kx) / lopt
    xpe = lt - _rows(pm.peslack, n)
    fpe = hill.k_lin * xpe + hill.k_pee * ca.fmax(xpe, 0.0) ** 2
    active = fn - fpe - hill.damping * v
    fl = ca.exp(-(((lt - 1.0) / _rows(pm.width, n)) ** 2))
    c3 = hill.vmax * hill.arel * (hill.gmax - 1.0) / (hill.arel + 1.0)
    conc = (hill.vmax + v) / (hill.vmax - ca.fmin(v, 0.0) / hill.arel)
    vp = ca.fmax(v, 0.0)
    fv = ca.if_else(v < 0.0, conc, (hill.gmax * vp + c3) / (vp + c3))
    a = active / ca.fmax(fl * fv, 1e-3)
    return a, lt, v, fmax * active


def _passive(qj: ca.SX, dqj: ca.SX, *, stiffness: float = 5000.0, transition_deg: float = 2.0,
             damping: float = 0.01) -> ca.SX:
    """``dynamics.passive_torque`` on (N x 6) matrices."""
    d, n = np.radians(transition_deg), qj.shape[0]

    def fplus(v: ca.SX) -> ca.SX:
        return 0.5 * (v + ca.sqrt(v * v + d * d))

    lo, hi = _rows(_PASSIVE_RANGE[:, 0], n), _rows(_PASSIVE_RANGE[:, 1], n)
    return -stiffness * (fplus(qj - hi) - fplus(lo - qj)) - damping * dqj


def _forces(problem: Problem, x: ca.SX, nodes: dict,
            dur: ca.SX) -> tuple[ca.SX, ca.SX, ca.SX]:
    """All 16 forces and rates (N x 16) and the passive moments (N x 6) (``Problem.forces``)."""
    pm, bs, n = problem.pm, problem.basis, len(problem.s)
    c = bs.n_coef
    ind, dep = list(pm.independent), list(pm.dependent)
    g = ca.reshape(x[problem.n_kin:], c, len(ind))
    f_ind = (bs.b0 @ g) ** 2 * _rows(pm.fmax[ind], n)
    df_ind = 2.0 * (bs.b0 @ g) * (bs.b1 @ g / dur) * _rows(pm.fmax[ind], n)
    qj, dqj = nodes["q"][:, 3:], nodes["qd"][:, 3:]
    tau_p = _passive(qj, dqj)
    rest = nodes["torque"] - tau_p - f_ind @ pm.moment_arm[ind]
    f_dep = rest @ np.linalg.inv(pm.moment_arm[dep])  # row form of R_d^T F_d = rest
    grad = np.gradient(np.eye(n), problem.s, axis=0)  # d/dt = (1/T) d/ds
    df_dep = grad @ f_dep / dur
    cols = {k: f_ind[:, i] for i, k in enumerate(ind)} | {k: f_dep[:, i]
                                                           for i, k in enumerate(dep)}
    dcols = {k: df_ind[:, i] for i, k in enumerate(ind)} | {k: df_dep[:, i]
                                                             for i, k in enumerate(dep)}
    force = ca.horzcat(*[cols[k] for k in range(16)])
    dforce = ca.horzcat(*[dcols[k] for k in range(16)])
    return force, dforce, tau_p


def _trapezoid(t: np.ndarray) -> ca.DM:
    """Weights (N) with ``w . y = np.trapezoid(y, t)``."""
    w = np.zeros(len(t))
    w[1:] += 0.5 * np.diff(t)
    w[:-1] += 0.5 * np.diff(t)
    return ca.DM(w)


def _cost(problem: Problem, a: ca.SX, vce: ca.SX, force_ce: ca.SX,
          dur: ca.SX) -> ca.SX:
    """``Problem._cost``: fatigue over normalised time, or the energy proxy [J/kg]."""
    pm, sc, n = problem.pm, problem.sc, len(problem.s)
    if sc.cost.kind == "fatigue":
        return ca.dot(_trapezoid(problem.s), ca.sum2(ca.fabs(a) ** sc.cost.exponent))
    power = -force_ce * vce * _rows(pm.lopt, n)
    work = 0.5 * (power + ca.sqrt(power**2 + 1.0))
    heat = ca.fabs(a) * _rows(pm.fmax * pm.lopt, n)
    rate = ca.sum2(work + heat) / pm.mass
    return ca.dot(_trapezoid(problem.s), rate) * dur


def _constraints(problem: Problem, nodes: dict, force: ca.SX, a: ca.SX,
                 par: ca.SX) -> tuple[dict, dict]:
    """Constraint blocks of ``Problem._constraints``, same names, order and scaling."""
    pm, sc, bw = problem.pm, problem.sc, problem.weight
    cs, n = sc.constraints, len(problem.s)
    grf = nodes["grf"] / bw
    fx, fz_h, fz_m = grf[:, 0], grf[:, 1], grf[:, 2]
    fz, mu = fz_h + fz_m, sc.contact.friction
    ang = nodes["q"][:, 2:]
    z_heel_l, z_mtp_l = nodes["sites"][:, 7], nodes["sites"][:, 9]
    tol = np.radians(cs.posture_tol_deg)
    q0, q1 = nodes["q"][0, 3:].T, nodes["q"][n - 1, 3:].T
    dev = ca.vertcat(q0 - problem.posture[:, 0], q1 - problem.posture[:, 1])
    ho = np.flatnonzero(problem.heel_off)
    flat = np.flatnonzero(~problem.heel_off)
    dep = list(pm.dependent)
    ineq = {
        "dependent_force": _flat(force[:, dep] / _rows(pm.fmax[dep], n)
                                 - cs.min_dependent_force),
        "activation_min": _flat(a), "activation_max": _flat(1.0 - a),
        "unilateral_mtp": fz_m, "unilateral_heel": fz_h[flat.tolist()],
        "friction": ca.vertcat(mu * fz - fx, mu * fz + fx),
        "rom": ca.vertcat(_flat(ang - _rows(problem.rom_lo, n)),
                          _flat(_rows(problem.rom_hi, n) - ang)),
        "clearance": ca.vertcat(z_mtp_l[1:] - cs.clearance, z_heel_l[: n - 1] - cs.clearance),
        "posture": ca.vertcat(tol - dev, tol + dev),
        "pitch": ca.vertcat(nodes["phi"][ho.tolist()],
                            np.radians(sc.contact.max_pitch_deg) - nodes["phi"][n - 1]),
    }
    eq = {"heel_off": fz_h[ho.tolist()]}
    if sc.timing.speed_rule == "hip_mean":
        x_hip = nodes["q"][:, 0]
        eq["speed"] = (x_hip[n - 1] - x_hip[0]) / par[1] / par[2] - 1.0
    if cs.swing_contact_at_ends:
        eq["swing_contact"] = ca.vertcat(z_mtp_l[0], z_heel_l[n - 1])
    return ineq, eq


def build_nlp(problem: Problem) -> SymbolicNLP:
    """CasADi cost and constraints of ``problem`` (a ``problem.Problem``)."""
    x, par = ca.SX.sym("x", problem.n_params), ca.SX.sym("p", 3)
    nodes = _skeleton_nodes(problem, x, par[1])
    force, dforce, _ = _forces(problem, x, nodes, par[1])
    qj, dqj = nodes["q"][:, 3:], nodes["qd"][:, 3:]
    lmt = _rows(problem.pm.l0, len(problem.s)) - qj @ problem.pm.moment_arm.T
    dlmt = -dqj @ problem.pm.moment_arm.T
    a, _, vce, force_ce = _activation(problem.pm, problem.hill, force, dforce, lmt, dlmt)
    ineq, eq = _constraints(problem, nodes, force, a, par)
    blocks = tuple([(k, v.numel(), "ineq") for k, v in ineq.items()]
                   + [(k, v.numel(), "eq") for k, v in eq.items()])
    g = ca.vertcat(*ineq.values(), *eq.values())
    m_i = sum(v.numel() for v in ineq.values())
    lbg = np.zeros(g.numel())
    ubg = np.concatenate([np.full(m_i, np.inf), np.zeros(g.numel() - m_i)])
    out = ca.Function("nodes", [x, par], [nodes["q"], nodes["grf"], nodes["torque"], force, a],
                      ["x", "p"], ["q", "grf", "torque", "force", "activation"])
    cost = par[0] * _cost(problem, a, vce, force_ce, par[1])
    return SymbolicNLP(x=x, p=par, cost=cost, g=g, lbg=lbg, ubg=ubg, blocks=blocks, nodes=out)
