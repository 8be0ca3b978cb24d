"""The report's pictures of a gait, rendered by MuJoCo offscreen in a child process.

The child (``python -m gaitopt.report.video``) sets no GL state in the parent, so a GL
backend that fails or crashes cannot take the report down. Backends tried: the user's
``MUJOCO_GL`` if set, else EGL then OSMesa. It writes, from one render:

- ``gait.mp4``: H.264 (libx264 in imageio-ffmpeg's own ffmpeg), WIDTH x HEIGHT at FPS
  frames per second of gait time (real time), side and front view; see `frames`;
- ``gait.gif``: a PREVIEW-sized, PREVIEW_FPS loop of the filmstrip's gait cycle (or of the
  first PREVIEW_S seconds) for the index page (Pillow);
- ``filmstrip.png``: one gait cycle, 8 side views;
- ``gait_frame_1.png``, ``gait_frame_2.png``: the video's first frame and the frame a
  quarter of the way through, full size, for documents.

A missing or failing H.264 encoder costs only the MP4 (the note names what is missing);
without a GL backend nothing is drawn and the note says why in one line.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

__all__ = ["FPS", "HEIGHT", "WIDTH", "Media", "media_figures", "render_filmstrip", "render_gait",
           "render_pair", "render_video"]

WIDTH, HEIGHT, FPS = 1280, 720, 30
PREVIEW, PREVIEW_FPS, PREVIEW_S = (640, 360), 15, 3.0
_ROOT = str(Path(__file__).resolve().parents[2])  # the folder holding the gaitopt package
MSG_NO_MODEL = "video skipped: {path} has no model.xml"
MSG_NO_GL = "video skipped: no OpenGL backend for offscreen rendering ({why}); try MUJOCO_GL=egl"
MSG_NO_MP4 = ("MP4 skipped: H.264 encoding through imageio-ffmpeg failed ({why}); install "
              "imageio-ffmpeg (`pip install imageio-ffmpeg`, it ships ffmpeg with libx264)")


@dataclasses.dataclass(frozen=True)
class Media:
    """What `render_gait` wrote (None where skipped) and one note line."""

    video: Path | None
    preview: Path | None
    filmstrip: Path | None
    frames: tuple[Path, ...]
    note: str


def _child(args: list[str], *, timeout: float) -> tuple[dict | None, str]:
    """Run the renderer child with each GL backend in turn: (its JSON answer, backend) or
    (None, why every backend failed)."""
    user = os.environ.get("MUJOCO_GL")
    failures = []
    for backend in ([user] if user else ["egl", "osmesa"]):
        env = {**os.environ, "MUJOCO_GL": backend,
               "PYTHONPATH": os.pathsep.join(filter(None, (_ROOT, os.environ.get("PYTHONPATH"))))}
        if backend in ("egl", "osmesa"):
            env["PYOPENGL_PLATFORM"] = backend
        try:
            proc = subprocess.run([sys.executable, "-m", "gaitopt.report.video", *args], env=env,
                                  capture_output=True, text=True, timeout=timeout, check=False)
        except subprocess.TimeoutExpired:
            failures.append(f"{backend}: timed out after {timeout:g} s")
            continue
        if proc.returncode == 0 and proc.stdout.strip():
            return json.loads(proc.stdout.strip().splitlines()[-1]), backend
        last = (proc.stderr.strip().splitlines() or [f"exit code {proc.returncode}"])[-1]
        failures.append(f"{backend}: {last[:160]}")
    return None, "; ".join(failures)


def render_gait(model_path: Path | None, traj_path: Path, out_dir: Path, *, start: float,
                end: float, cycle: tuple[float, float] | None = None, fps: int = FPS,
                width: int = WIDTH, height: int = HEIGHT, timeout: float = 900.0) -> Media:
    """Render world 0 of a trajectory between ``start`` and ``end`` [s] into ``out_dir``.

    Args:
      cycle: (heel strike, next heel strike) [s] for the filmstrip; None: no filmstrip.
    """
    if model_path is None:
        return Media(None, None, None, (), MSG_NO_MODEL.format(path=traj_path.parent))
    args = [str(model_path), str(traj_path), str(out_dir), f"--start={start}", f"--end={end}",
            f"--fps={fps}", f"--width={width}", f"--height={height}"]
    if cycle is not None:
        args.append(f"--cycle={cycle[0]},{cycle[1]}")
    got, how = _child(args, timeout=timeout)
    if got is None:
        return Media(None, None, None, (), MSG_NO_GL.format(why=how))
    path = {k: Path(v) if v else None for k, v in got["files"].items()}
    return Media(path["video"], path["preview"], path["filmstrip"],
                 tuple(Path(p) for p in got["frames"]),
                 f"video: {got['summary']} ({how})" + "".join(f"; {n}" for n in got["notes"]))


def render_filmstrip(model_path: Path | None, traj_path: Path, out: Path, *,
                     cycle: tuple[float, float], timeout: float = 300.0
                     ) -> tuple[Path | None, str]:
    """Only the filmstrip of one gait cycle, written to ``out``: (path or None, why not)."""
    if model_path is None:
        return None, f"{traj_path.parent} has no model.xml"
    got, how = _child([str(model_path), str(traj_path), str(out.parent), f"--start={cycle[0]}",
                       f"--end={cycle[1]}", "--fps=1", "--width=64", "--height=64",
                       f"--cycle={cycle[0]},{cycle[1]}", f"--filmstrip-only={out.name}"],
                      timeout=timeout)
    return (Path(got["files"]["filmstrip"]), "") if got else (None, f"no OpenGL backend ({how})")


def render_video(model_path: Path | None, traj_path: Path, out_stem: Path, *, start: float,
                 end: float, fps: int = FPS, width: int = WIDTH, height: int = HEIGHT,
                 timeout: float = 900.0) -> tuple[Path | None, str]:
    """The video (MP4, else the GIF) of `render_gait` in ``out_stem``'s folder, and its note."""
    m = render_gait(model_path, traj_path, out_stem.parent, start=start, end=end, fps=fps,
                    width=width, height=height, timeout=timeout)
    return m.video or m.preview, m.note


def render_pair(first: tuple[Path | None, Path, float], second: tuple[Path | None, Path, float],
                titles: tuple[str, str], out: Path, *, seconds: float, leg: str = "right",
                fps: int = FPS, timeout: float = 900.0) -> tuple[Path | None, str]:
    """Two gaits side by side (side views) in one MP4 at ``out``: each (model.xml,
    trajectory, start [s]) is played from its start for ``seconds``. (path or None, note)."""
    for model, traj, _ in (first, second):
        if model is None:
            return None, MSG_NO_MODEL.format(path=traj.parent)
    (m1, t1, s1), (m2, t2, s2) = first, second
    got, how = _child([str(m1), str(t1), str(out.parent), f"--start={s1}",
                       f"--end={s1 + seconds}", f"--fps={fps}", f"--width={WIDTH}",
                       f"--height={HEIGHT}", f"--beside-model={m2}",
                       f"--beside-trajectory={t2}", f"--beside-start={s2}",
                       f"--title={titles[0]}", f"--beside-title={titles[1]}",
                       f"--leg={leg}", f"--pair-only={out.name}"],
                      timeout=timeout)
    if got is None:
        return None, MSG_NO_GL.format(why=how)
    if not got["files"]["video"]:
        return None, got["notes"][0]
    return Path(got["files"]["video"]), f"video: {got['summary']} ({how})"


def media_figures(media: Media, label: str, figs: list[tuple[str, Path]]
                  ) -> list[tuple[str, Path]]:
    """``figs`` with the filmstrip first and the preview, video and frames last."""
    head = [(f"One gait cycle of {label} (side view, muscles coloured by activation)",
             media.filmstrip)] if media.filmstrip else []
    tail = [(f"Gait of {label} (preview)", media.preview)] if media.preview else []
    tail += [(f"Gait of {label}: side and front view, real time", media.video)] \
        if media.video else []
    tail += [(f"Video frame {i}", p) for i, p in enumerate(media.frames, start=1)]
    return head + figs + tail


# ---------------------------------------------------------------- child process
class _Mp4:
    """Frames streamed to ffmpeg; after a failure, `error` says why and frames are dropped."""

    def __init__(self, out: Path, size: tuple[int, int], fps: int) -> None:
        self.out, self.error, self.writer = out, "", None
        try:
            import imageio_ffmpeg

            self.writer = imageio_ffmpeg.write_frames(
                str(out), size, fps=fps, codec="libx264", pix_fmt_out="yuv420p", quality=6,
                macro_block_size=2, ffmpeg_log_level="error")
            self.writer.send(None)
        except (ImportError, OSError, RuntimeError) as e:
            self._fail(e)

    def _fail(self, e: BaseException) -> None:
        self.error = f"{type(e).__name__}: {(str(e).strip().splitlines() or [''])[0][:160]}"
        self.writer = None

    def send(self, frame: np.ndarray) -> None:
        if self.writer is not None:
            try:
                self.writer.send(np.ascontiguousarray(frame))
            except (OSError, RuntimeError) as e:
                self._fail(e)

    def close(self) -> Path | None:
        if self.writer is not None:
            try:
                self.writer.close()
            except (OSError, RuntimeError) as e:
                self._fail(e)
        if not self.error and not (self.out.is_file() and self.out.stat().st_size > 0):
            self.error = "ffmpeg wrote no video: its libx264 (H.264) encoder is missing"
        return None if self.error else self.out


def _write_gif(images: list, out: Path, duration_ms: int) -> None:  # noqa: ANN001 (PIL images)
    images[0].save(out, save_all=True, append_images=images[1:], duration=duration_ms, loop=0,
                   optimize=False)


def main(argv: list[str] | None = None) -> int:
    import mujoco  # noqa: F401 (fails here, in the child, when MUJOCO_GL is unusable)
    from PIL import Image

    from gaitopt.report.frames import TILE, filmstrip, video_frames
    from gaitopt.report.render import GaitPlayback, render_model
    from gaitopt.simulation.trajectory import Trajectory

    p = argparse.ArgumentParser(description="render a gaitopt trajectory (internal helper)")
    p.add_argument("model")
    p.add_argument("trajectory")
    p.add_argument("out_dir", type=Path)
    for name, kind in (("start", float), ("end", float), ("fps", int), ("width", int),
                       ("height", int)):
        p.add_argument(f"--{name}", type=kind, required=True)
    p.add_argument("--cycle", help="T0,T1: the filmstrip's gait cycle [s]")
    p.add_argument("--filmstrip-only", metavar="NAME", help="write only the filmstrip, as NAME")
    p.add_argument("--beside-model", help="the second gait's model.xml (side by side)")
    p.add_argument("--beside-trajectory", help="the second gait's trajectory.npz")
    p.add_argument("--beside-start", type=float, help="the second gait's start [s]")
    p.add_argument("--title", default="", help="the first gait's title")
    p.add_argument("--beside-title", default="", help="the second gait's title")
    p.add_argument("--leg", default="right", help="the leg whose heel strikes start both")
    p.add_argument("--pair-only", metavar="NAME", help="write only the side-by-side MP4")
    a = p.parse_args(argv)
    if a.pair_only:
        return _pair(a)
    traj = Trajectory.load(a.trajectory)
    play = GaitPlayback(render_model(a.model, width=max(a.width, TILE[0]),
                                     height=max(a.height, TILE[1])), traj)
    if a.filmstrip_only:
        t0, t1 = (float(s) for s in a.cycle.split(","))
        strip = filmstrip(play, t0, t1)
        name = _atomic(a.out_dir / a.filmstrip_only,
                       lambda f: Image.fromarray(strip).save(f, "PNG"))
        print(json.dumps({"files": {"filmstrip": str(name)}}))
        return 0
    times = np.arange(a.start, min(a.end, play.t_end), 1.0 / a.fps)
    if len(times) == 0:
        raise SystemExit("no frames in the requested time span")
    out: Path = a.out_dir
    out.mkdir(parents=True, exist_ok=True)
    mp4 = _Mp4(out / "gait.partial.mp4", (a.width, a.height), a.fps)
    step = max(1, round(a.fps / PREVIEW_FPS))
    shots = {len(times) // 4: out / "gait_frame_2.png", 0: out / "gait_frame_1.png"}
    cycle = [float(s) for s in a.cycle.split(",")] if a.cycle else None
    preview_end = cycle[1] if cycle else a.start + PREVIEW_S  # one cycle keeps the GIF small
    preview = []
    clock, cpu = time.perf_counter(), time.process_time()
    for i, frame in enumerate(video_frames(play, times, width=a.width, height=a.height)):
        mp4.send(frame)
        if i % step == 0 and times[i] < preview_end:
            preview.append(Image.fromarray(frame).resize(PREVIEW, Image.Resampling.BILINEAR)
                           .quantize(colors=96))
        if i in shots:
            _atomic(shots[i], lambda f, frame=frame: Image.fromarray(frame).save(f, "PNG"))
    video = mp4.close()
    seconds, cpu = time.perf_counter() - clock, time.process_time() - cpu
    files: dict[str, str | None] = {"video": None, "preview": None, "filmstrip": None}
    notes = [] if video else [MSG_NO_MP4.format(why=mp4.error)]
    if video:
        files["video"] = str(video.replace(out / "gait.mp4"))
    files["preview"] = str(_atomic(out / "gait.gif", lambda f: _write_gif(
        preview, f, round(1000 * step / a.fps))))
    if cycle:
        strip = filmstrip(play, *cycle)
        files["filmstrip"] = str(_atomic(out / "filmstrip.png",
                                         lambda f: Image.fromarray(strip).save(f, "PNG")))
    gait = len(times) / a.fps
    what = (f"gait.mp4, {a.width}x{a.height}" if video else
            f"gait.gif only, {PREVIEW[0]}x{PREVIEW[1]}")
    summary = (f"{what}, {a.fps} fps, {times[0]:.2f}-{times[0] + gait:.2f} s; rendered in "
               f"{seconds / gait:.1f} s per second of gait, {cpu / gait:.1f} s CPU")
    print(json.dumps({"files": files, "frames": sorted(str(s) for s in shots.values()),
                      "notes": notes, "summary": summary, "render_s": seconds, "cpu_s": cpu,
                      "gait_s": gait, "nframes": len(times)}))
    return 0


def _pair(a: argparse.Namespace) -> int:
    """The child's side-by-side mode: only the MP4 of two gaits' side views."""
    from gaitopt.report.frames import pair_frames
    from gaitopt.report.render import GaitPlayback, render_model
    from gaitopt.simulation.trajectory import Trajectory
    model2, traj2, start2 = a.beside_model, a.beside_trajectory, a.beside_start
    plays = [GaitPlayback(render_model(m, width=a.width // 2, height=a.height),
                          Trajectory.load(t)) for m, t in ((a.model, a.trajectory),
                                                           (model2, traj2))]
    starts = [a.start, start2]
    span = min(a.end - a.start, *(p.t_end - s for p, s in zip(plays, starts)))
    offsets = np.arange(math.ceil(span * a.fps - 1e-6)) / a.fps  # those < span
    a.out_dir.mkdir(parents=True, exist_ok=True)
    mp4 = _Mp4(a.out_dir / (Path(a.pair_only).stem + ".partial.mp4"), (a.width, a.height), a.fps)
    clock = time.perf_counter()
    for frame in pair_frames(plays, starts, [a.title, a.beside_title], offsets, leg=a.leg,
                             width=a.width, height=a.height):
        mp4.send(frame)
    video = mp4.close()
    files = {"video": str(video.replace(a.out_dir / a.pair_only)) if video else None}
    summary = (f"{a.pair_only}, {a.width}x{a.height}, {a.fps} fps, {span:.2f} s of each gait; "
               f"rendered in {(time.perf_counter() - clock) / max(span, 1e-9):.1f} s per "
               "second of gait")
    print(json.dumps({"files": files, "notes": [] if video else
                      [MSG_NO_MP4.format(why=mp4.error)], "summary": summary}))
    return 0


def _atomic(out: Path, write) -> Path:  # noqa: ANN001 (a callable taking the temporary path)
    tmp = out.with_name(out.stem + ".partial" + out.suffix)
    try:
        write(tmp)
        tmp.replace(out)
    except BaseException:  # a full disk, an interrupt: leave no half-written video
        tmp.unlink(missing_ok=True)
        raise
    return out


if __name__ == "__main__":
    sys.exit(main())
