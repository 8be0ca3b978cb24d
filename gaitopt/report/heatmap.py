"""Overall r over the weight grid of a weight sweep, one heat map per "CoT + X" form.

A form with one added criterion is one row of cells (its weights); with two, rows are
the first added criterion's weight and columns the second's; with three, columns are
the pairs of the last two. Cells hold the overall r of that weighting's run; a weighting
that was not run, or did not finish, is left blank, and a run that fell is marked.
"""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

__all__ = ["form_grid", "weight_heatmaps"]


def _num(v: str | None) -> float | None:
    return float(v) if v not in (None, "") else None


def form_grid(rows: list[dict[str, str]], form: str
              ) -> tuple[list[str], list[str], np.ndarray, np.ndarray]:
    """(row labels, column labels, r, fell) of one form's weightings, from sweep.csv rows.

    >>> rows = [{"form": "CoT+MusAct", "w_CoT": "1", "w_MusAct": w, "overall_r": r,
    ...          "status": "done", "fell": "False"} for w, r in (("0.1", "0.5"), ("5", "0.6"))]
    >>> labels, cols, r, fell = form_grid(rows, "CoT+MusAct")
    >>> labels, cols, r.tolist()
    (['MusAct'], ['0.1', '5'], [[0.5, 0.6]])
    """
    added = form.split("+")[1:]
    mine = [r for r in rows if r["form"] == form]
    axes = [sorted({float(r[f"w_{c}"]) for r in mine}) for c in added]
    if len(added) == 1:
        row_keys: list[tuple[float, ...]] = [()]
        col_keys = [(w,) for w in axes[0]]
        row_labels = [added[0]]
    else:
        row_keys = [(w,) for w in axes[0]]
        col_keys = list(itertools.product(*axes[1:]))
        row_labels = [f"{added[0]} {w:g}" for w in axes[0]]
    col_labels = ["/".join(f"{w:g}" for w in k) for k in col_keys]
    r = np.full((len(row_keys), len(col_keys)), np.nan)
    fell = np.zeros(r.shape, dtype=bool)
    for row in mine:
        key = tuple(float(row[f"w_{c}"]) for c in added)
        i, j = row_keys.index(key[:len(row_keys[0])]), col_keys.index(key[len(row_keys[0]):])
        value = _num(row.get("overall_r"))
        if row.get("status") == "done" and value is not None:
            r[i, j] = value
            fell[i, j] = row.get("fell") == "True"
    return row_labels, col_labels, r, fell


def weight_heatmaps(rows: list[dict[str, str]], path: Path) -> Path | None:
    """One panel per combination form; None when the sweep has no finished combination."""
    forms = [f for f in dict.fromkeys(r["form"] for r in rows if r["kind"] == "combination")
             if all(f"w_{c}" in rows[0] for c in f.split("+"))]  # a table with its weights
    grids = [(f, *form_grid(rows, f)) for f in forms]
    grids = [g for g in grids if np.isfinite(g[3]).any()]
    if not grids:
        return None
    done = np.concatenate([g[3][np.isfinite(g[3])] for g in grids])
    lo, hi = float(done.min()), float(done.max())
    if hi - lo < 1e-3:
        lo, hi = lo - 0.01, hi + 0.01
    heights = [len(g[1]) + 1.2 for g in grids]
    fig = Figure(figsize=(max(6.0, 0.55 * max(len(g[2]) for g in grids) + 2.5),
                          0.42 * sum(heights) + 0.8), layout="constrained")
    axes = fig.subplots(len(grids), 1, squeeze=False, height_ratios=heights)[:, 0]
    for ax, (form, row_labels, col_labels, r, fell) in zip(axes, grids):
        im = ax.imshow(np.ma.masked_invalid(r), cmap="viridis", vmin=lo, vmax=hi,
                       aspect="auto")
        for (i, j), v in np.ndenumerate(r):
            if np.isfinite(v):
                ax.text(j, i, f"{v:.2f}" + (" fell" if fell[i, j] else ""), ha="center",
                        va="center", fontsize=7, color="w" if v < (lo + hi) / 2 else "k")
        ax.set_xticks(range(len(col_labels)), col_labels, fontsize=7)
        ax.set_yticks(range(len(row_labels)), row_labels, fontsize=7)
        weights = "/".join(form.split("+")[1 + (len(form.split("+")) > 2):])
        ax.set_title(f"{form}: columns, weight of {weights}", fontsize=8, loc="left")
    fig.suptitle("Overall r over the weight grid (blank: not run)", fontsize=9)
    fig.colorbar(im, ax=list(axes), label="overall r", shrink=0.8)
    fig.savefig(path, dpi=110)
    return path
