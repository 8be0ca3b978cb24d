"""SCONE's own parameters on two activation laws: the stance knee over the first steps
(issue 36). `scenarios/init/H1922GaitRS2Hfd5.par` walked 4 s on gaitopt's default model
(OpenSim's first-order activation law) and on Hyfydy's (`model.activation: hyfydy`, the
law of the study's Gait3D scenario), and on the other physics options of docs/physics.md.
For each stance of at least 0.3 s (vertical GRF above 50 N) that ends before the fall: the
knee flexion at heel strike, its peak in the first third of stance, its mean over 30-65 %
of stance (mid-stance) and its minimum (negative: hyperextended, on the limit spring).

    python experiments/gait_region/knee_hyfydy.py   (from the repository root)

Prints one markdown table; docs/gait-region.md ("From the shipped gait") quotes it.
Deterministic (no noise).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

PAR = ROOT / "scenarios/init/H1922GaitRS2Hfd5.par"
MODELS = {  # label: the scenario's model entry
    "default (OpenSim's activation law)": "h1922",
    "Hyfydy's activation law": {"name": "h1922", "activation": "hyfydy"},
    "knee limit at 5 deg": {"name": "h1922", "knee_limit_deg": 5},
    "toes": {"name": "h1922", "toes": "mtp"},
    "glut_med wrap": {"name": "h1922", "glut_med_wrap": "cylinder"},
}
STANCE_N = 50.0  # N, vertical GRF of a loaded foot
MIN_STANCE = 0.3  # s


def stances(model: str | dict, duration: float = 4.0) -> tuple[float, list[dict]]:
    """The walk's end and one record per full stance of either leg."""
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_mapping, rebase_paths, scenario_from_mapping
    path = ROOT / "scenarios/h1922.yaml"
    d = load_mapping(path, rebase_paths)
    d["model"] = model
    d["simulation"]["duration"] = duration
    d["optimizer"]["init_use_best"] = True  # the .par's best column, as `gaitopt simulate`
    problem = build_problem(scenario_from_mapping(d, path=path), init_file=str(PAR))
    traj = problem.simulate(problem.params.mean[None, :])
    t, end = traj.time, float(traj.end_time[0])
    out = []
    for leg, side in enumerate("rl"):
        knee = -np.degrees(traj.qpos[0, :, traj.dof_names.index(f"knee_angle_{side}")])
        on = traj.grf[0, :, leg, 2] > STANCE_N
        change = np.flatnonzero(np.diff(on.astype(int))) + 1
        for s in change[~on[change - 1]]:  # heel strikes
            later = change[(change > s) & on[change - 1]]
            if not len(later) or t[later[0]] > end or t[later[0]] - t[s] < MIN_STANCE:
                continue
            e = later[0]
            n = e - s
            out.append({"side": side, "t": float(t[s]), "stance": float(t[e] - t[s]),
                        "strike": float(knee[s]), "peak": float(knee[s:s + n // 3].max()),
                        "mid": float(knee[s + int(0.3 * n):s + int(0.65 * n)].mean()),
                        "min": float(knee[s:e].min())})
    return end, sorted(out, key=lambda r: r["t"])


def markdown() -> str:
    lines = ["| model | walks [s] | stance (side, start) | duration [s] | knee at heel strike "
             "| loading peak | mid-stance mean | minimum [deg] |", "|" + "---|" * 8]
    for label, model in MODELS.items():
        end, recs = stances(model)
        for r in recs:
            lines.append(f"| {label} | {end:.2f} | {r['side']} at {r['t']:.2f} s | "
                         f"{r['stance']:.2f} | {r['strike']:.1f} | {r['peak']:.1f} | "
                         f"{r['mid']:.1f} | {r['min']:.1f} |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(markdown())
