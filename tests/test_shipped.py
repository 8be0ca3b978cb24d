"""The shipped walking result reproduces: `gaitopt simulate` on its .par walks 10 s."""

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
