"""`gaitopt view`: bad inputs and no display give one line and exit 2; under Xvfb it plays."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import threading
import time

import numpy as np
import pytest
from PIL import Image, ImageGrab

from gaitopt.cli import main
from tests.shared import ROOT, SHIPPED


def _run(capsys, *argv: str) -> tuple[int, list[str]]:
    rc = main(["view", *argv])
    return rc, capsys.readouterr().err.strip().splitlines()


def test_no_display_names_the_problem_and_the_report(capsys, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    rc, err = _run(capsys, str(SHIPPED))
    assert rc == 2 and len(err) == 1
    assert "no display (neither DISPLAY nor WAYLAND_DISPLAY is set)" in err[0]
    assert f"`gaitopt report {SHIPPED}`" in err[0]


def test_folder_without_trajectory(capsys, tmp_path):
    (tmp_path / "summary.json").write_text("{}")
    rc, err = _run(capsys, str(tmp_path))
    assert rc == 2 and err == [f"gaitopt: {tmp_path}: no trajectory.npz in this folder; give a "
                               "folder written by `gaitopt run` or `gaitopt simulate --out`, or "
                               "a .par with --scenario"]


def test_par_that_does_not_fit_the_scenario(capsys, tmp_path):
    lines = (SHIPPED / "best.par").read_text().splitlines()
    par = tmp_path / "half.par"
    par.write_text("\n".join(lines[:40] + ["no_such.param 1 1 0.1"]) + "\n")
    rc, err = _run(capsys, str(par), "--scenario", str(SHIPPED / "scenario.yaml"))
    assert rc == 2 and len(err) == 1
    assert f"{par}: does not fit scenario {SHIPPED / 'scenario.yaml'}: 1 parameters unknown " \
           "to the scenario (no_such.param)" in err[0]
    assert f"{93 - 40} parameters missing from the file" in err[0]


def test_par_without_a_scenario(capsys, tmp_path):
    par = tmp_path / "best.par"
    shutil.copy(SHIPPED / "best.par", par)
    rc, err = _run(capsys, str(par))
    assert rc == 2 and err == [f"gaitopt: {par}: give --scenario SCENARIO (no scenario.yaml "
                               "beside the file)"]


def _drawn(shot: Image.Image) -> tuple[int, int]:
    """Pixels of resting muscles (blue; the sky is greyer) and of the stance foot's GRF
    vector (green) in a screenshot."""
    r, g, b = np.moveaxis(np.asarray(shot.convert("RGB")).astype(int), -1, 0)
    return int(((b > 2 * r) & (b > 60)).sum()), int(((g > 2 * r) & (g > 2 * b) & (g > 80)).sum())


@pytest.mark.skipif(shutil.which("Xvfb") is None, reason="Xvfb not installed: apt-get install "
                    "xvfb (.ci/run installs it)")
def test_viewer_plays_under_xvfb(tmp_path):
    """Opens the viewer on a virtual X display, sees the gait drawn, closes by itself.

    No fixed sleeps: it waits for the viewer's "viewer open" line on stderr, then takes
    screenshots until the muscles and the GRF vector show (or the viewer has exited)."""
    read, write = os.pipe()
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1280x800x24",
                             "-nolisten", "tcp"], pass_fds=[write], stderr=subprocess.DEVNULL)
    os.close(write)
    view, err, opened = None, [], threading.Event()

    def follow(stream) -> None:  # drains stderr so the viewer never blocks on it
        for line in stream:
            err.append(line)
            if "viewer open" in line:
                opened.set()

    try:
        display = ":" + os.read(read, 16).decode().strip()
        env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL",
                                                                 "PYOPENGL_PLATFORM")}
        env["DISPLAY"] = display
        view = subprocess.Popen([sys.executable, "-m", "gaitopt.cli", "view", str(SHIPPED),
                                 "--close-after", "8"], env=env, cwd=ROOT,
                                stderr=subprocess.PIPE, text=True)
        reader = threading.Thread(target=follow, args=(view.stderr,), daemon=True)
        reader.start()
        assert opened.wait(timeout=60), "".join(err)
        drawn, shot = (0, 0), None
        while view.poll() is None and not (drawn[0] > 300 and drawn[1] > 50):
            shot = ImageGrab.grab(xdisplay=display)
            drawn = _drawn(shot)
            time.sleep(0.05)  # spares the CPU only: every shot is checked
        if shot is not None:
            shot.save(tmp_path / "viewer.png")
        assert view.wait(timeout=60) == 0, "".join(err)
        reader.join(timeout=10)
    finally:
        if view is not None and view.poll() is None:  # hung: leave nothing running
            view.kill()
            view.wait()
        xvfb.kill()
        xvfb.wait()
    assert drawn[0] > 300 and drawn[1] > 50, f"muscle paths {drawn[0]} px, GRF {drawn[1]} px"


def test_keys_play_pause_step_speed_and_home():
    from gaitopt.report.view import FRAME, KEYS, _Clock
    code = {action: key for key, action in KEYS.items()}
    c = _Clock(1.0, 3.0, 1.0)
    c.advance(0.5)
    assert c.t == 1.5 and c.playing
    c.key(code["pause"])
    c.advance(0.5)
    assert c.t == 1.5 and not c.playing
    c.key(code["pause"])
    c.key(code["step+"])
    assert c.t == 1.5 + FRAME and not c.playing  # a step pauses
    c.key(code["jump-"])
    c.key(code["jump-"])
    assert c.t == 1.0  # clamped at the start
    for _ in range(5):
        c.key(code["faster"])
    assert c.speed == 4.0
    c.key(code["pause"])
    c.advance(1.0)
    assert c.t == 1.0  # 1 + 4 s is past the end: playback loops to the start
    c.advance(0.25)
    c.key(code["home"])
    assert c.t == 1.0


def test_folder_without_model_takes_the_scenarios(capsys, tmp_path):
    from gaitopt.report.view import load_target
    shutil.copy(SHIPPED / "trajectory.npz", tmp_path / "trajectory.npz")
    rc, err = _run(capsys, str(tmp_path))
    assert rc == 2 and err == [f"gaitopt: {tmp_path}: no model.xml in this folder; give "
                               "--scenario to take its model"]
    play = load_target(tmp_path, scenario=SHIPPED / "scenario.yaml")()
    play.pose(5.0)
    assert play.model.nq == 19 and play.data.xpos[play.pelvis][0] > 3.0  # walked forward


def test_speed_must_be_positive(capsys):
    rc, err = _run(capsys, str(SHIPPED), "--speed", "0")
    assert rc == 2 and err == ["gaitopt: gaitopt view: --speed must be positive, got 0"]
