"""The clinician's view of a scored run: GPS/GVS, named gait features, the knee's moment.

`clinical` computes it for one `RunResult` (the knee decomposition and step width need
the run's model.xml; without one they are left out with a note); `clinical_tables` turns
it into (caption, header, rows, note) tables for metrics.md and the index pages.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import numpy as np

from gaitopt.errors import GaitoptError
from gaitopt.evaluation import references
from gaitopt.evaluation.features import Feature, gait_features
from gaitopt.evaluation.knee import LOADS, KneeMoments, knee_moments, source_names, step_width
from gaitopt.evaluation.profile import JOINTS, PELVIS, GaitProfile, gait_profile
from gaitopt.evaluation.scoring import foot_strikes
from gaitopt.report.load import RunResult
from gaitopt.report.tables import fmt_cell

__all__ = ["Clinical", "Table", "clinical", "clinical_tables", "run_model", "table_md"]

Table = tuple[str, list[str], list[list[str]], str]
"""(caption, header, rows, note under the table)."""


@dataclasses.dataclass(frozen=True)
class Clinical:
    """GPS/GVS, features and knee moment parts of one run (None where not computed)."""

    profile: GaitProfile | None
    features: list[Feature]
    knee: KneeMoments | None
    notes: tuple[str, ...]

    def to_dict(self, *, curves: bool = True) -> dict[str, Any]:
        return {"gait_profile": self.profile.to_dict() if self.profile else None,
                "features": {f.name: f.to_dict() for f in self.features},
                "knee_moment": self.knee.to_dict(curves=curves) if self.knee else None,
                "notes": list(self.notes)}

    def headline(self) -> dict[str, Any]:
        """GPS, GVSs, features (value, reference, deviation) and knee means, JSON-ready."""
        d = self.to_dict(curves=False)
        p = d["gait_profile"] or {}
        return {"gps_deg": p.get("gps_deg"), "gvs_deg": p.get("gvs_deg"),
                "features": {k: {x: f[x] for x in ("value", "reference", "deviation_sd", "unit")}
                             for k, f in d["features"].items()},
                "knee_moment_mean_0_50": d["knee_moment"]["mean"] if d["knee_moment"] else None}


def run_model(run: RunResult) -> tuple[Any, str]:
    """The run's compiled model, or None and why not."""
    if run.model_path is None:
        return None, "no model.xml in the run folder"
    from gaitopt.model import load_model
    try:
        model = load_model(run.model_path)
    except GaitoptError as e:
        return None, f"model.xml unusable ({e})"
    tr = run.trajectory
    if model.dof_names != tr.dof_names or model.muscle_names != tr.muscle_names:
        return None, "model.xml names differ from the trajectory's"
    return model, ""


def clinical(run: RunResult) -> Clinical | None:
    """The clinical view of a scored run; None when the run is not scored."""
    ev, tr = run.evaluation, run.trajectory
    if not ev.ok:
        return None
    cfg = ev.config
    profile = gait_profile(tr, references(cfg), config=cfg)
    model, why = run_model(run)
    side = ev.legs[0]
    used = np.array(ev.heel_strikes[side])[cfg.skip_cycles:cfg.needed_cycles + 1]
    notes = [] if model else [f"knee moment parts and step width skipped: {why}"]
    width = math.nan
    knee = None
    if model is not None:
        strikes = {s: foot_strikes(tr, s, cfg)[0] for s in ("right", "left")}
        width = step_width(model, tr, strikes, (float(used[0]), float(used[-1])))
        knee = knee_moments(model, tr, used, side=side)
    feats = gait_features(ev, tr, step_width=width, step_width_note="" if model else why)
    return Clinical(profile=profile, features=feats, knee=knee, notes=tuple(notes))


def _profile_table(runs: list[RunResult], cl: list[Clinical]) -> Table:
    first = cl[0].profile
    keys = list(first.gvs)
    head = ["variable", "leg", *[f"{r.label} GVS [deg]" for r in runs],
            "reference subjects' RMS GVS [deg]"]
    rows = []
    for k in keys:
        var, leg = (k, "pelvis (once)") if k in PELVIS else tuple(k.rsplit("_", 1))
        rows.append([var, leg, *[fmt_cell(c.profile.gvs.get(k, math.nan), 1) for c in cl],
                     fmt_cell(first.band[k], 1)])
    rows.append(["**GPS**", "all", *[f"**{fmt_cell(c.profile.gps, 1)}**" for c in cl],
                 fmt_cell(first.gps_band, 1)])
    for leg in first.legs:
        rows.append([f"GPS {leg}", f"pelvis + {leg}",
                     *[fmt_cell(c.profile.gps_leg.get(leg, math.nan), 1) for c in cl], "-"])
    note = (f"GVS = RMS over the 101 points of the cycle of (model - reference mean); GPS = RMS "
            f"of the {len(keys)} GVSs (Baker et al. 2009): pelvis {', '.join(PELVIS)} once, "
            f"{', '.join(JOINTS)} per leg. Reference subjects' RMS GVS = sqrt(mean SD^2), what "
            "the reference subjects score against their own mean. " + " ".join(first.notes))
    return "Gait Profile Score and Gait Variable Scores", head, rows, note


def _feature_table(run: RunResult, c: Clinical) -> Table:
    head = ["feature", "unit", "model", "reference", "reference SD", "deviation [SD]",
            "reference source", "note"]
    digits = {"BW": 3, "m": 3, "W/kg": 2, "Nm/kg": 2}
    rows = [[f.label, f.unit, fmt_cell(f.value, digits.get(f.unit, 1)),
             fmt_cell(f.reference, digits.get(f.unit, 1)) if math.isfinite(f.reference) else "n/a",
             fmt_cell(f.reference_sd, digits.get(f.unit, 1)), fmt_cell(f.deviation_sd, 1),
             f.source, f.note] for f in c.features]
    note = ("Deviation = (model - reference) / reference SD at the reference feature's location "
            "(its peak, or averaged over the window). Cycle of the reference leg "
            f"({run.evaluation.legs[0]}): 0 % = heel strike.")
    return f"{run.label}: gait features beside the reference", head, rows, note


def _knee_table(run: RunResult, c: Clinical) -> Table:
    k = c.knee
    means = k.means()
    ref = run.evaluation.variables["knee_flexion_moment"]
    ref_mean = float(np.nanmean(ref.exp_mean[:k.upto + 1]))
    rows = [["source", n.removeprefix("muscle:"), fmt_cell(means[n], 3)]
            for n in source_names(means)]
    rows += [["load", n, fmt_cell(means[n], 3)] for n in LOADS]
    rows += [["**net**", "internal knee moment (sum of either group)",
              f"**{fmt_cell(means['net'], 3)}**"],
             ["check", "the report's knee_flexion_moment (recorded channel)",
              fmt_cell(means["recorded"], 3)],
             ["reference", f"knee_flexion_moment mean ({ref.source})", fmt_cell(ref_mean, 3)]]
    note = (f"Means over 0-{k.upto} % of the {k.side} knee's cycle average, Nm/kg, internal "
            "moment, flexion positive; a source is a muscle's force times its knee moment arm, "
            "or the joint-limit spring; a load is the internal moment gravity, the "
            "ground contact or the segments' inertia demand (the knee row of the equation of "
            "motion). Largest per-sample mismatch of the sums: sources "
            f"{k.residual_sources:.1e}, loads {k.residual_loads:.1e} Nm/kg.")
    head = ["group", "part", "mean [Nm/kg]"]
    return f"{run.label}: stance knee moment by source, 0-{k.upto} %", head, rows, note


def clinical_tables(runs: list[RunResult], cl: list[Clinical]) -> list[Table]:
    """The GPS table across runs, then each run's features and knee table."""
    if not runs:
        return []
    out = [_profile_table(runs, cl)]
    for run, c in zip(runs, cl, strict=True):
        out.append(_feature_table(run, c))
        if c.knee is not None:
            out.append(_knee_table(run, c))
    return out


def table_md(t: Table) -> list[str]:
    """Markdown lines of one table with its caption and note."""
    caption, head, rows, note = t
    lines = [f"### {caption}", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return [*lines, "", note, ""]
