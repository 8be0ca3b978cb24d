"""Figures, metrics table and ``index.md`` for a USDEID result folder (built from files only)."""

from __future__ import annotations

import csv
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from gaitopt.errors import DataError  # noqa: E402
from gaitopt.runfolder import RunFolder  # noqa: E402
from gaitopt.usdeid.model import JOINT_NAMES, MUSCLE_GROUPS  # noqa: E402
from gaitopt.usdeid.reference import emg_on_off  # noqa: E402
from gaitopt.usdeid.trends import speed_trends, trend_table, trends_figure  # noqa: E402

__all__ = ["report", "TABLE_COLUMNS"]

TABLE_COLUMNS = (
    ("speed", "speed [m/s]"), ("ssp_duration_s", "T_SSP [s]"),
    ("mean_speed_m_s", "mean hip speed [m/s]"), ("stop", "stop"), ("feasible", "feasible"),
    ("iterations", "iter"), ("inf_du", "KKT inf_du"), ("max_violation", "max viol."),
    ("cost", "cost"),
    ("sum_sq_torque_Nm2", "sum tau^2 [Nm^2]"), ("grf_ap_min_bw", "Fx min [BW]"),
    ("grf_ap_max_bw", "Fx max [BW]"), ("grf_vertical_max_bw", "Fz max [BW]"),
    ("grf_vertical_mid_bw", "Fz mid [BW]"), ("swing_ankle_max_z_m", "swing ankle max z [m]"),
    ("swing_knee_max_z_m", "swing knee max z [m]"), ("swing_hip_max_z_m", "swing hip max z [m]"),
    ("cog_z_range_m", "COG z range [m]"), ("mse_angle_overall_pct", "MSE angles [%]"),
    ("mse_grf_ap_pct", "MSE Fx [%]"), ("mse_grf_vertical_pct", "MSE Fz [%]"),
    ("emg_timing_agreement_stance_pct", "EMG timing agree [%]"), ("seconds", "time [s]"),
)
_LABELS = {"hip_r": "right (stance) hip", "knee_r": "right knee", "ankle_r": "right ankle",
           "hip_l": "left (swing) hip", "knee_l": "left knee", "ankle_l": "left ankle"}


def _load(result_dir: Path) -> tuple[dict, list[dict]]:
    try:
        summary = RunFolder(result_dir).read_summary()
        runs = [dict(np.load(result_dir / f)) for f in summary["files"]]
    except (OSError, KeyError, ValueError) as exc:
        raise DataError(f"{result_dir}: summary.json: cannot read the USDEID result: {exc}; "
                        "rerun `gaitopt run` on the scenario") from exc
    return summary, runs


def _fmt(v: object) -> str:
    return f"{v:.4g}" if isinstance(v, float) else str(v)


def _grid(runs: list[dict], keys: list, title: str, fname: Path, *, getter, ref=None,
          ylabel: str = "") -> Path:
    fig, axes = plt.subplots(2, 3, figsize=(12, 6.5), sharex=True)
    for ax, key in zip(axes.ravel(), keys, strict=False):
        for r in runs:
            ax.plot(100 * r["s"], getter(r, key), label=f"{float(r['speed']):.2f} m/s")
        if ref is not None and ref(runs[0], key) is not None:
            ax.plot(100 * runs[0]["s"], ref(runs[0], key), "k--", label="Winter 1991")
        ax.set_title(_LABELS.get(key, key))
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("SSP [%]")
    axes.ravel()[0].legend(fontsize=7)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(fname, dpi=80)
    plt.close(fig)
    return fname


def _stick(r: dict, fname: Path) -> Path:
    fig, ax = plt.subplots(figsize=(8, 4))
    q, sites = r["q"], r["sites"]
    from gaitopt.usdeid.model import load_model  # stick figures need the segment geometry

    pm = load_model()
    for k in range(0, len(q), 3):
        hip = q[k, :2]
        tilt = q[k, 2]
        top = hip + 0.504 * np.array([np.sin(tilt), np.cos(tilt)]) * pm.height / 1.8
        lt = q[k, 3] - tilt  # stance thigh ccw absolute angle
        knee_r = hip + pm.thigh * np.array([np.sin(lt), -np.cos(lt)])
        ls = lt - q[k, 4]
        ankle_r = knee_r + pm.shank * np.array([np.sin(ls), -np.cos(ls)])
        col = plt.cm.viridis(k / len(q))
        ax.plot(*np.array([top, hip, knee_r, ankle_r, [0.0, 0.0]]).T, color=col, lw=1.5)
        ax.plot(*np.array([hip, sites[k, 1], sites[k, 2], sites[k, 3], sites[k, 4]]).T,
                color=col, lw=1.0, ls="--")
    ax.axhline(0.0, color="k", lw=0.8)
    ax.set_aspect("equal")
    ax.set_title(f"SSP stick figure at {float(r['speed']):.2f} m/s (solid: stance leg + HAT, "
                 "dashed: swing leg)")
    fig.tight_layout()
    fig.savefig(fname, dpi=80)
    plt.close(fig)
    return fname


def _figures(summary: dict, runs: list[dict], out: Path) -> list[Path]:
    start, end = summary.get("ssp_window_percent", (12.0, 50.0))
    ref_name = lambda r, k: r.get(f"ref_{k}")  # noqa: E731
    files = [
        _grid(runs, list(JOINT_NAMES), "Joint angles (Winter reference at the first speed)",
              out / "joint_angles.png", getter=lambda r, k: np.degrees(
                  r["q"][:, 3 + JOINT_NAMES.index(k)]), ref=ref_name, ylabel="deg"),
        _grid(runs, list(JOINT_NAMES), "Net joint torques", out / "joint_torques.png",
              getter=lambda r, k: r["torque"][:, JOINT_NAMES.index(k)], ylabel="Nm"),
    ]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for r in runs:
        g = r["grf"] / float(r["weight"])
        lab = f"{float(r['speed']):.2f} m/s"
        axes[0].plot(100 * r["s"], g[:, 0], label=lab)
        axes[1].plot(100 * r["s"], g[:, 1] + g[:, 2], label=lab)
    axes[0].plot(100 * runs[0]["s"], runs[0]["ref_grf_ap"], "k--", label="Winter 1991")
    axes[1].plot(100 * runs[0]["s"], runs[0]["ref_grf_vertical"], "k--", label="Winter 1991")
    for ax, t in zip(axes, ("horizontal GRF", "vertical GRF"), strict=True):
        ax.set(title=t, xlabel="SSP [%]", ylabel="BW")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    files.append(out / "grf.png")
    fig.savefig(files[-1], dpi=80)
    plt.close(fig)
    fig, axes = plt.subplots(1, 4, figsize=(14, 3.6))
    for r in runs:
        lab = f"{float(r['speed']):.2f} m/s"
        for ax, z in zip(axes, (r["sites"][:, 2, 1], r["sites"][:, 1, 1], r["sites"][:, 0, 1],
                                r["com"][:, 1]), strict=True):
            ax.plot(100 * r["s"], z, label=lab)
    for ax, t in zip(axes, ("swing ankle", "swing knee", "hip (swing side)", "COG"), strict=True):
        ax.set(title=f"vertical position: {t}", xlabel="SSP [%]", ylabel="m")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    files.append(out / "vertical_positions.png")
    fig.savefig(files[-1], dpi=80)
    plt.close(fig)
    fig, axes = plt.subplots(2, 4, figsize=(14, 6), sharex=True)
    for k, (ax, g) in enumerate(zip(axes.ravel(), MUSCLE_GROUPS, strict=True)):
        on = emg_on_off(runs[0]["s"], g, side="r", start=start, end=end)
        ax.fill_between(100 * runs[0]["s"], 0, on.astype(float), color="tab:blue", alpha=0.15,
                        step="mid", label="Perry EMG on")
        for r in runs:
            ax.plot(100 * r["s"], r["activation"][:, k], label=f"{float(r['speed']):.2f} m/s")
        ax.set(title=f"{g} (right, stance)", ylim=(0, 1.05))
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=6)
    fig.tight_layout()
    files.append(out / "activations.png")
    fig.savefig(files[-1], dpi=80)
    plt.close(fig)
    files.append(trends_figure(runs, out / "trends.png"))
    speeds = [float(r["speed"]) for r in runs]
    for target in (1.55, 4.07):
        k = int(np.argmin(np.abs(np.array(speeds) - target)))
        files.append(_stick(runs[k], out / f"stick_{speeds[k]:.2f}.png"))
    return files


_MSE_TEXT = {
    "range": "MSE = 100 mean((pred - ref)^2) / range(ref)^2 over the SSP nodes.",
    "relative": "MSE = 100 sum((pred - ref)^2) / sum(ref^2) over the SSP nodes.",
}


def _alt_line(row: dict) -> list[str]:
    alt = row.get("mse_alt")
    if not alt:
        return []
    return [f"With the other definition ({alt['definition']}): angles {alt['overall']:.1f} %, "
            f"horizontal GRF {alt['grf_ap']:.1f} %, vertical GRF {alt['grf_vertical']:.1f} %.",
            ""]


def _routes(rows: list[dict]) -> list[str]:
    out = [f"- {r['speed']} m/s: {' -> '.join(r['route'])}" for r in rows if r.get("route")]
    return ["Continuation route per speed:", "", *out, ""] if out else []


def _trend_lines(runs: list[dict]) -> list[str]:
    if len(runs) < 2:
        return []
    rows = trend_table(speed_trends(runs))
    v = [float(r["speed"]) for r in runs]
    out = [f"Speed trends ({v[0]:.2f} -> {v[-1]:.2f} m/s; direction: change beyond 5 %):", "",
           "| quantity | first | last | direction |", "|---|---|---|---|"]
    out += [f"| {r['quantity']} | {r['first']:.3g} | {r['last']:.3g} | {r['direction']} |"
            for r in rows]
    return [*out, ""]


def report(result_dir: Path, *, out_dir: Path) -> dict:
    """Write figures, ``metrics.csv``, ``metrics.md`` and ``index.md`` for a USDEID result.

    Returns:
        ``{"headline": {...}, "files": [...]}`` with the first speed's MSEs, the sum of squared
        torques per speed and the run time.
    """
    result_dir, out = Path(result_dir), Path(out_dir)
    summary, runs = _load(result_dir)
    out.mkdir(parents=True, exist_ok=True)
    rows = [{**r, "inf_du": r.get("kkt", {}).get("inf_du", "")} for r in summary["speeds"]]
    files = _figures(summary, runs, out)
    with (out / "metrics.csv").open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow([c for c, _ in TABLE_COLUMNS])
        for r in rows:
            w.writerow([r.get(c, "") for c, _ in TABLE_COLUMNS])
    lines = ["| " + " | ".join(h for _, h in TABLE_COLUMNS) + " |",
             "|" + "---|" * len(TABLE_COLUMNS)]
    lines += ["| " + " | ".join(_fmt(r.get(c, "")) for c, _ in TABLE_COLUMNS) + " |"
              for r in rows]
    table = "\n".join(lines)
    (out / "metrics.md").write_text(table + "\n")
    first = rows[0]
    head = {
        "speed": first["speed"], "mse_angle_overall_pct": first["mse_angle_overall_pct"],
        "mse_angle_pct": first["mse_angle_pct"], "mse_grf_ap_pct": first["mse_grf_ap_pct"],
        "mse_grf_vertical_pct": first["mse_grf_vertical_pct"],
        "sum_sq_torque_Nm2": {str(r["speed"]): r["sum_sq_torque_Nm2"] for r in rows},
        "max_violation": max(r["max_violation"] for r in rows),
        "run_seconds": summary["run_seconds"],
    }
    md = [f"# USDEID report: {summary['name']}", "",
          f"Result folder `{result_dir}`; run time {summary['run_seconds']} s.", "",
          f"At {first['speed']} m/s: joint-angle MSE {first['mse_angle_overall_pct']:.1f} % "
          f"(paper 7 %), horizontal GRF {first['mse_grf_ap_pct']:.1f} % (paper 11 %), "
          f"vertical GRF {first['mse_grf_vertical_pct']:.1f} % (paper 1 %). "
          f"{_MSE_TEXT[first.get('mse_definition', 'range')]}", "", *_alt_line(first),
          "Per-joint angle MSE [%]: " + ", ".join(
              f"{k} {v:.1f}" for k, v in first["mse_angle_pct"].items()), "",
          *_routes(rows), table, "", *_trend_lines(runs)]
    md += [f"![{f.stem}]({f.name})" for f in files]
    (out / "index.md").write_text("\n".join(md) + "\n")
    written = [str(f) for f in files] + [str(out / n) for n in ("metrics.csv", "metrics.md",
                                                                 "index.md")]
    return {"headline": head, "files": written}
