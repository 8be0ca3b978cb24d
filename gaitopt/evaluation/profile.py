"""Gait Variable Scores, the Gait Profile Score and the Movement Analysis Profile.

Baker et al. 2009 (Gait Posture 30:265-269): the GVS of a kinematic variable is the RMS
over the normalised cycle of (subject - reference mean) [deg]; the GPS is the RMS of the
GVSs. Baker samples every 2 %; here the report's 101 points (every 1 %) are used. The
variables (`PELVIS` once, `JOINTS` per leg) are Baker's nine without foot progression,
which the packaged reference data and the model's variables lack.
``reference_gvs`` is the RMS GVS the reference subjects themselves would have if the
pointwise SD is their spread about the mean: sqrt(mean_p SD_p^2), since
E[mean_p e_p^2] = mean_p SD_p^2 for deviations e_p of SD_p (docs/evaluation.md).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from gaitopt.evaluation.config import EvaluationConfig
from gaitopt.evaluation.cycles import normalise_cycles
from gaitopt.evaluation.reference import ReferenceCurve
from gaitopt.evaluation.scoring import foot_strikes, json_number
from gaitopt.evaluation.variables import VARIABLES, extract_variables
from gaitopt.simulation.trajectory import Trajectory

__all__ = ["JOINTS", "PELVIS", "GaitProfile", "gait_profile", "gps", "gvs",
           "reference_gvs"]

PELVIS = ("pelvis_tilt", "pelvis_list", "pelvis_rotation")
"""Counted once, from the first reference leg's cycles (Baker: 15 GVSs, pelvis once)."""
JOINTS = ("hip_flexion", "hip_adduction", "hip_rotation", "knee_flexion", "ankle_dorsiflexion")
"""Counted per leg: the report's five scored kinematic variables."""


def gvs(sim: np.ndarray, ref_mean: np.ndarray) -> np.ndarray:
    """Gait Variable Score: RMS over the last (cycle) axis of sim - ref_mean.

    >>> float(gvs(np.array([1., -1., 3.]), np.zeros(3)))
    1.9148542155126762
    """
    d = np.asarray(sim, float) - np.asarray(ref_mean, float)
    return np.sqrt((d ** 2).mean(axis=-1))


def gps(scores: np.ndarray) -> float:
    """Gait Profile Score: RMS of the GVSs (Baker's definition, not their mean).

    >>> gps(np.array([3., 4.]))
    3.5355339059327378
    """
    s = np.asarray(scores, float)
    return float(np.sqrt((s ** 2).mean())) if s.size else math.nan


def reference_gvs(sd: np.ndarray) -> np.ndarray:
    """RMS GVS of the reference subjects about their own mean: sqrt(mean_p SD_p^2).

    >>> float(reference_gvs(np.array([3., 4.])))
    3.5355339059327378
    """
    return np.sqrt((np.asarray(sd, float) ** 2).mean(axis=-1))


@dataclasses.dataclass(frozen=True)
class GaitProfile:
    """GVS per (variable, leg), their reference band and the GPS (overall and per leg).

    Keys of ``gvs`` are "pelvis_tilt" (pelvis, once) or "knee_flexion_right" (per leg).
    """

    gvs: dict[str, float]
    band: dict[str, float]
    gps: float
    gps_band: float
    gps_leg: dict[str, float]
    legs: tuple[str, ...]
    notes: tuple[str, ...]

    def to_dict(self) -> dict[str, Any]:
        return {"gps_deg": json_number(self.gps), "gps_reference_deg": json_number(self.gps_band),
                "gps_leg_deg": {s: json_number(v) for s, v in self.gps_leg.items()},
                "gvs_deg": {k: json_number(v) for k, v in self.gvs.items()},
                "gvs_reference_deg": {k: json_number(v) for k, v in self.band.items()},
                "legs": list(self.legs), "variables": {"pelvis (once)": list(PELVIS),
                                                        "per leg": list(JOINTS)},
                "definition": "GVS = RMS over 101 points of (model - reference mean); GPS = RMS "
                "of the GVSs (Baker 2009); reference = sqrt(mean SD^2)",
                "notes": list(self.notes)}


def _leg_means(traj: Trajectory, side: str, config: EvaluationConfig) -> np.ndarray | None:
    """(101 x V) cycle average of one leg, or None with too few complete cycles."""
    strikes = foot_strikes(traj, side, config)[0]  # world 0
    if len(strikes) - 1 < config.needed_cycles:
        return None
    used = strikes[config.skip_cycles:config.needed_cycles + 1]
    return normalise_cycles(traj.time, extract_variables(traj, side=side)[0], used).mean(axis=0)


def gait_profile(traj: Trajectory, refs: dict[str, ReferenceCurve], *,
                 config: EvaluationConfig) -> GaitProfile:
    """GVSs and GPS of world 0, both legs where each has enough cycles.

    Each leg's own cycles (its heel strikes, the evaluation's skip/average counts) give
    its joint curves; the pelvis comes from the first leg of ``config.legs`` that has
    them (the left leg's pelvis list and rotation are mirrored, as in the evaluation).
    """
    means = {s: _leg_means(traj, s, config) for s in ("right", "left")}
    legs = tuple(s for s in ("right", "left") if means[s] is not None)
    notes = [f"{s} leg: fewer than {config.needed_cycles} complete cycles, left out"
             for s in ("right", "left") if means[s] is None]
    notes.append("foot progression (Baker's ninth variable) is not scored: no reference curve "
                 "is packaged and the model has no such variable")
    pelvis_leg = next((s for s in (*config.side_list, *legs) if s in legs), None)
    keys: list[tuple[str, str, str]] = []  # (key, variable, leg)
    if pelvis_leg:
        keys += [(v, v, pelvis_leg) for v in PELVIS]
    keys += [(f"{v}_{s}", v, s) for s in legs for v in JOINTS]
    scores, band = {}, {}
    for key, v, s in keys:
        if v not in refs:
            notes.append(f"{v}: no reference curve, left out")
            continue
        scores[key] = float(gvs(means[s][:, VARIABLES.index(v)], refs[v].mean))
        band[key] = float(reference_gvs(refs[v].sd))
    per_leg = {s: gps(np.array([scores[k] for k in scores if k in PELVIS or k.endswith(s)]))
               for s in legs}
    return GaitProfile(gvs=scores, band=band, gps=gps(np.array(list(scores.values()))),
                       gps_band=gps(np.array(list(band.values()))), gps_leg=per_leg, legs=legs,
                       notes=tuple(notes))
