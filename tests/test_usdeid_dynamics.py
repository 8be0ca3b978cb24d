"""Stance-rooted kinematics, two-point contact, dependent-force solve, muscle inversion."""

import mujoco
import numpy as np
import pytest

from gaitopt.usdeid import model as M
from gaitopt.usdeid.dynamics import heel_off_pitch, inverse_dynamics, stance_rooted_coordinates
from gaitopt.usdeid.fourier import make_basis, squared_force
from gaitopt.usdeid.muscle import (
    HillConstants,
    contraction_force,
    dependent_forces,
    invert_activation,
    mt_length,
    se_elongation,
)

G = 9.81


@pytest.fixture(scope="module")
def pm():
    return M.load_model()


def _motion(pm, s, duration=0.5):
    rng = np.random.default_rng(7)
    coef = 0.2 * rng.normal(size=(6, 7))
    joints = make_basis(s, harmonics=3).evaluate(coef, duration=duration)
    pitch = heel_off_pitch(s, np.array([0.3, -0.1]), s_heel_off=0.5, duration=duration)
    return stance_rooted_coordinates(pm, joints, pitch)


def _site_z_x(pm, q, name):
    d = mujoco.MjData(pm.model)
    out = []
    for qk in q:
        d.qpos[:] = qk
        mujoco.mj_kinematics(pm.model, d)
        out.append(d.site_xpos[pm.sites[name]][[0, 2]].copy())
    return np.array(out)


def test_stance_foot_stays_on_the_ground(pm):
    s = np.linspace(0, 1, 41)
    q, qd, _ = _motion(pm, s)
    assert np.allclose(_site_z_x(pm, q, "mtp_r"), 0.0, atol=1e-12)
    flat = s <= 0.5
    heel = _site_z_x(pm, q, "heel_r")
    assert np.allclose(heel[flat, 1], 0.0, atol=1e-12) and np.all(heel[~flat, 1] > 0)
    d, jac = mujoco.MjData(pm.model), np.zeros((3, 9))
    for qk, vk in zip(q, qd, strict=True):  # the pivot does not slide
        d.qpos[:] = qk
        mujoco.mj_kinematics(pm.model, d)
        mujoco.mj_comPos(pm.model, d)
        mujoco.mj_jacSite(pm.model, d, jac, None, pm.sites["mtp_r"])
        assert np.allclose(jac @ vk, 0.0, atol=1e-10)


def test_root_derivatives_match_finite_differences(pm):
    h, dur = 1e-6, 0.5
    s = np.linspace(0.05, 0.95, 9)
    q, qd, qdd = _motion(pm, s, dur)
    qp, qdp, _ = _motion(pm, s + h / dur, dur)
    assert np.allclose((qp - q) / h, qd, atol=1e-4)
    assert np.allclose((qdp - qd) / h, qdd, atol=1e-3 * max(1.0, np.abs(qdd).max()))


def _standing(pm, lean):
    """One-leg stance at rest, whole body rotated about the ankle by ``lean`` [rad]."""
    z = np.zeros((1, 6))
    z[0, 2] = lean  # dorsiflexion with a flat foot tilts the straight body forward
    return stance_rooted_coordinates(pm, (z, 0 * z, 0 * z), (np.zeros(1),) * 3)


def test_static_contact_split_follows_the_lever_rule(pm):
    q, qd, qdd = _standing(pm, 0.02)
    st = inverse_dynamics(pm, mujoco.MjData(pm.model), q, qd, qdd)
    fx, fz_h, fz_m = st.grf[0]
    x_h, x_m = _site_z_x(pm, q, "heel_r")[0, 0], 0.0
    x_c = st.com[0, 0]
    assert fx == pytest.approx(0.0, abs=1e-8)
    assert fz_h + fz_m == pytest.approx(75.0 * G)
    assert fz_m == pytest.approx(75.0 * G * (x_c - x_h) / (x_m - x_h))
    assert fz_h > 0 and fz_m > 0


def test_centre_of_mass_beyond_metatarsal_needs_negative_heel_force(pm):
    st = inverse_dynamics(pm, mujoco.MjData(pm.model), *_standing(pm, 0.3))
    assert st.com[0, 0] > 0.0 and st.grf[0, 1] < 0.0  # violates the unilateral constraint


def test_torques_and_grf_reproduce_the_generalised_forces(pm):
    s = np.linspace(0, 1, 12)
    q, qd, qdd = _motion(pm, s)
    d = mujoco.MjData(pm.model)
    st = inverse_dynamics(pm, d, q, qd, qdd)
    jh, jm = np.zeros((3, 9)), np.zeros((3, 9))
    for k in range(len(s)):
        d.qpos[:], d.qvel[:], d.qacc[:] = q[k], qd[k], qdd[k]
        mujoco.mj_forward(pm.model, d)
        mujoco.mj_jacSite(pm.model, d, jh, None, pm.sites["heel_r"])
        mujoco.mj_jacSite(pm.model, d, jm, None, pm.sites["mtp_r"])
        fx, fzh, fzm = st.grf[k]
        gen = jm[0] * fx + jh[2] * fzh + jm[2] * fzm
        gen[3:] += st.torque[k]
        d.qfrc_applied[:] = gen  # forward dynamics with these forces gives the motion back
        mujoco.mj_forward(pm.model, d)
        assert np.allclose(d.qacc, qdd[k], atol=1e-6 * max(1.0, np.abs(qdd[k]).max()))


def test_dependent_force_solve_reproduces_torques_exactly(pm):
    rng = np.random.default_rng(2)
    tau = rng.normal(scale=60.0, size=(24, 6))
    f_ind = rng.uniform(0.0, 800.0, size=(24, 10))
    f_dep = dependent_forces(pm, tau, f_ind)
    force = np.zeros((24, 16))
    force[:, pm.independent], force[:, pm.dependent] = f_ind, f_dep
    assert np.allclose(force @ pm.moment_arm, tau, rtol=0, atol=1e-9)


def test_muscle_inversion_round_trip(pm):
    c = HillConstants()
    rng = np.random.default_rng(4)
    s = np.linspace(0, 1, 24)
    q = np.radians(rng.uniform(-10, 10, size=6)) + 0.1 * np.sin(2 * np.pi * s)[:, None]
    dq = 0.6 * np.pi * np.cos(2 * np.pi * s)[:, None] * np.ones(6)
    f, df = squared_force(make_basis(s, harmonics=2), 0.3 * rng.normal(size=(16, 5)) + 0.4,
                          pm.fmax, duration=0.5)
    lmt, dlmt = mt_length(pm, q, dq)
    ms = invert_activation(pm, f, df, lmt, dlmt, c)
    fn = f / pm.fmax
    assert np.allclose(contraction_force(pm, ms.activation, ms.lce, ms.vce, c), fn, atol=1e-9)
    x, _ = se_elongation(pm, fn, c)
    k = 1.0 / (c.umax * pm.lslack) ** 2
    assert np.allclose(c.k_lin * x + k * x**2, fn, atol=1e-12)  # SE carries the same force
    assert np.allclose(ms.lce * pm.lopt + x + pm.lslack, lmt)
