"""Tests of gaitopt.report on synthetic run and sweep folders."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from gaitopt.errors import DataError, ScenarioError
from gaitopt.evaluation import EvaluationConfig, references
from gaitopt.evaluation.metrics import pearson_r
from gaitopt.report import report
from gaitopt.report.video import render_video
from gaitopt.simulation.trajectory import Trajectory
from tests.shared import SHIPPED
from tests.walks import make_run

EXPECTED = {"metrics.csv", "metrics.md", "metrics.json", "index.md", "index.html",
            "waveforms_kinematics.png", "waveforms_grf.png", "waveforms_moments.png",
            "waveforms_powers.png", "waveforms_pelvis.png", "bars_r.png", "bars_rmse_sd.png",
            "bars_categories.png", "emg_waveforms.png", "emg_bars.png"}


def _r_by_hand(run: Path) -> tuple[float, float]:
    """Overall and kinematics r of a `make_run` walk, computed here, not by gaitopt: right heel
    strikes where the vertical GRF crosses 0.02 BW upward (linear between samples), cycles
    3-7 resampled to 101 points and averaged, Pearson r against the default reference means,
    averaged per category, then over the four scored ones (pelvis is not)."""
    tr = Trajectory.load(run / "trajectory.npz")
    t, d = tr.time, {n: i for i, n in enumerate(tr.dof_names)}
    deg = np.degrees(tr.qpos[0])
    mom = tr.actuator_moment[0] / tr.body_mass  # passive moments are zero here
    pw = mom * tr.qvel[0]
    f = tr.grf[0, :, 0] / tr.body_weight  # right foot
    j = np.flatnonzero((f[:-1, 2] < 0.02) & (f[1:, 2] >= 0.02))
    strikes = t[j] + (0.02 - f[j, 2]) / (f[j + 1, 2] - f[j, 2]) * (t[j + 1] - t[j])
    hip = [d[f"hip_{n}_r"] for n in ("flexion", "adduction", "rotation")]
    k, a = d["knee_angle_r"], d["ankle_angle_r"]
    signals = {  # reference names and signs
        "kinematics": [deg[:, hip[0]], deg[:, hip[1]], deg[:, hip[2]], -deg[:, k], deg[:, a]],
        "grf": [f[:, 2], f[:, 0], -f[:, 1]],
        "moments": [mom[:, hip[0]], mom[:, hip[1]], mom[:, hip[2]], -mom[:, k], mom[:, a]],
        "powers": [pw[:, hip].sum(axis=1), pw[:, k], pw[:, a]]}
    names = {"kinematics": ["hip_flexion", "hip_adduction", "hip_rotation", "knee_flexion",
                            "ankle_dorsiflexion"],
             "grf": ["grf_vertical", "grf_ap", "grf_ml"],
             "moments": ["hip_flexion_moment", "hip_adduction_moment", "hip_rotation_moment",
                         "knee_flexion_moment", "ankle_dorsiflexion_moment"],
             "powers": ["hip_power", "knee_power", "ankle_power"]}
    refs = references(EvaluationConfig())
    cycles = [s0 + np.linspace(0, 1, 101) * (s1 - s0) for s0, s1 in zip(strikes[2:7],
                                                                        strikes[3:8])]
    cat = {c: np.mean([pearson_r(np.mean([np.interp(ts, t, x) for ts in cycles], axis=0),
                                 refs[v].mean) for x, v in zip(xs, names[c], strict=True)])
           for c, xs in signals.items()}
    return float(np.mean(list(cat.values()))), float(cat["kinematics"])


def test_report_two_runs_writes_every_file(tmp_path):
    a = make_run(tmp_path / "walk_a")
    b = make_run(tmp_path / "walk_b", knee_error=0.3, model=False)
    lines = []
    out = report([a, b], out_dir=tmp_path / "rep", log=lines.append, fps=4,
                 video_size=(320, 180))
    names = {Path(f).name for f in out["files"]}
    assert EXPECTED <= names
    # headless GL is installed (.ci/run): the video must be made, not skipped
    video = [n for n in out["notes"] if n.startswith("video")]
    assert len(video) == 1 and video[0].startswith("video: gait.mp4, 320x180, 4 fps"), video
    assert "gait.mp4" in names
    for f in out["files"]:
        assert Path(f).stat().st_size > 0
    assert out["best"] == "walk_a"
    heads = {h["label"]: h for h in out["results"]}
    assert heads["walk_a"]["overall_r"] > heads["walk_b"]["overall_r"]
    for label, run in (("walk_a", a), ("walk_b", b)):
        overall, kinematics = _r_by_hand(run)
        assert heads[label]["overall_r"] == pytest.approx(overall, abs=1e-9), label
        assert heads[label]["categories"]["kinematics"]["r"] == pytest.approx(kinematics,
                                                                              abs=1e-9), label
    assert heads["walk_a"]["overall_rmse_sd"] < heads["walk_b"]["overall_rmse_sd"]
    md = (tmp_path / "rep" / "metrics.md").read_text()
    assert "walk_a r" in md and "walk_b RMSE/SD" in md and "**overall**" in md
    csv_lines = (tmp_path / "rep" / "metrics.csv").read_text().splitlines()
    assert csv_lines[0].startswith("level,category,variable,unit,walk_a r,walk_a RMSE/SD")
    index = (tmp_path / "rep" / "index.md").read_text()
    assert "![Joint angles](waveforms_kinematics.png)" in index and "ExpTrack" in index
    full = json.loads((tmp_path / "rep" / "metrics.json").read_text())
    assert len(full["walk_a"]["variables"]["knee_flexion"]["curves"]["sim_mean"]) == 101
    assert any("walk_a: overall r" in s for s in lines)


def test_report_sweep_folder(tmp_path):
    sweep = tmp_path / "sweep1"
    make_run(sweep / "runs" / "000", model=False)
    make_run(sweep / "runs" / "001", knee_error=0.3, model=False)
    make_run(sweep / "runs" / "002", duration=6.0, model=False)  # too few cycles
    (sweep / "sweep.csv").write_text("run_id,objective.weight\n000,1\n001,2\n002,5\n")
    out = report([sweep], out_dir=tmp_path / "rep", log=lambda s: None, video=False)
    names = {Path(f).name for f in out["files"]}
    assert {"sweep_sweep1.csv", "sweep_sweep1.md", "bars_r.png", "bars_categories.png"} <= names
    rows = (tmp_path / "rep" / "sweep_sweep1.csv").read_text().splitlines()
    assert rows[0].startswith("run_id,objective.weight,fitness,ok,cycles,speed_m_s,overall_r")
    assert rows[3].split(",")[3] == "False"
    heads = {h["label"]: h for h in out["results"]}
    assert heads["sweep1/002"]["overall_r"] is None and not heads["sweep1/002"]["ok"]
    assert out["best"] == "sweep1/000"


def test_report_without_enough_cycles_says_so(tmp_path):
    run = make_run(tmp_path / "short", duration=5.0, model=False)
    out = report([run], out_dir=tmp_path / "rep", video=False)
    assert any("no result has enough gait cycles" in n for n in out["notes"])
    assert "not scored" in (tmp_path / "rep" / "index.md").read_text()
    assert out["results"][0]["overall_r"] is None


def test_report_rejects_a_folder_that_is_not_a_result(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(DataError, match=r"empty: not a gaitopt result folder \(a run folder has "
                       r"summary.json and trajectory.npz"):
        report([tmp_path / "empty"], out_dir=tmp_path / "rep")


def test_report_scenario_errors_name_the_file(tmp_path):
    run = make_run(tmp_path / "bad", model=False)
    (run / "scenario.yaml").write_text("evaluation:\n  legz: right\n")
    with pytest.raises(ScenarioError, match=r"^.*/bad/scenario.yaml: evaluation.legz: unknown key "
                       r"\(did you mean 'legs'\?\)$"):
        report([run], out_dir=tmp_path / "rep", video=False)


def test_report_on_the_shipped_result(tmp_path):
    out = report([SHIPPED], out_dir=tmp_path / "rep", video=False)  # video: test_video.py
    names = {Path(f).name for f in out["files"]}
    assert out["results"][0]["ok"]  # the shipped gait is scored
    assert EXPECTED <= names
    assert np.isfinite(out["results"][0]["speed_m_s"])


def test_video_is_skipped_with_a_reason_when_gl_fails(tmp_path, monkeypatch):
    run = make_run(tmp_path / "walk")
    monkeypatch.setenv("MUJOCO_GL", "no-such-backend")
    path, note = render_video(run / "model.xml", run / "trajectory.npz", tmp_path / "gait",
                              start=3.0, end=3.5, fps=4)
    assert path is None and note.startswith("video skipped: no OpenGL backend for offscreen "
                                            "rendering (no-such-backend: ")
    assert "\n" not in note
    assert render_video(None, run / "trajectory.npz", tmp_path / "gait", start=3.0, end=3.5) == (
        None, f"video skipped: {run} has no model.xml")


def test_weight_grid_of_a_three_criterion_form_leaves_missing_weightings_blank(tmp_path):
    from gaitopt.report.heatmap import form_grid, weight_heatmaps
    form = "CoT+MusAct+HeadStab+FGImpact"
    rows = [{"form": form, "kind": "combination", "w_CoT": "1", "w_MusAct": a,
             "w_HeadStab": b, "w_FGImpact": c, "overall_r": r, "status": s, "fell": f}
            for a, b, c, r, s, f in (("1.5", "1.5", "1", "0.7", "done", "False"),
                                     ("1", "1", "1", "0.6", "done", "True"),
                                     ("1", "1.5", "1", "", "interrupted", ""))]
    labels, cols, r, fell = form_grid(rows, form)
    assert labels == ["MusAct 1", "MusAct 1.5"] and cols == ["1/1", "1.5/1"]
    assert np.isnan(r[0, 1]) and np.isnan(r[1, 0])  # not run / not finished
    assert r[1, 1] == 0.7 and r[0, 0] == 0.6 and fell.tolist() == [[True, False], [False, False]]
    assert weight_heatmaps(rows, tmp_path / "h.png").stat().st_size > 10_000
    assert weight_heatmaps([{**rows[2], "kind": "combination"}], tmp_path / "none.png") is None
