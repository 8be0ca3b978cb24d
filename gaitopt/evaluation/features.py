"""Named gait features of the cycle average beside the reference curves' own.

Each feature is read the same way off the model's cycle average and the reference mean
(101 points, 0-100 % of the reference leg's cycle). Its deviation is
(model feature - reference feature) / reference SD *at the reference feature's location*:
the SD at the reference curve's peak for a peak, the SD averaged over the window for a
window mean, the mean of the SDs at the reference maximum and minimum for a range. A
timing has no SD in the data (pointwise SDs say nothing about when a peak falls), nor has
step width (one subject), so their deviation is None. Windows: docs/evaluation.md.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from gaitopt.evaluation.cycles import normalise_cycles
from gaitopt.evaluation.scoring import Evaluation, json_number
from gaitopt.evaluation.variables import FOOT

__all__ = ["STEP_WIDTH_REFERENCE", "Feature", "gait_features", "model_other_foot", "peak",
           "peak_feature", "reference_single_stance", "single_stance", "window_mean"]

STEP_WIDTH_REFERENCE = (0.088, "falisse2019_subject1_3d (one subject, 1.32 m/s; step width "
                               "from its file, gaitopt/data/reference/README.md; no SD)")


@dataclasses.dataclass(frozen=True)
class Feature:
    """One feature: model value, reference value and SD, deviation in reference SDs."""

    name: str
    label: str
    unit: str
    value: float
    reference: float
    reference_sd: float
    source: str
    note: str = ""

    @property
    def deviation_sd(self) -> float:
        if not (self.reference_sd > 0):
            return math.nan
        return (self.value - self.reference) / self.reference_sd

    def to_dict(self) -> dict[str, Any]:
        return {"label": self.label, "unit": self.unit, "value": json_number(self.value),
                "reference": json_number(self.reference),
                "reference_sd": json_number(self.reference_sd),
                "deviation_sd": json_number(self.deviation_sd), "source": self.source,
                "note": self.note}


def peak(curve: np.ndarray, lo: int, hi: int, *, kind: str = "max") -> tuple[float, int]:
    """(value, percent) of the maximum ("max") or minimum ("min") over lo..hi % inclusive.

    >>> peak(np.array([0., 3., 1., 5.]), 0, 2)
    (3.0, 1)
    """
    seg = np.asarray(curve, float)[lo:hi + 1]
    i = int(np.argmax(seg) if kind == "max" else np.argmin(seg))
    return float(seg[i]), lo + i


def window_mean(curve: np.ndarray, mask: np.ndarray) -> float:
    """Mean of a 101-point curve where ``mask`` holds (NaN for an empty window).

    >>> window_mean(np.arange(4.), np.array([False, True, True, False]))
    1.5
    """
    mask = np.asarray(mask, bool)
    return float(np.asarray(curve, float)[mask].mean()) if mask.any() else math.nan


def _pct(lo: int, hi: int) -> np.ndarray:
    return (np.arange(101) >= lo) & (np.arange(101) <= hi)


def single_stance(fz_other: np.ndarray, fz_own: np.ndarray, threshold: float) -> np.ndarray:
    """Mask of the 101 points where the own foot is loaded and the other is not [BW].

    >>> single_stance(np.array([1., 0., 0.]), np.array([1., 1., 0.]), 0.02).tolist()
    [False, True, False]
    """
    return (np.asarray(fz_own) >= threshold) & (np.asarray(fz_other) < threshold)


def reference_single_stance(grf_vertical: np.ndarray, threshold: float) -> np.ndarray:
    """Single stance of a symmetric reference gait from its one-leg vertical GRF.

    The other foot's curve is taken as this one shifted by 50 %: single stance is where
    this foot is loaded (>= ``threshold``) and the shifted curve is not, i.e. from
    (toe-off - 50) % to 50 %.
    """
    own = np.asarray(grf_vertical, float)
    other = own[(np.arange(own.size) + 50) % 100]  # 0 and 100 % are one phase
    return single_stance(other, own, threshold)


def _span(mask: np.ndarray) -> str:
    i = np.flatnonzero(mask)
    return f"{i.min()}-{i.max()} %" if i.size else "none"


def model_other_foot(ev: Evaluation, traj: Any) -> np.ndarray:
    """Cycle average of the other foot's vertical GRF on the first leg's cycles [BW]."""
    side, cfg = ev.legs[0], ev.config
    other = "left" if side == "right" else "right"
    strikes = np.array(ev.heel_strikes[side])[cfg.skip_cycles:cfg.needed_cycles + 1]
    fz = traj.grf[0, :, FOOT[other], 2:3] / traj.body_weight
    return normalise_cycles(traj.time, fz, strikes).mean(axis=0)[:, 0]


def _curve(ev: Evaluation, var: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, str]:
    r = ev.variables[var]
    return r.sim_mean, r.exp_mean, r.exp_sd, r.source


def peak_feature(name: str, label: str, unit: str, sim: np.ndarray, ref: np.ndarray,
                 sd: np.ndarray, source: str, lo: int, hi: int, *, kind: str = "max",
                 timing: bool = False) -> list[Feature]:
    """The peak of ``sim`` and of ``ref`` over lo..hi % (and its timing, if asked).

    The deviation uses ``sd`` at the reference's peak.
    """
    v, i = peak(sim, lo, hi, kind=kind)
    rv, ri = peak(ref, lo, hi, kind=kind)
    edge = " (at the window's edge: no peak inside it)" if i in (lo, hi) else ""
    out = [Feature(name, f"{label}, {lo}-{hi} %", unit, v, rv, float(sd[ri]), source,
                   f"model at {i} %, reference at {ri} %{edge}")]
    if timing:
        out.append(Feature(f"{name}_timing", f"{label}: timing", "% cycle", float(i),
                           float(ri), math.nan, source, "no SD of the timing in the data"))
    return out


def _peak_features(ev: Evaluation, var: str, name: str, label: str, lo: int, hi: int,
                   kind: str, *, timing: bool = False) -> list[Feature]:
    sim, ref, sd, src = _curve(ev, var)
    return peak_feature(name, label, ev.variables[var].unit, sim, ref, sd, src, lo, hi,
                        kind=kind, timing=timing)


def gait_features(ev: Evaluation, traj: Any, *, step_width: float = math.nan,
                  step_width_note: str = "") -> list[Feature]:
    """The named features of one scored evaluation (``ev.ok``) and its trajectory (K = 1)."""
    cfg = ev.config
    out = _peak_features(ev, "knee_flexion", "knee_loading_peak",
                         "Loading-response knee flexion peak", 0, 20, "max", timing=True)
    sim, ref, sd, src = _curve(ev, "knee_flexion")
    out.append(Feature("knee_midstance_mean", "Mean knee flexion, 25-45 %", "deg",
                       window_mean(sim, _pct(25, 45)), window_mean(ref, _pct(25, 45)),
                       window_mean(sd, _pct(25, 45)), src))
    out += _peak_features(ev, "knee_flexion", "knee_swing_peak", "Peak swing knee flexion",
                          50, 100, "max")
    grf_sim, grf_ref = ev.variables["grf_vertical"].sim_mean, ev.variables["grf_vertical"].exp_mean
    ss_model = single_stance(model_other_foot(ev, traj), grf_sim, cfg.threshold_bw)
    ss_ref = reference_single_stance(grf_ref, cfg.threshold_bw)
    sim, ref, sd, src = _curve(ev, "pelvis_list")
    out.append(Feature(
        "pelvis_obliquity_single_stance", "Mean pelvic obliquity in single stance", "deg",
        window_mean(sim, ss_model), window_mean(ref, ss_ref), window_mean(sd, ss_ref), src,
        f"+ = stance-side (reference-leg) pelvis up, the swing side drops (typical); - = the "
        f"stance side drops (Trendelenburg); single stance: model {_span(ss_model)} (other foot "
        f"< {100 * cfg.threshold_bw:g} % BW), reference {_span(ss_ref)} (its GRF shifted 50 %)"))
    sim, ref, sd, src = _curve(ev, "hip_adduction_moment")
    out.append(Feature(
        "hip_adduction_moment_single_stance", "Mean hip adduction moment in single stance",
        "Nm/kg", window_mean(sim, ss_model), window_mean(ref, ss_ref), window_mean(sd, ss_ref),
        src, "internal moment, - = abductor; a smaller abductor moment than the reference's "
        "with the stance side dropping is compensated Trendelenburg (the load carried close to the "
        "stance hip); the single stance of the obliquity's row"))
    out.append(Feature("step_width", "Step width (heel to heel at heel strike, across the "
                       "direction of walking)", "m", step_width, STEP_WIDTH_REFERENCE[0],
                       math.nan, STEP_WIDTH_REFERENCE[1], step_width_note))
    sim, ref, sd, src = _curve(ev, "pelvis_tilt")
    out.append(Feature("pelvis_tilt_range", "Pelvic tilt range (max - min)", "deg",
                       float(np.ptp(sim)), float(np.ptp(ref)),
                       0.5 * float(sd[np.argmax(ref)] + sd[np.argmin(ref)]), src,
                       "SD: mean of the reference SDs at its maximum and minimum"))
    out += _peak_features(ev, "grf_ap", "grf_braking_peak", "Peak braking AP GRF", 0, 30, "min")
    out += _peak_features(ev, "grf_ap", "grf_propulsive_peak", "Peak propulsive AP GRF", 30, 70,
                          "max")
    out += _peak_features(ev, "ankle_power", "ankle_pushoff_power",
                          "Peak ankle push-off power", 30, 70, "max")
    return out
