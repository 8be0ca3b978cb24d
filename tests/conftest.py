"""Shared fixtures: the built-in model and the shipped scenario, loaded once."""

from pathlib import Path

import pytest

from gaitopt.h1922 import RIGID
from gaitopt.model import load_model

ROOT = Path(__file__).resolve().parents[1]
# the shipped stage-9 gait's scenario: rigid tendons (the default model is compliant)
SCENARIO = ROOT / "scenarios" / "h1922_rigid.yaml"
SCONE_PAR = ROOT / "scenarios" / "init" / "H1922GaitRS2Hfd5.par"
# the shipped walking result (README.md, scenarios/quickstart.yaml)
SHIPPED = ROOT / "results" / "h1922_gait" / "stage9_10s"


@pytest.fixture(scope="session")
def model():
    """The rigid-tendon model: MuJoCo's muscles, checked by hand in tests/test_model.py.

    The default model (compliant tendons) is checked in tests/test_muscle.py.
    """
    return load_model(RIGID)


@pytest.fixture(scope="session")
def shipped() -> Path:
    """The shipped walking result's run folder."""
    return SHIPPED
