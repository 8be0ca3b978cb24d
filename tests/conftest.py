"""Shared fixtures: the rigid model and the shipped gait (paths: tests/shared.py)."""

from pathlib import Path

import pytest

from gaitopt.model import load_model
from gaitopt.model.h1922 import RIGID
from tests.shared import SHIPPED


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
