"""Fourier-series parameterisation of trajectories and squared-series muscle forces.

A variable over the SSP is ``g(s) = a0 + sum_k a_k cos(k w s) + b_k sin(k w s)`` in normalised
time ``s = t / T`` (0 at SSP start, 1 at SSP end) with ``w = 2 pi / window``; ``window`` is in
units of T (default 2: a half-range series, so the end values are not forced equal; facts 1.5b).
Coefficients are stored ``[a0, a1, b1, ..., aK, bK]``. Time derivatives follow from
``d/dt = (1/T) d/ds``, so the same coefficients give the same spatial path at every speed.
"""

from __future__ import annotations

import dataclasses

import numpy as np

__all__ = ["FourierBasis", "make_basis", "squared_force"]


@dataclasses.dataclass(frozen=True)
class FourierBasis:
    """Basis matrices at the nodes, for derivatives with respect to normalised time s.

    Attributes:
        s: (N) normalised node times in [0, 1].
        b0, b1, b2: (N x C) basis values and first/second s-derivatives; C = 2 K + 1.
    """

    s: np.ndarray
    b0: np.ndarray
    b1: np.ndarray
    b2: np.ndarray

    @property
    def n_coef(self) -> int:
        return self.b0.shape[1]

    def evaluate(self, coef: np.ndarray, *, duration: float) -> tuple[np.ndarray, ...]:
        """Values and time derivatives at the nodes.

        Args:
            coef: (n x C) coefficients of n variables.
            duration: SSP duration T [s].

        Returns:
            (g, dg/dt, d2g/dt2), each (N x n).
        """
        return (self.b0 @ coef.T, self.b1 @ coef.T / duration,
                self.b2 @ coef.T / duration**2)

    def fit(self, values: np.ndarray, *, ridge: float = 1e-8) -> np.ndarray:
        """Least-squares coefficients (n x C) reproducing ``values`` (N x n) at the nodes."""
        a = self.b0
        lhs = a.T @ a + ridge * np.eye(a.shape[1])
        return np.linalg.solve(lhs, a.T @ values).T


def make_basis(s: np.ndarray, *, harmonics: int, window: float = 2.0) -> FourierBasis:
    """Basis with ``harmonics`` K at normalised times ``s`` (N) for a period ``window`` (in T).

    >>> b = make_basis(np.linspace(0, 1, 5), harmonics=2)
    >>> b.b0.shape, float(b.b0[0, 0])
    ((5, 5), 1.0)
    """
    s = np.asarray(s, dtype=float)
    w = 2.0 * np.pi / window
    cols0, cols1, cols2 = [np.ones_like(s)], [np.zeros_like(s)], [np.zeros_like(s)]
    for k in range(1, harmonics + 1):
        c, sn, kw = np.cos(k * w * s), np.sin(k * w * s), k * w
        cols0 += [c, sn]
        cols1 += [-kw * sn, kw * c]
        cols2 += [-kw**2 * c, -kw**2 * sn]
    return FourierBasis(s=s, b0=np.stack(cols0, 1), b1=np.stack(cols1, 1),
                        b2=np.stack(cols2, 1))


def squared_force(basis: FourierBasis, coef: np.ndarray, fmax: np.ndarray, *,
                  duration: float) -> tuple[np.ndarray, np.ndarray]:
    """Muscle forces ``F = Fmax g^2`` (never negative) and their time derivative.

    Args:
        basis: node basis.
        coef: (n x C) coefficients of the n muscles' series g.
        fmax: (n) maximum isometric forces [N].
        duration: SSP duration T [s].

    Returns:
        (F, dF/dt), each (N x n) [N, N/s].
    """
    g, dg, _ = basis.evaluate(coef, duration=duration)
    return fmax * g**2, fmax * 2.0 * g * dg
