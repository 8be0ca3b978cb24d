"""The report's convergence figure: per seed, best so far, step size, covariance axis ratio
and the shrink of the coordinate stds over the generations, with each seed's verdict
(docs/optimiser.md, "Convergence diagnostics and verdicts")."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from gaitopt.report.load import RunResult
from gaitopt.runfolder import RunFolder

__all__ = ["seed_histories", "convergence_figure"]

PANELS = (("best_so_far", "best so far", "log"), ("sigma", "sigma", "log"),
          ("axis_ratio", "axis ratio", "log"), ("shrink", "std / initial std", "log"))


def _optimiser_folder(run: RunResult) -> Path:
    """The folder whose seeds/ the run's result came from (a staged run's last stage)."""
    last = run.summary.get("final_stage")
    return run.path / last if isinstance(last, str) and (run.path / last).is_dir() else run.path


def seed_histories(folder: Path) -> dict[int, dict[str, np.ndarray]]:
    """seeds/<k>/history.csv of a run folder as columns of numbers; diagnostics that a
    gaitopt before 0.2 did not record are absent (or -1: not recorded)."""
    out = {}
    seeds = Path(folder) / RunFolder.SEEDS
    for d in sorted(seeds.iterdir()) if seeds.is_dir() else []:
        f = d / "history.csv"
        if not (d.name.isdigit() and f.is_file()):
            continue
        with open(f, newline="") as fh:
            rows = list(csv.DictReader(fh))
        if rows:
            out[int(d.name)] = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    return out


def convergence_figure(runs: list[RunResult], path: Path) -> Path | None:
    """One row of panels per run with seed histories; None if no run has any."""
    found = [(r, seed_histories(_optimiser_folder(r))) for r in runs]
    found = [(r, h) for r, h in found if h]
    if not found:
        return None
    fig = Figure(figsize=(13, 2.8 * len(found)))
    axes = fig.subplots(len(found), len(PANELS), squeeze=False)
    for row, (run, hist) in zip(axes, found):
        seeds = run.summary.get("seeds", {}) if isinstance(run.summary.get("seeds"), dict) else {}
        for ax, (key, label, scale) in zip(row, PANELS):
            for k, h in hist.items():
                y = h.get(key)
                if y is None or not (y > 0).any():
                    continue
                verdict = seeds.get(str(k), {}).get("verdict", "")
                ax.plot(h["generation"], np.where(y > 0, y, np.nan), lw=1,
                        label=f"{k} {verdict}".strip())
            ax.set_yscale(scale)
            ax.set_xlabel("generation")
            ax.set_title(f"{run.label}: {label}", fontsize=9)
            ax.grid(alpha=0.3)
        row[0].legend(fontsize=6, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    return path
