"""Does a stance law on the lateral COM velocity move the shipped knee gait's roll (issue 36)?
One `com` reflex in stance (KV on the body COM's sideways velocity, mirrored for the left
leg) on glut_med or add_mag, its gain set to a few values on
`results/h1922_predictive_knee/best.par`, not re-optimised; each gait is walked 10 s under
the shipped scenario (`scenarios/h1922_predictive_knee.yaml`) and scored as `gaitopt report`
scores it (pelvic obliquity r and where its cycle mean peaks, the reference's at 15 %, hip
adduction r, overall r, the knee features), then walked 30 s for where it falls.

    python experiments/gait_region/com_law.py   (from the repository root)

Prints one markdown table; docs/gait-region.md ("The roll's phase") quotes it.
Deterministic (no noise).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from path import cell, walks  # noqa: E402

SCENARIO = ROOT / "scenarios/h1922_predictive_knee.yaml"
START = ROOT / "results/h1922_predictive_knee/best.par"
# (muscle, delay [s], gains): 0 is the shipped gait itself
LAWS = (("glut_med", 0.05, (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6)),
        ("add_mag", 0.05, (-0.5, -0.25, 0.25, 0.5)),
        ("glut_med", 0.02, (0.1, 0.2, 0.3, 0.4)),
        ("glut_med", 0.01, (0.1, 0.2, 0.3, 0.4)))
LONG = 30.0  # s


def law(muscle: str, delay: float, gains: tuple[float, ...], duration: float) -> list[dict]:
    """One walks() record per gain, with pelvic obliquity's and hip adduction's r."""
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_mapping, rebase_paths, scenario_from_mapping
    d = load_mapping(SCENARIO, rebase_paths)
    d["controller"]["extra_reflexes"] = [*d["controller"]["extra_reflexes"], {
        "states": "stance", "type": "com", "target": muscle, "axis": "z", "delay": delay,
        "KV": "0~1<-10,10>"}]  # free, so that each world sets its own gain
    d["simulation"]["duration"] = duration
    problem = build_problem(scenario_from_mapping(d, path=SCENARIO), init_file=str(START))
    theta = np.tile(problem.params.mean, (len(gains), 1))
    theta[:, problem.params.names.index(f"S00011.{muscle}-com.KV")] = gains
    return [{"gain": g, **w} for g, w in zip(gains, walks(
        problem, theta, ("pelvis_list", "hip_adduction")), strict=True)]


def markdown() -> str:
    lines = ["| muscle | delay [ms] | KV | walks 10 s | falls in 30 s at [s] | obliquity r "
             "| obliquity peak [% of the cycle] | hip adduction r | overall r | knee LR peak [deg] "
             "| knee 25-45 % [deg] | pelvic obliquity [deg] |", "|" + "---|" * 12]
    for muscle, delay, gains in LAWS:
        long = law(muscle, delay, gains, LONG)
        for r, q in zip(law(muscle, delay, gains, 10.0), long, strict=True):
            end = f"{q['end_time']:.1f}" if q["fell"] else "walks"
            walked = f"falls at {r['end_time']:.1f} s" if r["fell"] else "yes"
            var, ft = r["variables"], r["features"]
            cells = [var.get("pelvis_list", {}).get("r"), var.get("pelvis_list", {}).get("peak"),
                     var.get("hip_adduction", {}).get("r"), r["overall_r"],
                     *(ft.get(k) for k in ("knee_loading_peak", "knee_midstance_mean",
                                           "pelvis_obliquity_single_stance"))]
            lines.append(f"| {muscle} | {1000 * delay:g} | {r['gain']:g} | {walked} | {end} | "
                         + " | ".join(cell(x, nd) for x, nd in zip(cells, (2, 0, 2, 3, 1, 1, 1),
                                                                    strict=True)) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(markdown())
