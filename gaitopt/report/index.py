"""The report's index page (Markdown and HTML): headline numbers and every figure.

With a filmstrip (one gait cycle), the page opens with it beside the joint-angle figure.
"""

from __future__ import annotations

import html
import math
from pathlib import Path

from gaitopt.report.load import RunResult
from gaitopt.report.tables import fmt_cell

__all__ = ["STUDY", "write_index"]

STUDY = {
    "best physiological (CoT+MusAct+HeadStab+FGImpact)": {
        "overall": (0.74, 1.56), "kinematics": (0.60, 1.17), "grf": (0.82, 2.14),
        "moments": (0.86, 1.32), "powers": (0.68, 1.59), "speed": 1.01},
    "ExpTrack": {"overall": (0.78, 1.36)},
}
"""The study's published numbers (r, RMSE/SD; speed in m/s), for comparison."""

CATS = ("kinematics", "grf", "moments", "powers")


def _headline_rows(runs: list[RunResult]) -> tuple[list[str], list[list[str]]]:
    head = ["result", "cycles", "speed [m/s]", "overall r", "overall RMSE/SD",
            *[f"{c} r / RMSE/SD" for c in CATS], "EMG mean r"]
    rows = []
    for run in runs:
        ev = run.evaluation
        rows.append([run.label, str(min(ev.complete_cycles.values())), fmt_cell(ev.speed),
                     fmt_cell(ev.overall_r), fmt_cell(ev.overall_rmse_sd),
                     *[f"{fmt_cell(ev.category_r.get(c, math.nan))} / "
                       f"{fmt_cell(ev.category_rmse_sd.get(c, math.nan))}" for c in CATS],
                     fmt_cell(ev.emg_mean_r)])
    for name, d in STUDY.items():
        rows.append([f"study: {name}", "-", fmt_cell(d.get("speed", math.nan)),
                     fmt_cell(d["overall"][0]), fmt_cell(d["overall"][1]),
                     *[f"{fmt_cell(d[c][0])} / {fmt_cell(d[c][1])}" if c in d else "-"
                       for c in CATS],
                     "-"])
    return head, rows


def _hero(figures: list[tuple[str, Path]]) -> list[tuple[str, Path]]:
    """The filmstrip and the joint-angle figure, shown first, side by side."""
    strip = [f for f in figures if f[1].name == "filmstrip.png"]
    angles = [f for f in figures if f[1].name == "waveforms_kinematics.png"]
    return strip + angles if strip else []


def _sections_html(sections: list[tuple[str, list[str], list[list[str]], str]]) -> list[str]:
    e = html.escape
    out = ["<h2>Clinical view</h2>"] if sections else []
    for caption, head, rows, note in sections:
        out += [f"<h3>{e(caption)}</h3><table border='1' cellpadding='4' "
                "style='border-collapse:collapse'><tr>"
                + "".join(f"<th>{e(h)}</th>" for h in head) + "</tr>"]
        out += ["<tr>" + "".join(f"<td>{e(c.replace('**', ''))}</td>" for c in r) + "</tr>"
                for r in rows]
        out += [f"</table><p>{e(note)}</p>"]
    return out


def write_index(runs: list[RunResult], *, figures: list[tuple[str, Path]],
                tables: list[Path], notes: list[str], out_dir: Path,
                sections: list[tuple[str, list[str], list[list[str]], str]] | None = None
                ) -> list[Path]:
    """Write index.md and index.html; figures are (caption, path) pairs inside out_dir;
    sections are (caption, header, rows, note) tables of the clinical view."""
    from gaitopt.report.clinical import table_md
    sections = sections or []
    head, rows = _headline_rows(runs)
    cfg = runs[0].evaluation.config
    method = (f"Heel strike: vertical GRF rising through {100 * cfg.threshold_bw:g} % body "
              f"weight, cycles shorter than {cfg.min_cycle_s:g} s rejected; first "
              f"{cfg.skip_cycles} cycles dropped, next {cfg.average_cycles} averaged "
              f"(legs: {cfg.legs}). RMSE/SD = RMSE over the 101 points / experimental SD "
              "averaged over the cycle. Overall = mean of the category means.")
    problems = [f"{r.label}: {r.evaluation.message}" for r in runs if not r.evaluation.ok]
    problems += [f"{r.label}: {v}: {why}" for r in runs for v, why in r.evaluation.missing.items()]
    hero = _hero(figures)
    figures = [f for f in figures if f not in hero]
    md = ["# gaitopt report", ""] + [f"![{c}]({p.name})" for c, p in hero] + ["", method, "",
          "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    md += ["| " + " | ".join(row) + " |" for row in rows]
    md += ["", "Tables: " + ", ".join(f"[{t.name}]({t.name})" for t in tables), ""]
    if problems or notes:
        md += ["## Notes", ""] + [f"- {p}" for p in (*problems, *notes)] + [""]
    if sections:
        md += ["## Clinical view", ""] + [x for t in sections for x in table_md(t)]
    for caption, path in figures:
        link = f"[{path.name}]({path.name})" if path.suffix == ".mp4" else \
            f"![{caption}]({path.name})"
        md += [f"## {caption}", "", link, ""]
    md_path = out_dir / "index.md"
    md_path.write_text("\n".join(md), encoding="utf-8")

    e = html.escape
    body = ["<h1>gaitopt report</h1>"]
    if hero:
        body += ["<div style='display:flex;flex-wrap:wrap;gap:12px;align-items:flex-start'>"]
        body += [f"<figure style='margin:0;flex:{3 if i == 0 else 2} 1 480px'><img src="
                 f"'{e(p.name)}' alt='{e(c)}' style='width:100%'><figcaption>{e(c)}"
                 "</figcaption></figure>" for i, (c, p) in enumerate(hero)]
        body += ["</div>"]
    body += [f"<p>{e(method)}</p><table border='1' cellpadding='4' "
            "style='border-collapse:collapse'><tr>" + "".join(f"<th>{e(h)}</th>" for h in head)
            + "</tr>"]
    body += ["<tr>" + "".join(f"<td>{e(c)}</td>" for c in row) + "</tr>" for row in rows]
    body += ["</table><p>Tables: " + ", ".join(f"<a href='{e(t.name)}'>{e(t.name)}</a>"
                                             for t in tables) + "</p>"]
    if problems or notes:
        body += ["<h2>Notes</h2><ul>"] + [f"<li>{e(p)}</li>" for p in (*problems, *notes)]
        body += ["</ul>"]
    body += _sections_html(sections)
    for caption, path in figures:
        tag = (f"<video src='{e(path.name)}' controls loop></video>" if path.suffix == ".mp4"
               else f"<img src='{e(path.name)}' alt='{e(caption)}' style='max-width:100%'>")
        body += [f"<h2>{e(caption)}</h2>{tag}"]
    html_path = out_dir / "index.html"
    html_path.write_text("<!doctype html><html><head><meta charset='utf-8'><title>gaitopt report"
                         "</title></head><body style='font-family:sans-serif'>"
                         + "\n".join(body) + "</body></html>\n", encoding="utf-8")
    return [md_path, html_path]
