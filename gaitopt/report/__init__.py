"""`gaitopt report`: tables, figures, an index page and a video from result folders.

`report` scores every run (a `gaitopt run` folder, or each run of a `gaitopt sweep`
folder) with `gaitopt.evaluation.evaluate` and writes into ``out_dir``: metrics.csv,
metrics.md and metrics.json; waveform figures per category; bar charts of r and RMSE/SD
per variable and per category; activations against EMG; the clinical view (GPS/GVS and
the Movement Analysis Profile, named gait features, the stance knee's moment by source:
`gaitopt.report.clinical`); sweep tables (and, for a
`gaitopt sweep weights` folder, the study's comparison figures); index.md and
index.html; and a video of the best gait (or a note saying why it was skipped).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

from gaitopt.evaluation import EvaluationConfig
from gaitopt.report import figures
from gaitopt.report.clinical import Clinical, clinical, clinical_tables, table_md
from gaitopt.report.clinical_figures import knee_figure, map_figure
from gaitopt.report.convergence import convergence_figure
from gaitopt.report.index import write_index
from gaitopt.report.load import RunResult, Sweep, load_results
from gaitopt.report.sweep_figures import sweep_figures
from gaitopt.report.tables import (
    metric_rows,
    sweep_rows,
    write_metrics_csv,
    write_metrics_md,
    write_rows,
)
from gaitopt.report.video import FPS, HEIGHT, WIDTH, Media, media_figures, render_gait
from gaitopt.runfolder import RunFolder

__all__ = ["MAX_OVERLAID", "headline", "report"]

MAX_OVERLAID = 4
"""Waveform and bar figures show at most this many results (the best by overall r)."""


def _rank(run: RunResult) -> tuple[int, float, float]:
    ev = run.evaluation
    r = ev.overall_r if math.isfinite(ev.overall_r) else -math.inf
    fit = run.summary.get("fitness")
    fit = float(fit) if isinstance(fit, int | float) and math.isfinite(fit) else math.inf
    return (0 if ev.ok else 1, -r, fit)


def headline(run: RunResult, clin: Clinical | None = None) -> dict[str, Any]:
    """The numbers a reader looks for first, JSON-ready (with the clinical view's, if given)."""
    d = run.evaluation.to_dict(curves=False)
    extra = clin.headline() if clin else {"gps_deg": None, "gvs_deg": None, "features": None,
                                          "knee_moment_mean_0_50": None}
    return {"label": run.label, "path": str(run.path), "ok": d["ok"], "message": d["message"],
            "overall_r": d["overall"]["r"], "overall_rmse_sd": d["overall"]["rmse_sd"],
            "categories": {c: {"r": v["r"], "rmse_sd": v["rmse_sd"]}
                           for c, v in d["categories"].items() if v["scored"]},
            "speed_m_s": d["speed_m_s"], "complete_cycles": d["cycles"]["complete"],
            "emg_mean_r": d["emg"]["mean_r"], "fitness": run.summary.get("fitness"),
            "fell": run.summary.get("fell"), "missing": d["missing"], **extra}


def _clinical_figures(shown: list[RunResult], clin: dict[str, Clinical | None], out: Path
                      ) -> list[tuple[str, Path]]:
    have = [r for r in shown if clin[r.label] is not None]
    if not have:
        return []
    made = [("Movement Analysis Profile (GVS per variable, GPS)",
             map_figure(have, [clin[r.label] for r in have], out / "map.png"))]
    knee = [r for r in have if clin[r.label].knee is not None]
    if knee:  # the best shown run with a model
        made.append((f"{knee[0].label}: stance knee moment by source, 0-50 %",
                     knee_figure(knee[0], clin[knee[0].label], out / "knee_moment.png")))
    return made


def _figures(shown: list[RunResult], out: Path) -> list[tuple[str, Path]]:
    made = []
    for cat in ("kinematics", "grf", "moments", "powers", "pelvis"):
        made.append((figures.TITLES[cat], figures.waveform_figure(
            shown, cat, out / f"waveforms_{cat}.png")))
    made.append(("Pearson r per variable", figures.variable_bars(shown, "r", out / "bars_r.png")))
    made.append(("RMSE/SD per variable", figures.variable_bars(
        shown, "rmse_sd", out / "bars_rmse_sd.png")))
    made.append(("Per category and overall", figures.category_bars(
        shown, out / "bars_categories.png")))
    made.append(("Muscle activation vs EMG", figures.emg_figure(shown, out / "emg_waveforms.png")))
    made.append(("Muscle activation: r and on/off agreement", figures.emg_bars(
        shown, out / "emg_bars.png")))
    conv = convergence_figure(shown, out / "convergence.png")
    if conv is not None:  # runs with per-seed histories (not simulate --out folders)
        made.append(("Convergence per seed (verdicts in the legend)", conv))
    return made


def _video(best: RunResult, out: Path, *, fps: int, size: tuple[int, int]) -> Media:
    ev = best.evaluation
    side = ev.legs[0]
    strikes = ev.heel_strikes[side]
    cfg = ev.config
    cycle = None
    if ev.ok:
        start, end = strikes[cfg.skip_cycles], strikes[cfg.needed_cycles]
        cycle = (strikes[cfg.skip_cycles], strikes[cfg.skip_cycles + 1])  # the filmstrip's
    else:
        start, end = float(best.trajectory.time[0]), float(best.trajectory.time[-1])
    return render_gait(best.model_path, RunFolder(best.path).trajectory_file, out, start=start,
                       end=end, cycle=cycle, fps=fps, width=size[0], height=size[1])


def _sweep_tables(sweeps: list[Sweep], out: Path) -> list[Path]:
    files = []
    for sw in sweeps:
        csv_path, md_path = out / f"sweep_{sw.label}.csv", out / f"sweep_{sw.label}.md"
        write_rows(sweep_rows(sw), csv_path, md_path)
        files += [csv_path, md_path]
    return files


def report(results: list[Path], *, out_dir: Path, log: Callable[[str], None] = lambda s: None,
           config: EvaluationConfig | None = None, video: bool = True, fps: int = FPS,
           video_size: tuple[int, int] = (WIDTH, HEIGHT)
           ) -> dict[str, Any]:
    """Score result folders and write the report.

    Args:
      results: run folders and/or sweep folders.
      out_dir: folder for the report (created).
      log: receives one line per step (progress, notes).
      config: evaluation settings for every result; default: each folder's
        scenario.yaml ``evaluation:`` section.
      video: render the best gait.
      fps: video frame rate.
      video_size: video (width, height) [px].

    Returns:
      {"results": headline per run, "best": label, "files": [paths], "notes": [lines]}.

    Raises:
      DataError: a folder that is not a result, or unreadable result files.
    """
    runs, sweeps = load_results(list(results), config=config)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for run in runs:
        ev = run.evaluation
        log(f"{run.label}: " + (f"overall r {ev.overall_r:.2f}, RMSE/SD {ev.overall_rmse_sd:.2f}, "
                                f"speed {ev.speed:.2f} m/s" if ev.ok else ev.message))
    ranked = sorted(runs, key=_rank)
    shown = [r for r in runs if r.evaluation.ok]
    if len(shown) > MAX_OVERLAID:
        shown = [r for r in ranked if r.evaluation.ok][:MAX_OVERLAID]
    notes: list[str] = []
    clin = {r.label: clinical(r) for r in runs}
    notes += sorted({n for c in clin.values() if c for n in c.notes})
    clin_shown = [r for r in shown if clin[r.label] is not None]
    clin_tables = clinical_tables(clin_shown, [clin[r.label] for r in clin_shown])
    clin_md = ["## Clinical view", "", *[x for t in clin_tables for x in table_md(t)]]
    rows = metric_rows(runs)
    tables = [out / "metrics.csv", out / "metrics.md", out / "metrics.json"]
    write_metrics_csv(rows, tables[0])
    write_metrics_md(rows, runs, tables[1])
    if clin_tables:
        with open(tables[1], "a", encoding="utf-8") as f:
            f.write("\n" + "\n".join(clin_md))
    full = {r.label: r.evaluation.to_dict() | {"clinical": clin[r.label].to_dict()
                                               if clin[r.label] else None} for r in runs}
    tables[2].write_text(json.dumps(full, indent=1, allow_nan=False), encoding="utf-8")
    tables += _sweep_tables(sweeps, out)
    figs: list[tuple[str, Path]] = []
    if shown:
        if len(shown) < len([r for r in runs if r.evaluation.ok]):
            notes.append(f"figures show the {len(shown)} best results by overall r; "
                         "metrics.csv has all")
        figs = _figures(shown, out) + _clinical_figures(shown, clin, out)
    else:
        notes.append("no result has enough gait cycles: waveform, bar and EMG figures skipped")
    sweep_figs, sweep_notes = sweep_figures(sweeps, out, stills=video)  # Figs. 1-4, B2-B6
    figs += sweep_figs
    notes += sweep_notes
    if video:
        media = _video(ranked[0], out, fps=fps, size=video_size)
        notes.append(media.note)
        figs = media_figures(media, ranked[0].label, figs)
    else:
        notes.append("video skipped: disabled")
    for n in notes:
        log(n)
    files = [*tables, *(p for _, p in figs)]
    files += write_index(runs, figures=figs, tables=tables, notes=notes, out_dir=out,
                         sections=clin_tables)
    log(f"report: {len(files)} files in {out}")
    return {"results": [headline(r, clin[r.label]) for r in runs], "best": ranked[0].label,
            "files": [str(p) for p in files], "notes": notes, "out_dir": str(out)}
