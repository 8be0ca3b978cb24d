"""Reference data over the SSP: Winter (1991) sagittal angles and GRF, Perry (1992) EMG timing.

The right leg is the stance leg. SSP percent ``p`` (0 at opposite toe-off, 100 at opposite heel
strike) maps to gait-cycle percent ``c = start + p (end - start) / 100`` of the right leg; the left
(swing) leg uses the right-leg curve at ``c + 50`` (the reference data are one leg's cycle).
"""

from __future__ import annotations

import csv
import importlib.resources

import numpy as np

from gaitopt.errors import DataError

__all__ = ["load_reference", "ssp_reference", "emg_on_off", "mse_percent", "MSE_KINDS", "EMG_MAP"]

# model muscle group -> Perry (1992) on/off channels (union when several)
EMG_MAP = {
    "iliopsoas": ("emg_iliacus",),
    "rectus_femoris": ("emg_rectus_femoris",),
    "glutei": ("emg_gluteus_maximus_upper", "emg_gluteus_maximus_lower"),
    "hamstrings": ("emg_semimembranosus", "emg_semitendinosus", "emg_biceps_femoris_long"),
    "vasti": ("emg_vastus_lateralis", "emg_vastus_medialis", "emg_vastus_intermedius"),
    "gastrocnemius": ("emg_gastrocnemius",),
    "tibialis_anterior": ("emg_tibialis_anterior",),
    "soleus": ("emg_soleus",),
}


def load_reference(name: str) -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Read a packaged long-format CSV: variable -> (percent, mean, sd), each (101)."""
    path = importlib.resources.files("gaitopt") / "data" / "reference" / name
    try:
        rows = list(csv.DictReader(path.open()))
    except OSError as exc:
        raise DataError(f"{name}: cannot read reference data: {exc}; reinstall gaitopt") from exc
    out: dict[str, list] = {}
    for r in rows:
        out.setdefault(r["variable"], []).append(
            (float(r["percent"]), float(r["mean"]), float(r["sd"] or "nan")))
    return {k: tuple(np.array(c) for c in zip(*sorted(v), strict=True)) for k, v in out.items()}


def _at(curve: tuple, cycle_percent: np.ndarray) -> np.ndarray:
    pct, mean = curve[0], curve[1]
    return np.interp(np.mod(cycle_percent, 100.0), pct, mean)


def ssp_reference(s: np.ndarray, *, start: float, end: float) -> dict[str, np.ndarray]:
    """Winter curves at normalised SSP times s (N): angles [deg] per joint, GRF [BW].

    Keys: ``hip_r, knee_r, ankle_r, hip_l, knee_l, ankle_l, grf_ap, grf_vertical``.
    """
    w = load_reference("winter1991_biomac_2d.csv")
    c = start + np.asarray(s) * (end - start)
    out = {}
    for side, shift in (("r", 0.0), ("l", 50.0)):
        for j, var in (("hip", "hip_flexion"), ("knee", "knee_flexion"),
                       ("ankle", "ankle_dorsiflexion")):
            out[f"{j}_{side}"] = _at(w[var], c + shift)
    out["grf_ap"] = _at(w["grf_ap"], c)
    out["grf_vertical"] = _at(w["grf_vertical"], c)
    return out


def emg_on_off(s: np.ndarray, group: str, *, side: str, start: float,
               end: float) -> np.ndarray:
    """Perry on/off (N, bool) of a muscle group at SSP times s for the ``r`` or ``l`` leg."""
    p = load_reference("perry1992_emg_onoff.csv")
    c = start + np.asarray(s) * (end - start) + (50.0 if side == "l" else 0.0)
    on = np.zeros(len(c), dtype=bool)
    for ch in EMG_MAP[group]:
        on |= _at(p[ch], np.round(c)) > 0.5
    return on


MSE_KINDS = ("relative", "range")


def mse_percent(pred: np.ndarray, ref: np.ndarray, kind: str = "relative") -> float:
    """Mean squared error in percent of the reference over the SSP nodes.

    ``relative``: ``100 sum((p - r)^2) / sum(r^2)`` (error energy over signal energy);
    ``range``: ``100 mean((p - r)^2) / (max r - min r)^2``.

    >>> round(mse_percent(np.array([0.0, 1.1]), np.array([0.0, 1.0]), "range"), 3)
    0.5
    >>> round(mse_percent(np.array([1.0, 2.2]), np.array([1.0, 2.0])), 3)
    0.8
    """
    err = np.asarray(pred) - np.asarray(ref)
    if kind == "range":
        span = float(np.ptp(ref))
        return float(100.0 * np.mean(err**2) / max(span, 1e-12) ** 2)
    return float(100.0 * np.sum(err**2) / max(float(np.sum(np.asarray(ref) ** 2)), 1e-12))
