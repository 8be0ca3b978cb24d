"""The H1922-like model: structure, moment-arm signs, fibre lengths, muscle force."""

import math
import re
import subprocess
import sys

import mujoco
import numpy as np
import pytest

from gaitopt.errors import ModelError
from gaitopt.model import MUSCLE_BASE_NAMES, default_init_state, h1922, load_model, model_facts
from tests.shared import ROOT


def test_structure(model):
    m = model.mj
    assert m.nv == 19 and m.nq == 19
    assert model.muscle_names == tuple(f"{b}_{s}" for s in "rl" for b in MUSCLE_BASE_NAMES)
    assert abs(model.body_mass - 74.53) < 0.5
    contact = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g) for g in range(m.ngeom)
               if m.geom_contype[g] and m.geom_bodyid[g] != 0]
    assert sorted(contact) == sorted(f"{g}_{s}" for g in ("heel", "toe_lat", "toe_med")
                                     for s in "rl")
    for obj, n in ((mujoco.mjtObj.mjOBJ_BODY, m.nbody), (mujoco.mjtObj.mjOBJ_JOINT, m.njnt),
                   (mujoco.mjtObj.mjOBJ_ACTUATOR, m.nu), (mujoco.mjtObj.mjOBJ_SENSOR, m.nsensor)):
        assert all(mujoco.mj_id2name(m, obj, i) for i in range(1, n)), obj


def test_committed_xml_matches_builder():
    assert (ROOT / "models" / "h1922.xml").read_text() == h1922.build_xml()


def test_muscle_parameters_round_trip(model):
    for i, name in enumerate(model.muscle_names):
        fmax, lopt, lslack, pen, _ = h1922.MUSCLES[name[:-2]]
        assert model.fmax[i] == pytest.approx(fmax, rel=1e-6)
        assert model.lopt[i] == pytest.approx(lopt, rel=1e-5)
        assert model.lslack[i] == pytest.approx(lslack, rel=1e-5)
        assert model.pennation[i] == pytest.approx(pen)


# (muscle, DOF, sign of the moment arm): positive drives the coordinate positive.
# knee_angle is negative in flexion; ankle_angle positive in dorsiflexion.
SIGNS = [("hamstrings", "hip_flexion", -1), ("hamstrings", "knee_angle", -1),
         ("rect_fem", "hip_flexion", +1), ("rect_fem", "knee_angle", +1),
         ("vasti", "knee_angle", +1), ("gastroc", "knee_angle", -1),
         ("gastroc", "ankle_angle", -1), ("soleus", "ankle_angle", -1),
         ("tib_ant", "ankle_angle", +1), ("iliopsoas", "hip_flexion", +1),
         ("glut_max", "hip_flexion", -1), ("glut_med", "hip_adduction", -1),
         ("add_mag", "hip_adduction", +1), ("bifemsh", "knee_angle", -1)]


@pytest.mark.parametrize("muscle,dof,sign", SIGNS)
@pytest.mark.parametrize("side", "rl")
def test_moment_arm_signs_at_initial_pose(model, muscle, dof, sign, side):
    facts = model_facts(model, default_init_state()[0])
    arms = {m["name"]: m["moment_arms"] for m in facts["muscles"]}[f"{muscle}_{side}"]
    assert np.sign(arms[f"{dof}_{side}"]) == sign
    assert abs(arms[f"{dof}_{side}"]) > 0.005


def test_left_right_mirror_symmetry(model):
    facts = model_facts(model, {"pelvis_ty": 0.94, "knee_angle_r": -0.5, "knee_angle_l": -0.5,
                                "hip_flexion_r": 0.3, "hip_flexion_l": 0.3})
    arms = {m["name"]: m for m in facts["muscles"]}
    for base in MUSCLE_BASE_NAMES:
        right, left = arms[f"{base}_r"], arms[f"{base}_l"]
        assert right["fibre_length_norm"] == pytest.approx(left["fibre_length_norm"], abs=1e-9)
        assert {k[:-2]: v for k, v in right["moment_arms"].items()} == pytest.approx(
            {k[:-2]: v for k, v in left["moment_arms"].items()}, abs=1e-9)


def test_knee_extensor_wrap_keeps_moment_arm_in_flexion(model):
    m, d = model.mj, mujoco.MjData(model.mj)
    j = model.dof("knee_angle_r")
    arms = []
    for q in np.radians([-5, -45, -90, -115]):
        d.qpos[:] = 0
        d.qpos[j] = q
        mujoco.mj_forward(m, d)
        J = np.zeros((m.nu, m.nv))
        mujoco.mju_sparse2dense(J, d.actuator_moment, d.moment_rownnz, d.moment_rowadr,
                                d.moment_colind)
        arms.append(-J[model.muscle_ids[model.muscle("vasti_r")], j])
    assert min(arms) > 0.03  # the wrap cylinder holds the patellar path in front of the knee


def test_fibre_lengths_at_initial_pose(model):
    facts = model_facts(model, default_init_state()[0])
    for m in facts["muscles"]:
        assert 0.5 <= m["fibre_length_norm"] <= 1.6, m["name"]


def test_muscle_force_against_hand_computation(model):
    """vasti_r at a known fibre length, velocity and activation."""
    m, d = model.mj, mujoco.MjData(model.mj)
    i = model.muscle("vasti_r")
    a_id = model.muscle_ids[i]
    d.qpos[model.dof("knee_angle_r")] = -0.4
    d.qvel[model.dof("knee_angle_r")] = -1.0  # flexing: vasti lengthen
    d.act[m.actuator_actadr[a_id]] = 0.4
    mujoco.mj_forward(m, d)
    fmax, lopt, lslack, pen, _ = h1922.MUSCLES["vasti"]
    L = (d.actuator_length[a_id] - lslack) / lopt
    V = d.actuator_velocity[a_id] / (lopt * 10.0)
    assert 0.615 < L < 1.0 and 0.0 < V < 0.5
    fl = 1 - 0.5 * ((1 - L) / (1 - 0.615)) ** 2  # between the half point and the peak
    fv = 1.5 - (0.5 - V) ** 2 / 0.5  # lengthening branch, fvmax 1.5
    expected = -fmax * math.cos(pen) * 0.4 * fl * fv  # no passive force below l_opt
    assert d.actuator_force[a_id] == pytest.approx(expected, rel=1e-9)


def test_missing_and_malformed_model_files(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<mujoco><worldbody><body></mujoco>")
    for path, text in ((tmp_path / "none.xml", "model file not found"), (bad, "malformed model")):
        r = subprocess.run([sys.executable, "-m", "gaitopt.cli", "model", str(path)],
                           capture_output=True, text=True)
        assert r.returncode == 2
        assert r.stderr.count("\n") == 1 and str(path) in r.stderr and text in r.stderr


def test_load_model_from_path_equals_builtin():
    a, b = load_model(ROOT / "models" / "h1922.xml"), load_model("h1922")
    assert a.dof_names == b.dof_names and np.array_equal(a.fmax, b.fmax)


def test_default_model_is_compliant_with_hunt_crossley_contact():
    assert h1922.build_xml(muscles="compliant", contact="hunt_crossley") == h1922.build_xml()
    a = load_model({"name": "h1922"})
    assert a.options == {} and a.compliant and a.mj.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    assert load_model(ROOT / "models" / "h1922.xml").compliant
    rigid = load_model(h1922.RIGID)
    assert rigid.options == {"muscles": "rigid", "contact": "mujoco"} and not rigid.compliant
    xml = h1922.build_xml(**rigid.options)
    assert xml != h1922.build_xml() and 'cone="pyramidal"' in xml


def test_compliant_option_keeps_the_muscle_table(model):
    c = load_model({"name": "h1922", "muscles": "compliant", "contact": "hunt_crossley"})
    assert c.compliant and c.muscle_names == model.muscle_names
    for k in ("fmax", "lopt", "lslack", "pennation"):
        np.testing.assert_allclose(getattr(c, k), getattr(model, k), rtol=1e-9)
    m = c.mj
    assert (m.actuator_dyntype[c.muscle_ids] == mujoco.mjtDyn.mjDYN_USER).all()
    assert (m.actuator_actnum[c.muscle_ids] == 2).all()
    assert m.npair == 6 and not m.tendon_damping.any()  # damping lives in the fibre


def test_unknown_model_option_is_a_one_line_error():
    r = subprocess.run([sys.executable, "-m", "gaitopt.cli", "simulate",
                        str(ROOT / "scenarios" / "h1922.yaml"), "--duration", "0.01",
                        "--set", "model={name: h1922, muscles: elastic}"],
                       capture_output=True, text=True)
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    assert "model.muscles: unknown value 'elastic' (valid: compliant, rigid)" in r.stderr
    for spec, text in (({"tendons": "compliant"}, "model.tendons: unknown model option (valid: "
                        "muscles, contact, activation, toes, off_axis, glut_med_wrap, "
                        "glut_med_strength, knee_limit_deg, mtp_stiffness, off_axis_stiffness, "
                        "activation_mix, slack_speed)"),
                       ({"muscles": "rigid", "slack_speed": 0.5},
                        "model.slack_speed: needs muscles: compliant (a rigid tendon is never "
                        "slack)"),
                       ({"activation": "hyfydy", "activation_mix": 0.5},
                        "model.activation_mix: needs muscles: compliant and activation: opensim"),
                       ({"activation_mix": 1.5}, "model.activation_mix: expected a number in "
                        "[0, 1], got 1.5"),
                       ({"muscles": "rigid", "activation": "hyfydy"},
                        "model.activation: 'hyfydy' needs muscles: compliant"),
                       ({"name": "other.xml", "muscles": "compliant"}, "options apply only to"),
                       ({"glut_med_strength": 3}, "model.glut_med_strength: expected a number "
                        "in [0.5, 2], got 3"),
                       ({"knee_limit_deg": "strong"}, "in [0, 10], got 'strong'"),
                       ({"mtp_stiffness": 100}, "model.mtp_stiffness: needs toes: mtp"),
                       ({"mtp_stiffness": 25}, "model.mtp_stiffness: needs toes: mtp"),
                       ({"toes": "mtp", "mtp_stiffness": 500}, "in [1, 300], got 500"),
                       ({"off_axis_stiffness": 1000}, "model.off_axis_stiffness: needs off_axis: "
                        "springs"),
                       ({"off_axis_stiffness": 500}, "model.off_axis_stiffness: needs off_axis: "
                        "springs or ankle"),
                       ({"off_axis": "springs", "off_axis_stiffness": 5000},
                        "in [50, 2000], got 5000"),
                       ({"off_axis": "rigid"}, "unknown value 'rigid' (valid: none, springs, "
                        "ankle)"),
                       ({"glut_med_wrap": "sphere"}, "model.glut_med_wrap: unknown value 'sphere' "
                        "(valid: none, cylinder)")):
        with pytest.raises(ModelError, match=re.escape(text)):
            load_model({"name": "h1922", **spec})


def test_glut_med_strength_scales_glut_med_alone():
    base, strong = load_model(), load_model({"name": "h1922", "glut_med_strength": 1.5})
    assert strong.options == {"glut_med_strength": 1.5}
    assert load_model({"name": "h1922", "glut_med_strength": 1}).options == {}
    glut = np.array(["glut_med" in n for n in base.muscle_names])
    assert glut.sum() == 2
    np.testing.assert_allclose(strong.fmax[glut] / base.fmax[glut], 1.5, rtol=1e-12)
    np.testing.assert_array_equal(strong.fmax[~glut], base.fmax[~glut])
    # the compliant actuator's own force parameter, not only the recorded table
    np.testing.assert_allclose(strong.mj.actuator_dynprm[strong.muscle_ids[glut], 0],
                               1.5 * base.mj.actuator_dynprm[base.muscle_ids[glut], 0], rtol=1e-12)


def test_knee_limit_option_moves_the_extension_spring():
    import mujoco
    for deg in (3.0, 5.0):
        m = load_model({"name": "h1922", "knee_limit_deg": deg})
        i = mujoco.mj_name2id(m.mj, mujoco.mjtObj.mjOBJ_ACTUATOR, "limit_knee_angle_r_hi")
        bias = m.mj.actuator_biasprm[i]
        # torque k (q_lim - q): zero at the limit, -500 Nm/rad beyond it (q above -deg)
        assert bias[1] == -500.0
        np.testing.assert_allclose(-bias[0] / bias[1], -np.radians(deg), rtol=1e-5)


def test_toes_split_the_foot_and_keep_its_mass_and_com():
    base, toes = load_model(), load_model({"name": "h1922", "toes": "mtp"})
    assert toes.options == {"toes": "mtp"} and toes.mj.nv == base.mj.nv + 2
    assert toes.dof_names == (*base.dof_names[:11], "mtp_angle_r", *base.dof_names[11:16],
                              "mtp_angle_l", *base.dof_names[16:])
    assert toes.body_mass == pytest.approx(base.body_mass, rel=1e-12)
    coms = []
    for m in (base, toes):
        d = mujoco.MjData(m.mj)
        mujoco.mj_kinematics(m.mj, d)
        mujoco.mj_comPos(m.mj, d)
        coms.append([d.subtree_com[m.foot_bodies[i]].copy() for i in (0, 1)])
    # calcn + toes = H1922's foot, to the MJCF's 6 printed digits
    np.testing.assert_allclose(coms[1], coms[0], atol=1e-7)
    pairs = [mujoco.mj_id2name(toes.mj, mujoco.mjtObj.mjOBJ_GEOM, g) for g in toes.mj.pair_geom2]
    assert pairs == [f"{g}_{s}" for s in "rl" for g in ("heel", "toe_lat", "toe_med", "toe_tip")]


def _toe_pose(model, mtp: float, ankle: float = 0.0) -> mujoco.MjData:
    d = mujoco.MjData(model.mj)
    d.qpos[model.dof("mtp_angle_r")] = mtp
    d.qpos[model.dof("ankle_angle_r")] = ankle
    d.qpos[model.dof("pelvis_ty")] = 1.0
    mujoco.mj_forward(model.mj, d)
    return d


def test_mtp_spring_and_limits_resist_toe_motion():
    toes = load_model({"name": "h1922", "toes": "mtp"})
    j = toes.dof("mtp_angle_r")
    tip = mujoco.mj_name2id(toes.mj, mujoco.mjtObj.mjOBJ_GEOM, "toe_tip_r")
    flat, up = _toe_pose(toes, 0.0), _toe_pose(toes, 0.3)
    assert up.geom_xpos[tip, 2] > flat.geom_xpos[tip, 2] + 0.005  # + is toe extension (up)
    # PredSim's linear spring about 0: -25 Nm/rad x 0.3 rad; the limit springs are silent
    assert up.qfrc_passive[j] == pytest.approx(-25 * 0.3, rel=1e-9)
    assert up.qfrc_actuator[j] == 0.0
    # below 0 (toes pressed under the sole) the lower limit spring pushes back at 100 Nm/rad
    down = _toe_pose(toes, -0.1)
    assert down.qfrc_actuator[j] == pytest.approx(100 * 0.1, rel=1e-6)
    assert _toe_pose(load_model({"name": "h1922", "toes": "mtp", "mtp_stiffness": 50}),
                     0.3).qfrc_passive[j] == pytest.approx(-50 * 0.3, rel=1e-9)


def test_ground_reaction_on_the_toes_counts_as_the_foot_s():
    """The GRF sensor sums calcn and its toes: a toe tip pressed into the ground alone,
    the sole lifted by plantarflexion, reads an upward force on the right foot."""
    toes = load_model({"name": "h1922", "toes": "mtp"})
    tip = mujoco.mj_name2id(toes.mj, mujoco.mjtObj.mjOBJ_GEOM, "toe_tip_r")
    d = _toe_pose(toes, 0.0, ankle=-0.8)
    lowest = d.geom_xpos[tip, 2] - 0.02
    d.qpos[toes.dof("pelvis_ty")] -= lowest + 0.003  # 3 mm into the ground
    d.qpos[toes.dof("ankle_angle_l")] = 0.8  # the left foot out of the way
    d.qpos[toes.dof("hip_flexion_l")] = 1.0
    mujoco.mj_forward(toes.mj, d)
    touching = {mujoco.mj_id2name(toes.mj, mujoco.mjtObj.mjOBJ_GEOM, int(c.geom2))
                for c in d.contact[:d.ncon]}
    assert touching == {"toe_tip_r"}
    f = np.zeros(6)
    mujoco.mj_contactForce(toes.mj, d, 0, f)  # in the contact frame: normal first
    assert f[0] > 0.0  # (body2="calcn_r" would read 0: the tip is on the toes' body)
    assert d.sensordata[toes.sensor["grf_r"]][2] == pytest.approx(f[0], rel=1e-9)
    assert np.all(d.sensordata[toes.sensor["grf_l"]] == 0.0)


OFF_AXES = ("knee_rx", "knee_ry", "ankle_rx", "ankle_ry")


def test_off_axis_springs_add_the_knee_and_ankle_off_axes():
    base, off = load_model(), load_model({"name": "h1922", "off_axis": "springs"})
    assert off.options == {"off_axis": "springs"} and off.mj.nv == base.mj.nv + 8

    def knee(s: str) -> tuple[str, str]:
        return f"knee_rx_{s}", f"knee_ry_{s}"

    def ankle(s: str) -> tuple[str, str]:
        return f"ankle_rx_{s}", f"ankle_ry_{s}"

    # each leg: hip x 3, knee_angle, knee_rx, knee_ry, ankle_angle, ankle_rx, ankle_ry
    assert off.dof_names == (*base.dof_names[:10], *knee("r"), base.dof_names[10], *ankle("r"),
                             *base.dof_names[11:15], *knee("l"), base.dof_names[15],
                             *ankle("l"), *base.dof_names[16:])
    assert off.body_mass == pytest.approx(base.body_mass, rel=1e-12)
    np.testing.assert_array_equal(off.fmax, base.fmax)


def test_off_axis_ankle_adds_the_ankle_off_axes_alone():
    """`off_axis: ankle`: Hyfydy's ankle off axes (inversion, rotation) with the knee a hinge;
    its stiffness option applies."""
    base = load_model()
    off = load_model({"name": "h1922", "off_axis": "ankle", "off_axis_stiffness": 1000})
    assert off.mj.nv == base.mj.nv + 4
    assert off.dof_names == (*base.dof_names[:11], "ankle_rx_r", "ankle_ry_r",
                             *base.dof_names[11:16], "ankle_rx_l", "ankle_ry_l",
                             *base.dof_names[16:])
    d = _off_pose(off, ankle_rx_l=0.1)
    assert d.qfrc_passive[off.dof("ankle_rx_l")] == pytest.approx(-100.0, rel=1e-12)


def _off_pose(model, **q: float) -> mujoco.MjData:
    d = mujoco.MjData(model.mj)
    for k, v in q.items():
        d.qpos[model.dof(k)] = v
    mujoco.mj_forward(model.mj, d)
    return d


def test_off_axis_springs_resist_with_the_hip_s_signs():
    """500 Nm/rad about 0 on each off axis (Hyfydy's joint_limit_stiffness), positive as the
    hip's adduction and internal rotation on both sides: knee rx (varus) carries the ankle
    medially, ry turns the toes in, ankle rx (inversion) lowers the lateral toe sphere."""
    off = load_model({"name": "h1922", "off_axis": "springs"})
    for s, medial in (("r", 1.0), ("l", -1.0)):  # MuJoCo's y points left
        rest = _off_pose(off)
        calcn = mujoco.mj_name2id(off.mj, mujoco.mjtObj.mjOBJ_BODY, f"calcn_{s}")
        toe_med, toe_lat = (mujoco.mj_name2id(off.mj, mujoco.mjtObj.mjOBJ_GEOM, f"{g}_{s}")
                            for g in ("toe_med", "toe_lat"))
        for j in OFF_AXES:
            d = _off_pose(off, **{f"{j}_{s}": 0.1})
            assert d.qfrc_passive[off.dof(f"{j}_{s}")] == pytest.approx(-50.0, rel=1e-12)
            moved = d.geom_xpos[toe_med] - rest.geom_xpos[toe_med]
            assert medial * moved[1] > 0.003  # the toes move medially
        d = _off_pose(off, **{f"knee_rx_{s}": 0.1})  # the ankle 0.43 m below: 0.43 sin 0.1
        assert medial * (d.xpos[calcn] - rest.xpos[calcn])[1] == pytest.approx(0.0429, abs=5e-4)
        d = _off_pose(off, **{f"ankle_rx_{s}": 0.1})
        assert d.geom_xpos[toe_lat, 2] < rest.geom_xpos[toe_lat, 2] - 0.004
    stiff = load_model({"name": "h1922", "off_axis": "springs", "off_axis_stiffness": 2000})
    assert _off_pose(stiff, knee_ry_r=0.1).qfrc_passive[stiff.dof("knee_ry_r")] == \
        pytest.approx(-200.0, rel=1e-12)


def _abduction_arm(model, side: str, adduction_deg: float, flexion_deg: float = 0.0) -> float:
    """glut_med's moment arm about hip adduction [m], abduction positive (model_facts' -dL/dq,
    negated: glut_med abducts)."""
    facts = model_facts(model, {f"hip_adduction_{side}": np.radians(adduction_deg),
                                f"hip_flexion_{side}": np.radians(flexion_deg)})
    m = next(x for x in facts["muscles"] if x["name"] == f"glut_med_{side}")
    return -m["moment_arms"][f"hip_adduction_{side}"]


def test_glut_med_wrap_keeps_the_abduction_moment_arm_in_adduction():
    base, wrap = load_model(), load_model({"name": "h1922", "glut_med_wrap": "cylinder"})
    assert wrap.options == {"glut_med_wrap": "cylinder"} and wrap.dof_names == base.dof_names
    for s in "rl":
        # abducted, the straight path clears the 4.5 cm cylinder: the same arm
        for deg in (-10.0, -5.0):
            assert _abduction_arm(wrap, s, deg) == pytest.approx(_abduction_arm(base, s, deg),
                                                                 rel=1e-9)
        # adducted 20 deg: H1922's straight path has 3.5 cm left, the wrapped one the radius
        assert _abduction_arm(base, s, 20.0) == pytest.approx(0.0351, abs=2e-4)
        assert _abduction_arm(wrap, s, 20.0) == pytest.approx(0.045, abs=5e-4)
        assert _abduction_arm(wrap, s, 20.0, 30.0) > _abduction_arm(base, s, 20.0, 30.0) + 0.008
