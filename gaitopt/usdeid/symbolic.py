"""CasADi expressions of the planar skeleton, for exact (algorithmic) derivatives.

- The planar kinematics of the MuJoCo tree (bodies, sites, centre of mass), read once from the
  compiled ``MjModel``.
- The inverse dynamics from the Lagrangian of that tree, ``d/dt dT/dqd - dT/dq + dV/dq``; it
  equals MuJoCo's ``mj_inverse`` (``M qacc + bias``, no passive forces; tested to 1e-8).
- The stance-rooted root of ``dynamics.stance_rooted_coordinates`` and the two-point ground
  reaction of ``dynamics.inverse_dynamics``, one node per call.
"""

from __future__ import annotations

import casadi as ca
import mujoco
import numpy as np

from gaitopt.errors import ModelError
from gaitopt.model.h1922 import GRAVITY as G
from gaitopt.usdeid.dynamics import SITE_ORDER
from gaitopt.usdeid.model import PlanarModel

__all__ = ["inverse_dynamics_function", "skeleton_function"]



def _roty(th: ca.SX, v: np.ndarray) -> ca.SX:
    """MuJoCo rotation about +y by ``th`` of an (x, z) vector ``v``."""
    c, s = ca.cos(th), ca.sin(th)
    return ca.vertcat(c * v[0] + s * v[1], -s * v[0] + c * v[1])


def _tree(m: mujoco.MjModel, qpos: ca.SX) -> tuple[list, list]:
    """World (x, z) origin and pitch of every body for ``qpos`` (9)."""
    if np.any(m.body_quat[:, 1:] != 0) or np.any(m.body_iquat[:, 1:] != 0) or np.any(m.jnt_pos):
        raise ModelError("planar model: bodies must be unrotated with joints at body origins; "
                         "regenerate it with gaitopt.usdeid.model.build_mjcf()")
    pos, ang = [ca.SX.zeros(2)], [ca.SX(0)]
    for b in range(1, m.nbody):
        p = m.body_parentid[b]
        th, x = ang[p], pos[p] + _roty(ang[p], m.body_pos[b][[0, 2]])
        for j in range(m.body_jntadr[b], m.body_jntadr[b] + m.body_jntnum[b]):
            q, axis = qpos[m.jnt_qposadr[j]], m.jnt_axis[j]
            if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_SLIDE:
                x = x + _roty(th, axis[[0, 2]]) * q
            else:
                th = th + axis[1] * q
        pos.append(x)
        ang.append(th)
    return pos, ang


def _points(m: mujoco.MjModel, qpos: ca.SX) -> tuple[dict, ca.SX, list, list]:
    """Site positions by name, whole-body COM (2) and per-body COM positions and pitches."""
    pos, ang = _tree(m, qpos)
    com = [pos[b] + _roty(ang[b], m.body_ipos[b][[0, 2]]) for b in range(m.nbody)]
    sites = {m.site(i).name: pos[m.site_bodyid[i]] + _roty(ang[m.site_bodyid[i]],
                                                          m.site_pos[i][[0, 2]])
             for i in range(m.nsite)}
    total = sum(com[b] * m.body_mass[b] for b in range(1, m.nbody)) / float(m.body_mass.sum())
    return sites, total, com, ang


def inverse_dynamics_function(pm: PlanarModel) -> ca.Function:
    """``qfrc = ID(q, qd, qdd)`` (9 each) from the Lagrangian of the planar tree."""
    m = pm.model
    q, v, a = (ca.SX.sym(n, m.nv) for n in ("q", "v", "a"))
    _, _, com, ang = _points(m, q)
    kin, pot = 0, 0
    for b in range(1, m.nbody):
        vel = ca.jtimes(com[b], q, v)
        kin += 0.5 * m.body_mass[b] * ca.sumsqr(vel) + 0.5 * m.body_inertia[b][1] * ca.jtimes(
            ang[b], q, v) ** 2
        pot += m.body_mass[b] * G * com[b][1]
    p = ca.gradient(kin, v)
    qfrc = ca.jtimes(p, q, v) + ca.jtimes(p, v, a) - ca.gradient(kin, q) + ca.gradient(pot, q)
    return ca.Function("inverse_dynamics", [q, v, a], [qfrc], ["q", "qd", "qdd"], ["qfrc"])


def skeleton_function(pm: PlanarModel) -> ca.Function:
    """One node: joints (q, qd, qdd: 6 each) and pitch (3) -> coordinates, ID, GRF, sites.

    Outputs ``q, qd, qdd`` (9), ``qfrc`` (9), ``grf`` (3: Fx, Fz heel, Fz M), ``torque`` (6),
    ``sites`` (12: x, z of ``SITE_ORDER``) and ``com`` (2), as ``dynamics.inverse_dynamics``.
    """
    m = pm.model
    if not np.array_equal(pm.qadr, np.arange(9)):
        raise ModelError("planar model: coordinates must be the first 9 dofs in COORD_NAMES order")
    qj, dqj, ddqj, ph = (ca.SX.sym(n, k) for n, k in (("qj", 6), ("dqj", 6), ("ddqj", 6),
                                                      ("pitch", 3)))
    # stance-rooted root (dynamics.stance_rooted_coordinates): hip = M - sum Rot(a_i) v_i
    a_f = -ph[0]
    a_s = a_f - qj[2]
    a_t = a_s + qj[1]
    hip = ca.SX.zeros(2)
    for ang, vec in ((a_f, pm.mtp), (a_s, (0.0, -pm.shank)), (a_t, (0.0, -pm.thigh))):
        c, s = ca.cos(ang), ca.sin(ang)
        hip -= ca.vertcat(c * vec[0] - s * vec[1], s * vec[0] + c * vec[1])
    root = ca.vertcat(hip, qj[0] - a_t)
    z, w, wd = ca.vertcat(qj, ph[0]), ca.vertcat(dqj, ph[1]), ca.vertcat(ddqj, ph[2])
    root_d = ca.jtimes(root, z, w)
    root_dd = ca.jtimes(root_d, z, w) + ca.jtimes(root, z, wd)
    q, qd, qdd = ca.vertcat(root, qj), ca.vertcat(root_d, dqj), ca.vertcat(root_dd, ddqj)
    qfrc = inverse_dynamics_function(pm)(q, qd, qdd)
    qs = ca.SX.sym("qs", 9)
    sites_s, com_s, _, _ = _points(m, qs)
    jh = ca.jacobian(sites_s["heel_r"], qs)
    jm = ca.jacobian(sites_s["mtp_r"], qs)
    basis_s = ca.horzcat(jm[0, :].T, jh[1, :].T, jm[1, :].T)  # (9 x 3): Fx at M, Fz_H, Fz_M
    pts = ca.Function("points", [qs], [basis_s, ca.vertcat(*[sites_s[n] for n in SITE_ORDER]),
                                       com_s])
    basis, sites, com = pts(q)
    grf = ca.solve(basis[:3, :], qfrc[:3])
    torque = qfrc[3:] - basis[3:, :] @ grf
    return ca.Function("skeleton", [qj, dqj, ddqj, ph],
                       [q, qd, qdd, qfrc, grf, torque, sites, com],
                       ["qj", "dqj", "ddqj", "pitch"],
                       ["q", "qd", "qdd", "qfrc", "grf", "torque", "sites", "com"])
