"""Does an arm's gait pass the issue's noise bar (issue 36)? 20 fresh draws of 1 % motor
noise, 20 s each (`gaitopt robustness`'s check seed, which no optimisation used), under the
arm's own last scenario; the bar is 18 of 20 walking. Beside them, the same 20 s walk without
noise: the protocol optimises 10 s walks, and a gait that ends after 10 s without noise
fails the bar on its horizon, not on the noise. A fall counts as sideways as in
sensitivity.py: the centre of mass moving sideways at 0.5 m/s or more when it ends.

    python experiments/gait_region/noise.py [ARM ...]   (from the repository root;
                                                       default baseline)

Prints one line per arm; analyse.py records every arm that walks 10 s, and every
finished stage of a staged arm, in docs/gait-region.json. Deterministic: the draws are seeded.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from sensitivity import SIDEWAYS, last_stage, lateral_speed_at_end  # noqa: E402

DRAWS, LEVEL, DURATION = 20, 0.01, 20.0  # the bar: 18 of 20 walk


def noise(arm: str, *, draws: int = DRAWS, level: float = LEVEL,
          duration: float = DURATION) -> dict:
    """The arm's best.par under ``draws`` draws of motor noise at ``level``: how many walk
    ``duration`` seconds, and when and how the others fall."""
    return noise_of(last_stage(arm), arm, draws=draws, level=level, duration=duration)


def noise_of(folder: Path, name: str, *, draws: int = DRAWS, level: float = LEVEL,
             duration: float = DURATION) -> dict:
    """`noise` of one run folder (a stage's, say), recorded under ``name``."""
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from gaitopt.tools.robustness import CHECK_SEED, check_problem
    p = build_problem(load_scenario(folder / "scenario.yaml"), init_file=str(folder / "best.par"))
    theta = p.params.mean
    quiet = check_problem(p, duration=duration).simulate(theta[None])
    traj = check_problem(p, duration=duration, draws=draws, motor_noise=level).simulate(
        np.repeat(theta[None], draws, axis=0), draw=np.arange(draws))
    fell = traj.fell | traj.diverged
    return {"arm": name, "draws": draws, "level": level, "duration": duration,
            "seed": CHECK_SEED, "noise_free_end": round(float(quiet.end_time[0]), 4),
            "walked": int((~fell).sum()),
            "sideways": int((fell & (np.abs(lateral_speed_at_end(traj)) >= SIDEWAYS)).sum()),
            "end_time": [round(float(t), 4) for t in traj.end_time]}


def line(rec: dict) -> str:
    falls = sorted(t for t in rec["end_time"] if t < rec["duration"])
    return (f"{rec['arm']}: without noise, ends at {rec['noise_free_end']:g} s; "
            f"{rec['walked']} of {rec['draws']} draws of "
            f"{100 * rec['level']:g} % motor noise walk {rec['duration']:g} s; "
            f"{len(falls)} fall ({rec['sideways']} sideways)"
            + (f", the first at {falls[0]:.2f} s" if falls else ""))


if __name__ == "__main__":
    for arm in sys.argv[1:] or ["baseline"]:
        print(line(noise(arm)))
