"""Agreement metrics between a simulated and an experimental curve.

All functions take curves with the cycle axis P (101 points) last and any leading batch
axes, ``(... x P)``, and return ``(...)``.
"""

from __future__ import annotations

import numpy as np

__all__ = ["mean_available", "peak_normalise", "pearson_r", "rmse_sd"]


def pearson_r(sim: np.ndarray, exp: np.ndarray) -> np.ndarray:
    """Pearson correlation over the last axis; NaN where either curve is constant.

    >>> float(pearson_r(np.array([1., 2., 3.]), np.array([1., 2., 4.]))).__round__(6)
    0.981981
    """
    sim, exp = np.broadcast_arrays(np.asarray(sim, float), np.asarray(exp, float))
    ds = sim - sim.mean(axis=-1, keepdims=True)
    de = exp - exp.mean(axis=-1, keepdims=True)
    den = np.sqrt((ds ** 2).sum(axis=-1) * (de ** 2).sum(axis=-1))
    with np.errstate(invalid="ignore", divide="ignore"):
        r = (ds * de).sum(axis=-1) / den
    return np.where(den > 0, r, np.nan)


def rmse_sd(sim: np.ndarray, exp: np.ndarray, sd: np.ndarray) -> np.ndarray:
    """RMSE over the cycle divided by the experimental SD averaged over the cycle.

    ``sqrt(mean_p (sim_p - exp_p)^2) / mean_p sd_p``; NaN where the mean SD is not positive.

    >>> float(rmse_sd(np.array([1., 3.]), np.array([0., 0.]), np.array([1., 3.])))
    1.118033988749895
    """
    sim, exp, sd = np.broadcast_arrays(*(np.asarray(a, float) for a in (sim, exp, sd)))
    rmse = np.sqrt(((sim - exp) ** 2).mean(axis=-1))
    msd = sd.mean(axis=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(msd > 0, rmse / msd, np.nan)


def mean_available(values) -> float:
    """Mean of the finite values; NaN when there are none.

    >>> mean_available([0.5, float('nan'), 1.0])
    0.75
    """
    arr = np.asarray(list(values), float)
    arr = arr[np.isfinite(arr)]
    return float(arr.mean()) if arr.size else float("nan")


def peak_normalise(curve: np.ndarray) -> np.ndarray:
    """Divide each curve by its maximum over the last axis (the study's EMG handling).

    >>> peak_normalise(np.array([1., 2., 4.])).tolist()
    [0.25, 0.5, 1.0]
    """
    curve = np.asarray(curve, float)
    peak = curve.max(axis=-1, keepdims=True)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(peak > 0, curve / peak, np.nan)
