"""Muscular side of USDEID: lengths, the dependent-force solve and inverse contraction dynamics.

Hill model of McLean, Su & van den Bogert 2003 as used by gait2d (docs/facts.md 6.4.2), normalised
to Fmax and Lce_opt, no pennation. Forces are inverted to activations (facts 4.5).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from gaitopt.usdeid.model import PlanarModel

__all__ = [
    "HillConstants",
    "mt_length",
    "dependent_forces",
    "invert_activation",
    "contraction_force",
    "se_elongation",
    "smooth_floor",
]


@dataclasses.dataclass(frozen=True)
class HillConstants:
    """Constants shared by all muscles (gait2dc, facts 4.1)."""

    vmax: float = 12.0  # maximum shortening velocity [Lce_opt/s]
    arel: float = 0.25  # Hill a/F0
    gmax: float = 1.5  # maximum eccentric force [Fmax]
    umax: float = 0.05  # SE strain at Fmax
    damping: float = 0.001  # CE damping [Fmax s / Lce_opt]
    k_lin: float = 0.01  # small linear stiffness of SE [Fmax/m] and PE [Fmax/Lce_opt]
    k_pee: float = 1.0  # PE quadratic stiffness [Fmax / Lce_opt^2]
    # inversion regularisation: SE tangent stiffness is floored (smoothly, over a band of
    # se_floor_width of the floor) at its value at this force [Fmax], so a near-slack tendon
    # does not turn a small force rate into a huge CE velocity
    se_floor_force: float = 0.02
    se_floor_width: float = 0.1


def mt_length(pm: PlanarModel, q: np.ndarray, dq: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Muscle-tendon lengths and velocities (N x 16) [m, m/s] from joint angles (N x 6)."""
    return pm.l0 - q @ pm.moment_arm.T, -dq @ pm.moment_arm.T


def dependent_forces(pm: PlanarModel, tau_muscle: np.ndarray, f_ind: np.ndarray) -> np.ndarray:
    """Forces (N x 6) of the dependent muscles that make ``R^T F`` equal ``tau_muscle`` exactly.

    Args:
        tau_muscle: (N x 6) torque the muscles must supply (net minus passive) [Nm].
        f_ind: (N x 10) forces of the independent muscles [N].
    """
    r_dep = pm.moment_arm[pm.dependent]  # (6 x 6), rows: dependent muscles
    rest = tau_muscle - f_ind @ pm.moment_arm[pm.independent]
    return np.linalg.solve(r_dep.T, rest.T).T


def se_elongation(pm: PlanarModel, fnorm: np.ndarray, c: HillConstants) -> tuple[np.ndarray, ...]:
    """SE elongation x [m] carrying the normalised force ``fnorm`` (>= 0), and dF/dx [1/m]."""
    k = 1.0 / (c.umax * pm.lslack) ** 2
    f = np.maximum(fnorm, 0.0)
    x = (-c.k_lin + np.sqrt(c.k_lin**2 + 4.0 * k * f)) / (2.0 * k)
    return x, c.k_lin + 2.0 * k * x


def smooth_floor(k: np.ndarray, floor: np.ndarray, width: float) -> np.ndarray:
    """``max(k, floor)`` smoothed over ``width * floor`` (C-infinity, never below the floor).

    >>> round(float(smooth_floor(np.array(1.0), np.array(1.0), 0.1)), 3)
    1.05
    """
    d = width * floor
    return 0.5 * (k + floor + np.sqrt((k - floor) ** 2 + d * d))


def _fl(lt: np.ndarray, width: np.ndarray) -> np.ndarray:
    return np.exp(-(((lt - 1.0) / width) ** 2))


def _fv(v: np.ndarray, c: HillConstants) -> np.ndarray:
    c3 = c.vmax * c.arel * (c.gmax - 1.0) / (c.arel + 1.0)
    conc = (c.vmax + v) / (c.vmax - np.minimum(v, 0.0) / c.arel)
    ecc = (c.gmax * np.maximum(v, 0.0) + c3) / (np.maximum(v, 0.0) + c3)
    return np.where(v < 0.0, conc, ecc)


def _fpe(lt: np.ndarray, pm: PlanarModel, c: HillConstants) -> np.ndarray:
    x = lt - pm.peslack
    return c.k_lin * x + c.k_pee * np.maximum(x, 0.0) ** 2


def contraction_force(pm: PlanarModel, a: np.ndarray, lt: np.ndarray, v: np.ndarray,
                      c: HillConstants) -> np.ndarray:
    """CE + PE + damping force (N x 16) [Fmax] for activation, normalised CE length and velocity."""
    return a * _fl(lt, pm.width) * _fv(v, c) + _fpe(lt, pm, c) + c.damping * v


@dataclasses.dataclass(frozen=True)
class MuscleState:
    """Inverse contraction dynamics at N nodes, all (N x 16).

    Attributes:
        activation: a [-] (feasible in [0, 1]).
        lce: normalised CE length [Lce_opt]; vce: CE velocity [Lce_opt/s], lengthening positive.
        force_ce: active CE force a fL fV [N].
    """

    activation: np.ndarray
    lce: np.ndarray
    vce: np.ndarray
    force_ce: np.ndarray


def invert_activation(pm: PlanarModel, force: np.ndarray, dforce: np.ndarray, lmt: np.ndarray,
                      dlmt: np.ndarray, c: HillConstants) -> MuscleState:
    """Activations (N x 16) that make the Hill model produce ``force`` at the given lengths.

    Args:
        force, dforce: (N x 16) muscle force and its rate [N, N/s].
        lmt, dlmt: (N x 16) muscle-tendon length and velocity [m, m/s].
    """
    fn, dfn = force / pm.fmax, dforce / pm.fmax
    x, kx = se_elongation(pm, fn, c)
    kx = smooth_floor(kx, 2.0 * np.sqrt(c.se_floor_force) / (c.umax * pm.lslack),
                      c.se_floor_width)
    lt = (lmt - pm.lslack - x) / pm.lopt
    v = (dlmt - dfn / kx) / pm.lopt
    active = fn - _fpe(lt, pm, c) - c.damping * v
    denom = _fl(lt, pm.width) * _fv(v, c)
    a = active / np.maximum(denom, 1e-3)  # fV <= 0 beyond -vmax: huge a, flagged by a <= 1
    return MuscleState(activation=a, lce=lt, vce=v, force_ce=pm.fmax * active)
