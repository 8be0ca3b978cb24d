"""Planar model: generated MJCF, anthropometrics, and inverse dynamics against hand checks."""

import mujoco
import numpy as np
import pytest

from gaitopt.usdeid import model as M
from gaitopt.usdeid.dynamics import inverse_dynamics
from tests.shared import ROOT

G = 9.81


@pytest.fixture(scope="module")
def pm():
    return M.load_model()


def test_committed_model_equals_generator():
    assert (ROOT / "models" / "planar7.xml").read_text() == M.build_mjcf()


def test_mass_segments_and_names(pm):
    m = pm.model
    assert mujoco.mj_getTotalmass(m) == pytest.approx(75.0)
    assert (m.nq, m.nv, m.ntendon, m.nu) == (9, 9, 16, 16)
    assert m.body("thigh_r").mass[0] == pytest.approx(7.5)
    for kind, count in ((mujoco.mjtObj.mjOBJ_BODY, m.nbody), (mujoco.mjtObj.mjOBJ_JOINT, m.njnt),
                        (mujoco.mjtObj.mjOBJ_SITE, m.nsite)):
        assert all(mujoco.mj_id2name(m, kind, i) for i in range(1 if kind == 1 else 0, count))


def test_scaled_model_scales_mass_and_length():
    m = mujoco.MjModel.from_xml_string(M.build_mjcf(mass=60.0, height=1.62))
    assert mujoco.mj_getTotalmass(m) == pytest.approx(60.0)
    assert -m.body("shank_r").pos[2] == pytest.approx(0.441 * 1.62 / 1.8)


def test_muscle_moment_arm_signs(pm):
    arm = dict(zip(M.MUSCLE_NAMES, pm.moment_arm, strict=True))
    assert arm["iliopsoas_r"][0] > 0 > arm["glutei_r"][0]  # hip flexor / extensor
    assert arm["vasti_r"][1] < 0 < arm["hamstrings_r"][1]  # knee extensor / flexor
    assert arm["tibialis_anterior_l"][5] > 0 > arm["soleus_l"][5]  # dorsi / plantar flexor
    assert np.allclose(arm["soleus_r"][3:], 0.0)


def test_tendon_actuators_apply_moment_arm_torques(pm):
    d = mujoco.MjData(pm.model)
    f = np.linspace(100.0, 1600.0, 16)
    d.ctrl[:] = f
    mujoco.mj_forward(pm.model, d)
    assert np.allclose(d.qfrc_actuator[pm.joint_adr], f @ pm.moment_arm)


def test_static_pose_gives_gravity_torques(pm):
    """Flexed right hip, straight leg, everything at rest: hand-computed gravity torques."""
    alpha = 0.4
    q = np.zeros((1, 9))
    q[0, 3] = alpha
    zero = np.zeros_like(q)
    st = inverse_dynamics(pm, mujoco.MjData(pm.model), q, zero, zero)
    mt, ms, mf = 7.5, 3.4875, 1.0875
    s, c = np.sin(alpha), np.cos(alpha)
    lever = (mt * 0.1910 * s + ms * (0.441 + 0.1917) * s
             + mf * ((0.441 + 0.4428) * s + 0.0768 * c + 0.0351 * s))
    assert st.qfrc[0, 3] == pytest.approx(G * lever, rel=1e-6)
    assert st.qfrc[0, 1] == pytest.approx(75.0 * G, rel=1e-9)  # root carries the weight
    assert st.qfrc[0, 0] == pytest.approx(0.0, abs=1e-9)
    assert st.qfrc[0, 6] == pytest.approx(G * mf * 0.0768, rel=1e-6)  # left foot at zero pose


def test_inverse_dynamics_returns_forward_dynamics_forces(pm):
    rng = np.random.default_rng(3)
    m, d = pm.model, mujoco.MjData(pm.model)
    d.qpos[:] = rng.uniform(-0.5, 0.5, 9)
    d.qvel[:] = rng.uniform(-2.0, 2.0, 9)
    d.qfrc_applied[:] = rng.uniform(-50.0, 50.0, 9)
    mujoco.mj_forward(m, d)
    q, qd, qdd = d.qpos.copy()[None], d.qvel.copy()[None], d.qacc.copy()[None]
    st = inverse_dynamics(pm, mujoco.MjData(m), q, qd, qdd)
    assert np.allclose(st.qfrc[0], d.qfrc_applied, atol=1e-8)
