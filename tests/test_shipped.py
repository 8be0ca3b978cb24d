"""The shipped walking results reproduce: `gaitopt simulate` on their .par files walks."""

import json
from pathlib import Path

import pytest

from gaitopt.cli import main
from gaitopt.runfolder.fingerprint import REPRODUCTION, describe_difference, fingerprint
from tests.reproductions import (
    PREDICTIVE,
    PREDICTIVE_DS,
    PREDICTIVE_KNEE,
    ROBUST,
    ROBUST_GAITS,
    TRACK,
    TRACK_R,
    reproduced_fitness,
)
from tests.shared import ROOT, SHIPPED


def _simulate(scenario: Path, capsys) -> dict:
    assert main(["simulate", str(scenario), "--params", str(SHIPPED / "best.par"),
                 "--json", "--quiet"]) == 0
    return json.loads(capsys.readouterr().out.strip().splitlines()[-1])


def test_shipped_gait_walks_the_full_10_s(capsys):
    s = _simulate(ROOT / "scenarios" / "h1922_rigid.yaml", capsys)
    assert not s["fell"] and s["simulated_time"] == pytest.approx(10.0)
    assert s["speed"] >= 0.75 and s["distance"] >= 7.5
    assert s["skipped_parameters"] == []


GAITS = [(ROBUST, "h1922.yaml"), (TRACK, "h1922.yaml"), (TRACK_R, "h1922_gait_track_r.yaml"),
         (PREDICTIVE, "h1922.yaml"), (PREDICTIVE_DS, "h1922_predictive_ds.yaml"),
         (PREDICTIVE_KNEE, "h1922_predictive_knee.yaml")]
# (the scenario that has the gait's controller)
IDS = list(ROBUST_GAITS)


@pytest.mark.parametrize(("folder", "scenario"), GAITS, ids=IDS)
def test_robust_gaits_walk_30_s_without_noise(capsys, folder, scenario):
    """Issue 12's first bar, on the default model, beyond the 10 s of the study's protocol."""
    assert main(["simulate", str(ROOT / "scenarios" / scenario), "--params",
                 str(folder / "best.par"), "--duration", "30", "--json", "--quiet"]) == 0
    s = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert not s["fell"] and s["simulated_time"] == pytest.approx(30.0)
    assert s["speed"] >= 0.75 and s["skipped_parameters"] == []


@pytest.mark.parametrize(("name", "run"), [("h1922_predictive_ds", PREDICTIVE_DS),
                                           ("h1922_predictive_knee", PREDICTIVE_KNEE)])
def test_shipped_predictive_gait_is_its_run_folders(name, run):
    """results/<name> ships its run's best.par, and scenarios/<name>.yaml holds the run's
    model and controller: the same free parameters within the same bounds."""
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario

    shipped = ROOT / "results" / name / "best.par"
    assert shipped.read_bytes() == (run / "best.par").read_bytes()
    scenarios = [load_scenario(p) for p in (ROOT / "scenarios" / f"{name}.yaml",
                                            run / "scenario.yaml")]
    assert scenarios[0].model == scenarios[1].model
    ours, theirs = (build_problem(s).params for s in scenarios)
    assert ours.names == theirs.names and len(ours.names) == 106  # H1922RS2v3's 93 and 13
    assert (ours.lower == theirs.lower).all() and (ours.upper == theirs.upper).all()


# Two kinds of reproduction (docs/reliability.md, "What reproduces"):
# - bit for bit, against reproduction.json, where this platform is the one it was recorded
#   on (gaitopt.runfolder.fingerprint: CPU, flags, libc, compiled packages), skipped elsewhere;
# - within a tolerance, against the optimiser's own record (summary.json), anywhere. A
#   difference of one ulp grows about 2.7x per simulated second in these chaotic gaits:
#   from 1e-16, about 2e-12 after 10 s (1.6e-12 measured between an AVX-512 and an AVX2
#   machine) and 1e-3 after 30 s (3e-5 measured). So 1e-6 for the 10 s gait and 1e-2 for
#   the 30 s ones, below what any fall costs (100 x the time cut off: a fall in the last
#   1 % of 30 s adds 1, 12 % of the robust gait's 8.2).
ALL = [SHIPPED, *ROBUST_GAITS.values()]
ALL_IDS = ["rigid", *ROBUST_GAITS]
TOLERANCE = {SHIPPED: 1e-6, ROBUST: 1e-2, TRACK: 1e-2, TRACK_R: 1e-2, PREDICTIVE: 1e-2,
             PREDICTIVE_DS: 1e-2, PREDICTIVE_KNEE: 1e-2}


def _recorded(folder: Path) -> dict:
    return json.loads((folder / REPRODUCTION).read_text())


@pytest.mark.parametrize("folder", ALL, ids=ALL_IDS)
def test_shipped_fitness_reproduces_bit_for_bit_on_its_platform(folder):
    rec = _recorded(folder)
    diff = describe_difference(rec["platform"])
    if diff:
        pytest.skip(f"recorded on another platform: {'; '.join(diff)}")
    assert reproduced_fitness(folder) == rec["fitness"]


@pytest.mark.parametrize("folder", ALL, ids=ALL_IDS)
def test_shipped_fitness_reproduces_within_tolerance_anywhere(folder):
    summary = json.loads((folder / "summary.json").read_text())
    assert reproduced_fitness(folder) == pytest.approx(summary["fitness"], rel=TOLERANCE[folder])
    assert summary.get("stages", [{"validated": True}])[-1]["validated"]


def test_simulate_notes_a_result_made_on_another_platform(tmp_path, capsys):
    """One line on stderr where the fingerprint differs, nothing where it matches."""
    argv = ["simulate", str(ROOT / "scenarios" / "h1922.yaml"), "--duration", "0.05", "--quiet"]
    for cpu, expected in ((None, 0), ("Another CPU 9000", 1)):
        d = tmp_path / f"gait_{expected}"
        d.mkdir()
        (d / "best.par").write_bytes((ROBUST / "best.par").read_bytes())
        rec = {**_recorded(ROBUST), "platform": fingerprint()}  # this platform's, on any
        if cpu:
            rec["platform"]["cpu"] = cpu
        (d / REPRODUCTION).write_text(json.dumps(rec))
        assert main([*argv, "--params", str(d / "best.par")]) == 0
        notes = [ln for ln in capsys.readouterr().err.splitlines() if ln.startswith("note:")]
        assert len(notes) == expected
    assert "was made on another platform (cpu" in notes[0] and "Another CPU 9000" in notes[0]
