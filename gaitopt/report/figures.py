"""Report figures (matplotlib, no pyplot state): waveforms, bar charts, EMG.

Waveforms follow the study's Fig. 3: the experimental mean +- 1 SD band behind the
simulated cycle average and its spread (+- 1 SD over the averaged cycles). Bar charts
follow Figs. 1, 2, 4, 5 and 7: one bar per result, side by side.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from gaitopt.evaluation import CATEGORIES, MUSCLES, UNITS
from gaitopt.evaluation.reference import PERCENT
from gaitopt.report.load import RunResult

__all__ = [
    "TITLES",
    "category_bars",
    "emg_bars",
    "emg_figure",
    "variable_bars",
    "waveform_figure",
]

TITLES = {"kinematics": "Joint angles", "pelvis": "Pelvis angles (reported, not scored)",
          "grf": "Ground reaction forces", "moments": "Internal joint moments",
          "powers": "Joint powers"}
EXP = "0.55"  # grey of the experimental band
STRONG_R = 0.7  # r above this: strong agreement (the study's grading)


def _pretty(name: str) -> str:
    """Axis title for a variable name.

    >>> _pretty('grf_ml')
    'GRF ml'
    """
    return name.replace("grf", "GRF").replace("_", " ")


def _grid(n: int) -> tuple[int, int]:
    cols = min(n, 3)
    return math.ceil(n / cols), cols


def _save(fig: Figure, path: Path) -> Path:
    fig.savefig(path, dpi=110)
    return path


def waveform_figure(runs: list[RunResult], category: str, path: Path) -> Path:
    """Simulated cycle averages against the experimental band for one category."""
    names = CATEGORIES[category]
    rows, cols = _grid(len(names))
    fig = Figure(figsize=(4.2 * cols, (2.9 + 0.15 * len(runs)) * rows + 0.9),
                 layout="constrained")
    axes = fig.subplots(rows, cols, squeeze=False).ravel()
    for ax in axes[len(names):]:
        ax.set_visible(False)
    handles = {}
    for ax, v in zip(axes, names, strict=False):
        first = runs[0].evaluation.variables[v]
        if np.isfinite(first.exp_mean).any():
            sd = np.nan_to_num(first.exp_sd)
            handles["band"] = ax.fill_between(PERCENT, first.exp_mean - sd, first.exp_mean + sd,
                                              color=EXP, alpha=0.35, lw=0, zorder=1)
            (handles["exp"],) = ax.plot(PERCENT, first.exp_mean, color="k", ls="--", lw=1.2,
                                        zorder=2)
        else:
            ax.text(0.5, 0.9, "no reference", transform=ax.transAxes, ha="center", color="0.3")
        for i, run in enumerate(runs):
            res = run.evaluation.variables[v]
            c = f"C{i}"
            ax.fill_between(PERCENT, res.sim_mean - res.sim_sd, res.sim_mean + res.sim_sd,
                            color=c, alpha=0.2, lw=0, zorder=3)
            (handles[run.label],) = ax.plot(PERCENT, res.sim_mean, color=c, lw=1.8, zorder=4)
        stats = [(f"{run.label[:14]}: " if len(runs) > 1 else "")
                 + f"r {run.evaluation.variables[v].r:.2f}, "
                 f"RMSE/SD {run.evaluation.variables[v].rmse_sd:.2f}" for run in runs]
        src = first.source.split("_")[0] if first.source else ""
        ax.set_title(f"{_pretty(v)}" + (f" (ref. {src})" if src else "") + "\n"
                     + "\n".join(stats), fontsize=8.5)
        ax.set_ylabel(f"[{UNITS[category]}]")
        ax.set_xlabel("gait cycle [%]")
        ax.set_xlim(0, 100)
        ax.axhline(0, color="0.8", lw=0.6, zorder=0)
    labels = {"band": "experimental mean ± 1 SD", "exp": "experimental mean"}
    keys = [k for k in ("band", "exp") if k in handles] + [r.label for r in runs]
    fig.legend([handles[k] for k in keys],
               [labels.get(k, f"{k} (mean ± SD over cycles)") for k in keys],
               loc="outside lower center", ncol=min(len(keys), 3), fontsize=8, frameon=False)
    fig.suptitle(f"{TITLES[category]}: simulated cycle average vs experimental data")
    return _save(fig, path)


def _bars(ax, labels: list[str], values: np.ndarray, runs: list[RunResult]) -> None:
    """Grouped bars: (R x N) values, one colour per run; a cross where a value is missing."""
    n_runs = len(runs)
    width = 0.8 / n_runs
    x = np.arange(len(labels))
    for i, run in enumerate(runs):
        pos = x - 0.4 + width * (i + 0.5)
        v = values[i]
        ax.bar(pos, np.nan_to_num(v), width, color=f"C{i}", label=run.label, zorder=2)
        miss = ~np.isfinite(v)
        ax.plot(pos[miss], np.zeros(miss.sum()), "x", color="k", ms=6, zorder=3)
    ax.set_xticks(x, [_pretty(s) for s in labels], rotation=40, ha="right", fontsize=8)
    ax.axhline(0, color="k", lw=0.6)
    ax.grid(axis="y", color="0.9", zorder=0)


def variable_bars(runs: list[RunResult], metric: str, path: Path) -> Path:
    """Pearson r or RMSE/SD ("r" or "rmse_sd") per scored variable, grouped by category."""
    cats = [c for c in runs[0].evaluation.config.scored_categories]
    names = [v for c in cats for v in CATEGORIES[c]]
    vals = np.array([[getattr(r.evaluation.variables[v], metric) for v in names] for r in runs])
    fig = Figure(figsize=(max(8.0, 0.45 * len(names) * max(1, len(runs) / 2) + 2), 4.4),
                 layout="constrained")
    ax = fig.subplots()
    _bars(ax, names, vals, runs)
    edges = np.cumsum([len(CATEGORIES[c]) for c in cats])[:-1] - 0.5
    for e in edges:
        ax.axvline(e, color="0.6", lw=0.8, ls=":")
    if metric == "r":
        ax.axhline(STRONG_R, color="0.3", ls="--", lw=0.8, label=f"r = {STRONG_R} (strong)")
        ax.set_ylim(min(-0.5, np.nanmin(vals, initial=0) - 0.05), 1.05)
        ax.set_ylabel("Pearson r [-]")
    else:
        ax.axhline(1.0, color="0.3", ls="--", lw=0.8, label="RMSE = 1 SD")
        ax.set_ylabel("RMSE / SD [-]")
    ax.legend(fontsize=8, ncol=min(len(runs) + 1, 4), loc="upper left", bbox_to_anchor=(0, -0.35))
    title = "Pearson r" if metric == "r" else "RMSE/SD"
    fig.suptitle(f"{title} per variable (categories: {', '.join(cats)}); × = missing")
    return _save(fig, path)


def category_bars(runs: list[RunResult], path: Path) -> Path:
    """Category means and the overall mean of r and RMSE/SD, results side by side."""
    cats = list(runs[0].evaluation.config.scored_categories)
    labels = [*cats, "overall"]
    fig = Figure(figsize=(10, 4.2), layout="constrained")
    axes = fig.subplots(1, 2)
    for ax, metric in zip(axes, ("r", "rmse_sd"), strict=True):
        vals = np.array([[getattr(r.evaluation, f"category_{metric}").get(c, np.nan) for c in cats]
                         + [getattr(r.evaluation, f"overall_{metric}")] for r in runs])
        _bars(ax, labels, vals, runs)
        for i in range(len(runs)):
            for j, v in enumerate(vals[i]):
                if np.isfinite(v):
                    pos = j - 0.4 + 0.8 / len(runs) * (i + 0.5)
                    ax.text(pos, v, f"{v:.2f}", ha="center", va="bottom", fontsize=7)
        ref = STRONG_R if metric == "r" else 1.0
        ax.axhline(ref, color="0.3", ls="--", lw=0.8)
        ax.set_ylabel("Pearson r [-]" if metric == "r" else "RMSE / SD [-]")
    axes[0].legend(fontsize=8, loc="lower left")
    fig.suptitle("Agreement per category and overall (mean of category means)")
    return _save(fig, path)


def emg_figure(runs: list[RunResult], path: Path) -> Path:
    """Peak-normalised activations against peak-normalised EMG and on/off timing."""
    rows, cols = math.ceil(len(MUSCLES) / 4), 4
    fig = Figure(figsize=(14, 2.8 * rows + 0.8), layout="constrained")
    axes = fig.subplots(rows, cols, squeeze=False).ravel()
    for ax in axes[len(MUSCLES):]:
        ax.set_visible(False)
    handles = {}
    for ax, m in zip(axes, MUSCLES, strict=False):
        first = runs[0].evaluation.emg[m]
        if first.exp_on is not None:
            on = first.exp_on.astype(float)
            handles["on"] = ax.fill_between(PERCENT, 1.02, 1.12, where=on > 0, color="tab:orange",
                                            alpha=0.6, lw=0, step="mid")
        if first.kind == "envelope":
            sd = np.nan_to_num(first.exp_sd)
            handles["band"] = ax.fill_between(PERCENT, first.exp - sd, first.exp + sd, color=EXP,
                                              alpha=0.35, lw=0)
            (handles["exp"],) = ax.plot(PERCENT, first.exp, "k--", lw=1.2)
        for i, run in enumerate(runs):
            e = run.evaluation.emg[m]
            (handles[run.label],) = ax.plot(PERCENT, e.sim, color=f"C{i}", lw=1.6)
        r = first.r
        ax.set_title(f"{m}: " + (f"r {r:.2f}" if math.isfinite(r) else "no envelope (on/off only)"
                                 if first.kind == "onoff" else "no EMG"), fontsize=9)
        ax.set_xlim(0, 100)
        ax.set_ylim(-0.05, 1.15)
        ax.set_xlabel("gait cycle [%]")
        ax.set_ylabel("/ peak [-]")
    names = {"band": "EMG mean ± 1 SD (Falisse 2019, peak-normalised)", "exp": "EMG mean",
             "on": "EMG on (Perry 1992)"}
    keys = [k for k in ("band", "exp", "on") if k in handles] + [r.label for r in runs]
    fig.legend([handles[k] for k in keys], [names.get(k, f"{k} activation") for k in keys],
               loc="outside lower center", ncol=min(len(keys), 4), fontsize=8, frameon=False)
    fig.suptitle("Muscle activation vs EMG (both peak-normalised; reference only, not scored)")
    return _save(fig, path)


def emg_bars(runs: list[RunResult], path: Path) -> Path:
    """Pearson r per muscle (× where only on/off timing exists) and the on/off agreement."""
    fig = Figure(figsize=(11, 6.5), layout="constrained")
    ax_r, ax_on = fig.subplots(2, 1)
    vals = np.array([[r.evaluation.emg[m].r for m in MUSCLES] for r in runs])
    _bars(ax_r, list(MUSCLES), vals, runs)
    ax_r.axhline(STRONG_R, color="0.3", ls="--", lw=0.8)
    ax_r.set_ylabel("Pearson r [-]")
    ax_r.set_title("r against EMG envelopes (× = no envelope available)", fontsize=10)
    ax_r.legend(fontsize=8, loc="lower left")
    on = np.array([[r.evaluation.emg[m].onoff_agreement for m in MUSCLES] for r in runs])
    _bars(ax_on, list(MUSCLES), on, runs)
    ax_on.set_ylim(0, 1.05)
    ax_on.set_ylabel("fraction of cycle [-]")
    thr = runs[0].evaluation.config.emg_onoff_threshold
    ax_on.set_title(f"on/off agreement with Perry (1992); on = activation ≥ {thr:g} × peak",
                    fontsize=10)
    fig.suptitle("Muscle activation vs EMG (reference category, not in the overall score)")
    return _save(fig, path)
