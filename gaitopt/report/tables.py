"""Metrics tables: per variable, category and overall, one column group per result."""

from __future__ import annotations

import csv
import math
from pathlib import Path

from gaitopt.evaluation import CATEGORIES, UNITS
from gaitopt.report.load import RunResult, Sweep

__all__ = ["fmt_cell", "metric_rows", "sweep_rows", "write_metrics_csv", "write_metrics_md",
           "write_rows"]

SCORED = ("kinematics", "grf", "moments", "powers")


def fmt_cell(x: float | None, digits: int = 2) -> str:
    """Table cell text for a number; a dash for a missing value.

    >>> fmt_cell(0.7349), fmt_cell(float('nan'))
    ('0.73', '-')
    """
    return "-" if x is None or not math.isfinite(x) else f"{x:.{digits}f}"


def metric_rows(runs: list[RunResult]) -> list[dict[str, object]]:
    """Rows (level, category, variable, unit, then '<label> r' / '<label> RMSE/SD' per run)."""
    rows: list[dict[str, object]] = []

    def row(level: str, cat: str, var: str, unit: str, get) -> None:
        d: dict[str, object] = {"level": level, "category": cat, "variable": var, "unit": unit}
        for run in runs:
            r, e = get(run) if run.evaluation.ok else (math.nan, math.nan)
            d[f"{run.label} r"], d[f"{run.label} RMSE/SD"] = r, e
        rows.append(d)

    for cat, names in CATEGORIES.items():
        for v in names:
            row("variable", cat, v, UNITS[cat], lambda run, v=v: (
                run.evaluation.variables[v].r, run.evaluation.variables[v].rmse_sd))
        row("category", cat, "(mean)", "", lambda run, c=cat: (
            run.evaluation.category_r[c], run.evaluation.category_rmse_sd[c]))
    row("overall", "overall", "(mean of categories)", "", lambda run: (
        run.evaluation.overall_r, run.evaluation.overall_rmse_sd))
    row("emg", "activation", "(mean r vs EMG)", "", lambda run: (
        run.evaluation.emg_mean_r, math.nan))
    for run in runs:
        rows[-1][f"{run.label} RMSE/SD"] = math.nan
    speed = {"level": "speed", "category": "speed", "variable": "walking speed", "unit": "m/s"}
    cycles = {"level": "cycles", "category": "cycles", "variable": "complete cycles", "unit": ""}
    for run in runs:
        speed[f"{run.label} r"], speed[f"{run.label} RMSE/SD"] = run.evaluation.speed, math.nan
        n = min(run.evaluation.complete_cycles.values())
        cycles[f"{run.label} r"], cycles[f"{run.label} RMSE/SD"] = float(n), math.nan
    return [*rows, speed, cycles]


def write_metrics_csv(rows: list[dict[str, object]], path: Path) -> None:
    """CSV with empty cells for missing values."""
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if isinstance(v, float) and not math.isfinite(v) else
                            round(v, 4) if isinstance(v, float) else v) for k, v in r.items()})


def write_metrics_md(rows: list[dict[str, object]], runs: list[RunResult], path: Path) -> None:
    """Markdown table; category and overall rows in bold; unscored categories marked."""
    head = ["category", "variable", "unit"] + [f"{r.label} {m}" for r in runs
                                               for m in ("r", "RMSE/SD")]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * 3 + "---:|" * (2 * len(runs))]
    scored = runs[0].evaluation.config.scored_categories if runs else SCORED
    for row in rows:
        cat = str(row["category"]) + ("" if row["category"] in (*scored, "overall") or
                                      row["level"] in ("speed", "cycles") else " (not scored)")
        cells = [cat, str(row["variable"]), str(row["unit"])]
        for run in runs:
            digits = 0 if row["level"] == "cycles" else 2
            cells += [fmt_cell(row[f"{run.label} r"], digits),
                      fmt_cell(row[f"{run.label} RMSE/SD"])]
        if row["level"] in ("category", "overall"):
            cells = [f"**{c}**" if c not in ("", "-") else c for c in cells]
        lines.append("| " + " | ".join(cells) + " |")
    notes = [f"- {r.label}: {r.evaluation.message}" for r in runs if not r.evaluation.ok]
    path.write_text("\n".join(lines + ([""] + notes if notes else [])) + "\n", encoding="utf-8")


def sweep_rows(sweep: Sweep) -> list[dict[str, object]]:
    """One row per run of a sweep: its sweep.csv columns, then its scores."""
    by_id = {str(r.get("run_id", "")): r for r in sweep.table}
    rows = []
    for run in sweep.runs:
        ev = run.evaluation
        d: dict[str, object] = {"run_id": run.path.name}
        d.update({k: v for k, v in by_id.get(run.path.name, {}).items() if k != "run_id"})
        d.update({"fitness": run.summary.get("fitness"), "ok": ev.ok,
                  "cycles": min(ev.complete_cycles.values()), "speed_m_s": ev.speed,
                  "overall_r": ev.overall_r, "overall_rmse_sd": ev.overall_rmse_sd})
        for c in SCORED:
            d[f"{c}_r"] = ev.category_r.get(c, math.nan)
            d[f"{c}_rmse_sd"] = ev.category_rmse_sd.get(c, math.nan)
        rows.append(d)
    return rows


def write_rows(rows: list[dict[str, object]], csv_path: Path, md_path: Path) -> None:
    """A plain table as CSV and Markdown."""
    write_metrics_csv(rows, csv_path)
    keys = list(rows[0])
    lines = ["| " + " | ".join(keys) + " |", "|" + "---|" * len(keys)]
    for r in rows:
        lines.append("| " + " | ".join(fmt_cell(v) if isinstance(v, float) else str(v)
                                       for v in r.values()) + " |")
    md_path.write_text("\n".join(lines) + "\n", encoding="utf-8")
