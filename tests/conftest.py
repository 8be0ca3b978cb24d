"""Shared fixtures: the built-in model and the shipped scenario, loaded once."""

from pathlib import Path

import pytest

from gaitopt.model import load_model

ROOT = Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "h1922_gait.yaml"
SCONE_PAR = ROOT / "scenarios" / "init" / "H1922GaitRS2Hfd5.par"
# the shipped walking result (README.md, scenarios/quickstart.yaml)
SHIPPED = ROOT / "results" / "h1922_gait" / "stage9_10s"


@pytest.fixture(scope="session")
def model():
    return load_model("h1922")


@pytest.fixture(scope="session")
def shipped() -> Path:
    """The shipped walking result's run folder."""
    return SHIPPED
