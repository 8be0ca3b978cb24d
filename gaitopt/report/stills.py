"""Filmstrips of several results stacked into one picture (the sweep's best vs ExpTrack)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from gaitopt.report.load import RunResult
from gaitopt.report.video import render_filmstrip
from gaitopt.runfolder import RunFolder

__all__ = ["cycle_of", "stacked_filmstrips"]

BAR = 44  # [px], height of the title bar above each filmstrip


def cycle_of(run: RunResult) -> tuple[float, float]:
    """The first averaged gait cycle of a scored run: (heel strike, next heel strike) [s]."""
    ev = run.evaluation
    strikes = ev.heel_strikes[ev.legs[0]]
    k = ev.config.skip_cycles
    return float(strikes[k]), float(strikes[k + 1])


def stacked_filmstrips(runs: list[tuple[str, RunResult]], out: Path) -> tuple[Path | None, str]:
    """One filmstrip per (title, scored run), stacked top to bottom into ``out`` (PNG).

    Returns:
      (out, "") or (None, why the stills were skipped).
    """
    rows = []
    for title, run in runs:
        tmp = out.with_name(f".{out.stem}_{len(rows)}.png")
        try:
            path, why = render_filmstrip(run.model_path, RunFolder(run.path).trajectory_file,
                                         tmp, cycle=cycle_of(run))
            if path is None:
                return None, f"stills skipped: {run.label}: {why}"
            with Image.open(path) as im:
                strip = np.asarray(im.convert("RGB"))
        finally:  # the strip's temporary picture, also when a write failed
            tmp.unlink(missing_ok=True)
        bar = Image.new("RGB", (strip.shape[1], BAR), (255, 255, 255))
        ImageDraw.Draw(bar).text((10, 8), title, fill=(0, 0, 0),
                                 font=ImageFont.load_default(size=26))
        rows += [np.asarray(bar), strip]
    Image.fromarray(np.concatenate(rows, axis=0)).save(out, "PNG")
    return out, ""
