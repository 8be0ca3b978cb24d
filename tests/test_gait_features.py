"""The clinical view: GVS/GPS, named gait features, the knee moment by source (#36)."""

from __future__ import annotations

import json
import math
import re

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.colors import to_rgb

from gaitopt.cli import main
from gaitopt.controller.params import read_par
from gaitopt.evaluation import EvaluationConfig, references
from gaitopt.evaluation.features import peak_feature, reference_single_stance
from gaitopt.evaluation.knee import LOADS, knee_moment_samples, source_names
from gaitopt.evaluation.profile import gait_profile, gps, gvs
from gaitopt.problem import build_problem
from gaitopt.problem.scenario import load_scenario
from gaitopt.report.clinical import clinical
from gaitopt.report.load import load_run
from tests.shared import ROOT
from tests.walks import DOFS, synthetic_walk

PREDICTIVE = ROOT / "results" / "h1922_predictive"


def test_gvs_and_gps_by_hand():
    ref = np.linspace(0.0, 30.0, 101)
    sim = ref + np.where(np.arange(101) <= 50, 2.0, -4.0)  # +2 deg on 51 points, -4 on 50
    assert float(gvs(sim, ref)) == pytest.approx(math.sqrt((51 * 4 + 50 * 16) / 101), rel=1e-12)
    assert gps(np.array([3.0, 4.0, 12.0])) == pytest.approx(math.sqrt(169 / 3), rel=1e-12)


def test_gait_profile_scores_each_leg_over_thirteen_variables():
    """A +-5 deg offset of the right knee: GVS_+^2 + GVS_-^2 = 2 GVS_0^2 + 2 * 5^2 for an RMS
    (the walk's own phase error cancels), and no other GVS moves."""
    cfg = EvaluationConfig()
    prof = {}
    for c in (0.0, 5.0, -5.0):
        tr = synthetic_walk()
        tr.qpos[0, :, DOFS.index("knee_angle_r")] -= np.radians(c)  # c deg more flexion
        prof[c] = gait_profile(tr, references(cfg), config=cfg)
    p0, pp, pm = prof[0.0], prof[5.0], prof[-5.0]
    assert len(p0.gvs) == 13 and p0.legs == ("right", "left")
    k = "knee_flexion_right"
    assert pp.gvs[k] ** 2 + pm.gvs[k] ** 2 == pytest.approx(2 * p0.gvs[k] ** 2 + 50, rel=1e-9)
    assert {n: v for n, v in pp.gvs.items() if n != k} == {n: v for n, v in p0.gvs.items()
                                                            if n != k}
    squares = np.square(list(pp.gvs.values()))
    assert pp.gps == pytest.approx(math.sqrt(squares.sum() / 13), rel=1e-12)
    right = [v for n, v in pp.gvs.items() if not n.endswith("_left")]
    assert len(right) == 8 and pp.gps_leg["right"] == pytest.approx(gps(np.array(right)))


def test_loading_response_peak_and_its_timing_on_a_hand_built_curve():
    p = np.arange(101.0)
    sim = 5 + 13 * np.exp(-((p - 14) / 5) ** 2) + 55 * np.exp(-((p - 72) / 8) ** 2)
    ref = 6 + 14 * np.exp(-((p - 12) / 5) ** 2) + 58 * np.exp(-((p - 70) / 8) ** 2)
    sd = 2 + p / 50  # 2.24 deg at 12 %
    peak, timing = peak_feature("lr", "LR peak", "deg", sim, ref, sd, "hand", 0, 20,
                                timing=True)
    assert peak.value == pytest.approx(18.0, abs=1e-9) and timing.value == 14.0
    assert peak.reference == pytest.approx(20.0, abs=1e-9) and timing.reference == 12.0
    assert peak.reference_sd == pytest.approx(2.24)
    assert peak.deviation_sd == pytest.approx((18.0 - 20.0) / 2.24)
    assert math.isnan(timing.deviation_sd)


def test_reference_single_stance_from_one_leg_grf():
    grf = np.where(np.arange(101) < 60, 1.0, 0.0)  # stance 0-59 %
    ss = reference_single_stance(grf, 0.02)
    assert np.flatnonzero(ss).tolist() == list(range(10, 50))


def test_stance_hip_moment_is_read_over_the_obliquity_single_stance():
    """Both frontal-plane features are plain means of their curves over the single stance
    that the obliquity's note names (contiguous in the shipped gait)."""
    run = load_run(PREDICTIVE / "walk10s")
    feats = {f.name: f for f in clinical(run).features}
    obl, hip = feats["pelvis_obliquity_single_stance"], feats["hip_adduction_moment_single_stance"]
    (m0, m1), (r0, r1) = [tuple(map(int, g)) for g in
                          re.findall(r"(\d+)-(\d+) %", obl.note)]
    assert 8 <= m0 < m1 <= 55 and (r0, r1) == (13, 48)
    for f, var in ((obl, "pelvis_list"), (hip, "hip_adduction_moment")):
        v = run.evaluation.variables[var]
        assert f.value == pytest.approx(np.mean(v.sim_mean[m0:m1 + 1]), rel=1e-12)
        assert f.reference == pytest.approx(np.mean(v.exp_mean[r0:r1 + 1]), rel=1e-12)
        assert f.reference_sd == pytest.approx(np.mean(v.exp_sd[r0:r1 + 1]), rel=1e-12)
    assert hip.unit == "Nm/kg" and hip.deviation_sd > 1.5  # less abductor moment than the reference


def test_knee_moment_parts_sum_to_the_net_moment_in_a_real_simulation():
    problem = build_problem(load_scenario(ROOT / "scenarios" / "h1922.yaml"))
    theta = problem.params.mean.copy()
    best = read_par(PREDICTIVE / "best.par").best
    for i, n in enumerate(problem.params.names):
        theta[i] = best.get(n, theta[i])
    tr = problem.simulate(theta[None], duration=0.6)
    parts = knee_moment_samples(problem.model, tr, side="right")
    net = parts["net"]
    muscles = [n for n in parts if n.startswith("muscle:")]
    assert muscles == [f"muscle:{m}_r" for m in ("hamstrings", "bifemsh", "rect_fem", "vasti",
                                                 "gastroc")]
    scale = np.abs(net).max()
    assert scale > 0.3  # Nm/kg: the stance knee carries a moment
    sources = sum(parts[n] for n in source_names(parts))
    loads = sum(parts[n] for n in LOADS)
    np.testing.assert_allclose(sources, net, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(loads, net, rtol=0, atol=1e-5 * scale)
    # the recorded channel lags by one 2.5 ms substep: half a sample
    lagged = 0.5 * (net[1:] + net[:-1])
    err = np.sqrt(np.mean((lagged - parts["recorded"][1:]) ** 2))
    assert err < 0.05 * np.sqrt(np.mean(net ** 2))


def test_report_json_carries_gps_gvs_features_and_knee_parts(tmp_path, capsys):
    out = tmp_path / "rep"
    assert main(["report", str(PREDICTIVE / "walk10s"), "--no-video", "--out", str(out),
                 "--json", "--quiet"]) == 0
    head = json.loads(capsys.readouterr().out.strip().splitlines()[-1])["results"][0]
    gvs_deg = head["gvs_deg"]
    legs = [f"{v}_{s}" for s in ("right", "left") for v in
            ("hip_flexion", "hip_adduction", "hip_rotation", "knee_flexion", "ankle_dorsiflexion")]
    assert list(gvs_deg) == ["pelvis_tilt", "pelvis_list", "pelvis_rotation", *legs]
    assert head["gps_deg"] == pytest.approx(math.sqrt(np.mean(np.square(list(gvs_deg.values())))))
    assert head["gps_deg"] == pytest.approx(8.04, abs=0.01)
    f = head["features"]
    assert set(f) == {"knee_loading_peak", "knee_loading_peak_timing", "knee_midstance_mean",
                      "knee_swing_peak", "pelvis_obliquity_single_stance",
                      "hip_adduction_moment_single_stance", "step_width",
                      "pelvis_tilt_range", "grf_braking_peak", "grf_propulsive_peak",
                      "ankle_pushoff_power"}
    assert f["pelvis_obliquity_single_stance"]["value"] < 0  # the stance side drops
    # ... and the abductors carry about half the reference's moment (compensated Trendelenburg)
    hip = f["hip_adduction_moment_single_stance"]
    assert -0.45 < hip["value"] < -0.25 and -0.70 < hip["reference"] < -0.55
    assert f["step_width"]["reference"] == 0.088 and f["step_width"]["deviation_sd"] is None
    assert f["knee_midstance_mean"]["deviation_sd"] == pytest.approx(
        (f["knee_midstance_mean"]["value"] - f["knee_midstance_mean"]["reference"])
        / json.loads((out / "metrics.json").read_text())["walk10s"]["clinical"]["features"]
        ["knee_midstance_mean"]["reference_sd"])
    knee = head["knee_moment_mean_0_50"]
    sources = [k for k in knee if k.startswith("muscle:")] + ["limit spring",
                                                              "joint damping/stiffness"]
    assert sum(knee[k] for k in sources) == pytest.approx(knee["net"], abs=1e-9)
    assert sum(knee[k] for k in LOADS) == pytest.approx(knee["net"], abs=1e-5)
    assert knee["net"] == pytest.approx(knee["recorded"], abs=0.01)
    # the MAP draws the run's bars (matplotlib's C0) over the grey reference bands
    img = plt.imread(out / "map.png")[..., :3]
    near = lambda rgb: (np.abs(img - np.array(rgb)).max(axis=-1) < 0.02).sum()  # noqa: E731
    assert near(to_rgb("C0")) > 500 and near(to_rgb("0.8")) > 500
    assert near(to_rgb("C0")) < img.shape[0] * img.shape[1] / 2
    knee = plt.imread(out / "knee_moment.png")[..., :3]
    assert (knee.min(axis=-1) < 0.9).mean() > 0.01  # drawn, not a blank canvas
    index = (out / "index.md").read_text()
    assert "Gait Profile Score" in index and "stance knee moment by source" in index
