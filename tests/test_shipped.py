"""The shipped walking results reproduce: `gaitopt simulate` on their .par files walks."""

import json
from pathlib import Path

import pytest

from gaitopt.cli import main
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


def test_shipped_gait_reproduces_the_optimisers_fitness(capsys):
    summary = json.loads((SHIPPED / "summary.json").read_text())
    s = _simulate(SHIPPED / "scenario.yaml", capsys)
    # the .par holds every double exactly (17 digits), so the numbers are the optimiser's
    assert s["fitness"] == summary["fitness"]
    assert s["distance"] == summary["distance"]
    assert s["fell"] == summary["fell"]


ROBUST = ROOT / "results" / "h1922_gait_robust"  # `gaitopt run scenarios/h1922_gait_robust.yaml`
TRACK = ROOT / "results" / "h1922_gait_track"  # `gaitopt run scenarios/h1922_gait_track.yaml`
TRACK_R = ROOT / "results" / "h1922_gait_track_r"  # `... scenarios/h1922_gait_track_r.yaml`
GAITS = [(ROBUST, "h1922.yaml"), (TRACK, "h1922.yaml"),
         (TRACK_R, "h1922_gait_track_r.yaml")]  # the scenario that has the gait's controller
IDS = ["robust", "track", "track_r"]


@pytest.mark.parametrize(("folder", "scenario"), GAITS, ids=IDS)
def test_robust_gaits_walk_30_s_without_noise(capsys, folder, scenario):
    """Issue 12's first bar, on the default model, beyond the 10 s of the study's protocol."""
    assert main(["simulate", str(ROOT / "scenarios" / scenario), "--params",
                 str(folder / "best.par"), "--duration", "30", "--json", "--quiet"]) == 0
    s = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert not s["fell"] and s["simulated_time"] == pytest.approx(30.0)
    assert s["speed"] >= 0.75 and s["skipped_parameters"] == []


@pytest.mark.parametrize("folder", [g for g, _ in GAITS], ids=IDS)
def test_robust_gaits_reproduce_their_validated_fitness(capsys, folder):
    summary = json.loads((folder / "summary.json").read_text())
    sets = [a for kv in summary["reproduce"] for a in ("--set", kv)]
    assert main(["simulate", str(folder / summary["reproduce_scenario"]), "--params",
                 str(folder / "best.par"), *sets, "--json", "--quiet"]) == 0
    s = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert s["draws"]["objective"] == summary["fitness"]
    assert summary["stages"][-1]["validated"]
