"""Does any one lever take the robust gait's stance knee off its limit spring (issue 36)?
Each lever is one added reflex term (or one of the gait's own parameters) set to a few
values on `results/h1922_gait_robust/best.par`, not re-optimised, and every gait is walked
10 s under the protocol's scenario (arm_baseline.yaml) and scored as `gaitopt report`
scores it: mean knee flexion at 25-45 % of the cycle (the issue's bar: 5 deg), the
loading-response peak, the single-stance pelvic obliquity.

    python experiments/gait_region/knee_levers.py   (from the repository root)

Prints one markdown table; docs/gait-region.md ("The mid-stance knee") quotes it.
Deterministic (no noise).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from path import cell, walked, walks  # noqa: E402

START = ROOT / "results/h1922_gait_robust/best.par"
FREE = "0~1<-10,10>"  # a free parameter, so that each world sets its own value
# (label, added reflex or None, the parameter varied, its values); states as docs/controller.md
LEVERS = (
    ("stance bifemsh, KP(-0.175 - knee angle)",
     {"states": "stance", "type": "dof", "target": "bifemsh", "source": "knee_angle",
      "delay": 0.01, "KP": FREE, "P0": -0.175}, "S00011.bifemsh-knee_angle.KP",
     (0.0, -1.0, -2.0, -3.0, -5.0)),  # 0: the gait itself
    ("LateStance vasti C0", {"states": ["LateStance"], "target": "vasti", "delay": 0.02,
                             "C0": FREE}, "S00010.vasti.C0", (-0.02, -0.05, -0.1, -0.2)),
    ("LateStance soleus C0", {"states": ["LateStance"], "target": "soleus", "delay": 0.035,
                              "C0": FREE}, "S00010.soleus.C0", (-0.005, -0.01, -0.015, -0.02)),
    ("stance hamstrings on the pelvis's tilt, KP (the gait's 1.01)", None,
     "S00011.hamstrings-pelvis_tilt.KP", (1.05, 1.1, 1.3)),
    ("stance glut_max KL (the gait's 0.40)", None, "S00011.glut_max.KL", (0.45, 0.5, 0.6)),
    ("stance vasti L0 (the gait's 0.32)", None, "S00011.vasti.L0", (0.33, 0.35, 0.4)),
)


def lever(reflex: dict | None, name: str, values: tuple[float, ...]) -> list[dict]:
    """One record per value: the walk's end, objective and knee features."""
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_mapping, rebase_paths, scenario_from_mapping
    path = ROOT / "experiments/gait_region/arm_baseline.yaml"
    d = load_mapping(path, rebase_paths)
    if reflex is not None:
        d["controller"]["extra_reflexes"] = [reflex]
    problem = build_problem(scenario_from_mapping(d, path=path), init_file=str(START))
    theta = np.tile(problem.params.mean, (len(values), 1))
    theta[:, problem.params.names.index(name)] = values
    return [{"value": v, **w} for v, w in zip(values, walks(problem, theta))]


def markdown() -> str:
    lines = ["| lever | value | walks 10 s | objective | knee 25-45 % [deg] | "
             "knee LR peak [deg] | pelvic obliquity [deg] |", "|" + "---|" * 7]
    for label, reflex, name, values in LEVERS:
        for r in lever(reflex, name, values):
            ft = r["features"]
            lines.append(f"| {label} | {r['value']:g} | {walked(r)} | {r['fitness']:.3f} | "
                         + " | ".join(cell(ft.get(k), 1) for k in (
                             "knee_midstance_mean", "knee_loading_peak",
                             "pelvis_obliquity_single_stance")) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(markdown())
