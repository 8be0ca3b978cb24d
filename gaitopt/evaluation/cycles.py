"""Gait cycles: heel strikes from the vertical GRF, and time normalisation to 0-100 %."""

from __future__ import annotations

import numpy as np

__all__ = ["cycle_average", "heel_strikes", "normalise_cycles"]


def heel_strikes(fz: np.ndarray, time: np.ndarray, *, threshold: float, min_cycle: float,
                 min_swing: float = 0.0, alive: np.ndarray | None = None) -> list[np.ndarray]:
    """Heel-strike times of one foot: the vertical GRF crossing ``threshold`` upward.

    The crossing time is interpolated linearly between the two samples around it. Two rules
    reject contact chatter: the foot must have been unloaded (below ``threshold``) without
    a break for at least ``min_swing`` before the crossing, so a force that flickers around
    the threshold at toe-off is not a new strike; and a crossing less than ``min_cycle``
    after the previous accepted one is dropped. Only pairs of consecutive alive samples
    are searched; a foot never loaded before a crossing counts as unloaded since the start.

    Args:
      fz: (K x T) vertical GRF of the foot [BW].
      time: (T) sample times [s].
      threshold: crossing level [BW], e.g. 0.02.
      min_cycle: shortest accepted interval between strikes [s].
      min_swing: shortest unloaded time before an accepted strike [s].
      alive: (K x T) mask of simulated samples; all alive if None.

    Returns:
      K arrays of strike times [s], increasing.

    >>> fz = np.array([[0, 0, 1, 1, 0, 1, 0, 0, 0, 1.]])
    >>> heel_strikes(fz, np.arange(10.), threshold=.5, min_cycle=3)[0].tolist()
    [1.5, 4.5, 8.5]
    >>> heel_strikes(fz, np.arange(10.), threshold=.5, min_cycle=3, min_swing=2)[0].tolist()
    [1.5, 8.5]
    """
    fz = np.atleast_2d(fz)
    ok = np.ones(fz.shape, bool) if alive is None else np.atleast_2d(alive).astype(bool)
    loaded = fz >= threshold
    up = ~loaded[:, :-1] & loaded[:, 1:] & ok[:, :-1] & ok[:, 1:]
    # index of the last loaded sample at or before each sample (-1: none yet)
    idx = np.where(loaded, np.arange(fz.shape[1]), -1)
    last_loaded = np.maximum.accumulate(idx, axis=1)
    out = []
    for k in range(fz.shape[0]):
        (j,) = np.nonzero(up[k])
        f0, f1 = fz[k, j], fz[k, j + 1]
        t = time[j] + (threshold - f0) / (f1 - f0) * (time[j + 1] - time[j])
        prev = last_loaded[k, j]
        unloaded = np.where(prev >= 0, time[j] - time[np.maximum(prev, 0)], np.inf)
        kept: list[float] = []
        for tk in t[unloaded >= min_swing]:
            if not kept or tk - kept[-1] >= min_cycle:
                kept.append(float(tk))
        out.append(np.array(kept))
    return out


def normalise_cycles(time: np.ndarray, values: np.ndarray, strikes: np.ndarray) -> np.ndarray:
    """Resample each cycle between consecutive strikes onto 0, 1, ..., 100 %.

    Args:
      time: (T) sample times [s], increasing.
      values: (T x n) signals.
      strikes: (C + 1) strike times bounding C cycles [s].

    Returns:
      (C x 101 x n) linearly interpolated values.

    >>> normalise_cycles(np.arange(5.), 2 * np.arange(5.)[:, None], np.array([0., 4.]))[0, 50]
    array([4.])
    """
    strikes = np.asarray(strikes, float)
    frac = np.linspace(0.0, 1.0, 101)
    ts = strikes[:-1, None] + frac[None, :] * np.diff(strikes)[:, None]
    i = np.clip(np.searchsorted(time, ts, side="right") - 1, 0, len(time) - 2)
    w = ((ts - time[i]) / (time[i + 1] - time[i]))[..., None]
    return values[i] * (1.0 - w) + values[i + 1] * w


def cycle_average(cycles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Mean and spread (population SD) over cycles: (C x 101 x n) -> 2 x (101 x n).

    >>> [a.ravel().tolist() for a in cycle_average(np.array([[[1.]], [[3.]]]))]
    [[2.0], [1.0]]
    """
    return cycles.mean(axis=0), cycles.std(axis=0)
