"""Skeletal side of USDEID: stance-rooted kinematics, inverse dynamics and the two-point contact.

The right foot is the stance foot. During the SSP its metatarsal point M stays fixed at the
origin; until heel-off the foot is flat, afterwards it pitches about M by ``phi`` (heel up). The
root coordinates (hat_x, hat_z, hat_tilt) therefore follow from the stance joints by forward
kinematics from M, so the stance foot satisfies its contact kinematics by construction
(facts 1.4, "kinematic consistency"). MuJoCo's ``mj_inverse`` (recursive Newton-Euler on the
floating tree) then gives the generalised forces; the three root equations are satisfied by the
ground reaction (Fx, Fz at the heel H, Fz at M), and the rest are the net joint torques.
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from gaitopt.usdeid.model import PlanarModel

__all__ = [
    "SkeletalState",
    "heel_off_pitch",
    "stance_rooted_coordinates",
    "inverse_dynamics",
    "passive_torque",
]

_J = np.array([[0.0, -1.0], [1.0, 0.0]])  # d/da Rot(a) v = J Rot(a) v


def _rot(a: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Counter-clockwise rotation (seen from -y) of (x, z) vector v by angles a (N): (N x 2)."""
    c, s = np.cos(a), np.sin(a)
    return np.stack([c * v[0] - s * v[1], s * v[0] + c * v[1]], axis=-1)


def heel_off_pitch(s: np.ndarray, coef: np.ndarray, *, s_heel_off: float,
                   duration: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Stance-foot pitch phi (heel up, rad) and its time derivatives at normalised times s (N).

    ``phi = c1 u^3 + c2 u^4`` with ``u = (s - s_ho) / (1 - s_ho)`` after heel-off, 0 before, so
    phi, its rate and acceleration are continuous at heel-off.
    """
    span = 1.0 - s_heel_off
    u = np.clip((s - s_heel_off) / span, 0.0, None)
    c1, c2 = coef
    phi = c1 * u**3 + c2 * u**4
    d1 = (3 * c1 * u**2 + 4 * c2 * u**3) / (span * duration)
    d2 = (6 * c1 * u + 12 * c2 * u**2) / (span * duration) ** 2
    return phi, d1, d2


def stance_rooted_coordinates(pm: PlanarModel, joints: tuple[np.ndarray, ...],
                              pitch: tuple[np.ndarray, ...]) -> tuple[np.ndarray, ...]:
    """All 9 coordinates from the 6 joint angles and the stance-foot pitch.

    Args:
        pm: the planar model.
        joints: (q, dq, ddq) of the joints in ``JOINT_NAMES`` order, each (N x 6).
        pitch: (phi, dphi, ddphi), each (N).

    Returns:
        (q, qd, qdd), each (N x 9) in ``COORD_NAMES`` order.
    """
    q, dq, ddq = joints
    phi, dphi, ddphi = pitch
    # absolute counter-clockwise angles of stance foot, shank, thigh; sign of each joint
    a_f, w_f, z_f = -phi, -dphi, -ddphi
    a_s, w_s, z_s = a_f - q[:, 2], w_f - dq[:, 2], z_f - ddq[:, 2]
    a_t, w_t, z_t = a_s + q[:, 1], w_s + dq[:, 1], z_s + ddq[:, 1]
    links = ((a_f, w_f, z_f, pm.mtp), (a_s, w_s, z_s, np.array([0.0, -pm.shank])),
             (a_t, w_t, z_t, np.array([0.0, -pm.thigh])))
    pos = np.zeros((len(phi), 2))
    vel, acc = np.zeros_like(pos), np.zeros_like(pos)
    for a, w, z, v in links:  # hip = M - sum Rot(a_i) v_i
        r = _rot(a, v)
        jr = r @ _J.T
        pos -= r
        vel -= jr * w[:, None]
        acc -= jr * z[:, None] - r * (w**2)[:, None]
    tilt = q[:, 0] - a_t
    out = []
    for p, t, j in ((pos, tilt, q), (vel, dq[:, 0] - w_t, dq), (acc, ddq[:, 0] - z_t, ddq)):
        out.append(np.column_stack([p, t, j]))
    return tuple(out)


@dataclasses.dataclass(frozen=True)
class SkeletalState:
    """Inverse-dynamics results at N nodes.

    Attributes:
        qfrc: (N x 9) generalised forces from ``mj_inverse`` [N, Nm].
        grf: (N x 3) ground reaction on the stance foot: Fx (+ forward), Fz at heel, Fz at M [N].
        torque: (N x 6) net joint torques in ``JOINT_NAMES`` order [Nm].
        sites: (N x 6 x 2) world (x, z) of hip, knee_l, ankle_l, heel_l, mtp_l, heel_r [m].
        com: (N x 2) whole-body centre of mass (x, z) [m].
    """

    qfrc: np.ndarray
    grf: np.ndarray
    torque: np.ndarray
    sites: np.ndarray
    com: np.ndarray


SITE_ORDER = ("hip_l", "knee_l", "ankle_l", "heel_l", "mtp_l", "heel_r")


def inverse_dynamics(pm: PlanarModel, data: mujoco.MjData, q: np.ndarray, qd: np.ndarray,
                     qdd: np.ndarray) -> SkeletalState:
    """Run ``mj_inverse`` per node and split the root forces onto the two contact points.

    Args:
        pm: the planar model; ``data`` is a scratch ``MjData`` of ``pm.model``.
        q, qd, qdd: (N x 9) coordinates in ``COORD_NAMES`` order.

    Returns:
        The skeletal state; ``grf`` solves ``J_root^T F = qfrc_root`` exactly.
    """
    m, n = pm.model, q.shape[0]
    qfrc, grf, torque = np.zeros((n, 9)), np.zeros((n, 3)), np.zeros((n, 6))
    sites, com = np.zeros((n, len(SITE_ORDER), 2)), np.zeros((n, 2))
    jh, jm = np.zeros((3, m.nv)), np.zeros((3, m.nv))
    sid = [pm.sites[s] for s in SITE_ORDER]
    heel, mtp = pm.sites["heel_r"], pm.sites["mtp_r"]
    root, jnt = pm.qadr[:3], pm.joint_adr
    for k in range(n):
        data.qpos[pm.qadr], data.qvel[pm.qadr], data.qacc[pm.qadr] = q[k], qd[k], qdd[k]
        mujoco.mj_inverse(m, data)
        mujoco.mj_jacSite(m, data, jh, None, heel)
        mujoco.mj_jacSite(m, data, jm, None, mtp)
        f = data.qfrc_inverse[pm.qadr]
        # columns: Fx (applied at M; both points on the ground give the same moment), Fz_H, Fz_M
        basis = np.stack([jm[0], jh[2], jm[2]], axis=1)  # (nv x 3)
        grf[k] = np.linalg.solve(basis[root], f[:3])
        torque[k] = f[3:] - basis[jnt] @ grf[k]
        qfrc[k] = f
        sites[k] = data.site_xpos[sid][:, [0, 2]]
        com[k] = data.subtree_com[1][[0, 2]]
    return SkeletalState(qfrc=qfrc, grf=grf, torque=torque, sites=sites, com=com)


# gait2d soft joint limits (facts 4.6) in this model's signs [deg]: hip, knee flexion, ankle
_PASSIVE_RANGE = np.radians([[-90.0, 160.0], [0.0, 160.0], [-60.0, 60.0]] * 2)


def passive_torque(q: np.ndarray, dq: np.ndarray, *, stiffness: float = 5000.0,
                   transition_deg: float = 2.0, damping: float = 0.01) -> np.ndarray:
    """Passive joint moments (N x 6) [Nm] of soft range-of-motion springs and joint damping.

    ``M = -k [f+(q - qmax) - f+(qmin - q)] - B dq`` with ``f+(x) = (x + sqrt(x^2 + d^2)) / 2``.
    """
    d = np.radians(transition_deg)

    def fplus(x: np.ndarray) -> np.ndarray:
        return 0.5 * (x + np.sqrt(x * x + d * d))

    lo, hi = _PASSIVE_RANGE[:, 0], _PASSIVE_RANGE[:, 1]
    return -stiffness * (fplus(q - hi) - fplus(lo - q)) - damping * dq
