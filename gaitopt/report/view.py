"""`gaitopt view RESULT_OR_PAR [--scenario S]`: play a gait back in MuJoCo's viewer.

A result folder is played from its trajectory.npz and model.xml; a SCONE .par file is
first simulated with its scenario (``--scenario``, else the scenario.yaml beside the file),
which must have exactly the file's parameters. The picture is the report video's (see
`gaitopt.report.render`): muscle paths coloured by activation, ground reaction forces,
visual feet, a ground grid. The passive viewer is driven by our own loop:

=============  ==========================================================
key            action
=============  ==========================================================
Space          play / pause
Right, Left    step one frame (1/60 s of gait) forward / back (pauses)
Page Up/Down   jump 0.5 s forward / back
Up, Down       speed x2 / /2 (1/16 to 4 times real time)
Home           back to the start
=============  ==========================================================

The mouse moves the camera as usual in MuJoCo's viewer (the camera follows the pelvis);
the viewer's other keys work as documented by MuJoCo. Without a display, `view` stops
with a one-line error that names the problem and `gaitopt report` as the alternative.
"""

from __future__ import annotations

import os
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path

import mujoco

from gaitopt.errors import DataError, GaitoptError
from gaitopt.report.render import SIDE, GaitPlayback, render_model
from gaitopt.runfolder import RunFolder
from gaitopt.simulation.trajectory import Trajectory

__all__ = ["KEYS", "load_target", "view"]

MSG_NO_DISPLAY = ("gaitopt view: no display ({why}); for a video without one, run "
                  "`gaitopt report {target}` (writes report/gait.mp4)")
MSG_NO_TRAJECTORY = ("{path}: no trajectory.npz in this folder; give a folder written by "
                     "`gaitopt run` or `gaitopt simulate --out`, or a .par with --scenario")
MSG_NO_MODEL = "{path}: no model.xml in this folder; give --scenario to take its model"
MSG_NO_SCENARIO = "{par}: give --scenario SCENARIO (no scenario.yaml beside the file)"
MSG_MISFIT = ("{par}: does not fit scenario {scn}: {what}; use the scenario the file was "
              "optimised with")
MSG_LAYOUT = "{path}: trajectory does not fit the model ({why})"
FRAME = 1.0 / 60.0  # [s], display frame period and the arrow keys' step in gait time
KEYS = {32: "pause", 262: "step+", 263: "step-", 266: "jump+", 267: "jump-", 265: "faster",
        264: "slower", 268: "home"}
"""GLFW key codes -> actions (see the module docstring)."""


def _model_from_scenario(scenario: Path) -> mujoco.MjModel:
    from gaitopt.model import load_model, model_xml
    from gaitopt.problem.scenario import load_scenario
    return render_model(xml=model_xml(load_model(load_scenario(scenario, []).model)))


def _par_loader(par_path: Path, scenario: Path, log: Callable[[str], None]
                ) -> Callable[[], tuple[mujoco.MjModel, Trajectory]]:
    """Check that the .par fits the scenario; return the (slow) simulation to run later."""
    from gaitopt.controller.params import read_par
    from gaitopt.model import model_xml
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    problem = build_problem(load_scenario(scenario, []))
    par = read_par(par_path)
    names = problem.params.names
    unknown = [n for n in par.names if n not in names]
    missing = [n for n in names if n not in par.best]
    if unknown or missing:
        what = "; ".join(f"{len(v)} parameters {k} ({', '.join(v[:3])}{', ...' * (len(v) > 3)})"
                         for k, v in (("unknown to the scenario", unknown),
                                      ("missing from the file", missing)) if v)
        raise DataError(MSG_MISFIT.format(par=par_path, scn=scenario, what=what))
    theta = problem.params.mean.copy()
    for i, n in enumerate(names):
        theta[i] = par.best[n]

    def simulate() -> tuple[mujoco.MjModel, Trajectory]:
        log(f"simulating {par_path.name} for {problem.scenario.simulation.duration:g} s ...")
        return render_model(xml=model_xml(problem.model)), problem.simulate(theta[None])
    return simulate


def load_target(target: Path, *, scenario: Path | None = None,
                log: Callable[[str], None] = lambda s: None
                ) -> Callable[[], GaitPlayback]:
    """Check a result folder or .par file; return the loader of its playback.

    The checks (files present, .par parameters equal to the scenario's) run now; the
    loader reads or simulates the gait.

    Raises:
      DataError, ScenarioError, ModelError: missing or unfit inputs (one-line messages).
    """
    if target.is_dir():
        rf = RunFolder(target)
        if not rf.trajectory_file.is_file():
            raise DataError(MSG_NO_TRAJECTORY.format(path=target))
        if not rf.model_file.is_file() and scenario is None:
            raise DataError(MSG_NO_MODEL.format(path=target))

        def read() -> tuple[mujoco.MjModel, Trajectory]:
            traj = rf.read_trajectory()
            if rf.model_file.is_file():
                return render_model(rf.model_file), traj
            return _model_from_scenario(scenario), traj
        make = read
    elif target.is_file() and target.suffix == ".par":
        scenario = scenario or RunFolder(target.parent).scenario_file
        if not scenario.is_file():
            raise DataError(MSG_NO_SCENARIO.format(par=target))
        make = _par_loader(target, scenario, log)
    else:
        raise DataError(f"{target}: not a result folder or a .par file")

    def playback() -> GaitPlayback:
        model, traj = make()
        try:
            return GaitPlayback(model, traj)
        except ValueError as e:
            raise DataError(MSG_LAYOUT.format(path=target, why=e)) from None
    return playback


def _check_display(target: Path) -> None:
    if sys.platform.startswith("linux") and not (os.environ.get("DISPLAY")
                                                 or os.environ.get("WAYLAND_DISPLAY")):
        raise GaitoptError(MSG_NO_DISPLAY.format(why="neither DISPLAY nor WAYLAND_DISPLAY is "
                                                 "set", target=target))
    import glfw
    try:
        ok = glfw.init()
    except glfw.GLFWError as e:
        ok, why = False, str(e)
    else:
        why = "GLFW could not initialise"
    if not ok:
        raise GaitoptError(MSG_NO_DISPLAY.format(why=f"{why}, DISPLAY="
                                                 f"{os.environ.get('DISPLAY', '')}",
                                                 target=target))


class _Clock:
    """Gait time under the keys: play/pause, speed, steps."""

    def __init__(self, t0: float, t1: float, speed: float) -> None:
        self.t0, self.t1, self.t, self.speed, self.playing = t0, t1, t0, speed, True

    def key(self, code: int) -> None:
        act = KEYS.get(code)
        if act == "pause":
            self.playing = not self.playing
        elif act in ("step+", "step-", "jump+", "jump-"):
            self.playing = False
            size = FRAME if act.startswith("step") else 0.5
            self.t = min(max(self.t + (size if act.endswith("+") else -size), self.t0), self.t1)
        elif act in ("faster", "slower"):
            self.speed = min(max(self.speed * (2.0 if act == "faster" else 0.5), 1 / 16), 4.0)
        elif act == "home":
            self.t = self.t0

    def advance(self, wall: float) -> None:
        if self.playing:
            self.t += wall * self.speed
            if self.t > self.t1:  # loop
                self.t = self.t0


def view(target: Path, *, scenario: Path | None = None, speed: float = 1.0,
         close_after: float | None = None, log: Callable[[str], None] = lambda s: None) -> int:
    """Open the viewer on ``target``; returns when the window is closed (or after
    ``close_after`` wall seconds)."""
    if not speed > 0:
        raise GaitoptError(f"gaitopt view: --speed must be positive, got {speed:g}")
    load = load_target(target, scenario=scenario, log=log)
    _check_display(target)  # before reading or simulating the gait
    play, title = load(), str(target)
    import mujoco.viewer
    clock = _Clock(play.t_start, play.t_end, speed)
    play.pose(clock.t)
    log(f"viewing {title}: {play.t_start:.2f}-{play.t_end:.2f} s; Space play/pause, "
        "Left/Right step, PgUp/PgDn 0.5 s, Up/Down speed, Home start")
    opened = time.perf_counter()
    before = set(threading.enumerate())
    with mujoco.viewer.launch_passive(play.model, play.data, key_callback=clock.key,
                                      show_left_ui=False, show_right_ui=False) as v:
        ui_threads = set(threading.enumerate()) - before
        with v.lock():
            play.camera({**SIDE, "distance": 3.5}, v.cam)
        last, first = time.perf_counter(), True
        while v.is_running():
            now = time.perf_counter()
            clock.advance(now - last)
            last = now
            with v.lock():
                play.pose(clock.t)
                v.cam.lookat[:] = play.camera(SIDE).lookat  # follow the pelvis; the mouse
                v.user_scn.ngeom = 0  # still turns and zooms
                play.add_grf(v.user_scn)
            v.set_texts((mujoco.mjtFontScale.mjFONTSCALE_150, mujoco.mjtGridPos.mjGRID_TOPLEFT,
                         f"t = {clock.t:.2f} s\nspeed x{clock.speed:g}"
                         + ("" if clock.playing else "\npaused"), title))
            v.sync()
            if first:
                log("viewer open")
                first = False
            if close_after is not None and now - opened > close_after:
                break
            time.sleep(max(0.0, FRAME - (time.perf_counter() - now)))
    for t in ui_threads:  # let the viewer tear GLFW down before the interpreter exits
        t.join(timeout=10.0)
    return 0
