"""The sweep table, rebuilt from the run folders, and the selection of the best weightings.

One row per enumerated run: objective form and weights, status, the best seed's
convergence verdict and sigma shrink (docs/optimiser.md), best fitness, overall r and
RMSE/SD, category means, walking speed, fell. Each finished run's score is kept
in its folder as ``evaluation.json`` (`RunFolder.evaluation`, which `gaitopt report`
shares), so the table can be rebuilt at any moment from the folders alone.

Selection (the study's sections 2.6, 3.2): highest overall r, rounded to
`R_DECIMALS` as reported, ties broken by the lowest overall RMSE/SD, then by the
fitness; runs without a score (too few gait cycles) or that fell rank last.
"""

from __future__ import annotations

import csv
import io
import json
import math
from pathlib import Path
from typing import Any

from gaitopt.evaluation import EvaluationConfig
from gaitopt.runfolder import RunFolder, Status
from gaitopt.runfolder.files import write_text
from gaitopt.sweep.config import RunSpec

__all__ = ["R_DECIMALS", "rank_key", "table_rows", "select", "write_table", "format_table",
           "read_table"]

R_DECIMALS = 2
RULE = ("highest overall r (rounded to 2 decimals), ties by lowest overall RMSE/SD, then "
        "lowest fitness; unscored or fallen runs last")


def _status(folder: RunFolder) -> tuple[str, int | None]:
    status = folder.status()
    if status is Status.INTERRUPTED and folder.has_checkpoint():
        return status.value, folder.read_checkpoint().generation
    return status.value, None


def _row(spec: RunSpec, folder: Path, criteria: list[str], cats: list[str],
         config: EvaluationConfig) -> dict[str, Any]:
    row: dict[str, Any] = {"run_id": spec.run_id, "kind": spec.kind, "form": spec.form}
    row.update({f"w_{c}": spec.weights.get(c, 0.0) for c in criteria})
    status, gen = _status(RunFolder(folder))
    row.update({"status": status, "generations": gen, "verdict": None, "shrink": None,
                "fitness": None, "fell": None, "speed_m_s": None, "scored": None,
                "overall_r": None, "overall_rmse_sd": None})
    row.update({f"{c}_{m}": None for c in cats for m in ("r", "rmse_sd")})
    if status != "done":
        return row
    summary = RunFolder(folder).read_summary()
    ev = RunFolder(folder).evaluation(config)
    speed = ev["speed_m_s"] if ev["speed_m_s"] is not None else summary["speed"]
    best = summary.get("seeds", {}).get(str(summary.get("best_seed")), {})
    row.update({"verdict": best.get("verdict"), "shrink": best.get("shrink")})
    row.update({"generations": summary["generations"], "fitness": summary["fitness"],
                "fell": summary["fell"], "speed_m_s": speed, "scored": ev["ok"],
                "overall_r": ev["overall"]["r"], "overall_rmse_sd": ev["overall"]["rmse_sd"]})
    for c in cats:
        for m in ("r", "rmse_sd"):
            row[f"{c}_{m}"] = ev["categories"].get(c, {}).get(m)
    return row


def table_rows(specs: list[RunSpec], runs_dir: Path, config: EvaluationConfig
               ) -> list[dict[str, Any]]:
    """One row per run, in enumeration order, from the folders under ``runs_dir``."""
    criteria: list[str] = []
    for s in specs:
        criteria += [c for c in s.weights if c not in criteria]
    cats = list(config.scored_categories)
    return [_row(s, runs_dir / s.run_id, criteria, cats, config) for s in specs]


def rank_key(row: dict[str, Any]) -> tuple:
    """The selection rule as a sort key (best first), of a table row."""
    r, e, f = row["overall_r"], row["overall_rmse_sd"], row["fitness"]
    group = 0 if row["scored"] and not row["fell"] else (1 if row["scored"] else 2)
    return (group, -round(r, R_DECIMALS) if r is not None else math.inf,
            e if e is not None else math.inf, f if f is not None else math.inf, row["run_id"])


def _pick(row: dict[str, Any]) -> dict[str, Any]:
    return {k: row[k] for k in ("run_id", "form", "overall_r", "overall_rmse_sd", "speed_m_s",
                                "fitness", "fell", "scored")}


def select(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Best weighting per objective form, the overall best (ExpTrack apart), ExpTrack."""
    done = [r for r in rows if r["status"] == "done"]
    forms: dict[str, dict[str, Any]] = {}
    for form in dict.fromkeys(r["form"] for r in done):  # in enumeration order
        forms[form] = _pick(min((r for r in done if r["form"] == form), key=rank_key))
    physiological = sorted((r for r in done if r["kind"] != "tracking"), key=rank_key)
    tracking = sorted((r for r in done if r["kind"] == "tracking"), key=rank_key)
    return {"rule": RULE, "done": len(done), "total": len(rows),
            "best": _pick(physiological[0]) if physiological else None,
            "exptrack": _pick(tracking[0]) if tracking else None,
            "best_per_form": forms}


def _csv(rows: list[dict[str, Any]]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if v is None else f"{v:.6g}" if isinstance(v, float) else v)
                    for k, v in r.items()})
    return buf.getvalue()


def _cell(v: object) -> str:
    if v is None:
        return "-"
    return f"{v:.3f}" if isinstance(v, float) else str(v)


def format_table(rows: list[dict[str, Any]], selection: dict[str, Any]) -> str:
    """Markdown table (main columns) and the selection, for the terminal and sweep.md."""
    cols = ["run_id", "status", "generations", "verdict", "fitness", "overall_r",
            "overall_rmse_sd", "speed_m_s", "fell"]
    cols += [k for k in rows[0] if k.endswith("_r") and k not in cols]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    lines += ["| " + " | ".join(_cell(r[c]) for c in cols) + " |" for r in rows]
    verdicts = [r["verdict"] for r in rows if r["verdict"]]
    lines += ["", f"{selection['done']}/{selection['total']} runs done; selection: "
              f"{selection['rule']}",
              "verdicts of the best seeds: " + (", ".join(
                  f"{verdicts.count(v)} {v}" for v in dict.fromkeys(sorted(verdicts)))
                  or "none recorded") + " (compare only runs of the same verdict and budget)"]
    for form, p in selection["best_per_form"].items():
        lines.append(f"  best {form:<32} {p['run_id']:<36} r {_cell(p['overall_r'])}  "
                     f"RMSE/SD {_cell(p['overall_rmse_sd'])}")
    for name in ("best", "exptrack"):
        p = selection[name]
        if p:
            lines.append(f"  {'overall best' if name == 'best' else 'ExpTrack':<37} "
                         f"{p['run_id']:<36} r {_cell(p['overall_r'])}  "
                         f"RMSE/SD {_cell(p['overall_rmse_sd'])}")
    return "\n".join(lines)


def write_table(out_dir: Path, rows: list[dict[str, Any]], selection: dict[str, Any]) -> None:
    """sweep.csv (all columns), sweep.md and selection.json, each written atomically."""
    write_text(out_dir / "sweep.csv", _csv(rows))
    write_text(out_dir / "sweep.md", format_table(rows, selection) + "\n")
    write_text(out_dir / "selection.json", json.dumps(selection, indent=2) + "\n")


def read_table(out_dir: Path) -> list[dict[str, str]]:
    """Rows of sweep.csv as strings."""
    with open(out_dir / "sweep.csv", newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))
