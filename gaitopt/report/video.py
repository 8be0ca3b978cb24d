"""Video of a gait, rendered with MuJoCo's offscreen renderer in a child process.

The child (``python -m gaitopt.report.video``) sets no GL state in the parent, so a GL
backend that fails or crashes cannot take the report down. Backends tried: the user's
``MUJOCO_GL`` if set, else EGL then OSMesa. Written as MP4 when imageio-ffmpeg is
installed, else as GIF with Pillow; when neither or no GL backend works, the caller
gets a one-line note saying why the video was skipped.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

__all__ = ["render_video", "video_format"]

_ROOT = str(Path(__file__).resolve().parents[2])  # the folder holding the gaitopt package
MSG_NO_WRITER = "video skipped: neither Pillow (GIF) nor imageio-ffmpeg (MP4) is installed"
MSG_NO_MODEL = "video skipped: {path} has no model.xml"
MSG_NO_GL = "video skipped: no OpenGL backend for offscreen rendering ({why}); try MUJOCO_GL=egl"


def video_format() -> str | None:
    """"mp4", "gif" or None, by the writers installed."""
    if importlib.util.find_spec("imageio_ffmpeg") is not None:
        return "mp4"
    if importlib.util.find_spec("PIL") is not None:
        return "gif"
    return None


def render_video(model_path: Path | None, traj_path: Path, out_stem: Path, *, start: float,
                 end: float, fps: int = 20, width: int = 400, height: int = 300,
                 timeout: float = 300.0) -> tuple[Path | None, str]:
    """Render world 0 of a trajectory file between ``start`` and ``end`` [s].

    Returns:
      (file written or None, a one-line note).
    """
    fmt = video_format()
    if fmt is None:
        return None, MSG_NO_WRITER
    if model_path is None:
        return None, MSG_NO_MODEL.format(path=traj_path.parent)
    out = out_stem.with_suffix(f".{fmt}")
    user = os.environ.get("MUJOCO_GL")
    failures = []
    for backend in ([user] if user else ["egl", "osmesa"]):
        cmd = [sys.executable, "-m", "gaitopt.report.video", str(model_path), str(traj_path),
               str(out), f"--start={start}", f"--end={end}", f"--fps={fps}",
               f"--width={width}", f"--height={height}"]
        env = {**os.environ, "MUJOCO_GL": backend,
               "PYTHONPATH": os.pathsep.join(filter(None, (_ROOT, os.environ.get("PYTHONPATH"))))}
        if backend in ("egl", "osmesa"):
            env["PYOPENGL_PLATFORM"] = backend
        try:
            proc = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=timeout,
                                  check=False)
        except subprocess.TimeoutExpired:
            failures.append(f"{backend}: timed out after {timeout:g} s")
            continue
        if proc.returncode == 0 and out.is_file():
            return out, f"video: {out.name} ({backend}, {fps} fps, {start:.1f}-{end:.1f} s)"
        last = (proc.stderr.strip().splitlines() or [f"exit code {proc.returncode}"])[-1]
        failures.append(f"{backend}: {last[:160]}")
    return None, MSG_NO_GL.format(why="; ".join(failures))


def _frames(model_path: str, traj_path: str, *, start: float, end: float, fps: int,
            width: int, height: int) -> list[np.ndarray]:
    import mujoco

    from gaitopt.trajectory import Trajectory

    model = mujoco.MjModel.from_xml_path(model_path)
    traj = Trajectory.load(traj_path)
    if traj.qpos.shape[-1] != model.nq:
        raise SystemExit(f"{model_path}: nq = {model.nq}, trajectory has "
                         f"{traj.qpos.shape[-1]} coordinates")
    data = mujoco.MjData(model)
    model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
    model.vis.global_.offheight = max(model.vis.global_.offheight, height)
    renderer = mujoco.Renderer(model, height=height, width=width)
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_TRACKING
    pelvis = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "pelvis")
    cam.trackbodyid = pelvis if pelvis >= 0 else min(1, model.nbody - 1)
    cam.distance, cam.azimuth, cam.elevation = 3.2, 120.0, -12.0
    alive_end = traj.time[np.asarray(traj.alive[0], bool)][-1]
    times = np.arange(start, min(end, alive_end), 1.0 / fps)
    frames = []
    for t in times:
        i = min(int(np.searchsorted(traj.time, t)), len(traj.time) - 1)
        data.qpos[:] = traj.qpos[0, i]
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)  # the tracking camera looks at the subtree COM
        mujoco.mj_camlight(model, data)
        renderer.update_scene(data, camera=cam)
        frames.append(renderer.render().copy())
    renderer.close()
    return frames


def _write(frames: list[np.ndarray], out: Path, fps: int) -> None:
    if out.suffix == ".mp4":
        import imageio_ffmpeg

        h, w = frames[0].shape[:2]
        writer = imageio_ffmpeg.write_frames(str(out), (w, h), fps=fps)
        writer.send(None)
        for f in frames:
            writer.send(np.ascontiguousarray(f))
        writer.close()
        return
    from PIL import Image

    images = [Image.fromarray(f).quantize(colors=128) for f in frames]
    images[0].save(out, save_all=True, append_images=images[1:], duration=round(1000 / fps),
                   loop=0, optimize=False)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description="render a gaitopt trajectory (internal helper)")
    p.add_argument("model")
    p.add_argument("trajectory")
    p.add_argument("out", type=Path)
    for name, kind in (("start", float), ("end", float), ("fps", int), ("width", int),
                       ("height", int)):
        p.add_argument(f"--{name}", type=kind, required=True)
    a = p.parse_args(argv)
    frames = _frames(a.model, a.trajectory, start=a.start, end=a.end, fps=a.fps, width=a.width,
                     height=a.height)
    if not frames:
        raise SystemExit("no frames in the requested time span")
    tmp = a.out.with_name(a.out.stem + ".partial" + a.out.suffix)
    _write(frames, tmp, a.fps)
    tmp.replace(a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
