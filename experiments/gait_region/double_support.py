"""How the pelvis rolls in the first double support (issue 36). On a run folder's scored
cycles (the report's cycle means, right leg), from heel strike (0 %) to the other foot's
toe-off, where single stance begins: the pelvic obliquity (+: the reference leg's side up)
and the knee flexion of the leading leg (the reference leg, 0 % on) and of the trailing one
(the same curve 50 % later: the gaits and the reference are taken as symmetric), beside the
reference's over its own double support (its vertical GRF shifted by 50 %, as the report's
single stance). For the model also what the legs do: the change over its double support of
the leading hip centre's height less the trailing one's, split into the thighs', the shanks'
and the ankles' part (each segment's vertical extent, leading less trailing, from the
recorded states; the ankle: the calcaneus body's origin, the ankle joint's centre).

    python experiments/gait_region/double_support.py [RUN ...]   (from the repository root;
                                                                  default baseline)

analyse.py records DOUBLE_SUPPORT_RUNS in docs/gait-region.json. Deterministic: no
simulation.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from frontal import run_folder  # noqa: E402


def _window(pelvis: np.ndarray, knee: np.ndarray, end: int) -> dict:
    """The double support 0..end % of one set of cycle curves (101 points)."""
    return {"end_pct": int(end), "obliquity": [float(pelvis[0]), float(pelvis[end])],
            "knee_leading": [float(knee[0]), float(knee[end])],
            "knee_trailing": [float(knee[50]), float(knee[50 + end])]}


def _heights(model: Any, tr: Any, samples: list[tuple[int, int]]) -> dict:
    """Mean change [mm] from each (heel strike, single stance) sample pair of the leading
    (right) less the trailing (left) hip height, and its thigh, shank and ankle parts."""
    import mujoco

    from gaitopt.evaluation.knee import balance_engine, set_recorded_state
    mj = balance_engine(model)
    d = mujoco.MjData(mj)
    ids = {f"{b}_{s}": mujoco.mj_name2id(mj, mujoco.mjtObj.mjOBJ_BODY, f"{b}_{s}")
           for b in ("femur", "tibia", "calcn") for s in "rl"}
    if min(ids.values()) < 0:
        raise ValueError(f"no body {min(ids, key=ids.get)} in the run's model")

    def parts(i: int) -> np.ndarray:
        set_recorded_state(model, d, tr, i)
        mujoco.mj_forward(mj, d)
        z = {k: d.xpos[v, 2] for k, v in ids.items()}
        extent = {s: [z[f"femur_{s}"] - z[f"tibia_{s}"], z[f"tibia_{s}"] - z[f"calcn_{s}"]]
                  for s in "rl"}  # the thigh's and the shank's vertical extent
        return np.array([z["femur_r"] - z["femur_l"], *np.subtract(extent["r"], extent["l"]),
                         z["calcn_r"] - z["calcn_l"]])
    change = 1000 * np.mean([parts(b) - parts(a) for a, b in samples], axis=0)
    return dict(zip(("hips_mm", "thighs_mm", "shanks_mm", "ankles_mm"), map(float, change)))


def double_support(run: str) -> dict:
    """One run folder's first double support and the reference's."""
    from gaitopt.evaluation.features import model_other_foot, reference_single_stance, single_stance
    from gaitopt.evaluation.variables import FOOT
    from gaitopt.report.clinical import run_model
    from gaitopt.report.load import load_run
    folder = run_folder(run)
    res = load_run(folder)
    ev, tr = res.evaluation, res.trajectory
    if not ev.ok:
        raise ValueError(f"{folder}: not scored ({ev.message})")
    side, cfg = ev.legs[0], ev.config
    if side != "right":
        raise ValueError(f"{folder}: scored on the {side} leg; the legs' split needs the right")
    strikes = np.array(ev.heel_strikes[side])[cfg.skip_cycles:cfg.needed_cycles + 1]
    grf, pelvis, knee = (ev.variables[v] for v in ("grf_vertical", "pelvis_list", "knee_flexion"))
    ss_model = single_stance(model_other_foot(ev, tr), grf.sim_mean, cfg.threshold_bw)
    ss_ref = reference_single_stance(grf.exp_mean, cfg.threshold_bw)
    t, fz = tr.time, tr.grf[0, :, FOOT["left"], 2] / tr.body_weight
    samples = []
    for hs in strikes[:-1]:  # the sample at heel strike, and the first without the other foot
        i = int(np.searchsorted(t, hs))
        samples.append((i, i + int(np.argmax(fz[i:] < cfg.threshold_bw))))
    model, why = run_model(res)
    if model is None:
        raise ValueError(f"{folder}: no model ({why})")
    return {"run": run, "model": _window(pelvis.sim_mean, knee.sim_mean, int(np.argmax(ss_model)))
            | _heights(model, tr, samples),
            "reference": _window(pelvis.exp_mean, knee.exp_mean, int(np.argmax(ss_ref)))}


def _row(name: str, w: dict) -> str:
    o, a, b = w["obliquity"], w["knee_leading"], w["knee_trailing"]
    legs = " | ".join(f"{w[k]:+.0f}" if k in w else "n/a"
                      for k in ("hips_mm", "thighs_mm", "shanks_mm", "ankles_mm"))
    return (f"| {name} | 0-{w['end_pct']} % | {o[0]:+.1f} -> {o[1]:+.1f} | {a[0]:.1f} -> "
            f"{a[1]:.1f} | {b[0]:.1f} -> {b[1]:.1f} | {legs} |")


def markdown(recs: list[dict]) -> str:
    """The double-support table of docs/gait-region.md: the reference's row first."""
    rows = ["| run | double support | pelvic obliquity [deg] | leading knee [deg] | trailing "
            "knee [deg] | leading less trailing hip height, change [mm] | of it: thighs | "
            "shanks | ankles |", "|" + "---|" * 9, _row("reference", recs[0]["reference"])]
    return "\n".join(rows + [_row(r["run"], r["model"]) for r in recs])


if __name__ == "__main__":
    print(markdown([double_support(r) for r in sys.argv[1:] or ["baseline"]]))
