"""Gait state machine and reflexes: scripted inputs against hand computations."""

import math

import numpy as np
import pytest

from gaitopt.controller import GaitState, ReflexController, body_euler, build_table, gait_transition
from gaitopt.controller.protocol import Observation
from gaitopt.controller.spec import ControllerSpec
from gaitopt.errors import ScenarioError

S = GaitState


def _next(state, load, sag, thr=0.2):
    st = np.array([state], np.int8)
    return gait_transition(st, np.array([load]), np.array([sag]),
                           stance_threshold=np.array([thr]), swing_threshold=np.array([thr]),
                           late_stance=0.0, liftoff=-1.0, landing=0.0)[0].tolist()


@pytest.mark.parametrize("state,load,sag,expected", [
    # (right, left) legs; load [BW]; sag = foot x - pelvis x [leg lengths]
    ((-1, -1), (0.9, 0.0), (0.2, -0.1), (S.EARLY_STANCE, S.SWING)),  # unknown: stance ahead
    ((-1, -1), (0.9, 0.0), (-0.2, 0.1), (S.LATE_STANCE, S.LANDING)),  # behind / swing ahead
    ((-1, -1), (0.9, 0.9), (-0.2, 0.1), (S.LIFTOFF, S.EARLY_STANCE)),  # double support
    ((S.EARLY_STANCE, S.SWING), (0.9, 0.0), (0.1, -0.1), (S.EARLY_STANCE, S.SWING)),  # stays
    ((S.EARLY_STANCE, S.SWING), (0.9, 0.0), (-0.05, -0.1), (S.LATE_STANCE, S.SWING)),
    ((S.EARLY_STANCE, S.EARLY_STANCE), (0.9, 0.9), (-0.2, 0.2), (S.LIFTOFF, S.EARLY_STANCE)),
    ((S.LATE_STANCE, S.SWING), (0.9, 0.0), (-0.3, 0.1), (S.LATE_STANCE, S.LANDING)),
    ((S.LATE_STANCE, S.LANDING), (0.9, 0.5), (-0.3, 0.3), (S.LIFTOFF, S.EARLY_STANCE)),
    ((S.LIFTOFF, S.EARLY_STANCE), (0.3, 0.9), (-0.3, 0.3), (S.LIFTOFF, S.EARLY_STANCE)),
    ((S.LIFTOFF, S.EARLY_STANCE), (0.1, 0.9), (-0.3, 0.3), (S.SWING, S.EARLY_STANCE)),
    ((S.SWING, S.LATE_STANCE), (0.0, 0.9), (-0.1, 0.1), (S.SWING, S.LATE_STANCE)),  # behind
    ((S.SWING, S.LATE_STANCE), (0.0, 0.9), (0.1, -0.1), (S.LANDING, S.LATE_STANCE)),
    ((S.SWING, S.LATE_STANCE), (0.5, 0.9), (0.1, -0.1), (S.EARLY_STANCE, S.LIFTOFF)),
    ((S.LANDING, S.LATE_STANCE), (0.1, 0.9), (0.2, -0.2), (S.LANDING, S.LATE_STANCE)),
    ((S.LANDING, S.LATE_STANCE), (0.3, 0.9), (0.2, -0.2), (S.EARLY_STANCE, S.LIFTOFF)),
])
def test_state_transitions(state, load, sag, expected):
    assert _next(state, load, sag) == list(expected)


def test_liftoff_threshold_ends_late_stance():
    st = np.array([[S.LATE_STANCE, S.SWING]], np.int8)
    nxt = gait_transition(st, np.array([[0.9, 0.0]]), np.array([[-0.5, 0.0]]),
                          stance_threshold=np.array([0.2]), swing_threshold=np.array([0.2]),
                          late_stance=0.0, liftoff=-0.4, landing=0.5)
    assert nxt.tolist() == [[S.LIFTOFF, S.SWING]]


def _spec(reflexes, **kw):
    return ControllerSpec.from_mapping({"reflexes": reflexes, "stance_load_threshold": 0.2, **kw},
                                       where="test")


def _obs(model, K, t=0.0, **over):
    nm, nv = model.nmuscle, model.mj.nv
    sd = np.zeros((K, model.mj.nsensordata))
    for b in ("torso", "femur_r", "femur_l"):
        sd[:, model.sensor[f"{b}_quat"]] = [1.0, 0, 0, 0]
    sd[:, model.sensor["calcn_r_pos"]] = [0.2, 0, 0]  # right foot ahead, loaded
    sd[:, model.sensor["calcn_l_pos"]] = [-0.2, 0, 0]
    grf = np.zeros((K, 2, 3))
    grf[:, 0, 2] = model.body_weight
    d = dict(time=t, qpos=np.zeros((K, nv)), qvel=np.zeros((K, nv)), force=np.zeros((K, nm)),
             fiber_length=np.ones((K, nm)), fiber_velocity=np.zeros((K, nm)), grf=grf,
             sensordata=sd)
    d.update(over)
    return Observation(**d)


def _controller(model, reflexes, K=1, **kw):
    table = build_table(model, _spec(reflexes, **kw), control_rate=200.0, initial_offsets={})
    theta = np.tile(table.params.mean, (K, 1))
    return ReflexController(model, table, theta, control_rate=200.0), table


def test_muscle_reflex_hand_computation_and_clamp(model):
    ctrl, _ = _controller(model, [{"target": "soleus", "delay": 0.0, "KF": 2.0, "F0": 0.1,
                                   "KL": 0.5, "L0": 0.9, "KV": 0.3, "C0": 0.05}], K=2)
    K = 2
    F = np.zeros((K, 22))
    L = np.ones((K, 22))
    V = np.zeros((K, 22))
    i = model.muscle("soleus_r")
    F[:, i], L[:, i], V[:, i] = [0.4, 0.05], [1.1, 0.8], [0.5, -0.5]
    u, _ = ctrl.reset(_obs(model, K, force=F, fiber_length=L, fiber_velocity=V))
    # KF, KL brackets may go negative (SCONE defaults); KV is clamped at 0.
    expected = [0.05 + 2 * 0.3 + 0.5 * 0.2 + 0.3 * 0.5, 0.05 + 2 * -0.05 + 0.5 * -0.1 + 0.0]
    assert u[:, i] == pytest.approx(np.clip(expected, 0.01, 1.0))
    # left: F = 0, L = 1: 0.05 + 2 (0 - 0.1) + 0.5 (1 - 0.9) < 0.01, clamped
    assert u[:, model.muscle("soleus_l")] == pytest.approx(0.01)


def test_reflex_delay_is_exact(model):
    ctrl, _ = _controller(model, [{"target": "tib_ant", "delay": 0.035, "KL": 1.0, "L0": 0.5}])
    i = model.muscle("tib_ant_r")
    L = np.full((1, 22), 0.6)
    ctrl.reset(_obs(model, 1, fiber_length=L))
    out = []
    for n in range(1, 12):
        L = np.full((1, 22), 0.6 if n < 3 else 0.9)  # step at control step 3 (t = 15 ms)
        u, _ = ctrl.step(_obs(model, 1, t=n * 0.005, fiber_length=L))
        out.append(round(float(u[0, i]), 12))
    # 35 ms = 7 control steps: the step shows at control step 3 + 7 = 10
    assert out == [0.1] * 9 + [0.4] * 2


def test_dof_reflex_and_left_mirroring(model):
    ctrl, _ = _controller(model, [{"type": "dof", "target": "glut_med", "source": "pelvis_list",
                                   "mirror_left": True, "delay": 0.0, "KP": 2.0, "P0": 0.0,
                                   "KV": 0.5, "C0": 0.1}])
    q, qd = np.zeros((1, 19)), np.zeros((1, 19))
    q[0, model.dof("pelvis_list")], qd[0, model.dof("pelvis_list")] = -0.1, 0.2
    u, _ = ctrl.reset(_obs(model, 1, qpos=q, qvel=qd))
    # right: 0.1 + 2 (0 - -0.1) + 0.5 (0 - 0.2) = 0.2 ; left mirrored: 0.1 + 2 (-0.1) + 0.5 (0.2)
    assert u[0, model.muscle("glut_med_r")] == pytest.approx(0.2)
    assert u[0, model.muscle("glut_med_l")] == pytest.approx(0.01)  # 0.0 clamped to 0.01


def test_gait_state_gates_reflexes(model):
    ctrl, _ = _controller(model, [{"states": "stance", "target": "vasti", "delay": 0.0,
                                   "C0": 0.5}, {"states": "swing", "target": "iliopsoas",
                                                "delay": 0.0, "C0": 0.3}])
    u, _ = ctrl.reset(_obs(model, 1))  # right loaded & ahead: early stance; left: swing
    assert ctrl.gait_state.tolist() == [[S.EARLY_STANCE, S.SWING]]
    assert u[0, model.muscle("vasti_r")] == pytest.approx(0.5)
    assert u[0, model.muscle("vasti_l")] == pytest.approx(0.01)
    assert u[0, model.muscle("iliopsoas_l")] == pytest.approx(0.3)
    assert u[0, model.muscle("iliopsoas_r")] == pytest.approx(0.01)


def test_trunk_pd_on_torso_orientation(model):
    ctrl, _ = _controller(model, [], trunk=[{"type": "body", "target": "lumbar_extension",
                                             "source": "torso", "axis": "z", "delay": 0.0,
                                             "KP": 100.0, "KV": 10.0, "P0": -0.1}])
    sd = _obs(model, 1).sensordata
    th = 0.2  # torso pitched about the right (facts z) axis = MuJoCo -y
    sd[:, model.sensor["torso_quat"]] = [np.cos(th / 2), 0, -np.sin(th / 2), 0]
    sd[:, model.sensor["torso_angvel"]] = [0, -0.5, 0]
    _, tau = ctrl.reset(_obs(model, 1, sensordata=sd))
    assert tau[0, 0] == pytest.approx(100 * (-0.1 - 0.2) + 10 * (0 - 0.5))


def test_body_euler_axes():
    a = 0.3
    q = np.array([[[np.cos(a / 2), np.sin(a / 2), 0, 0],  # about MuJoCo x = facts x
                   [np.cos(a / 2), 0, 0, np.sin(a / 2)]]])  # about MuJoCo z = facts y
    ori, _ = body_euler(q, np.zeros((1, 2, 3)))
    assert ori[0, 0] == pytest.approx([a, 0, 0])
    assert ori[0, 1] == pytest.approx([0, a, 0])


def test_symmetric_parameters_are_shared(model):
    _, table = _controller(model, [{"target": "soleus", "delay": 0.035, "KL": "~0.5<0,10>"}])
    assert table.params.names == ("S11111.soleus.KL",)
    assert table.gain[0] == table.gain[1] == 0  # both legs read parameter 0
    _, table2 = _controller(model, [{"target": "soleus", "delay": 0.035, "KL": "~0.5<0,10>"}],
                            symmetric=False)
    assert set(table2.params.names) == {"S11111.soleus_r.KL", "S11111.soleus_l.KL"}


def test_compiled_loops_match_scalar_forms_in_any_layout(model):
    """The numba kernels against plain scalar Python (libm's trig, sums in term order), and
    a world's numbers alone equal to its numbers among others: no BLAS, no SIMD rounding."""
    from gaitopt.controller.kernels import reflex_terms, sum_into_targets
    rng = np.random.default_rng(0)
    # body Euler angles: R from the quaternion, Rf = C^T R C (exact: C permutes), math's trig
    q = rng.standard_normal((50, 3, 4))
    q /= np.sqrt((q * q).sum(axis=2, keepdims=True))
    w, x, y, z = np.moveaxis(q, -1, 0)
    R = np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1)], -2)
    C = np.array([[1.0, 0, 0], [0, 0, -1.0], [0, 1.0, 0]])
    Rf = C.T @ R @ C
    expected = np.array([[[math.atan2(-r[1, 2], r[1, 1]), math.atan2(-r[2, 0], r[0, 0]),
                           math.asin(min(max(r[1, 0], -1.0), 1.0))] for r in row] for row in Rf])
    omega = rng.standard_normal((50, 3, 3))
    ori, om = body_euler(q, omega)
    np.testing.assert_array_equal(ori, expected)
    np.testing.assert_array_equal(om, np.stack([omega[..., 0], omega[..., 2], -omega[..., 1]], -1))
    for k in (0, 7, 49):  # one world alone, as in a batch of 50
        np.testing.assert_array_equal(body_euler(q[k:k + 1], omega[k:k + 1])[0], ori[k:k + 1])
    # reflex terms against the numpy form
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from tests.shared import SCENARIO
    t = build_problem(load_scenario(SCENARIO)).table
    K, T = 17, len(t.target)
    buf = rng.standard_normal((int(t.delay.max()) + 1, K, t.nsignal))
    state = rng.integers(0, 5, (K, 2)).astype(np.int8)
    gain, off = rng.standard_normal((K, T)), rng.standard_normal((K, T))
    always, leg = t.leg < 0, np.where(t.leg < 0, 0, t.leg)
    yk = np.empty((K, T))
    reflex_terms(buf, 3, state, t.source, t.delay, t.mirror, t.sign, t.clamp, t.mask, leg,
                 always, gain, off, t.gate_q, t.gate_v, t.gate_above, yk)
    xs = t.sign * (t.mirror * buf[(3 - t.delay) % len(buf), :, t.source].T - off)
    xs = np.where(t.clamp, np.maximum(xs, 0.0), xs)
    yn = gain * xs * (always | (((t.mask >> state[:, leg]) & 1) == 1))
    np.testing.assert_array_equal(yk, yn)
    # the sum into targets: term order, the same for a world alone (K = 1) and among 102
    y = rng.standard_normal((102, T)) * np.exp(rng.uniform(-20, 20, (102, T)))
    out = np.empty((102, 25))
    sum_into_targets(y, t.target, out)
    ref = np.zeros((102, 25))
    for k in range(102):
        for i in range(T):
            ref[k, t.target[i]] = float(ref[k, t.target[i]]) + float(y[k, i])
    np.testing.assert_array_equal(out, ref)
    for k in (0, 1, 101):
        one = np.empty((1, 25))
        sum_into_targets(y[k:k + 1], t.target, one)
        np.testing.assert_array_equal(one[0], out[k])


def test_com_placement_reflex_reads_the_other_foot_and_mirrors_sideways(model):
    """type: com: KP (P0 - d) + KV (V0 - v), d = COM - the other calcaneus, facts frame."""
    ctrl, _ = _controller(model, [
        {"states": "all", "type": "com", "target": "glut_med", "axis": "z", "delay": 0.0,
         "KP": 2.0, "P0": 0.1, "KV": 0.5, "C0": 0.3},
        {"states": "all", "type": "com", "target": "iliopsoas", "axis": "x", "delay": 0.0,
         "KV": 0.4, "V0": 1.0, "C0": 0.2}])
    sd = _obs(model, 1).sensordata
    # MuJoCo (x forward, y left, z up): facts z (right) = -y
    sd[:, model.sensor["com_pos"]] = [0.0, 0.02, 0.9]
    sd[:, model.sensor["com_vel"]] = [1.2, -0.1, 0.0]
    sd[:, model.sensor["calcn_r_pos"]] = [0.2, -0.08, 0.0]
    sd[:, model.sensor["calcn_l_pos"]] = [-0.2, 0.09, 0.0]
    u, _ = ctrl.reset(_obs(model, 1, sensordata=sd))
    # right leg: d = -(0.02 - 0.09) = 0.07 right of the left foot, v = 0.1 to the right
    assert u[0, model.muscle("glut_med_r")] == pytest.approx(0.3 + 2 * (0.1 - 0.07)
                                                             + 0.5 * (0 - 0.1))
    # left leg, mirrored: d = -(0.02 + 0.08) = -0.1 -> 0.1 left of the right foot, v -> -0.1
    assert u[0, model.muscle("glut_med_l")] == pytest.approx(0.3 + 2 * (0.1 - 0.1)
                                                             + 0.5 * (0 + 0.1))
    # forward velocity is not mirrored: 0.2 + 0.4 (1.0 - 1.2) on both legs
    assert u[0, [model.muscle("iliopsoas_r"), model.muscle("iliopsoas_l")]] == pytest.approx(
        [0.12, 0.12])


def test_extra_reflexes_follow_the_trunk_in_parameter_order(model):
    _, table = _controller(model, [{"target": "soleus", "delay": 0.0, "KL": "~0.5<0,10>"}],
                           trunk=[{"type": "body", "target": "lumbar_rotation", "source": "torso",
                                   "axis": "y", "delay": 0.0, "KP": "~100<0,500>"}],
                           extra_reflexes=[{"states": "swing", "type": "com",
                                            "target": "add_mag", "axis": "z", "delay": 0.05,
                                            "KV": "~0.1<-5,5>"}])
    assert table.params.names == ("S11111.soleus.KL", "lumbar_joints.lumbar_rotation-torso.KP",
                                  "S11100.add_mag-com.KV")


def test_com_reflex_with_zero_gains_changes_nothing(model):
    """The placement scenario's start: its gains at 0 give SCONE's controller exactly."""
    rng = np.random.default_rng(3)
    plain, t0 = _controller(model, [{"target": "soleus", "delay": 0.01, "KL": 0.7, "L0": 0.8}])
    extra, t1 = _controller(model, [{"target": "soleus", "delay": 0.01, "KL": 0.7, "L0": 0.8}],
                            extra_reflexes=[{"type": "com", "target": "soleus", "axis": "x",
                                             "delay": 0.0, "KV": 0.0, "KP": 0.0, "V0": 1.0}])
    assert len(t1.target) == len(t0.target) + 4  # KP and KV on each leg
    for n in range(4):
        sd = _obs(model, 1).sensordata
        sd[:, model.sensor["com_vel"]] = rng.standard_normal(3)
        obs = _obs(model, 1, t=n * 0.005, sensordata=sd,
                   fiber_length=rng.uniform(0.5, 1.5, (1, 22)))
        a, b = (plain.reset(obs), extra.reset(obs)) if n == 0 else (plain.step(obs),
                                                                   extra.step(obs))
        np.testing.assert_array_equal(a[0], b[0])


def test_two_reflexes_naming_one_parameter_are_refused(model):
    """Parameter names hold no axis: a second com reflex on one muscle needs a scope."""
    from gaitopt.errors import ScenarioError
    com = {"states": "swing", "type": "com", "target": "glut_med", "delay": 0.05}
    with pytest.raises(ScenarioError, match="two reflexes define the parameter "
                                            "'S11100.glut_med-com.KP'"):
        _controller(model, [{**com, "axis": "z", "KP": "~0.1<-5,5>"},
                            {**com, "axis": "x", "KP": "~0.3<-5,5>"}])
    _, table = _controller(model, [{**com, "axis": "z", "KP": "~0.1<-5,5>"},
                                   {**com, "axis": "x", "KP": "~0.3<-5,5>", "scope": "fwd"}])
    assert table.params.names == ("S11100.glut_med-com.KP", "fwd.glut_med-com.KP")
    assert table.params.mean.tolist() == [0.1, 0.3]


@pytest.mark.parametrize("knee,knee_vel,gated", [
    (-0.1, 0.5, True),  # within 10 deg of extension and extending: feedback off
    (-0.1, -0.5, False),  # flexing
    (-0.3, 0.5, False),  # extending, but flexed beyond the threshold
])
def test_knee_overextension_gate_drops_the_vasti_feedback_and_keeps_c0(model, knee, knee_vel,
                                                                       gated):
    ctrl, _ = _controller(model, [{"target": "vasti", "delay": 0.0, "KF": 2.0, "C0": 0.05}],
                          gates=[{"target": "vasti", "dof": "knee_angle", "above": -0.175}])
    F, q, qd = np.zeros((1, 22)), np.zeros((1, 19)), np.zeros((1, 19))
    F[0, model.muscle("vasti_r")] = F[0, model.muscle("vasti_l")] = 0.3
    q[0, model.dof("knee_angle_r")], qd[0, model.dof("knee_angle_r")] = knee, knee_vel
    q[0, model.dof("knee_angle_l")], qd[0, model.dof("knee_angle_l")] = -0.5, 0.5
    u, _ = ctrl.reset(_obs(model, 1, force=F, qpos=q, qvel=qd))
    assert u[0, model.muscle("vasti_r")] == pytest.approx(0.05 if gated else 0.05 + 2 * 0.3)
    assert u[0, model.muscle("vasti_l")] == pytest.approx(0.05 + 2 * 0.3)  # its own knee


def test_a_gate_without_its_reflex_is_refused():
    with pytest.raises(ScenarioError, match=r"test.gates\[0\]: no muscle reflex of vasti from "
                                            "bifemsh to gate"):
        _spec([{"target": "vasti", "delay": 0.0, "KF": 1.0}],
              gates=[{"target": "vasti", "source": "bifemsh", "dof": "knee_angle",
                      "above": -0.175}])
