"""Sign conventions of the evaluator on the real model (posed, then one control step)."""

import dataclasses

import numpy as np
import pytest

from gaitopt.controller.protocol import ConstantController
from gaitopt.evaluation import VARIABLES, extract_variables
from gaitopt.simulation import initial_state, simulate
from gaitopt.simulation.config import SimConfig


def _posed(model, pose):
    mj = model.mj.__copy__()
    mj.dof_armature[:] = 1e4  # hold the pose for the step
    held = dataclasses.replace(model, mj=mj)
    q, v = initial_state(held, pose, {}, 1)
    return simulate(held, ConstantController(1, 22, 0.01), q, v,
                    config=SimConfig(duration=0.005))


def test_posed_model_gives_positive_angles_of_the_right_size(model):
    pose = {"hip_flexion_r": 0.3, "hip_adduction_r": 0.1, "hip_rotation_r": 0.2,
            "knee_angle_r": -0.6, "ankle_angle_r": 0.15,
            "hip_flexion_l": 0.3, "hip_adduction_l": 0.1, "hip_rotation_l": 0.2,
            "knee_angle_l": -0.6, "ankle_angle_l": 0.15}
    tr = _posed(model, pose)
    for side in ("right", "left"):
        v = dict(zip(VARIABLES, extract_variables(tr, side=side)[0, 0]))
        assert v["hip_flexion"] == pytest.approx(np.degrees(0.3), abs=0.2)
        assert v["hip_adduction"] == pytest.approx(np.degrees(0.1), abs=0.2)
        assert v["hip_rotation"] == pytest.approx(np.degrees(0.2), abs=0.2)
        assert v["knee_flexion"] == pytest.approx(np.degrees(0.6), abs=0.2)
        assert v["ankle_dorsiflexion"] == pytest.approx(np.degrees(0.15), abs=0.2)


def test_static_loads_give_the_right_moment_signs(model):
    # knee hyperextended past its -3 deg limit: the limit spring flexes it (flexor moment > 0);
    # ankle plantarflexed past -60 deg: the spring dorsiflexes it (dorsiflexor moment > 0)
    tr = _posed(model, {"knee_angle_r": 0.05, "ankle_angle_l": -1.2})
    r = dict(zip(VARIABLES, extract_variables(tr, side="right")[0, 0]))
    left = dict(zip(VARIABLES, extract_variables(tr, side="left")[0, 0]))
    k = 500.0 / model.body_mass
    assert r["knee_flexion_moment"] > 0.9 * k * (0.05 + np.radians(3))
    assert left["ankle_dorsiflexion_moment"] > 0.9 * k * (1.2 - np.radians(60))
