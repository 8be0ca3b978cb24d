"""The lockstep batch simulator: ground placement, weight bearing, falls, determinism."""

import dataclasses

import numpy as np
import pytest

from gaitopt.controller.protocol import ConstantController
from gaitopt.errors import GaitoptError
from gaitopt.model import default_init_state
from gaitopt.simulation import initial_state, simulate
from gaitopt.simulation.config import SimConfig


def _stiff_joints(model):
    """A copy of the model whose DOFs, except pelvis_ty, barely move (huge armature).

    Armature adds to the mass matrix, so the vertical dynamics and the contact solve
    stay consistent (heavy joint damping would not: Euler treats it implicitly).
    """
    mj = model.mj.__copy__()
    mj.dof_armature[:] = 1e4
    mj.dof_armature[model.dof("pelvis_ty")] = 0.0
    return dataclasses.replace(model, mj=mj)


def test_feet_carry_body_weight_after_settling(model):
    held = _stiff_joints(model)
    q, v = initial_state(held, {"knee_angle_r": -0.1, "knee_angle_l": -0.1}, {}, 1)
    tr = simulate(held, ConstantController(1, 22, 0.01), q, v,
                  config=SimConfig(duration=1.0, initial_load=0.8))
    fz = tr.grf[0, :, :, 2].sum(axis=1)
    assert not tr.fell[0]
    assert fz[-20:].mean() == pytest.approx(model.body_weight, rel=0.05)
    assert (tr.grf[0, -1, :, 2] > 0.4 * model.body_weight).all()  # both feet share it


def test_initial_placement_puts_feet_on_the_ground(model):
    """Each pose gets its own pelvis height: feet a few mm into the ground, no launch."""
    pos, vel = default_init_state()
    q, v = initial_state(model, pos, {}, 2)
    q[1, model.dof("ankle_angle_r")] += 0.1  # a different pose needs a different height
    tr = simulate(model, ConstantController(2, 22, 0.05), q, v, config=SimConfig(duration=0.1))
    ty = tr.qpos[:, 0, model.dof("pelvis_ty")]
    assert ty[0] != ty[1] and abs(ty[0] - pos["pelvis_ty"]) < 0.05
    fz = tr.grf[:, :, :, 2].sum(axis=2)
    assert (fz[:, 0] > 0).all() and fz.max() < 3 * model.body_weight


def test_no_excitation_falls_and_is_detected(model):
    pos, vel = default_init_state()
    q, v = initial_state(model, pos, vel, 1)
    tr = simulate(model, ConstantController(1, 22, 0.01), q, v, config=SimConfig(duration=2.0))
    assert tr.fell[0] and not tr.diverged[0]
    assert 0.05 < tr.end_time[0] < 2.0
    stop = np.flatnonzero(~tr.alive[0])[0]
    assert (tr.qpos[0, stop:] == tr.qpos[0, stop - 1]).all()  # held after the fall
    com = tr.com_pos[0, :stop, 2]
    assert com[-1] < 0.87 * com[0]


def _three_worlds(model):
    pos, vel = default_init_state()
    off = np.zeros((3, 19))
    off[1, model.dof("hip_flexion_r")] = 0.05
    off[2, model.dof("knee_angle_l")] = -0.1
    return initial_state(model, pos, vel, 3, off)


def test_determinism_and_batch_equals_single_worlds(model):
    q, v = _three_worlds(model)
    cfg = SimConfig(duration=0.4)
    a = simulate(model, ConstantController(3, 22, 0.05), q, v, config=cfg)
    b = simulate(model, ConstantController(3, 22, 0.05), q, v, config=cfg)
    for f in ("qpos", "qvel", "grf", "activation", "force", "head_acc"):
        np.testing.assert_array_equal(getattr(a, f), getattr(b, f))
    for k in range(3):
        one = simulate(model, ConstantController(1, 22, 0.05), q[k:k + 1], v[k:k + 1], config=cfg)
        np.testing.assert_array_equal(one.qpos[0], a.qpos[k])


def test_divergent_world_is_isolated(model):
    q, v = _three_worlds(model)
    v[1, model.dof("knee_angle_r")] = 1e12  # blows up
    tr = simulate(model, ConstantController(3, 22, 0.05), q, v, config=SimConfig(duration=0.2))
    assert tr.diverged.tolist() == [False, True, False]
    assert np.isfinite(tr.qpos[[0, 2]]).all()


def test_recording_rate_and_shapes(model):
    q, v = _three_worlds(model)
    tr = simulate(model, ConstantController(3, 22), q, v,
                  config=SimConfig(duration=0.1, record_rate=100.0))
    assert tr.time.shape == (11,) and tr.qpos.shape == (3, 11, 19)
    assert tr.grf.shape == (3, 11, 2, 3) and tr.activation.shape == (3, 11, 22)
    np.testing.assert_allclose(np.diff(tr.time), 0.01)


def test_bad_rates_are_reported():
    with pytest.raises(GaitoptError, match=r"^simulation.control_rate: 300.0 Hz is not a whole "
                                           r"number of 2.5 ms timesteps$"):
        SimConfig(control_rate=300.0, record_rate=100.0).substeps(0.0025)
    with pytest.raises(GaitoptError, match=r"^simulation.record_rate: 70.0 Hz must divide "
                                           r"control_rate 200.0 Hz$"):
        SimConfig(record_rate=70.0)


@pytest.mark.parametrize("overrides, message", [
    (["simulation.record_rate=70"], "simulation.record_rate: 70.0 Hz must divide control_rate "
     "200.0 Hz"),
    (["simulation.control_rate=300", "simulation.record_rate=100"],
     "simulation.control_rate: 300.0 Hz is not a whole number of 2.5 ms timesteps"),
    (["simulation.timestep=0.003"],
     "simulation.control_rate: 200.0 Hz is not a whole number of 3 ms timesteps"),
])
def test_bad_rates_fail_when_the_scenario_loads(overrides, message):
    """Rates are checked against the timestep (the model's or `simulation.timestep`) by
    the loader, before any model is compiled, and the error names the file."""
    from gaitopt.errors import ScenarioError
    from gaitopt.problem.scenario import load_scenario
    from tests.shared import SCENARIO
    with pytest.raises(ScenarioError) as e:
        load_scenario(SCENARIO, overrides)
    assert str(e.value) == f"{SCENARIO}: {message}"


def test_selected_channels_match_a_full_recording(model):
    """Recording fewer channels changes no number; a stopped world's row holds its last
    alive sample in every channel; the others have no samples."""
    pos, vel = default_init_state()
    q, v = initial_state(model, pos, vel, 2)
    v[1] = 0.0  # world 1 starts still, world 0 pitches forward: they fall at different times
    ctrl = [ConstantController(2, 22, e) for e in (0.01, 0.01)]
    cfg = SimConfig(duration=1.5, record_rate=100.0)
    full = simulate(model, ctrl[0], q, v, config=cfg)
    few = simulate(model, ctrl[1], q, v, config=cfg, channels=("qpos", "grf"))
    assert full.fell.all() and full.end_time[0] != full.end_time[1]
    np.testing.assert_array_equal(few.qpos, full.qpos)
    np.testing.assert_array_equal(few.grf, full.grf)
    np.testing.assert_array_equal(few.alive, full.alive)
    assert few.activation.shape == (2, 0, 22) and few.com_pos.shape == (2, 0, 3)
    for k in range(2):
        last = np.flatnonzero(full.alive[k])[-1]
        for f in ("qpos", "activation", "grf", "actuator_moment"):
            x = getattr(full, f)[k]
            assert (x[last + 1:] == x[last]).all() and not (x[last] == 0).all()
    with pytest.raises(GaitoptError, match="unknown channel 'qpoz'"):
        simulate(model, ctrl[0], q, v, config=SimConfig(duration=0.01), channels=("qpoz",))


def test_engine_settings_apply_to_a_copy_and_are_checked(model):
    from gaitopt.errors import ScenarioError
    from gaitopt.problem.scenario import load_scenario
    from tests.shared import SCENARIO
    cfg = SimConfig(solver_tolerance=1e-5, solver_iterations=10, integrator="euler",
                    cone="elliptic", timestep=0.005)
    mj = cfg.engine_model(model.mj)
    assert (mj.opt.tolerance, mj.opt.iterations, mj.opt.timestep) == (1e-5, 10, 0.005)
    assert mj.opt.integrator == 0 and mj.opt.cone == 1  # mjINT_EULER, mjCONE_ELLIPTIC
    assert model.mj.opt.tolerance == 1e-8 and model.mj.opt.timestep == 0.0025  # untouched
    assert SimConfig().engine_model(model.mj) is model.mj
    assert cfg.substeps(mj.opt.timestep) == 1  # 5 ms: one step per 200 Hz control step
    q, v = initial_state(model, *default_init_state(), 1)
    coarse = simulate(model, ConstantController(1, 22, 0.05), q, v,
                      config=dataclasses.replace(cfg, duration=0.1))
    fine = simulate(model, ConstantController(1, 22, 0.05), q, v, config=SimConfig(duration=0.1))
    assert np.isfinite(coarse.qpos).all() and not np.array_equal(coarse.qpos, fine.qpos)
    with pytest.raises(ScenarioError, match="simulation.integrator: expected euler"):
        load_scenario(SCENARIO, ["simulation.integrator=rk4"])
    with pytest.raises(ScenarioError, match="simulation.solver_iterations"):
        SimConfig(solver_iterations=0)


def test_world_groups_side_by_side_change_no_number():
    """Problem.simulate's groups (one per thread, run side by side) give the numbers of
    one batch bit for bit, a group of a single world included."""
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from gaitopt.simulation import world_groups
    from tests.shared import SCENARIO
    assert [len(g) for g in world_groups(5, SimConfig(nthread=2))] == [3, 2]
    assert [len(g) for g in world_groups(3, SimConfig(nthread=3))] == [1, 1, 1]
    assert len(world_groups(8, SimConfig(nthread=2, overlap=False))) == 1
    p = build_problem(load_scenario(SCENARIO, ["simulation.duration=0.3"]))
    theta = p.params.mean + 0.3 * p.params.std * np.random.default_rng(3).standard_normal(
        (3, len(p.params)))
    runs = []
    for overlap in (True, False):  # three groups of one world, then one group of three
        sim = dataclasses.replace(p.scenario.simulation, nthread=3, overlap=overlap)
        q = dataclasses.replace(p, scenario=dataclasses.replace(p.scenario, simulation=sim))
        runs.append(q.simulate(theta))
    for f in ("qpos", "excitation", "grf", "gait_state", "alive", "end_time"):
        np.testing.assert_array_equal(getattr(runs[0], f), getattr(runs[1], f))


def test_dropping_fallen_worlds_from_the_controller_changes_no_number(monkeypatch):
    from gaitopt.controller import ReflexController
    from gaitopt.controller.params import read_par
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from tests.shared import SCENARIO, SHIPPED
    p = build_problem(load_scenario(SCENARIO, ["simulation.duration=1.2",
                                               "simulation.overlap=false"]))
    par = read_par(SHIPPED / "best.par")
    theta = np.tile([par.best[n] for n in p.params.names], (6, 1))
    theta[1:] += 5.0 * p.params.std * np.random.default_rng(3).standard_normal((5, theta.shape[1]))
    selected = []
    select = ReflexController.select
    monkeypatch.setattr(ReflexController, "select",
                        lambda self, keep: selected.append(len(keep)) or select(self, keep))
    fast = p.simulate(theta)
    monkeypatch.delattr(ReflexController, "select")
    full = p.simulate(theta)
    assert selected and selected[-1] == 1  # it did drop worlds, down to the lone walker
    assert full.fell.tolist() == [False] + [True] * 5
    for f in ("qpos", "excitation", "activation", "gait_state", "alive", "end_time"):
        np.testing.assert_array_equal(getattr(fast, f), getattr(full, f))


def test_pyramidal_cone_is_refused_with_hunt_crossley_contact():
    """The fitted creep (solreffriction) acts on elliptic cones only (docs/physics.md)."""
    from gaitopt.errors import ScenarioError
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from tests.shared import ROOT, SCENARIO

    default = load_scenario(ROOT / "scenarios" / "h1922.yaml", ["simulation.cone=pyramidal"])
    with pytest.raises(ScenarioError, match="h1922.yaml: simulation.cone: pyramidal drops the "
                                            "contact pairs' fitted friction creep"):
        build_problem(default)
    rigid = build_problem(load_scenario(SCENARIO, ["simulation.cone=pyramidal"]))
    assert rigid.model.mj.npair == 0
