"""Pictures of a gait: video frames (side and front view, labelled) and a filmstrip.

Needs a working OpenGL context (`MUJOCO_GL` = egl, osmesa or glfw); the report calls it
in a child process, see `gaitopt.report.video`.
"""

from __future__ import annotations

from collections.abc import Iterator

import mujoco
import numpy as np
from PIL import Image, ImageDraw, ImageFont

from gaitopt.report.render import FRONT, GRF_SCALE, SIDE, GaitPlayback

__all__ = ["FILMSTRIP_FRAMES", "Views", "filmstrip", "pair_frames", "video_frames"]

FILMSTRIP_FRAMES = 8
TILE = (300, 420)  # filmstrip tile width, height [px]
STRIP_VIEW = {**SIDE, "distance": 2.5, "height": 0.88}  # head to feet in a portrait tile
LEGEND = (f"muscles: activation 0 (blue) to 1 (red); green bars: ground reaction force "
          f"({GRF_SCALE:g} m per body weight)")


def _font(size: int) -> ImageFont.ImageFont | ImageFont.FreeTypeFont:
    return ImageFont.load_default(size=size)


class Views:
    """One offscreen renderer drawing a playback from named camera views."""

    def __init__(self, play: GaitPlayback, width: int, height: int) -> None:
        self.play = play
        self.renderer = mujoco.Renderer(play.model, height=height, width=width, max_geom=2000)
        self.renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0  # 2x faster, no loss
        self.cam = mujoco.MjvCamera()

    def draw(self, view: dict[str, float]) -> np.ndarray:
        """(height x width x 3) uint8 picture of the current pose from ``view``."""
        self.renderer.update_scene(self.play.data, camera=self.play.camera(view, self.cam))
        self.play.add_grf(self.renderer.scene)
        return self.renderer.render().copy()

    def close(self) -> None:
        self.renderer.close()


def _label(img: np.ndarray, lines: list[tuple[tuple[int, int], str, int]]) -> np.ndarray:
    pic = Image.fromarray(img)
    draw = ImageDraw.Draw(pic)
    for (x, y), text, size in lines:
        draw.text((x, y), text, fill=(255, 255, 255), font=_font(size), stroke_width=2,
                  stroke_fill=(0, 0, 0))
    return np.asarray(pic)


def video_frames(play: GaitPlayback, times: np.ndarray, *, width: int, height: int
                 ) -> Iterator[np.ndarray]:
    """(height x width x 3) frames: side view left, front view right, time label."""
    half = width // 2
    views = Views(play, half, height)
    size = max(12, height // 30)
    try:
        for t in times:
            play.pose(float(t))
            img = np.concatenate([views.draw(SIDE), views.draw(FRONT)], axis=1)
            yield _label(img, [((size, size // 2), f"t = {t:6.2f} s", size),
                               ((size, height - 2 * size), LEGEND, max(10, size * 2 // 3)),
                               ((half - 4 * size, size // 2), "side", size),
                               ((width - 4 * size, size // 2), "front", size)])
    finally:
        views.close()


def pair_frames(plays: list[GaitPlayback], starts: list[float], titles: list[str],
                offsets: np.ndarray, *, leg: str, width: int, height: int
                ) -> Iterator[np.ndarray]:
    """(height x width x 3) frames: the side view of each gait, side by side, each at its
    own ``start + offset`` (so both begin at a heel strike), titled."""
    views = [Views(p, width // len(plays), height) for p in plays]
    size = max(12, height // 30)
    try:
        for dt in offsets:
            tiles = []
            for play, v, t0, title in zip(plays, views, starts, titles):
                play.pose(t0 + float(dt))
                tiles.append(_label(v.draw(SIDE), [((size, size // 2), title, size)]))
            img = np.concatenate(tiles, axis=1)
            yield _label(img, [((size, height - 2 * size), f"{dt:5.2f} s from a {leg} heel "
                                f"strike; {LEGEND}", max(10, size * 2 // 3))])
    finally:
        for v in views:
            v.close()


def filmstrip(play: GaitPlayback, t0: float, t1: float, *, frames: int = FILMSTRIP_FRAMES,
              tile: tuple[int, int] = TILE) -> np.ndarray:
    """One gait cycle [t0, t1) as ``frames`` side views in a row, each labelled by % cycle."""
    views = Views(play, *tile)
    size = max(12, tile[1] // 22)
    tiles = []
    try:
        for k in range(frames):
            play.pose(t0 + (t1 - t0) * k / frames)
            tiles.append(_label(views.draw(STRIP_VIEW), [((size // 2, size // 3),
                                                    f"{100 * k / frames:.0f} %", size)]))
    finally:
        views.close()
    return np.concatenate(tiles, axis=1)
