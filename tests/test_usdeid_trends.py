"""Speed trends of the shipped four-speed USDEID result, read from its files only."""

import json
from pathlib import Path

import numpy as np
import pytest

from gaitopt.usdeid.trends import speed_trends, trend_table, trends_figure

SHIPPED = Path(__file__).resolve().parents[1] / "results" / "ssp2d_usdeid"


@pytest.fixture(scope="module")
def shipped():
    summary = json.loads((SHIPPED / "summary.json").read_text())
    return summary, [dict(np.load(SHIPPED / f)) for f in summary["files"]]


def test_trends_agree_with_the_summary_rows(shipped):
    summary, runs = shipped
    tr = speed_trends(runs)
    rows = summary["speeds"]
    assert list(tr["speed"]) == [r["speed"] for r in rows] == [1.55, 2.07, 3.10, 4.07]
    assert np.allclose(tr["COG vertical excursion [m]"], [r["cog_z_range_m"] for r in rows])
    assert np.allclose(tr["peak Fz [BW]"], [r["grf_vertical_max_bw"] for r in rows])
    assert np.allclose(tr["swing ankle mean z [m]"], [r["swing_ankle_mean_z_m"] for r in rows])
    assert np.allclose(tr["change of swing hip mean z [m]"][0], 0.0)
    # the Winter reference is the same trial at every speed
    assert np.ptp(tr["winter:peak Fz [BW]"]) == 0.0 and tr["winter:peak Fz [BW]"][0] > 1.0


def test_trend_directions_and_figure(shipped, tmp_path):
    _, runs = shipped
    table = {r["quantity"]: r for r in trend_table(speed_trends(runs))}
    assert {"up", "down", "flat"} >= {r["direction"] for r in table.values()}
    assert not any(k.startswith(("winter:", "change of")) for k in table)
    flat = {"first": 1.0, "last": 1.04}, {"first": 1.0, "last": 0.9}, {"first": 2.0, "last": 3.0}
    got = trend_table({"speed": np.array([1.0, 2.0]), **{
        f"q{i}": np.array([r["first"], r["last"]]) for i, r in enumerate(flat)}})
    assert [r["direction"] for r in got] == ["flat", "down", "up"]
    png = trends_figure(runs, tmp_path / "trends.png")
    assert png.stat().st_size > 20_000 and png.read_bytes()[:4] == b"\x89PNG"
