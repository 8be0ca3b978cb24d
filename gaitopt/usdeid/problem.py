"""The USDEID nonlinear program for one speed: decision vector, evaluation, cost and constraints.

Decision vector ``x`` (P): Fourier coefficients of the 6 joint angles [rad] (6 x C), the two
heel-off pitch coefficients [rad], and the Fourier coefficients of ``g`` for the 10 independent
muscles (10 x C), with ``F = Fmax g^2``. The root follows from the stance chain, the 6 dependent
muscle forces from the torque balance, so the only constraints left are inequalities (plus the
heel-off, swing-contact and mean-speed equalities). All constraints are scaled to O(1):
forces by body weight or Fmax, angles in rad.
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from gaitopt.model.h1922 import GRAVITY as G
from gaitopt.usdeid import dynamics, muscle
from gaitopt.usdeid.fourier import make_basis, squared_force
from gaitopt.usdeid.model import JOINT_NAMES, PlanarModel
from gaitopt.usdeid.reference import ssp_reference
from gaitopt.usdeid.scenario import Scenario

__all__ = ["Problem", "Evaluation", "IterLog", "node_interval", "violation"]



def node_interval(sc: Scenario, speed: float) -> float:
    """Node interval [s]: pure time scaling, ``dt = dt_ref * v_ref / v`` (facts 1.2)."""
    return sc.timing.reference_interval * sc.timing.reference_speed / speed


@dataclasses.dataclass(frozen=True)
class Kinematics:
    """Coordinates (N x 9 each), joint angles (N x 6 each), pitch (N) and the skeletal state."""

    q: np.ndarray
    qd: np.ndarray
    qdd: np.ndarray
    pitch: np.ndarray
    skel: dynamics.SkeletalState


@dataclasses.dataclass(frozen=True)
class Evaluation:
    """Everything at the N nodes for one decision vector.

    Attributes:
        kin: kinematics and inverse dynamics.
        force: (N x 16) muscle forces [N]; tau_passive: (N x 6) [Nm].
        mus: inverse contraction dynamics (activations etc.).
        cost: scalar cost; ineq: (M_i) constraints >= 0; eq: (M_e) constraints == 0.
    """

    kin: Kinematics
    force: np.ndarray
    tau_passive: np.ndarray
    mus: muscle.MuscleState
    cost: float
    ineq: np.ndarray
    eq: np.ndarray


class Problem:
    """One speed's NLP. Config and precomputed tables live here; evaluation is pure."""

    def __init__(self, pm: PlanarModel, sc: Scenario, *, speed: float) -> None:
        self.pm, self.sc, self.speed = pm, sc, float(speed)
        self.data = mujoco.MjData(pm.model)
        n = sc.timing.nodes
        self.s = np.linspace(0.0, 1.0, n) if sc.timing.intervals == n - 1 else (
            np.arange(n) / n)
        self.duration = sc.timing.ssp_fraction * sc.timing.intervals * node_interval(sc, speed)
        self.basis = make_basis(self.s, harmonics=sc.fourier.harmonics, window=sc.fourier.window)
        c = self.basis.n_coef
        self.n_kin = 6 * c + 2
        self.n_mus = len(pm.independent) * c
        self.heel_off = self.s > sc.contact.heel_off + 1e-12
        self.hill = muscle.HillConstants()
        self.weight = pm.mass * G
        self.ref = ssp_reference(self.s, start=sc.validation.ssp_start_percent,
                                 end=sc.validation.ssp_end_percent)
        cs = sc.constraints
        rom = np.radians([cs.rom_hat, cs.rom_hip, cs.rom_knee, cs.rom_ankle,
                          cs.rom_hip, cs.rom_knee, cs.rom_ankle])
        self.rom_lo, self.rom_hi = rom[:, 0], rom[:, 1]
        ends = np.radians([[self.ref[j][0], self.ref[j][-1]] for j in JOINT_NAMES])
        self.posture = ends  # (6 x 2) start and end joint angles [rad]

    @property
    def n_params(self) -> int:
        return self.n_kin + self.n_mus

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Lower and upper bounds (P) of the decision vector."""
        b = self.sc.fourier.bound
        lo, hi = np.full(self.n_params, -b), np.full(self.n_params, b)
        lo[6 * self.basis.n_coef: self.n_kin] = -np.radians(90.0)
        hi[6 * self.basis.n_coef: self.n_kin] = np.radians(90.0)
        return lo, hi

    def kinematics(self, xk: np.ndarray) -> Kinematics:
        """Joint series, stance-rooted root and ``mj_inverse`` for the kinematic part (n_kin)."""
        c = self.basis.n_coef
        joints = self.basis.evaluate(xk[: 6 * c].reshape(6, c), duration=self.duration)
        pitch = dynamics.heel_off_pitch(self.s, xk[6 * c: 6 * c + 2],
                                        s_heel_off=self.sc.contact.heel_off,
                                        duration=self.duration)
        q, qd, qdd = dynamics.stance_rooted_coordinates(self.pm, joints, pitch)
        skel = dynamics.inverse_dynamics(self.pm, self.data, q, qd, qdd)
        return Kinematics(q=q, qd=qd, qdd=qdd, pitch=pitch[0], skel=skel)

    def forces(self, kin: Kinematics, xm: np.ndarray) -> tuple[np.ndarray, ...]:
        """All 16 muscle forces and rates (N x 16) and passive torques (N x 6)."""
        pm, c = self.pm, self.basis.n_coef
        ind = pm.independent
        f_ind, df_ind = squared_force(self.basis, xm.reshape(len(ind), c), pm.fmax[ind],
                                      duration=self.duration)
        qj, dqj = kin.q[:, 3:], kin.qd[:, 3:]
        tau_p = dynamics.passive_torque(qj, dqj)
        tau_m = kin.skel.torque - tau_p
        f_dep = muscle.dependent_forces(pm, tau_m, f_ind)
        # rate of the dependent forces: second-order finite differences over the nodes
        df_dep = np.gradient(f_dep, self.s * self.duration, axis=0)
        force, dforce = np.zeros((len(self.s), 16)), np.zeros((len(self.s), 16))
        force[:, ind], dforce[:, ind] = f_ind, df_ind
        force[:, pm.dependent], dforce[:, pm.dependent] = f_dep, df_dep
        return force, dforce, tau_p

    def evaluate(self, x: np.ndarray, kin: Kinematics | None = None) -> Evaluation:
        """Full evaluation; pass ``kin`` to reuse the kinematic part (muscle-only change)."""
        if kin is None:
            kin = self.kinematics(x[: self.n_kin])
        force, dforce, tau_p = self.forces(kin, x[self.n_kin:])
        lmt, dlmt = muscle.mt_length(self.pm, kin.q[:, 3:], kin.qd[:, 3:])
        mus = muscle.invert_activation(self.pm, force, dforce, lmt, dlmt, self.hill)
        ineq, eq = self._constraints(kin, force, mus)
        return Evaluation(kin=kin, force=force, tau_passive=tau_p, mus=mus,
                          cost=self._cost(mus), ineq=ineq, eq=eq)

    def _cost(self, mus: muscle.MuscleState) -> float:
        a = mus.activation
        if self.sc.cost.kind == "fatigue":
            rate = np.sum(np.abs(a) ** self.sc.cost.exponent, axis=1)
            return float(np.trapezoid(rate, self.s))
        pm = self.pm
        power = -mus.force_ce * mus.vce * pm.lopt  # CE power, shortening positive [W]
        work = 0.5 * (power + np.sqrt(power**2 + 1.0))
        heat = np.abs(a) * pm.fmax * pm.lopt  # maintenance heat, 1 Lce_opt/s scale [W]
        rate = np.sum(work + heat, axis=1) / pm.mass
        return float(np.trapezoid(rate, self.s * self.duration))

    def _constraints(self, kin: Kinematics, force: np.ndarray,
                     mus: muscle.MuscleState) -> tuple[np.ndarray, np.ndarray]:
        pm, sc, bw = self.pm, self.sc, self.weight
        cs = sc.constraints
        fx, fz_h, fz_m = (kin.skel.grf[:, i] / bw for i in range(3))
        fz = fz_h + fz_m
        mu = sc.contact.friction
        a = mus.activation
        ang = kin.q[:, 2:]
        sites = kin.skel.sites
        z_heel_l, z_mtp_l = sites[:, 3, 1], sites[:, 4, 1]
        q0, q1 = kin.q[0, 3:], kin.q[-1, 3:]
        tol = np.radians(cs.posture_tol_deg)
        dev = np.concatenate([q0 - self.posture[:, 0], q1 - self.posture[:, 1]])
        ineq = dict(
            dependent_force=(force[:, pm.dependent] / pm.fmax[pm.dependent]
                             - cs.min_dependent_force).ravel(),
            activation_min=a.ravel(), activation_max=(1.0 - a).ravel(),
            unilateral_mtp=fz_m, unilateral_heel=fz_h[~self.heel_off],
            friction=np.concatenate([mu * fz - fx, mu * fz + fx]),
            rom=np.concatenate([(ang - self.rom_lo).ravel(), (self.rom_hi - ang).ravel()]),
            clearance=np.concatenate([z_mtp_l[1:] - cs.clearance,
                                      z_heel_l[:-1] - cs.clearance]),
            posture=np.concatenate([tol - dev, tol + dev]),
            pitch=np.concatenate([kin.pitch[self.heel_off],
                                  [np.radians(sc.contact.max_pitch_deg) - kin.pitch[-1]]]),
        )
        x_hip = kin.q[:, 0]
        eq = dict(heel_off=fz_h[self.heel_off])
        if sc.timing.speed_rule == "hip_mean":
            eq["speed"] = [(x_hip[-1] - x_hip[0]) / self.duration / self.speed - 1.0]
        if cs.swing_contact_at_ends:
            eq["swing_contact"] = [z_mtp_l[0], z_heel_l[-1]]
        self.blocks = ([(k, np.size(v), "ineq") for k, v in ineq.items()]
                       + [(k, np.size(v), "eq") for k, v in eq.items()])
        return (np.concatenate([np.ravel(v) for v in ineq.values()]),
                np.concatenate([np.ravel(v) for v in eq.values()]))

    def violations(self, ev: Evaluation) -> dict[str, float]:
        """Largest violation per constraint block (scaled units)."""
        out, i, j = {}, 0, 0
        for name, size, kind in self.blocks:
            if kind == "ineq":
                out[name] = float(max(0.0, -ev.ineq[i:i + size].min())) if size else 0.0
                i += size
            else:
                out[name] = float(np.abs(ev.eq[j:j + size]).max()) if size else 0.0
                j += size
        return out

    def initial_guess(self) -> np.ndarray:
        """Fourier fit of Winter's joint angles, 10 deg final heel-off pitch, 5 % Fmax forces."""
        c = self.basis.n_coef
        angles = np.radians(np.column_stack([self.ref[j] for j in JOINT_NAMES]))
        x = np.zeros(self.n_params)
        x[: 6 * c] = self.basis.fit(angles).ravel()
        x[6 * c] = np.radians(10.0)
        mus = np.zeros((len(self.pm.independent), c))
        mus[:, 0] = np.sqrt(0.05)
        x[self.n_kin:] = mus.ravel()
        return x


@dataclasses.dataclass(frozen=True)
class IterLog:
    """One logged iteration: cost and max constraint violation (scaled units)."""

    iteration: int
    cost: float
    violation: float


def violation(ev: Evaluation) -> float:
    """Largest constraint violation: max(0, -ineq) and |eq|, in scaled units."""
    worst = -ev.ineq.min() if ev.ineq.size else 0.0
    return float(max(0.0, worst, np.abs(ev.eq).max() if ev.eq.size else 0.0))
