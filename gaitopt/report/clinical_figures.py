"""Figures of the clinical view: the Movement Analysis Profile and the knee's moment parts."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from gaitopt.evaluation.knee import LOADS, source_names
from gaitopt.evaluation.profile import PELVIS
from gaitopt.report.clinical import Clinical
from gaitopt.report.load import RunResult

__all__ = ["knee_figure", "map_figure"]

BAND = "0.8"  # grey of the reference band


def _label(key: str) -> str:
    """Axis label of a GVS key.

    >>> _label('knee_flexion_right'), _label('pelvis_list')
    ('knee flexion R', 'pelvis list')
    """
    if key in PELVIS:
        return key.replace("_", " ")
    var, leg = key.rsplit("_", 1)
    return f"{var.replace('_', ' ')} {leg[0].upper()}"


def map_figure(runs: list[RunResult], cl: list[Clinical], path: Path) -> Path:
    """Bars of each GVS and the GPS per run, behind them the reference subjects' RMS GVS."""
    first = cl[0].profile
    keys = list(first.gvs)
    labels = [*map(_label, keys), "GPS"]
    band = np.array([first.band[k] for k in keys] + [first.gps_band])
    x = np.arange(len(labels))
    fig = Figure(figsize=(max(8.0, 0.55 * len(labels) + 2), 4.4), layout="constrained")
    ax = fig.subplots()
    ax.bar(x, band, 0.9, color=BAND, zorder=1, label="reference subjects' RMS GVS, sqrt(mean SD²)")
    width = 0.7 / len(runs)
    for i, (run, c) in enumerate(zip(runs, cl, strict=True)):
        vals = np.array([c.profile.gvs.get(k, np.nan) for k in keys] + [c.profile.gps])
        ax.bar(x - 0.35 + width * (i + 0.5), np.nan_to_num(vals), width, color=f"C{i}",
               label=run.label, zorder=2)
    ax.axvline(len(keys) - 0.5, color="0.4", lw=0.8, ls=":")
    ax.set_xticks(x, labels, rotation=40, ha="right", fontsize=8)
    ax.set_ylabel("GVS / GPS [deg]")
    ax.grid(axis="y", color="0.9", zorder=0)
    ax.legend(fontsize=8, loc="upper left")
    fig.suptitle("Movement Analysis Profile: RMS deviation from the reference mean per variable "
                 "(Baker et al. 2009)")
    fig.savefig(path, dpi=110)
    return path


def knee_figure(run: RunResult, c: Clinical, path: Path) -> Path:
    """The knee moment's sources (muscles, limit spring) and loads over 0-50 % of the cycle."""
    k = c.knee
    pct = np.arange(k.upto + 1)
    ref = run.evaluation.variables["knee_flexion_moment"]
    fig = Figure(figsize=(11, 5.4), layout="constrained")
    axes = fig.subplots(1, 2, sharey=True)
    groups = (("sources: muscles (force x moment arm) and passive", source_names(k.curves)),
              ("loads: what gravity, ground contact and inertia demand", list(LOADS)))
    for ax, (title, names) in zip(axes, groups, strict=True):
        m, s = ref.exp_mean[pct], ref.exp_sd[pct]
        ax.fill_between(pct, m - s, m + s, color=BAND, label="reference mean ± SD")
        for j, n in enumerate(names):
            if np.abs(k.curves[n]).max() > 0:
                ax.plot(pct, k.curves[n], color=f"C{j}", lw=1.2, label=n.removeprefix("muscle:"))
        ax.plot(pct, k.curves["net"], color="k", lw=2.2, label="net (sum)")
        ax.plot(pct, k.curves["recorded"], color="k", lw=1, ls="--",
                label="report's knee_flexion_moment")
        ax.axhline(0, color="k", lw=0.5)
        ax.set_title(title, fontsize=9)
        ax.set_xlabel(f"% of the {k.side} gait cycle")
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=3)
        ax.grid(color="0.92")
    axes[0].set_ylabel("internal knee moment [Nm/kg], flexion +")
    fig.suptitle(f"{run.label}: the stance knee's moment by source (cycle average)")
    fig.savefig(path, dpi=110)
    return path
