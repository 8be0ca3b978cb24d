"""Pelvis assistance (`simulation.assist`): the PD law, the default's bits, batch-mates, errors."""

import dataclasses

import mujoco.batch
import numpy as np
import pytest

from gaitopt.controller.protocol import ConstantController
from gaitopt.errors import ScenarioError
from gaitopt.model import default_init_state
from gaitopt.simulation import initial_state, simulate
from gaitopt.simulation.assist import AssistConfig, PelvisAssist
from gaitopt.simulation.config import SimConfig
from gaitopt.simulation.trajectory import ARRAY_FIELDS, Trajectory

GAINS = dict(kp_height=1000.0, kd_height=100.0, kp_list=200.0, kd_list=20.0)


def test_force_on_a_hand_set_pelvis_state_is_the_pd_value(model):
    b = mujoco.batch.Batch(model.mj, nsim=3, nthread=1, persistent=True)
    ty, lst = model.dof("pelvis_ty"), model.dof("pelvis_list")
    qpos, qvel = np.zeros((3, model.mj.nv)), np.zeros((3, model.mj.nv))
    qpos[:, ty], qvel[:, ty] = [0.85, 0.95, 0.85], [-0.2, 0.0, -0.2]
    qpos[:, lst], qvel[:, lst] = 0.1, 0.5
    a = PelvisAssist(AssistConfig(height=0.9, scale=0.5, **GAINS), b, ty, lst, np.ones(3))
    a.apply(qpos, qvel, np.array([True, True, False]))
    qfrc = b.bind("qfrc_applied")
    # 0.5 x (1000 x 0.05 + 100 x 0.2); above the target: no pull down; stopped: nothing
    assert qfrc[:, ty] == pytest.approx([35.0, 0.0, 0.0], rel=1e-12)
    assert qfrc[:, lst] == pytest.approx([-15.0, -15.0, 0.0], rel=1e-12)  # 0.5 x (-20 - 10)
    others = np.delete(np.arange(model.mj.nv), [ty, lst])
    assert (qfrc[:, others] == 0).all()
    qpos[:, ty] = 0.9  # a second step: only the damping pushes
    a.apply(qpos, qvel, np.array([True, True, False]))
    f, tau = a.means()
    assert f == pytest.approx([(35.0 + 10.0) / 2, 0.0, 0.0], rel=1e-12)
    assert tau == pytest.approx([15.0, 15.0, 0.0], rel=1e-12)


def test_initial_height_is_each_worlds_own(model):
    b = mujoco.batch.Batch(model.mj, nsim=2, nthread=1, persistent=True)
    ty, lst = model.dof("pelvis_ty"), model.dof("pelvis_list")
    a = PelvisAssist(AssistConfig(**GAINS), b, ty, lst, np.array([0.9, 0.8]))
    qpos = np.zeros((2, model.mj.nv))
    qpos[:, ty] = 0.85
    f, _ = a.forces(qpos, np.zeros_like(qpos))
    assert f == pytest.approx([50.0, 0.0], rel=1e-12)  # 1000 x 0.05; above its own target


def _worlds(model, n=3):
    pos, vel = default_init_state()
    off = np.zeros((n, 19))
    off[1:, model.dof("hip_flexion_r")] = 0.05
    off[2:, model.dof("knee_angle_l")] = -0.1
    return initial_state(model, pos, vel, n, off)


def _run(model, q, v, assist, duration=0.6):
    return simulate(model, ConstantController(len(q), 22, 0.05), q, v,
                    config=SimConfig(duration=duration, assist=assist))


def test_scale_zero_or_no_key_is_the_unassisted_simulation_bit_for_bit(model):
    q, v = _worlds(model)
    plain = _run(model, q, v, None)
    off = _run(model, q, v, AssistConfig(scale=0.0))
    for f in ARRAY_FIELDS:
        np.testing.assert_array_equal(getattr(off, f), getattr(plain, f), err_msg=f)
    assert (plain.assist_force == 0).all() and (plain.assist_moment == 0).all()
    on = _run(model, q, v, AssistConfig(scale=1.0))  # the same worlds, helped
    assert not np.array_equal(on.qpos, plain.qpos)
    assert (on.assist_force > 0).all() and (on.assist_moment > 0).all()


def test_a_worlds_assisted_numbers_do_not_depend_on_its_batch_mates(model):
    q, v = _worlds(model, 4)
    v[3, model.dof("knee_angle_r")] = 1e12  # a mate that blows up at once
    help_ = AssistConfig(scale=0.7)  # each world its own target height
    batch = _run(model, q, v, help_, duration=1.0)
    assert batch.diverged.tolist() == [False, False, False, True]
    rev = _run(model, q[::-1].copy(), v[::-1].copy(), help_, duration=1.0)
    for k in range(3):
        one = _run(model, q[k:k + 1], v[k:k + 1], help_, duration=1.0)
        for f in ARRAY_FIELDS:
            if f != "time":
                np.testing.assert_array_equal(getattr(one, f)[0], getattr(batch, f)[k],
                                              err_msg=f)
                np.testing.assert_array_equal(getattr(rev, f)[3 - k], getattr(batch, f)[k],
                                              err_msg=f)


def test_trajectory_files_keep_the_assist_and_older_files_read_zero(model, tmp_path):
    q, v = _worlds(model, 2)
    tr = _run(model, q, v, AssistConfig(), duration=0.1)
    tr.save(tmp_path / "t.npz")
    back = Trajectory.load(tmp_path / "t.npz")
    np.testing.assert_array_equal(back.assist_force, tr.assist_force)
    assert (back.assist_force > 0).all()
    with np.load(tmp_path / "t.npz") as z:
        old = {k: z[k] for k in z.files if not k.startswith("assist_")}
    np.savez(tmp_path / "old.npz", **old)
    assert Trajectory.load(tmp_path / "old.npz").assist_moment.tolist() == [0.0, 0.0]
    assert Trajectory.concat([tr, tr.world(1)]).assist_force.tolist() == [
        *tr.assist_force, tr.assist_force[1]]


@pytest.mark.parametrize("override, message", [
    ("simulation.assist.kp_hieght=3",
     "simulation.assist.kp_hieght: unknown key (did you mean 'kp_height'?)"),
    ("simulation.assist=3", "simulation.assist: expected a mapping, got 3"),
    ("simulation.assist.scale=1.5",
     "simulation.assist.scale: expected a number in [0, 1], got 1.5"),
    ("simulation.assist.height=tall", "simulation.assist.height: expected 'initial' or a "
     "pelvis height in (0, 3] m, got 'tall'"),
    ("simulation.assist.kd_list=-1",
     "simulation.assist.kd_list: expected a number in [0, 100000], got -1"),
])
def test_a_malformed_assist_key_is_a_one_line_error_naming_it(override, message):
    from gaitopt.problem.scenario import load_scenario
    from tests.shared import SCENARIO
    with pytest.raises(ScenarioError) as e:
        load_scenario(SCENARIO, [override])
    assert str(e.value) == f"{SCENARIO}: {message}"


def test_an_assist_made_in_code_is_checked_too():
    with pytest.raises(ScenarioError, match=r"^simulation.assist.scale: expected a number in "):
        AssistConfig(scale=-0.1)
    with pytest.raises(ScenarioError, match=r"^simulation.assist.height: expected 'initial'"):
        dataclasses.replace(AssistConfig(), height="low")
