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
from path import cell  # noqa: E402

SCENARIO = ROOT / "scenarios/h1922_predictive_knee.yaml"
START = ROOT / "results/h1922_predictive_knee/best.par"
# (muscle, delay [s], gains): 0 is the shipped gait itself
LAWS = (("glut_med", 0.05, (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6)),
        ("add_mag", 0.05, (-0.5, -0.25, 0.25, 0.5)),
        ("glut_med", 0.02, (0.1, 0.2, 0.3, 0.4)),
        ("glut_med", 0.01, (0.1, 0.2, 0.3, 0.4)))
LONG = 30.0  # s


def law(muscle: str, delay: float, gains: tuple[float, ...], duration: float) -> list[dict]:
    """One record per gain: the walk's end and, where it has the report's cycles, its r."""
    from gaitopt.evaluation.features import gait_features
    from gaitopt.evaluation.scoring import evaluate, json_number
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
    traj = problem.simulate(theta)
    fit = problem.fitness(traj)
    out = []
    for k, g in enumerate(gains):
        ev = evaluate(traj, config=problem.scenario.evaluation, world=k)
        ft = {f.name: json_number(f.value) for f in gait_features(ev, traj.world(k))} \
            if ev.ok else {}
        r = {v: json_number(ev.variables[v].r) if ev.ok else None
             for v in ("pelvis_list", "hip_adduction")}
        roll = ev.variables["pelvis_list"].sim_mean if ev.ok else None  # 0-100 % of the cycle
        r["roll_peak"] = int(np.argmax(roll)) if ev.ok else None
        out.append({"gain": g, "fell": bool(fit.fell[k]), "end_time": float(fit.end_time[k]),
                    "overall_r": json_number(ev.overall_r) if ev.ok else None, **r,
                    **{f: ft.get(f) for f in ("knee_loading_peak", "knee_midstance_mean",
                                              "pelvis_obliquity_single_stance")}})
    return out


def markdown() -> str:
    lines = ["| muscle | delay [ms] | KV | walks 10 s | falls in 30 s at [s] | obliquity r "
             "| obliquity peak [% of the cycle] | hip adduction r | overall r | knee LR peak [deg] "
             "| knee 25-45 % [deg] | pelvic obliquity [deg] |", "|" + "---|" * 12]
    for muscle, delay, gains in LAWS:
        long = law(muscle, delay, gains, LONG)
        for r, q in zip(law(muscle, delay, gains, 10.0), long, strict=True):
            end = f"{q['end_time']:.1f}" if q["fell"] else "walks"
            walks = f"falls at {r['end_time']:.1f} s" if r["fell"] else "yes"
            lines.append(f"| {muscle} | {1000 * delay:g} | {r['gain']:g} | {walks} | {end} | "
                         + " | ".join(cell(r[k], nd) for k, nd in (
                             ("pelvis_list", 2), ("roll_peak", 0), ("hip_adduction", 2),
                             ("overall_r", 3),
                             ("knee_loading_peak", 1), ("knee_midstance_mean", 1),
                             ("pelvis_obliquity_single_stance", 1))) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(markdown())
