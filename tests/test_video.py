"""The report's video, filmstrip and sweep stills, rendered headless (EGL or OSMesa)."""

from __future__ import annotations

import dataclasses
import shutil
import subprocess
import sys

import imageio_ffmpeg
import mujoco
import numpy as np
import pytest
from PIL import Image

from gaitopt.report.load import load_run
from gaitopt.report.render import GRF_SCALE, GaitPlayback, muscle_rgba, render_model
from gaitopt.report.stills import BAR, stacked_filmstrips
from gaitopt.report.video import FPS, HEIGHT, WIDTH, render_gait, render_pair
from gaitopt.simulation.trajectory import Trajectory
from tests.shared import ROOT, SHIPPED

MODEL, TRAJ = SHIPPED / "model.xml", SHIPPED / "trajectory.npz"


def test_defaults_are_hd_real_time():
    assert (WIDTH, HEIGHT, FPS) == (1280, 720, 30)


def test_half_second_renders_to_h264_gif_filmstrip_and_frames(tmp_path):
    m = render_gait(MODEL, TRAJ, tmp_path, start=4.0, end=4.5, cycle=(4.0, 5.1), width=320,
                    height=180)
    assert m.video == tmp_path / "gait.mp4" and "per second of gait" in m.note
    reader = imageio_ffmpeg.read_frames(str(m.video))
    meta = next(reader)
    frames = list(reader)
    assert meta["codec"] == "h264" and tuple(meta["size"]) == (320, 180)
    assert meta["fps"] == FPS and len(frames) == 15  # 0.5 s at 30 fps
    with Image.open(m.preview) as gif:
        assert gif.n_frames == 8  # every second frame: 15 fps
    with Image.open(m.filmstrip) as strip:
        assert strip.size == (8 * 300, 420)
    assert [p.name for p in m.frames] == ["gait_frame_1.png", "gait_frame_2.png"]
    with Image.open(m.frames[0]) as f:
        assert f.size == (320, 180)


def test_missing_encoder_costs_only_the_mp4(tmp_path, monkeypatch):
    monkeypatch.setenv("IMAGEIO_FFMPEG_EXE", str(tmp_path / "no-ffmpeg"))
    m = render_gait(MODEL, TRAJ, tmp_path, start=4.0, end=4.1, width=160, height=90)
    assert m.video is None and m.preview == tmp_path / "gait.gif" and m.preview.is_file()
    assert "MP4 skipped" in m.note and "no-ffmpeg" in m.note and "\n" not in m.note


def test_feet_are_visual_only():
    plain, shown = mujoco.MjModel.from_xml_path(str(MODEL)), render_model(MODEL)
    assert shown.nq == plain.nq and shown.ngeom == plain.ngeom + 2
    np.testing.assert_array_equal(shown.body_mass, plain.body_mass)
    feet = [mujoco.mj_name2id(shown, mujoco.mjtObj.mjOBJ_GEOM, f"gaitopt_foot_{s}")
            for s in "rl"]
    assert all(shown.geom_contype[g] == 0 and shown.geom_conaffinity[g] == 0 for g in feet)
    assert np.count_nonzero(shown.geom_contype) == np.count_nonzero(plain.geom_contype)


def _scene_rgba(play: GaitPlayback, tendon: int) -> np.ndarray:
    scene = mujoco.MjvScene(play.model, 2000)
    mujoco.mjv_updateScene(play.model, play.data, mujoco.MjvOption(), None, mujoco.MjvCamera(),
                           mujoco.mjtCatBit.mjCAT_ALL, scene)
    return np.array([scene.geoms[i].rgba for i in range(scene.ngeom)
                     if scene.geoms[i].objtype == mujoco.mjtObj.mjOBJ_TENDON
                     and scene.geoms[i].objid == tendon])


def test_muscle_colour_follows_its_activation():
    traj = Trajectory.load(TRAJ)
    play = GaitPlayback(render_model(MODEL), traj)
    k = int(np.argmax(np.ptp(traj.activation[0], axis=0)))  # the muscle used the most
    tendon = mujoco.mj_name2id(play.model, mujoco.mjtObj.mjOBJ_TENDON, traj.muscle_names[k])
    act = traj.activation[0, :, k]
    colours = {}
    for i in (int(np.argmin(act)), int(np.argmax(act))):
        play.pose(float(traj.time[i]))
        colours[i] = _scene_rgba(play, tendon)
        np.testing.assert_allclose(colours[i], np.tile(muscle_rgba(act[i:i + 1]),
                                                       (len(colours[i]), 1)), atol=1e-6)
    low, high = colours.values()
    assert act.max() - act.min() > 0.5
    assert high[0, 0] - low[0, 0] > 0.3 and low[0, 2] - high[0, 2] > 0.3  # redder, less blue


def test_grf_vector_starts_at_the_foot_and_scales_with_body_weight():
    traj = Trajectory.load(TRAJ)
    play = GaitPlayback(render_model(MODEL), traj)
    i = int(np.argmax(traj.grf[0, :, 0, 2]))  # right-foot peak
    play.pose(float(traj.time[i]))
    scene = mujoco.MjvScene(play.model, 2000)
    assert play.add_grf(scene) >= 1
    g = scene.geoms[0]  # a capsule: size[2] is its half-length
    expect = np.linalg.norm(traj.grf[0, i, 0]) * GRF_SCALE / traj.body_weight
    assert abs(2 * g.size[2] - expect) < 1e-6 and expect > 0.5
    heel = mujoco.mj_name2id(play.model, mujoco.mjtObj.mjOBJ_BODY, "calcn_r")
    bottom = g.pos - g.mat.reshape(3, 3)[:, 2] * g.size[2]
    assert abs(bottom[2]) < 1e-6 and np.linalg.norm(bottom[:2] - play.data.xpos[heel][:2]) < 0.25


_PIXELS = """
import dataclasses, sys
import numpy as np
from gaitopt.report.frames import Views
from gaitopt.report.render import SIDE, GaitPlayback, render_model
from gaitopt.simulation.trajectory import Trajectory
traj = Trajectory.load(sys.argv[1])
for a in (0.0, 1.0):
    t = dataclasses.replace(traj, activation=np.full_like(traj.activation, a))
    play = GaitPlayback(render_model(sys.argv[2]), t)
    play.pose(4.3)
    img = Views(play, 320, 360).draw({**SIDE, "distance": 1.8}).astype(int)
    red = (img[..., 0] > 150) & (img[..., 1] < 90) & (img[..., 2] < 90)
    print(int(red.sum()))
"""


def test_rendered_muscles_turn_red_when_active():
    env = {"MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "egl", "PATH": "/usr/bin:/bin"}
    out = subprocess.run([sys.executable, "-c", _PIXELS, str(TRAJ), str(MODEL)], env=env,
                         capture_output=True, text=True, check=True, cwd=ROOT, timeout=120)
    rest, active = (int(s) for s in out.stdout.split())
    assert active > 500 and active > 20 * max(rest, 1)


def test_sweep_stills_stack_best_over_exptrack(tmp_path):
    sweep = ROOT / "results" / "sweep_subset" / "runs"
    # copies: loading a run may refresh its evaluation.json, never in the repository
    runs = [load_run(shutil.copytree(sweep / n, tmp_path / "runs" / n))
            for n in ("HeadStab1", "ExpTrack1")]
    path, why = stacked_filmstrips([("best", runs[0]), ("ExpTrack", runs[1])],
                                   tmp_path / "stills.png")
    assert why == "" and path == tmp_path / "stills.png"
    with Image.open(path) as im:
        assert im.size == (8 * 300, 2 * (BAR + 420))
    assert not list(tmp_path.glob(".*"))  # the single filmstrips were removed


def test_two_gaits_side_by_side_each_from_its_own_start(tmp_path):
    sweep = ROOT / "results" / "sweep_subset" / "runs"
    gaits = [(sweep / n / "model.xml", sweep / n / "trajectory.npz", t0)
             for n, t0 in (("HeadStab1", 2.0), ("ExpTrack1", 3.85))]
    path, note = render_pair(*gaits, ("best", "ExpTrack"), tmp_path / "pair.mp4", seconds=0.5)
    assert path == tmp_path / "pair.mp4" and "pair.mp4, 1280x720" in note
    reader = imageio_ffmpeg.read_frames(str(path))
    meta = next(reader)
    # ExpTrack1's trajectory ends at 4.0 s: both halves stop when the shorter one does
    assert tuple(meta["size"]) == (WIDTH, HEIGHT) and len(list(reader)) == 5  # 0.15 s
    path, note = render_pair((None, gaits[0][1], 2.0), gaits[1], ("a", "b"),
                             tmp_path / "none.mp4", seconds=0.5)
    assert path is None and note == f"video skipped: {sweep / 'HeadStab1'} has no model.xml"


def test_trajectory_that_does_not_fit_the_model_is_refused():
    traj = Trajectory.load(TRAJ)
    short = dataclasses.replace(traj, qpos=traj.qpos[..., :5])
    with pytest.raises(ValueError, match="model has nq = 19, the trajectory 5 coordinates"):
        GaitPlayback(render_model(MODEL), short)


def test_index_opens_with_the_filmstrip_beside_the_joint_angles(tmp_path):
    from gaitopt.report.index import write_index
    from tests.walks import make_run
    run = load_run(make_run(tmp_path / "walk", model=False))
    names = ["waveforms_grf.png", "waveforms_kinematics.png", "filmstrip.png", "gait.mp4"]
    figs = [(n.split(".")[0], tmp_path / n) for n in names]
    md, html = write_index([run], figures=figs, tables=[], notes=[], out_dir=tmp_path)
    page = html.read_text()
    first = [page.index(s) for s in ("filmstrip.png", "waveforms_kinematics.png", "<table",
                                      "waveforms_grf.png", "gait.mp4")]
    assert first == sorted(first) and page.count("waveforms_kinematics.png") == 1
    assert "<video src='gait.mp4' controls loop>" in page
    lines = md.read_text().splitlines()
    assert lines[2:4] == ["![filmstrip](filmstrip.png)",
                          "![waveforms_kinematics](waveforms_kinematics.png)"]
