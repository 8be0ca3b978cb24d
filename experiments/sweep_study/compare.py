"""The study's sweep against the paper: the tables of docs/study.md, as markdown.

    python experiments/sweep_study/compare.py [results/sweep_study] > /tmp/tables.md

Reads only the sweep folder (sweep.csv, selection.json, each run's evaluation.json and the
robustness.json of the runs checked in check/). The paper's figures are from
scone-h1922-3d-verification: section 3.1 (single criteria), 3.2 and Table 1 (the optimum,
its category means and speed), 3.3 (the optimum's r per variable, Fig. 5) and the ExpTrack
paragraph after Table 1.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from gaitopt.sweep.table import rank_key, read_table

PAPER_OPTIMUM = "CoT1+MusAct1.5+HeadStab1.5+FGImpact1"
PAPER_CATEGORIES = {"kinematics": (0.60, 1.17), "grf": (0.82, 2.14), "moments": (0.86, 1.32),
                    "powers": (0.68, 1.59)}  # the optimum's (r, RMSE/SD), section 3.2
PAPER_VARIABLES = {  # the optimum's r per variable, section 3.3 (Fig. 5)
    "hip_flexion": 0.91, "hip_adduction": -0.43, "hip_rotation": 0.58, "knee_flexion": 0.98,
    "ankle_dorsiflexion": 0.96, "grf_vertical": 0.91, "grf_ap": 0.96, "grf_ml": 0.59,
    "hip_flexion_moment": 0.74, "hip_adduction_moment": 0.88, "hip_rotation_moment": 0.89,
    "knee_flexion_moment": 0.77, "ankle_dorsiflexion_moment": 0.99, "hip_power": 0.58,
    "knee_power": 0.54, "ankle_power": 0.93}
PAPER = {"CoT1": "0.67 / 1.75 (best single)", "MusAct1": "0.59-0.66 (range)",
         "HeadStab1": "0.59-0.66 (range)", "FGImpact1": "0.59-0.66 (range)",
         PAPER_OPTIMUM: "0.74 / 1.56, 1.01 m/s (the optimum)", "ExpTrack1": "0.78 / 1.36"}


def _f(v: str | float | None, nd: int = 3) -> str:
    return "-" if v in (None, "") else f"{float(v):.{nd}f}"


def _eval(sweep: Path, run_id: str) -> dict:
    return json.loads((sweep / "runs" / run_id / "evaluation.json").read_text())


def _key(r: dict[str, str]) -> tuple:
    """The sweep's selection rule (`rank_key`) of a sweep.csv row (strings)."""
    num = {k: float(r[k]) if r[k] else None for k in ("overall_r", "overall_rmse_sd",
                                                      "fitness")}
    return rank_key({**r, **num, "scored": r["scored"] == "True", "fell": r["fell"] == "True"})


def _row(r: dict[str, str]) -> str:
    return (f"| {r['run_id']} | {_f(r['overall_r'])} | {_f(r['overall_rmse_sd'])} | "
            f"{_f(r['speed_m_s'], 2)} | {r['generations']} | {r.get('verdict') or '-'} | "
            f"{PAPER.get(r['run_id'], '')} |")


HEAD = ("| run | r | RMSE/SD | speed m/s | generations | verdict | paper r / RMSE/SD |\n"
        "|---|---|---|---|---|---|---|")


def tables(sweep: Path) -> str:
    rows = [r for r in read_table(sweep) if r["status"] == "done"]
    by_id = {r["run_id"]: r for r in rows}
    sel = json.loads((sweep / "selection.json").read_text())
    out = [f"{len(rows)} of {sel['total']} runs done.", "",
           "**Figure 1: the single criteria**", "", HEAD]
    out += [_row(r) for r in rows if r["kind"] == "single"]
    out += ["", "**Figure 2: the best weighting of each form** (ranked by the selection "
            "rule: walking runs first, then r to 2 decimals, then RMSE/SD)", "",
            "| rank | form | best weighting | r | RMSE/SD | speed m/s | verdict |",
            "|---|---|---|---|---|---|---|"]
    best = sorted(sel["best_per_form"].items(), key=lambda kv: _key(by_id[kv[1]["run_id"]]))
    for i, (form, p) in enumerate(best, 1):
        out.append(f"| {i} | {form} | {p['run_id']} | {_f(p['overall_r'])} | "
                   f"{_f(p['overall_rmse_sd'])} | {_f(p['speed_m_s'], 2)} | "
                   f"{by_id[p['run_id']].get('verdict') or '-'} |")
    shown = [i for i in (PAPER_OPTIMUM, sel["best"]["run_id"] if sel["best"] else None,
                         "ExpTrack1") if i in by_id]
    shown = list(dict.fromkeys(shown))
    evs = {i: _eval(sweep, i) for i in shown if by_id[i]["scored"] == "True"}
    shown = list(evs)
    if not shown:
        return "\n".join(out)
    out += ["", "**Figure 4: per category** (r / RMSE/SD)", "",
            "| category | " + " | ".join(shown) + " | paper's optimum |",
            "|---|" + "---|" * (len(shown) + 1)]
    for cat, (pr, pe) in PAPER_CATEGORIES.items():
        cells = [f"{_f(evs[i]['categories'][cat]['r'], 2)} / "
                 f"{_f(evs[i]['categories'][cat]['rmse_sd'], 2)}" for i in shown]
        out.append(f"| {cat} | " + " | ".join(cells) + f" | {pr:.2f} / {pe:.2f} |")
    cells = [f"{_f(evs[i]['overall']['r'], 2)} / {_f(evs[i]['overall']['rmse_sd'], 2)}"
             for i in shown]
    out.append("| overall | " + " | ".join(cells) + " | 0.74 / 1.56 |")
    out += ["", "**Figure 5: r per variable**", "",
            "| variable | " + " | ".join(shown) + f" | paper's optimum | {PAPER_OPTIMUM} - "
            "paper |",
            "|---|" + "---|" * (len(shown) + 2)]
    for var, pr in PAPER_VARIABLES.items():
        rs = [evs[i]["variables"][var]["r"] for i in shown]
        ours = evs[PAPER_OPTIMUM]["variables"][var]["r"] if PAPER_OPTIMUM in evs else None
        out.append(f"| {var} | " + " | ".join(_f(r, 2) for r in rs) + f" | {pr:.2f} | "
                   + (f"{ours - pr:+.2f} |" if ours is not None else "- |"))
    return "\n".join(out + robustness(sweep))


def _walks(c: dict) -> str:
    return "yes" if c["walked"] == c["draws"] else f"falls at {c['median_end_time']:.1f} s"


def robustness(sweep: Path) -> list[str]:
    """The table of `gaitopt robustness` for the runs checked in <sweep>/check/<run_id>/."""
    checks = sorted((sweep / "check").glob("*/robustness.json"))
    if not checks:
        return []
    recs = [json.loads(p.read_text()) for p in checks]
    parts = ("long", "motor_noise", "param_noise", "half_timestep")
    setup = {tuple((r[k]["duration"], r[k]["motor_noise"], r[k]["param_noise"]) for k in parts)
             for r in recs}
    if len(setup) > 1:
        raise ValueError(f"{sweep / 'check'}: the checks differ in duration or noise level")
    (long_s, *_), (motor_s, motor, _), (param_s, _, param), (half_s, *_) = setup.pop()
    out = ["", "**Robustness** (`gaitopt robustness`: fresh draws, the run's own scenario)", "",
           f"| run | {long_s:g} s without noise | {100 * motor:g} % motor noise, {motor_s:g} s "
           f"| {100 * param:g} % parameter noise, {param_s:g} s | half timestep, {half_s:g} s |",
           "|---|---|---|---|---|"]
    for path, r in zip(checks, recs):
        m, p = r["motor_noise"], r["param_noise"]
        out.append(f"| {path.parent.name} | {_walks(r['long'])} | {m['walked']} of {m['draws']} "
                   f"| {p['walked']} of {p['draws']} | {_walks(r['half_timestep'])} |")
    return out


if __name__ == "__main__":
    print(tables(Path(sys.argv[1] if len(sys.argv) > 1 else "results/sweep_study")))
