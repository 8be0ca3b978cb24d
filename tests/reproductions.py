"""The shipped gaits' fitness as `gaitopt simulate` reproduces it, and its record.

Each shipped gait folder holds `reproduction.json`: the fitness that `gaitopt simulate`
gives for its best.par, the command's arguments and the platform (gaitopt.runfolder.fingerprint)
it ran on. tests/test_shipped.py compares bit for bit where the platform is the same, and
within a stated tolerance against the optimiser's own record (summary.json) anywhere.
After a change that moves the last digits, record them anew on one machine:

    python -m tests.reproductions
"""

from __future__ import annotations

import contextlib
import io
import json
import sys
from pathlib import Path

from gaitopt.cli import main
from gaitopt.runfolder.fingerprint import REPRODUCTION, fingerprint
from tests.shared import ROOT, SHIPPED

ROBUST = ROOT / "results" / "h1922_gait_robust"  # `gaitopt run scenarios/h1922_gait_robust.yaml`
TRACK = ROOT / "results" / "h1922_gait_track"  # `gaitopt run scenarios/h1922_gait_track.yaml`
TRACK_R = ROOT / "results" / "h1922_gait_track_r"  # `... scenarios/h1922_gait_track_r.yaml`
# the study's optimum as a predictive gait (docs/budget-scaling.md): its run folder
PREDICTIVE = ROOT / "results" / "h1922_predictive" / "01_robust30"
# the same with the double-support terms (issue 36, results/h1922_predictive_ds): its run folder
PREDICTIVE_DS = ROOT / "results" / "gait_region" / "double_support_knee_long20b"
# with the knee gate, limit and slack fibre (issue 36, results/h1922_predictive_knee): its stage
PREDICTIVE_KNEE = ROOT / "results" / "gait_region" / "fine_hold012c" / "01_hold012c"
ROBUST_GAITS = {"robust": ROBUST, "track": TRACK, "track_r": TRACK_R, "predictive": PREDICTIVE,
                "predictive_ds": PREDICTIVE_DS, "predictive_knee": PREDICTIVE_KNEE}


def reproduce_args(folder: Path) -> list[str]:
    """`gaitopt simulate` arguments that reproduce a folder's optimiser fitness."""
    summary = json.loads((folder / "summary.json").read_text())
    scenario = folder / summary.get("reproduce_scenario", "scenario.yaml")
    sets = [a for kv in summary.get("reproduce", []) for a in ("--set", kv)]
    return ["simulate", str(scenario), "--params", str(folder / "best.par"), *sets,
            "--json", "--quiet"]


def reproduced_fitness(folder: Path) -> float:
    """The fitness `gaitopt simulate` gives now: over the draws where the run had noise."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(reproduce_args(folder)) == 0
    s = json.loads(out.getvalue().strip().splitlines()[-1])
    return s["draws"]["objective"] if "draws" in s else s["fitness"]


def record(folder: Path) -> dict:
    rel = [a.replace(str(ROOT) + "/", "") for a in reproduce_args(folder)]
    d = {"fitness": reproduced_fitness(folder), "command": ["gaitopt", *rel],
         "platform": fingerprint()}
    (folder / REPRODUCTION).write_text(json.dumps(d, indent=2) + "\n")
    return d


if __name__ == "__main__":
    for f in (SHIPPED, *ROBUST_GAITS.values()):
        d = record(f)
        old = json.loads((f / "summary.json").read_text())["fitness"]
        sys.stdout.write(f"{f.relative_to(ROOT)}: {d['fitness']!r} (optimiser: {old!r}, "
                         f"{(d['fitness'] - old) / old:+.2e})\n")
