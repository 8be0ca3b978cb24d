"""The study's comparison figures for a `gaitopt sweep weights` folder.

Read from the sweep folder's files only (sweep.csv: ``run_id``, ``kind``, ``form``;
selection.json: the best weighting per form, the overall best and ExpTrack):

- Fig. 1, B2, B3: the single criteria: r and RMSE/SD per category and overall, and
  per variable.
- Fig. 2, B5, B6: the same for the best weighting of each objective form (the base
  criterion alone first).
- the overall r over the weight grid of each CoT-based form (a heat map each).
- Fig. 3, 4: waveforms of the overall best objective (the selection's best, ExpTrack
  apart) against ExpTrack, and their r and RMSE/SD per category and overall; above them,
  one gait cycle of each as a filmstrip (side view, muscles coloured by activation), and
  a video of the two side by side (``sweep_<name>_best_vs_exptrack.mp4``).

Runs without a score (too few gait cycles) are left out, with a note.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

from gaitopt.report import figures
from gaitopt.report.heatmap import weight_heatmaps
from gaitopt.report.load import RunResult, Sweep
from gaitopt.report.stills import cycle_of, stacked_filmstrips
from gaitopt.report.video import render_pair
from gaitopt.runfolder import RunFolder

__all__ = ["sweep_figures", "is_weight_sweep"]

PAIR_CYCLES = 3  # gait cycles in the side-by-side video
MSG_NOT_SCORED = "{sweep}: {what}: no scored run (too few gait cycles); figure skipped"
MSG_LEFT_OUT = "{sweep}: {what}: left out unscored runs {ids}"


def is_weight_sweep(sweep: Sweep) -> bool:
    """A sweep written by `gaitopt sweep weights` (its table has kind and form columns)."""
    return bool(sweep.table) and {"kind", "form"} <= set(sweep.table[0])


def _named(run: RunResult) -> RunResult:
    return dataclasses.replace(run, label=run.path.name)


def _scored(runs: list[RunResult], what: str, sweep: str, notes: list[str]) -> list[RunResult]:
    ok = [r for r in runs if r.evaluation.ok]
    if len(ok) < len(runs):
        ids = ", ".join(r.label for r in runs if not r.evaluation.ok)
        notes.append(MSG_LEFT_OUT.format(sweep=sweep, what=what, ids=ids) if ok
                     else MSG_NOT_SCORED.format(sweep=sweep, what=what))
    return ok


def _comparison(runs: list[RunResult], stem: Path, fig: tuple[str, str, str], what: str
                ) -> list[tuple[str, Path]]:
    return [(f"{fig[0]}: {what}, r and RMSE/SD per category and overall",
             figures.category_bars(runs, stem.with_name(stem.name + "_overall.png"))),
            (f"{fig[1]}: {what}, Pearson r per variable",
             figures.variable_bars(runs, "r", stem.with_name(stem.name + "_r.png"))),
            (f"{fig[2]}: {what}, RMSE/SD per variable",
             figures.variable_bars(runs, "rmse_sd", stem.with_name(stem.name + "_rmse_sd.png")))]


def _one(sweep: Sweep, out: Path, notes: list[str], stills: bool
         ) -> list[tuple[str, Path]]:
    by_id = {r.path.name: _named(r) for r in sweep.runs}
    rows = [r for r in sweep.table if r["run_id"] in by_id]
    sel_file = sweep.path / "selection.json"
    sel = json.loads(sel_file.read_text()) if sel_file.is_file() else {}
    made: list[tuple[str, Path]] = []
    stem = out / f"sweep_{sweep.label}"
    single = _scored([by_id[r["run_id"]] for r in rows if r["kind"] == "single"],
                     "single criteria", sweep.label, notes)
    if single:
        made += _comparison(single, stem.with_name(stem.name + "_single"),
                            ("Fig. 1", "Fig. B2", "Fig. B3"), "single criteria")
    kind = {r["run_id"]: r["kind"] for r in rows}
    best = [p["run_id"] for p in sel.get("best_per_form", {}).values()
            if p["run_id"] in by_id and kind.get(p["run_id"]) == "combination"]
    base = [r["run_id"] for r in rows if r["kind"] == "single"][:1]  # e.g. CoT alone
    forms = _scored([by_id[i] for i in base + best], "best weighting per form", sweep.label,
                    notes) if best else []
    if forms:
        made += _comparison(forms, stem.with_name(stem.name + "_forms"),
                            ("Fig. 2", "Fig. B5", "Fig. B6"), "best weighting per form")
    heat = weight_heatmaps(rows, stem.with_name(stem.name + "_weights_r.png"))
    if heat is not None:
        made.append(("Overall r over the weight grid of each CoT-based form", heat))
    pair = [(sel.get(k) or {}).get("run_id") for k in ("best", "exptrack")]
    if all(p in by_id for p in pair):
        shown = _scored([by_id[p] for p in pair], "best vs ExpTrack", sweep.label, notes)
        if len(shown) == 2:
            for cat in shown[0].evaluation.config.scored_categories:
                path = stem.with_name(f"{stem.name}_best_vs_exptrack_{cat}.png")
                made.append((f"Fig. 3: {figures.TITLES[cat]}, best objective vs ExpTrack",
                             figures.waveform_figure(shown, cat, path)))
            made.append(("Fig. 4: best objective vs ExpTrack, r and RMSE/SD",
                         figures.category_bars(shown, stem.with_name(
                             stem.name + "_best_vs_exptrack_overall.png"))))
            if stills:
                path, why = stacked_filmstrips(
                    [(f"best objective: {shown[0].label}", shown[0]),
                     (f"ExpTrack: {shown[1].label}", shown[1])],
                    stem.with_name(stem.name + "_best_vs_exptrack_stills.png"))
                if path is not None:
                    made.append(("One gait cycle: best objective (top) vs ExpTrack "
                                    "(bottom), muscles coloured by activation", path))
                    made += _pair_video(shown, stem, sweep.label, notes)
                else:  # no OpenGL: no video either
                    notes.append(f"{sweep.label}: {why}")
    return made


def _pair_video(shown: list[RunResult], stem: Path, label: str, notes: list[str]
                ) -> list[tuple[str, Path]]:
    """The best objective's gait beside ExpTrack's, from a right heel strike each, over
    PAIR_CYCLES of the shorter cycle."""
    starts = [cycle_of(r) for r in shown]
    seconds = PAIR_CYCLES * min(t1 - t0 for t0, t1 in starts)
    path, note = render_pair(
        *[(r.model_path, RunFolder(r.path).trajectory_file, t0) for r, (t0, _) in
          zip(shown, starts)], (f"best objective: {shown[0].label}", f"ExpTrack: "
                                f"{shown[1].label}"),
        stem.with_name(stem.name + "_best_vs_exptrack.mp4"), seconds=seconds,
        leg=shown[0].evaluation.legs[0])
    notes.append(f"{label}: {note}")
    return [("Video: best objective (left) beside ExpTrack (right), side views, real time",
             path)] if path is not None else []


def sweep_figures(sweeps: list[Sweep], out: Path, *, stills: bool = True
                  ) -> tuple[list[tuple[str, Path]], list[str]]:
    """Figures of every weight sweep among ``sweeps``: ([(title, path)], notes).

    ``stills``: also render one gait cycle of the best run and of ExpTrack, and the two
    gaits side by side in a video (needs OpenGL).
    """
    made: list[tuple[str, Path]] = []
    notes: list[str] = []
    for sw in sweeps:
        if is_weight_sweep(sw):
            made += _one(sw, out, notes, stills)
    return made, notes
