"""Divergence detection: every blow-up is caught, whichever DOF or actuator MuJoCo names.

MuJoCo's warnings record (lastinfo, number); lastinfo is the index of the DOF or
actuator, so a blow-up at index 0 reads 0 there. These tests put a blow-up at
index 0 and at the last index of each and check that only that world is flagged.
"""

import dataclasses

import numpy as np
import pytest

from gaitopt.controller.protocol import ConstantController
from gaitopt.model import default_init_state
from gaitopt.simulation import QVEL_LIMIT, initial_state, simulate
from gaitopt.simulation.config import SimConfig

_CFG = SimConfig(duration=0.1)


def _worlds(model, k=3):
    pos, vel = default_init_state()
    return initial_state(model, pos, vel, k)


class _FaultyController(ConstantController):
    """Constant excitations, except NaN at one input of world 1 from the 5th call on."""

    def __init__(self, muscle: int | None = None, lumbar: int | None = None) -> None:
        super().__init__(3, 22, 0.05)
        self._calls, self._muscle, self._lumbar = 0, muscle, lumbar

    def step(self, obs):
        self._calls += 1
        u, tau = self._u.copy(), self._tau.copy()
        if self._calls >= 5:
            if self._muscle is not None:
                u[1, self._muscle] = np.nan
            if self._lumbar is not None:
                tau[1, self._lumbar] = np.nan
        return u, tau


@pytest.mark.parametrize("dof", [0, 18])
def test_blow_up_at_first_and_last_dof_is_flagged(model, dof):
    assert model.mj.nv == 19
    q, v = _worlds(model)
    v[1, dof] = 1e12  # MuJoCo warns at this DOF and resets the world to a finite state
    tr = simulate(model, ConstantController(3, 22, 0.05), q, v, config=_CFG)
    assert tr.diverged.tolist() == [False, True, False]
    assert tr.end_time[1] < 0.01 and not tr.alive[1, 2:].any()


@pytest.mark.parametrize("inputs", [{"muscle": 0}, {"lumbar": 2}])
def test_bad_control_at_first_and_last_actuator_is_flagged(model, inputs):
    """A NaN excitation of actuator 0 or torque of the last driven actuator (24):
    MuJoCo zeroes the controls and warns; the world is flagged, not scored."""
    assert model.muscle_ids[0] == 0 and model.lumbar_ids[-1] == 24
    q, v = _worlds(model)
    tr = simulate(model, _FaultyController(**inputs), q, v, config=_CFG)
    assert tr.diverged.tolist() == [False, True, False]
    assert 0.02 <= tr.end_time[1] <= 0.04


def test_blow_up_at_the_last_actuator_is_flagged(model):
    """Actuator 46 (a joint-limit actuator, the last one) produces a NaN force."""
    mj = model.mj.__copy__()
    last = mj.nu - 1
    mj.actuator_gainprm[last, 0] = np.nan
    mj.actuator_biasprm[last, :3] = np.nan
    bad = dataclasses.replace(model, mj=mj)
    q, v = _worlds(bad, 1)
    tr = simulate(bad, ConstantController(1, 22, 0.05), q, v, config=_CFG)
    assert tr.diverged.tolist() == [True]


def test_runaway_speed_is_flagged_without_a_warning(model):
    """A finite speed above the limit (MuJoCo only warns above 1e10) is divergence."""
    q, v = _worlds(model)
    v[1, model.dof("pelvis_tx")] = 2 * QVEL_LIMIT
    tr = simulate(model, ConstantController(3, 22, 0.05), q, v, config=_CFG)
    assert tr.diverged.tolist() == [False, True, False]
