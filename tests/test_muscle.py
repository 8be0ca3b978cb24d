"""The compliant-tendon muscle: curves, single-muscle tests, callbacks inside Batch."""

from __future__ import annotations

import math

import mujoco
import mujoco.batch
import numpy as np
import pytest

from gaitopt.model import default_init_state, load_model, set_pose
from gaitopt.model import muscle as hill
from gaitopt.model.h1922 import build_xml
from gaitopt.tools import calibration as checks


def test_curves_match_the_facts() -> None:
    assert hill.fl(1.0) == 1.0
    assert hill.fl(0.46) == 0.0 and hill.fl(1.81) == 0.0
    assert abs(hill.fl(0.47)) < 0.01 and abs(hill.fl(1.80)) < 0.01
    assert hill.fp(1.0) == 0.0 and hill.fp(1.5) == pytest.approx(0.4535, abs=1e-4)
    assert hill.fv(0.0) == 1.0 and hill.fv(-1.0) == 0.0
    assert hill.fv(-1e-9) == pytest.approx(hill.fv(1e-9), abs=1e-6)
    assert hill.fv(100.0) == pytest.approx(1.6, abs=0.002)
    assert hill.tendon_force(hill.TENDON_STRAIN_AT_FMAX) == pytest.approx(1.0, abs=1e-12)
    assert hill.TENDON_STRAIN_AT_FMAX == pytest.approx(0.0485, abs=1e-4)
    v = np.linspace(-1.2, 1.5, 28)
    np.testing.assert_allclose(hill.fv_array(v), [hill.fv(x) for x in v])
    np.testing.assert_allclose(hill.fl_array(v + 1), [hill.fl(x + 1) for x in v])


def test_isometric_matches_the_analytic_equilibrium_and_strain_at_fmax() -> None:
    rows = checks.isometric((0.7, 1.0, 1.3))
    np.testing.assert_allclose(rows[:, 1], rows[:, 2], rtol=1e-4)
    np.testing.assert_allclose(rows[:, 0], (0.7, 1.0, 1.3), rtol=1e-4)
    lce, f, _, strain = checks.isometric((1.0,), muscle=(2000.0, 0.1, 0.2, 0.0))[0]
    assert f == pytest.approx(2000.0, rel=1e-4)
    assert strain == pytest.approx(0.0485, abs=2e-4)


def test_isokinetic_force_follows_the_force_velocity_curve() -> None:
    rows = checks.isokinetic((-0.5, -0.2, 0.2))
    np.testing.assert_allclose(rows[:, 2], rows[:, 3], rtol=1e-3)
    assert np.all(np.diff(rows[:, 2]) > 0.1)  # shortening weakens, lengthening strengthens
    np.testing.assert_array_equal(np.sign(rows[:, 1]), np.sign(rows[:, 0]))  # fibre follows


def test_quick_release_shortens_at_the_force_velocity_speed() -> None:
    rows = checks.quick_release((0.3, 0.7))
    assert np.all(rows[:, 2] < 0)
    np.testing.assert_allclose(rows[:, 2], rows[:, 3], rtol=0.05, atol=0.002)


def _step_rigid(n: int) -> np.ndarray:
    m = mujoco.MjModel.from_xml_string(build_xml(muscles="rigid", contact="mujoco"))
    d = mujoco.MjData(m)
    d.qpos[2] = 1.0
    d.ctrl[:22] = 0.5
    for _ in range(n):
        mujoco.mj_step(m, d)
    return d.qpos.copy()


def test_callbacks_leave_other_actuators_alone() -> None:
    hill.install()
    with_cb = _step_rigid(50)
    bias, dyn = mujoco.get_mjcb_act_bias(), mujoco.get_mjcb_act_dyn()
    mujoco.set_mjcb_act_bias(None)
    mujoco.set_mjcb_act_dyn(None)
    try:
        without = _step_rigid(50)
    finally:
        mujoco.set_mjcb_act_bias(bias)
        mujoco.set_mjcb_act_dyn(dyn)
    np.testing.assert_array_equal(with_cb, without)
    # a user actuator that is not a gaitopt muscle gets no force
    xml = checks.muscle_xml(1000, 0.1, 0.2, 0.0, length=0.35).replace(str(hill.MAGIC), "7")
    m = mujoco.MjModel.from_xml_string(xml)
    d = mujoco.MjData(m)
    d.act[:] = 1.0, 0.1
    mujoco.mj_forward(m, d)
    assert d.actuator_force[0] == 0.0 and not d.act_dot.any()


def _compliant_batch(K: int, nthread: int, bad: int | None = None) -> tuple:
    model = load_model({"name": "h1922", "muscles": "compliant"})
    m = model.mj
    d = mujoco.MjData(m)
    pos, _ = default_init_state()
    set_pose(model, pos, d)
    d.qpos[model.dof("pelvis_ty")] = 1.0
    b = mujoco.batch.Batch(m, nsim=K, nthread=nthread, persistent=True)
    qpos, act, ctrl = b.bind("qpos"), b.bind("act"), b.bind("ctrl")
    b.reset(stage=mujoco.mjtStage.mjSTAGE_NONE.value)
    qpos[:] = d.qpos
    act[:] = 0.0
    act[:, m.actuator_actadr[model.muscle_ids]] = 0.2
    ctrl[:, model.muscle_ids] = np.linspace(0.05, 0.9, K)[:, None]
    if bad is not None:
        act[bad, m.actuator_actadr[model.muscle_ids[3]] + 1] = np.nan
    try:
        b.step(nstep=40)
    except mujoco.batch.SimulationError:
        pass
    return model, b, qpos.copy(), act.copy()


def test_batch_threads_match_and_start_at_equilibrium() -> None:
    model, _, q1, a1 = _compliant_batch(4, 1)
    _, _, q2, a2 = _compliant_batch(4, 2)
    np.testing.assert_array_equal(q1, q2)
    np.testing.assert_array_equal(a1, a2)
    lce = a1[:, model.mj.actuator_actadr[model.muscle_ids] + 1] / model.lopt
    assert np.all((lce > 0.3) & (lce < 1.8))


def test_non_finite_fibre_state_marks_only_that_world() -> None:
    model, b, qpos, act = _compliant_batch(3, 2, bad=1)
    warn = b.warning[:, :, 1].sum(axis=1)  # (K x mjNWARNING x (lastinfo, number))
    assert warn[1] > 0  # MuJoCo saw the non-finite force and reset that world
    assert warn[0] == 0 and warn[2] == 0
    assert np.isfinite(qpos[[0, 2]]).all() and np.isfinite(act[[0, 2]]).all()


def test_equilibrium_at_the_initial_pose_balances_every_muscle() -> None:
    model = load_model({"name": "h1922", "muscles": "compliant"})
    d = mujoco.MjData(model.mj)
    pos, _ = default_init_state()
    set_pose(model, pos, d)
    mujoco.mj_forward(model.mj, d)
    lmt = d.actuator_length[model.muscle_ids]
    p = hill.params(model.mj, model.muscle_ids)
    lce = hill.equilibrium(p, lmt[None], np.full((1, 22), 0.05))[0]
    for j in range(model.nmuscle):
        muscle = tuple(p[j, :4])
        f_ref, x_ref = checks.static_force(lmt[j], 0.05, muscle)
        assert lce[j] == pytest.approx(x_ref, rel=1e-6), model.muscle_names[j]
        w = p[j, 1] * math.sin(p[j, 3])
        strain = (lmt[j] - math.sqrt(lce[j] ** 2 - w * w) - p[j, 2]) / p[j, 2]
        assert p[j, 0] * hill.tendon_force(strain) == pytest.approx(f_ref, rel=1e-5, abs=1e-6)


def test_simulated_compliant_gait_reads_and_records_the_fibre_state() -> None:
    from pathlib import Path

    from gaitopt.tools.calibration import _scone_problem
    root = Path(__file__).resolve().parents[1]
    problem, theta = _scone_problem(root)
    traj = problem.simulate(theta[None], duration=0.3)
    assert traj.alive[0, -1] and not traj.diverged[0]
    eq = checks.initial_equilibrium(root)
    np.testing.assert_allclose(traj.fiber_length[0, 0], [r[2] for r in eq], rtol=1e-9)
    np.testing.assert_allclose(traj.force[0, 0], [r[5] for r in eq], rtol=1e-6, atol=1e-6)
    # the recorded state is the fibre's, not the rigid (l_mt - l_s) / l_opt
    assert np.abs(traj.fiber_length[0, 0] - [r[3] for r in eq]).max() > 0.05
    v = traj.fiber_velocity[0]
    assert np.isfinite(v).all() and np.abs(v[10:]).max() > 0.1
    fit = problem.fitness(traj)
    assert np.isfinite(fit.total).all()


@pytest.mark.parametrize("u, opensim, hyfydy", [
    # a = 0.3: OpenSim's tau 10 ms x (0.5 + 1.5 a) up, 40 ms / (0.5 + 1.5 a) down;
    # Hyfydy's (u - a)(75 u + 25)
    (0.8, 0.5 / 0.0095, 0.5 * 85.0), (0.1, -0.2 * 0.95 / 0.04, -0.2 * 32.5)])
def test_activation_laws_and_their_mix_give_the_hand_computed_rate(
        u: float, opensim: float, hyfydy: float) -> None:
    def rate(options: dict) -> float:
        model = load_model({"name": "h1922", **options})
        m, d = model.mj, mujoco.MjData(model.mj)
        set_pose(model, default_init_state()[0], d)
        i = model.muscle_ids[0]
        d.act[m.actuator_actadr[i]] = 0.3
        d.ctrl[i] = u
        mujoco.mj_forward(m, d)
        return float(d.act_dot[m.actuator_actadr[i]])
    assert rate({}) == pytest.approx(opensim, rel=1e-12)
    assert rate({"activation": "hyfydy"}) == pytest.approx(hyfydy, rel=1e-12)
    assert rate({"activation_mix": 1.0}) == pytest.approx(hyfydy, rel=1e-12)
    assert rate({"activation_mix": 0.25}) == pytest.approx(0.75 * opensim + 0.25 * hyfydy,
                                                          rel=1e-12)


def _slack_fibre_rate(gap: float, options: dict) -> tuple[float, float, float]:
    """(fibre rate [m/s], v_max l_opt [m/s], timestep) of vasti_r, nearly inactive, with
    its fibre `gap` m longer than its slack tendon leaves room for (below l_opt: no passive
    force), the knee at 5 deg."""
    model = load_model({"name": "h1922", **options})
    m, d = model.mj, mujoco.MjData(model.mj)
    q, _ = default_init_state()
    set_pose(model, {**q, "knee_angle_r": -math.radians(5.0)}, d)
    i = model.muscle("vasti_r")
    lopt, ls, pen, vmax = m.actuator_dynprm[i, 1:5]
    mujoco.mj_forward(m, d)
    path = math.sqrt((d.actuator_length[i] - ls) ** 2 + (lopt * math.sin(pen)) ** 2)
    assert path + gap < lopt
    d.act[m.actuator_actadr[i]] = 0.01
    d.act[m.actuator_actadr[i] + 1] = path + gap
    d.ctrl[i] = 0.01
    mujoco.mj_forward(m, d)
    return float(d.act_dot[m.actuator_actadr[i] + 1]), vmax * lopt, m.opt.timestep


def test_an_inactive_damped_fibre_lags_its_slack_tendon() -> None:
    """The default fibre (damped, as OpenSim's Millard2012EquilibriumMuscle) with a slack
    tendon shortens only as fast as 0.01 x f_L f_V balances its damping: under 0.1 v_max."""
    rate, vmax, _ = _slack_fibre_rate(0.02, {})
    assert -0.1 * vmax < rate < -0.01 * vmax


@pytest.mark.parametrize("gap", [0.02, 5e-4])
def test_a_slack_fibre_shortens_at_least_at_slack_speed_and_stops_on_the_path(
        gap: float) -> None:
    """slack_speed 0.5: -0.5 v_max l_opt, or what closes the gap in one step if less (5e-4
    m: more than the damped fibre's 1.7e-4 m per 2.5 ms step, less than 0.5 v_max's)."""
    rate, vmax, h = _slack_fibre_rate(gap, {"slack_speed": 0.5})
    assert rate == pytest.approx(max(-0.5 * vmax, -gap / h), rel=1e-9)
