"""How long the vasti take to bear load after heel strike (issue 36). On each scored heel
strike of the reference leg (the report's cycles: 2 dropped, 5 kept): the time until
vasti force reaches FORCE [N], the knee flexion and the vasti's activation then. A run folder
with best.par and scenario.yaml is walked 10 s without noise first (analyse.py's
quiet_walk); a recorded walk (e.g. results/h1922_predictive_ds/walk10s) is read as
it is.

    python experiments/gait_region/vasti_slack.py RUN ...   (from the repository root; a
                                                             folder under results/)

Deterministic.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from analyse import quiet_walk  # noqa: E402

FORCE = 200.0  # N: the vasti bear load


def _measure(walk: Path) -> dict:
    from gaitopt.report.load import load_run
    res = load_run(walk)
    ev, tr = res.evaluation, res.trajectory
    if not ev.ok:
        raise ValueError(f"{walk}: no scored cycles")
    side = ev.legs[0]
    s = side[0]
    strikes = np.array(ev.heel_strikes[side])[ev.config.skip_cycles:ev.config.needed_cycles]
    muscles, dofs = list(tr.muscle_names), list(tr.dof_names)
    vi, kj = muscles.index(f"vasti_{s}"), dofs.index(f"knee_angle_{s}")
    force, act, knee = tr.force[0, :, vi], tr.activation[0, :, vi], tr.qpos[0, :, kj]
    delay, flexion, activation = [], [], []
    for t0 in strikes:
        i0 = int(np.searchsorted(tr.time, t0))
        i = i0 + int(np.argmax(force[i0:] >= FORCE))
        delay.append(round(1000.0 * float(tr.time[i] - tr.time[i0]), 3))
        flexion.append(float(np.degrees(-knee[i])))
        activation.append(float(act[i]))
    return {"strikes": len(strikes), "delay_ms": delay, "knee_deg": flexion,
            "activation": activation}


def vasti_slack(folder: Path) -> dict:
    """_measure on a folder's 10 s walk without noise (walked here if it is a run folder)."""
    if not (folder / "best.par").is_file():
        return _measure(folder)
    with quiet_walk(folder) as out:
        return _measure(out)


if __name__ == "__main__":
    for run in sys.argv[1:]:
        r = vasti_slack(Path(run))
        d, k, a = (np.array(r[x]) for x in ("delay_ms", "knee_deg", "activation"))
        print(f"{run}: {r['strikes']} strikes; {FORCE:g} N after {d.min():.0f}-{d.max():.0f} ms "
              f"(median {np.median(d):.0f}), the knee then at {np.median(k):.1f} deg "
              f"({k.min():.1f}-{k.max():.1f}), vasti activation {np.median(a):.2f}")
