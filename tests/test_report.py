"""Tests of gaitopt.report on synthetic run and sweep folders."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from gaitopt.errors import DataError
from gaitopt.report import report
from gaitopt.report.video import render_video
from tests.shared import SHIPPED
from tests.walks import make_run

EXPECTED = {"metrics.csv", "metrics.md", "metrics.json", "index.md", "index.html",
            "waveforms_kinematics.png", "waveforms_grf.png", "waveforms_moments.png",
            "waveforms_powers.png", "waveforms_pelvis.png", "bars_r.png", "bars_rmse_sd.png",
            "bars_categories.png", "emg_waveforms.png", "emg_bars.png"}


def test_report_two_runs_writes_every_file(tmp_path):
    a = make_run(tmp_path / "walk_a")
    b = make_run(tmp_path / "walk_b", knee_error=0.3, model=False)
    lines = []
    out = report([a, b], out_dir=tmp_path / "rep", log=lines.append, fps=4,
                 video_size=(320, 180))
    names = {Path(f).name for f in out["files"]}
    assert EXPECTED <= names
    video = [n for n in out["notes"] if n.startswith("video")]
    assert len(video) == 1
    assert ("gait.gif" in names or "gait.mp4" in names) != video[0].startswith("video skipped")
    for f in out["files"]:
        assert Path(f).stat().st_size > 0
    assert out["best"] == "walk_a"
    heads = {h["label"]: h for h in out["results"]}
    assert heads["walk_a"]["overall_r"] > heads["walk_b"]["overall_r"]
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
    with pytest.raises(Exception, match=r"bad/scenario.yaml: evaluation.legz: unknown key "
                       r"\(did you mean 'legs'\?\)"):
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
