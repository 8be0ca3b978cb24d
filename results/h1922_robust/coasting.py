"""Does a gait keep its speed? Forward speed per 2 s of a 30 s noise-free walk, for the gait
and for copies with one push-off or trunk parameter changed (session 6's diagnosis).

    python results/h1922_robust/coasting.py <best.par>

Prints one line per world: the change, when it fell, and its mean forward COM speed over
successive 2 s windows. All worlds run in one batch of the default model (scenarios/h1922.yaml).
"""

import sys

import numpy as np

from gaitopt.params import read_par
from gaitopt.problem import build_problem
from gaitopt.scenario import load_scenario

CHANGES = [("the gait", {})]
for f in (1.05, 1.1, 1.2):
    CHANGES += [(f"soleus.KF x {f}", {"S11111.soleus.KF": f}),
                (f"soleus and gastroc KF x {f}", {"S11111.soleus.KF": f, "S11111.gastroc.KF": f})]
for f in (0.9, 1.1):
    CHANGES.append((f"trunk lean target P0 x {f}", {"lumbar_joints.lumbar_extension-torso.P0": f}))


def main(path: str) -> None:
    problem = build_problem(load_scenario("scenarios/h1922.yaml", ["simulation.duration=30"]))
    par, names = read_par(path), problem.params.names
    base = np.array([par.best[n] for n in names])
    rows = []
    for _, scale in CHANGES:
        x = base.copy()
        for name, factor in scale.items():
            x[names.index(name)] *= factor
        rows.append(np.clip(x, problem.params.lower, problem.params.upper))
    tr = problem.simulate(np.array(rows))
    for k, (label, _) in enumerate(CHANGES):
        v, alive = tr.com_vel[k, :, 0], tr.alive[k]
        bins = [v[(tr.time >= a) & (tr.time < a + 2) & alive].mean()
                for a in range(0, int(tr.end_time[k]) - 1, 2)]
        end = f"falls at {tr.end_time[k]:5.2f} s" if tr.fell[k] else "walks 30 s       "
        print(f"{label:30s} {end}  speed per 2 s [m/s]: " + " ".join(f"{b:.2f}" for b in bins))


if __name__ == "__main__":
    main(sys.argv[1])
