"""The objective along the straight line in parameter space from a flexed-knee gait to the
stiff-knee one (issue 36): theta(a) = (1 - a) theta_from + a theta_to, both arms' best.par,
each point walked 10 s under the protocol's scenario and scored as `gaitopt report` scores
it (the knee at 25-45 %, the loading-response peak, overall r).

    python experiments/gait_region/path.py [FROM TO]     (from the repository root;
                                                          default exptrack_start baseline)

Prints the Markdown table of one line; analyse.py records the lines of docs/gait-region.md
("Between the two shapes") in docs/gait-region.json. Deterministic (the protocol has no
noise): a rerun prints the same numbers.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from gaitopt.problem import Problem

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
ARMS = ROOT / "results" / "gait_region"
# finer near the ends, where each gait's own basin ends
STEPS = np.array([0.0, 0.02, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.98, 1.0])


def walks(problem: Problem, theta: np.ndarray, variables: tuple[str, ...] = ()) -> list[dict]:
    """Each row of theta walked as one world: its fitness, fall, criteria, named features
    ({} when too short to score), overall r, and for each of `variables` its r and where its
    cycle mean peaks [% of the cycle] ({} when too short)."""
    from gaitopt.evaluation.features import gait_features
    from gaitopt.evaluation.scoring import evaluate, json_number
    traj = problem.simulate(theta)
    fit = problem.fitness(traj)
    out = []
    for k in range(len(theta)):
        ev = evaluate(traj, config=problem.scenario.evaluation, world=k)
        out.append({"fitness": float(fit.total[k]), "fell": bool(fit.fell[k]),
                    "end_time": float(fit.end_time[k]),
                    "criteria": {c: float(v[k]) for c, v in fit.raw.items()},
                    "features": ({f.name: json_number(f.value)
                                  for f in gait_features(ev, traj.world(k))} if ev.ok else {}),
                    "overall_r": json_number(ev.overall_r) if ev.ok else None,
                    "variables": ({v: {"r": json_number(ev.variables[v].r),
                                       "peak": int(np.argmax(ev.variables[v].sim_mean))}
                                   for v in variables} if ev.ok else {})})
    return out


def path(start: str, end: str, steps: np.ndarray = STEPS) -> list[dict]:
    """One record per point: a, fitness, its terms, walks, and the knee features."""
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    scn = load_scenario(ROOT / "experiments/gait_region/arm_baseline.yaml")  # init_use_best
    a0, a1 = (build_problem(scn, init_file=str(ARMS / arm / "best.par")).params.mean
              for arm in (start, end))
    theta = (1 - steps[:, None]) * a0 + steps[:, None] * a1
    out = []
    for a, w in zip(steps, walks(build_problem(scn), theta)):
        ft = w.pop("features")
        out.append({"a": float(a), **{k: w[k] for k in ("fitness", "fell", "end_time",
                                                         "criteria")},
                    "knee_midstance_mean": ft.get("knee_midstance_mean"),
                    "knee_loading_peak": ft.get("knee_loading_peak"),
                    "overall_r": w["overall_r"]})
    return out


def cell(x: float | None, nd: int) -> str:
    """A table cell: x to nd decimals, n/a where the walk was too short to score."""
    return "n/a" if x is None else f"{x:.{nd}f}"


def walked(rec: dict) -> str:
    """The "walks 10 s" cell of a walks() record."""
    return "yes" if not rec["fell"] else f"falls at {rec['end_time']:.1f} s"


def markdown(rows: list[dict]) -> str:
    lines = ["| a | walks 10 s | objective | CoT | MusAct | HeadStab | FGImpact | "
             "knee 25-45 % [deg] | knee LR peak [deg] | overall r |", "|" + "---|" * 10]
    for r in rows:
        c = r["criteria"]
        lines.append(f"| {r['a']:.2f} | {walked(r)} | {r['fitness']:.4f} | {c['CoT']:.3f} "
                     f"| {c['MusAct']:.3f} | {c['HeadStab']:.3f} | {c['FGImpact']:.3f} "
                     f"| {cell(r['knee_midstance_mean'], 1)} | {cell(r['knee_loading_peak'], 1)} "
                     f"| {cell(r['overall_r'], 3)} |")
    return "\n".join(lines)


if __name__ == "__main__":
    names = sys.argv[1:3] if len(sys.argv) >= 3 else ["exptrack_start", "baseline"]
    print(markdown(path(*names)))
