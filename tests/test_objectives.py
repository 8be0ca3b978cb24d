"""Objective terms on synthetic recordings, against hand computations."""

import dataclasses

import numpy as np
import pytest

from gaitopt.problem.objectives import (
    BASAL,
    ObjectiveConfig,
    cost_of_transport,
    distance,
    fitness,
    fitness_channels,
    foot_ground_impact,
    head_stability,
    metabolic_power,
    muscle_activity,
)
from gaitopt.simulation.trajectory import Trajectory


def synthetic(model, K=2, T=101, dt=0.01, speed=1.2):
    t = np.arange(T) * dt
    z = lambda *s: np.zeros((K, T) + s)  # noqa: E731
    com = z(3)
    com[:, :, 0] = speed * t
    com[:, :, 2] = 0.95
    return Trajectory(dof_names=model.dof_names, muscle_names=model.muscle_names,
                      body_mass=model.body_mass, time=t, qpos=z(19), qvel=z(19),
                      excitation=z(22) + 0.01, activation=z(22) + 0.01, force=z(22),
                      fiber_length=z(22) + 1.0, fiber_velocity=z(22), grf=z(2, 3),
                      head_acc=z(3), com_pos=com, com_vel=z(3), actuator_moment=z(19),
                      passive_moment=z(19), gait_state=np.zeros((K, T, 2), np.int8),
                      alive=np.ones((K, T), bool), fell=np.zeros(K, bool),
                      diverged=np.zeros(K, bool), end_time=np.full(K, t[-1]))


def test_constant_velocity_head_gives_zero_headstab(model):
    assert head_stability(synthetic(model)) == pytest.approx([0.0, 0.0])


def test_headstab_hand_computation(model):
    tr = synthetic(model)
    tr.head_acc[0, :, :] = [1.0, -2.0, 0.5]  # |a| sum 3.5 for 1 s over 1.2 m
    assert head_stability(tr)[0] == pytest.approx(3.5 * 1.0 / 1.2)


def test_ramp_grf_gives_known_fgimpact(model):
    tr = synthetic(model)
    bw = model.body_weight
    tr.grf[0, :, 0, 2] = np.linspace(0, 1.0, 101) * bw  # 0 -> 1 BW vertical, right foot
    tr.grf[0, :, 1, 0] = np.linspace(0, -0.2, 101) * bw  # AP on the left foot
    assert foot_ground_impact(tr)[0] == pytest.approx((1.0 + 0.2) / 1.2)
    assert foot_ground_impact(tr)[1] == 0.0


def test_musact_hand_computation(model):
    tr = synthetic(model)
    tr.activation[1] = 0.5
    # integral of sum a^2 over 1 s: 22 x 0.25 (the first sample has no interval)
    assert muscle_activity(tr)[1] == pytest.approx(22 * 0.25 * 1.0 / 1.2)


def test_metabolics_hand_worked_points(model):
    i = model.muscle("vasti_r")
    mass = model.fmax[i] / 0.25e6 * 1059.7 * model.lopt[i]
    u = np.full(22, 1.0)
    # isometric at l_opt, full excitation and activation: r' = 0.5, A = 1:
    # AM = 1.5 (128 x 0.5 + 25) = 133.5 W/kg; shortening heat 0; work 0
    p = metabolic_power(model, u, u, np.ones(22), np.zeros(22))
    assert p[i] == pytest.approx(133.5 * mass)
    # shortening at 1 l_opt/s: Sdot = 1.5 (25 x 0.5 + 15.3 x 0.5) = 30.225 W/kg;
    # work = F_active v / m with F_active = Fmax fV(-0.1) = Fmax 0.81
    V = np.full(22, -1.0)
    p = metabolic_power(model, u, u, np.ones(22), V)
    work = model.fmax[i] * 0.81 * model.lopt[i] / mass
    assert p[i] == pytest.approx((133.5 + 30.225 + work) * mass)
    # minimal excitation: heat floored at 1 W/kg
    tiny = np.full(22, 0.0)
    assert metabolic_power(model, tiny, tiny, np.ones(22), np.zeros(22))[i] == pytest.approx(mass)


def test_cot_includes_basal_rate(model):
    tr = synthetic(model)
    tr = dataclasses.replace(tr, excitation=np.zeros_like(tr.excitation),
                             activation=np.zeros_like(tr.activation))
    mass_m = model.fmax / 0.25e6 * 1059.7 * model.lopt
    expected = (1.2 * model.body_mass + mass_m.sum()) * 1.0 / (model.body_mass * 1.2)
    assert cost_of_transport(model, tr) == pytest.approx([expected] * 2)


def test_penalties_and_failed_simulations(model):
    tr = synthetic(model, K=3)
    tr.end_time[1] = 0.25
    tr.fell[1] = True
    tr.alive[1, 26:] = False
    tr.diverged[2] = True
    cfg = ObjectiveConfig(weights={"CoT": 1.0})
    fit = fitness(model, tr, config=cfg, duration=1.0)
    assert fit.terms["fall"][1] == pytest.approx(100 * 0.75)
    assert fit.terms["fall"][0] == 0.0 and fit.terms["speed"][0] == 0.0
    assert fit.total[2] == cfg.failure_fitness  # penalised, not averaged away
    slow = synthetic(model, K=1, speed=0.5)
    fit = fitness(model, slow, config=cfg, duration=1.0)
    assert fit.terms["speed"][0] == pytest.approx(100 * (1 - 0.5 / 0.75))


def test_knee_penalty_is_the_mean_limit_moment_while_alive(model):
    """KneeExt: |knee limit moment| [Nm], averaged over both knees and the walk's samples."""
    tr = synthetic(model, K=2)
    kr, kl = (model.dof_names.index(f"knee_angle_{s}") for s in "rl")
    tr.passive_moment[:, :, kr] = -10.0  # the extension limit pushes toward flexion
    tr.passive_moment[:, 51:, kl] = 4.0
    tr.alive[1, 51:] = False  # world 1 stopped before its left knee loaded
    assert "knee" not in fitness(model, tr, config=ObjectiveConfig(), duration=1.0).terms
    cfg = ObjectiveConfig(knee_penalty=2.0)
    fit = fitness(model, tr, config=cfg, duration=1.0)
    # world 0: (10 + 4 x 50 of 100 weighted samples) / 2; world 1: 10 / 2 while alive
    np.testing.assert_allclose(fit.terms["knee"], [2.0 * (10 + 4 * 0.5) / 2, 2.0 * 5.0],
                               rtol=1e-12)
    assert "passive_moment" in fitness_channels(cfg)
    assert "passive_moment" not in fitness_channels(ObjectiveConfig())


def test_exptrack_is_passed_in(model):
    """objectives knows no reference curves: ExpTrack is the caller's criterion."""
    tr = synthetic(model, K=2)
    cfg = ObjectiveConfig(weights={"ExpTrack": 2.0})
    fit = fitness(model, tr, config=cfg, duration=1.0, exptrack=lambda t: np.array([1.5, 3.0]))
    np.testing.assert_array_equal(fit.raw["ExpTrack"], [1.5, 3.0])
    np.testing.assert_array_equal(fit.terms["ExpTrack"], [3.0, 6.0])
    with pytest.raises(ValueError, match="ExpTrack is weighted but no `exptrack` criterion"):
        fitness(model, tr, config=cfg, duration=1.0)


def test_cot_of_stopped_worlds_skips_their_samples_exactly(model):
    rng = np.random.default_rng(3)
    tr = synthetic(model, K=3)
    for f in ("excitation", "activation"):  # no two samples alike
        getattr(tr, f)[:] = rng.uniform(0.01, 1.0, getattr(tr, f).shape)
    tr.fiber_length[:] = rng.uniform(0.6, 1.4, tr.fiber_length.shape)
    tr.fiber_velocity[:] = rng.uniform(-5, 5, tr.fiber_velocity.shape)
    for k, last in enumerate((40, 60)):  # two fell; the rest repeats their last sample
        tr.alive[k, last + 1:] = False
        tr.end_time[k], tr.fell[k] = tr.time[last], True
    # metabolic power is computed only where a world is alive: the same as computing all
    p = metabolic_power(model, tr.excitation, tr.activation, tr.fiber_length,
                        tr.fiber_velocity).sum(axis=2)
    dt = np.diff(tr.time, prepend=tr.time[0]) * tr.alive
    energy = ((p + BASAL * model.body_mass) * dt).sum(axis=1)
    expected = energy / (model.body_mass * distance(tr))
    assert np.array_equal(cost_of_transport(model, tr), expected)


def test_speed_window_judges_the_end_of_a_coasting_walk(model):
    tr = synthetic(model, K=1)  # 1 s at 1.2 m/s ...
    t = tr.time
    tr.com_pos[0, :, 0] = np.where(t < 0.5, 1.2 * t, 0.6 + 0.6 * (t - 0.5))  # ... 0.6 after 0.5 s
    mean = ObjectiveConfig(weights={"CoT": 1.0})
    assert fitness(model, tr, config=mean, duration=1.0).terms["speed"][0] == 0.0  # 0.9 m/s
    last = ObjectiveConfig(weights={"CoT": 1.0}, speed_window=0.4)
    assert fitness(model, tr, config=last, duration=1.0).terms["speed"][0] == pytest.approx(
        100 * (1 - 0.6 / 0.75))
