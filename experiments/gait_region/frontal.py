"""Where the stance leg carries the body in the frontal plane (issue 36).

Every gait here carries about half the reference's stance hip abductor moment
(`hip_adduction_moment_single_stance`). This measures why, on a run folder's recorded walk,
over the samples of its scored cycles in single stance on the reference leg (its foot
loaded, the other < 2 % BW):

- the stance hip's adduction moment by part (gaitopt.evaluation.knee's exact balance on the
  hip_adduction row; Nm/kg, + = adductor): the net (and the trajectory's recorded channel),
  what the ground reaction demands, and glut_med's and add_mag's parts;
- how far medial of the stance hip centre the centre of pressure, the calcaneus origin and
  the centre of mass lie, across the direction of walking [mm];
- the lateral forefoot sphere's share of the stance foot's normal force.

    python experiments/gait_region/frontal.py [RUN ...]   (from the repository root; a run
                                                           under results/gait_region,
                                                           default baseline)

analyse.py records FRONTAL_RUNS in docs/gait-region.json. Deterministic: no simulation, each
recorded state is rebuilt (mj_forward).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))
from sensitivity import ARMS, last_stage  # noqa: E402

PARTS = {"net": "net", "recorded": "recorded", "ground": "ground contact",
         "glut_med": "muscle:glut_med_{s}", "add_mag": "muscle:add_mag_{s}"}  # {s}: the side


def run_folder(run: str) -> Path:
    """An arm's last stage ("baseline") or a named stage ("pelvis_anneal/01_track")."""
    return ARMS / run if "/" in run else last_stage(run)


def frontal(run: str) -> dict:
    """The frontal-plane load of the stance leg in one run folder's recorded walk."""
    import mujoco

    from gaitopt.evaluation.knee import balance_engine, knee_moment_samples, set_recorded_state
    from gaitopt.evaluation.variables import FOOT
    from gaitopt.report.clinical import run_model
    from gaitopt.report.load import load_run
    folder = run_folder(run)
    res = load_run(folder)
    ev, tr = res.evaluation, res.trajectory
    model, why = run_model(res)
    if model is None or not ev.ok:
        raise ValueError(f"{folder}: not scored or no model ({why})")
    side, cfg = ev.legs[0], ev.config
    other = "left" if side == "right" else "right"
    strikes = np.array(ev.heel_strikes[side])[cfg.skip_cycles:cfg.needed_cycles + 1]
    t, bw = tr.time, tr.body_weight
    own, oth = (tr.grf[0, :, FOOT[s], 2] / bw for s in (side, other))
    idx = np.flatnonzero((t >= strikes[0]) & (t <= strikes[-1]) & (own >= cfg.threshold_bw)
                         & (oth < cfg.threshold_bw))
    parts = knee_moment_samples(model, tr, side=side, samples=idx, joint="hip_adduction",
                                sign=1.0)
    mj = balance_engine(model)
    d = mujoco.MjData(mj)
    s = side[0]
    body = {n: mujoco.mj_name2id(mj, mujoco.mjtObj.mjOBJ_BODY, f"{n}_{s}")
            for n in ("femur", "calcn")}
    com = tr.com_pos[0, :, :2]
    heading = com[idx[-1]] - com[idx[0]]
    left = np.array([-heading[1], heading[0]]) / np.linalg.norm(heading)
    medial = left if side == "right" else -left  # across the walk, towards the midline
    geoms = {mujoco.mj_name2id(mj, mujoco.mjtObj.mjOBJ_GEOM, f"{g}_{s}"): g
             for g in ("heel", "toe_lat", "toe_med", "toe_tip")}  # toe_tip: toes: mtp
    cop, foot, mass, lat = [], [], [], []
    f6 = np.zeros(6)
    for i in idx:
        set_recorded_state(model, d, tr, i)
        mujoco.mj_forward(mj, d)
        force, moment, toe_lat = 0.0, np.zeros(2), 0.0
        for j in range(d.ncon):
            c = d.contact[j]
            g = geoms.get(c.geom1, geoms.get(c.geom2))
            if g is None:
                continue
            mujoco.mj_contactForce(mj, d, j, f6)
            force += f6[0]
            moment += f6[0] * c.pos[:2]
            toe_lat += f6[0] if g == "toe_lat" else 0.0
        hip = d.xpos[body["femur"], :2]
        cop.append(medial @ (moment / force - hip))
        foot.append(medial @ (d.xpos[body["calcn"], :2] - hip))
        mass.append(medial @ (com[i] - hip))
        lat.append(toe_lat / force)
    mm = lambda x: float(1000.0 * np.mean(x))  # noqa: E731
    return {"run": run, "folder": folder.relative_to(ROOT).as_posix(), "side": side,
            "samples": int(idx.size),
            "hip_moment": {k: float(np.mean(parts[v.format(s=s)])) for k, v in PARTS.items()},
            "cop_medial_mm": mm(cop), "calcn_medial_mm": mm(foot), "com_medial_mm": mm(mass),
            "toe_lat_share": float(np.mean(lat))}


def markdown(recs: list[dict]) -> str:
    """The frontal table of docs/gait-region.md."""
    rows = ["| run | stance hip moment [Nm/kg] | demanded by the ground | glut_med | add_mag | "
            "centre of pressure medial of the hip [mm] | calcaneus medial of the hip [mm] | "
            "centre of mass medial of the hip [mm] | lateral forefoot's share |",
            "|" + "---|" * 9]
    for r in recs:
        h = r["hip_moment"]
        rows.append(f"| {r['run']} | {h['net']:.3f} | {h['ground']:.3f} | {h['glut_med']:.3f} "
                    f"| {h['add_mag']:.3f} | {r['cop_medial_mm']:.1f} "
                    f"| {r['calcn_medial_mm']:.1f} | {r['com_medial_mm']:.1f} "
                    f"| {r['toe_lat_share']:.2f} |")
    return "\n".join(rows)


if __name__ == "__main__":
    print(markdown([frontal(r) for r in sys.argv[1:] or ["baseline"]]))
