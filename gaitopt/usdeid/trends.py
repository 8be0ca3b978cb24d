"""Speed trends of a USDEID result: the quantities the paper follows across its four speeds.

Per speed (from the saved node arrays only): joint-angle ranges, peak ground reactions, stance-leg
activation peaks, the COG excursion and the swing ankle and hip heights. ``trends_figure`` draws
them against speed in one figure; ``trend_table`` gives each quantity's direction.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from gaitopt.usdeid.model import JOINT_NAMES, MUSCLE_GROUPS  # noqa: E402

__all__ = ["speed_trends", "trends_figure", "trend_table"]


def speed_trends(runs: list[dict]) -> dict[str, np.ndarray]:
    """Quantities per speed (S each; S speeds in run order), keyed by a readable name.

    Angle ranges [deg], GRF peaks [BW], activation peaks [-] of the stance (right) leg, COG
    vertical excursion and swing heights [m]. Winter's values over the same SSP window are under
    ``winter:<name>`` where the reference has them.
    """
    out: dict[str, list] = {}

    def add(name: str, value: float) -> None:
        out.setdefault(name, []).append(float(value))

    for r in runs:
        ang = np.degrees(r["q"][:, 3:])
        g = r["grf"] / float(r["weight"])
        fz = g[:, 1] + g[:, 2]
        add("speed", r["speed"])
        for i, j in enumerate(JOINT_NAMES):
            add(f"range {j} [deg]", np.ptp(ang[:, i]))
            add(f"winter:range {j} [deg]", np.ptp(r[f"ref_{j}"]))
        add("peak Fz [BW]", fz.max())
        add("winter:peak Fz [BW]", r["ref_grf_vertical"].max())
        add("mid-SSP Fz [BW]", fz[len(fz) // 2])
        add("winter:mid-SSP Fz [BW]", r["ref_grf_vertical"][len(fz) // 2])
        add("peak braking Fx [BW]", -g[:, 0].min())
        add("winter:peak braking Fx [BW]", -r["ref_grf_ap"].min())
        add("peak propulsive Fx [BW]", g[:, 0].max())
        add("winter:peak propulsive Fx [BW]", r["ref_grf_ap"].max())
        for k, m in enumerate(MUSCLE_GROUPS):
            add(f"peak a {m}", r["activation"][:, k].max())
        add("COG vertical excursion [m]", np.ptp(r["com"][:, 1]))
        add("swing ankle mean z [m]", r["sites"][:, 2, 1].mean())
        add("swing hip mean z [m]", r["sites"][:, 0, 1].mean())
    for key in ("swing ankle mean z [m]", "swing hip mean z [m]"):  # change from first speed
        out[key.replace("swing", "change of swing")] = [z - out[key][0] for z in out[key]]
    return {k: np.array(v) for k, v in out.items()}


def trend_table(tr: dict[str, np.ndarray]) -> list[dict]:
    """Per quantity: value at the first and last speed and the direction (up/down/flat, 5 %)."""
    rows = []
    for k, v in tr.items():
        if k == "speed" or k.startswith(("winter:", "change of")):
            continue
        rel = (v[-1] - v[0]) / max(abs(v[0]), 1e-9)
        way = "up" if rel > 0.05 else ("down" if rel < -0.05 else "flat")
        rows.append({"quantity": k, "first": float(v[0]), "last": float(v[-1]),
                     "direction": way})
    return rows


def trends_figure(runs: list[dict], fname: Path) -> Path:
    """One figure, four panels of trends against speed; Winter's values as open markers."""
    tr = speed_trends(runs)
    v = tr["speed"]
    fig, axes = plt.subplots(1, 4, figsize=(17, 4.2))
    panels = (
        ("joint-angle range [deg]", [f"range {j} [deg]" for j in JOINT_NAMES]),
        ("peak ground reaction [BW]", ["peak Fz [BW]", "mid-SSP Fz [BW]",
                                       "peak braking Fx [BW]", "peak propulsive Fx [BW]"]),
        ("stance-leg activation peak [-]", [f"peak a {m}" for m in MUSCLE_GROUPS]),
        ("COG excursion, swing-height change [m]", ["COG vertical excursion [m]",
                                                    "change of swing ankle mean z [m]",
                                                    "change of swing hip mean z [m]"]),
    )
    for ax, (title, keys) in zip(axes, panels, strict=True):
        for n, key in enumerate(keys):
            col = plt.cm.tab10(n % 10)
            ax.plot(v, tr[key], "o-", color=col, label=key.split(" [")[0])
            ref = tr.get(f"winter:{key}")
            if ref is not None:
                ax.plot(v[0], ref[0], "s", mfc="none", color=col, ms=9)
        ax.set(title=title, xlabel="speed [m/s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6)
    fig.suptitle("USDEID speed trends (open squares: Winter 1991, one natural-cadence trial, "
                 "drawn at the first speed)", fontsize=10)
    fig.tight_layout()
    fig.savefig(fname, dpi=80)
    plt.close(fig)
    return fname
