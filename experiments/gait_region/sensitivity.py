"""How wide is the region that walks around an arm's gait (issue 36)? Each parameter in turn
is moved by +-h of its prior SD (the .par's std, the scale that CMA-ES's sigma multiplies),
the others held, and every one of the 2 N gaits is walked 10 s under the arm's own last
scenario. A fall counts as sideways when the centre of mass moves sideways at 0.5 m/s or
more when it ends.

    python experiments/gait_region/sensitivity.py [ARM ...]   (from the repository root;
                                                             default baseline)

Prints one line per arm and its earliest falls; analyse.py records the arms of
docs/gait-region.md ("Why every search is local") in docs/gait-region.json. Deterministic
(the protocol has no noise).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
ARMS = ROOT / "results" / "gait_region"
SIDEWAYS = 0.5  # m/s of lateral COM speed at the end of a fall


def last_stage(arm: str) -> Path:
    """The folder whose scenario.yaml and best.par are the arm's result: a staged run's
    final stage (its summary.json's `final_stage`), else the run itself."""
    folder = ARMS / arm
    return folder / json.loads((folder / "summary.json").read_text()).get("final_stage", "")


def lateral_speed_at_end(traj) -> np.ndarray:
    """(K,) the centre of mass's sideways speed at each world's last live sample [m/s]."""
    last = traj.alive.sum(axis=1) - 1
    return traj.com_vel[np.arange(len(last)), last, 1]


def sensitivity(arm: str, h: float = 1.0) -> dict:
    """Falls among the 2 N one-parameter steps of +-h prior SDs from the arm's best.par."""
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    folder = last_stage(arm)
    problem = build_problem(load_scenario(folder / "scenario.yaml"),
                            init_file=str(folder / "best.par"))
    names, mean, std = problem.params.names, problem.params.mean, problem.params.std
    n = len(mean)
    theta = np.repeat(mean[None], 2 * n, axis=0)
    theta[2 * np.arange(n), np.arange(n)] += h * std
    theta[2 * np.arange(n) + 1, np.arange(n)] -= h * std
    traj = problem.simulate(theta)
    fit = problem.fitness(traj)
    vy = lateral_speed_at_end(traj)
    fell = fit.fell
    order = np.argsort(np.where(fell, fit.end_time, np.inf), kind="stable")
    earliest = [{"param": names[k // 2], "step": "+-"[k % 2], "end_time": float(fit.end_time[k]),
                 "lateral_speed": float(vy[k])} for k in order[:10] if fell[k]]
    return {"arm": arm, "h": h, "params": n, "steps": 2 * n, "falls": int(fell.sum()),
            "sideways": int((fell & (np.abs(vy) >= SIDEWAYS)).sum()),
            "median_std_over_mean": float(np.median(std / np.maximum(np.abs(mean), 1e-12))),
            "earliest": earliest}


def line(rec: dict) -> str:
    return (f"{rec['arm']}: {rec['falls']} of {rec['steps']} steps of {rec['h']:g} prior SD "
            f"fall, {rec['sideways']} of them sideways (median SD/|mean| "
            f"{rec['median_std_over_mean']:.4f})")


if __name__ == "__main__":
    for arm in sys.argv[1:] or ["baseline"]:
        rec = sensitivity(arm)
        print(line(rec))
        for e in rec["earliest"]:
            print(f"  {e['param']} {e['step']}1 SD: falls at {e['end_time']:.2f} s, "
                  f"lateral {e['lateral_speed']:+.2f} m/s")
