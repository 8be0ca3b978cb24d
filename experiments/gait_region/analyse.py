"""Issue 36's arms table: each finished arm of results/gait_region/ scored as `gaitopt report`
scores it (10 s, 2 cycles dropped, 5 averaged; the clinical view of docs/evaluation.md).

    python experiments/gait_region/analyse.py            (from the repository root)
    python experiments/gait_region/analyse.py --tables   (the tables, from the JSON only)
    python experiments/gait_region/analyse.py --add ARM ...   (those arms' rows anew)

Writes docs/gait-region.json ({"protocol", "arms", "paths", "muscle_cost", "sensitivity",
"noise", "stages", "frontal", "stage_scores", "double_support", "knee_stages", "stage_checks",
"shipped"},
paths relative to the repository; "paths": path.py's lines between two arms;
"muscle_cost": three arms' CoT by muscle;
"sensitivity": sensitivity.py's one-parameter steps around seven arms; "noise": noise.py's
draws of motor noise for every arm that walks 10 s; "stages": every finished stage of the
STAGED arms, its search and its noise draws; "frontal": frontal.py's stance-leg load of
FRONTAL_RUNS; "stage_scores": every stage of the STAGE_SCORED arms, scored as an arm;
"knee_stages": every stage of the KNEE_STAGED arms, scored over every variable;
"stage_checks": every stage of the CHECKED arms walked without noise and under noise;
"shipped": the shipped predictive gait, SHIPPED's files and its 10 s walk scored beside the
gait shipped before it) and prints the Markdown tables of docs/gait-region.md.
"""

from __future__ import annotations

import contextlib
import io
import json
import math
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(Path(__file__).resolve().parent))  # path.py, sensitivity.py, noise.py

ARMS = ROOT / "results" / "gait_region"
JSON = ROOT / "docs" / "gait-region.json"
PROTOCOL = {"start": "results/h1922_gait_robust/best.par", "sigma": 0.03,
            "objective": "scenarios/h1922_predictive.yaml (CoT 1 + MusAct 1.5 + HeadStab 1.5 "
                         "+ FGImpact 1, the study's penalties)",
            "budget": "1 seed x 100 generations x lambda 17 (1,700 evaluations), 10 s walks",
            "runner": "experiments/gait_region/arms.sh"}
# the shipped predictive gait (results/h1922_predictive_knee/README.md): the first arm with
# both knee bars and both robustness bars; before it, the double-support gait
SHIPPED = {"scenario": "scenarios/h1922_predictive_knee.yaml",
           "params": "results/h1922_predictive_knee/best.par",
           "arm": "fine_hold012c",
           "walk": "results/h1922_predictive_knee/walk10s",
           "robustness": "results/h1922_predictive_knee/check/robustness.json",
           "before": "results/h1922_predictive_ds/walk10s"}
# (arm, what it changes), in the table's order
CHANGES = {"baseline": "nothing (the common protocol)",
           "knee_gate": "Geyer & Herr's knee-overextension gate on the stance vasti",
           "foot_placement": "frontal foot placement: COM position and velocity reflexes on "
                             "the swing glut_med and add_mag",
           "knee_gate_placement": "knee gate and foot placement together",
           "abductors": "glut_med's max isometric force x 1.5 (model option glut_med_strength), "
                        "reached in five stages of +0.1",
           "knee_limit": "the knee's extension limit at 5 deg instead of 3 (model option "
                         "knee_limit_deg), reached through 4 deg",
           "exptrack_start": "the start: the study's ExpTrack gait from SCONE's parameters at "
                             "1.00 m/s (starts/exptrack_track10.par), not the robust gait",
           "exptrack_wide": "the start: the ExpTrack gait of stage 03_wide, 0.76 m/s "
                            "(starts/exptrack_wide.par), not the robust gait",
           "toes": "a toe segment on a passive MTP joint (25 Nm/rad) with a toe-tip contact "
                   "sphere (model option toes: mtp)",
           "foot_placement_wide": "foot placement with a 15x wider prior spread on its gains",
           "exptrack_anneal": "the ExpTrack start, then ExpTrack 4 (50 generations) annealed "
                              "to the optimum alone (50)",
           "exptrack_long": "the ExpTrack start at 8x the budget: 4 seeds x 200 generations",
           "off_axis": "Hyfydy's off-axis springs at the knee and ankle (model option off_axis: "
                       "springs), reached from 2000 Nm/rad down to 500 in five stages",
           "pelvis_anneal": "ExpTrack 4 on the pelvis and hip adduction alone (50 generations) "
                            "annealed to the optimum alone (50)",
           "placement_sigma": "the start: foot_placement_wide's gait, at sigma 0.1 instead of "
                              "0.03",
           "placement_pelvis": "pelvis_anneal's curriculum from foot_placement_wide's gait at "
                               "sigma 0.1",
           "placement_track": "exptrack_anneal's curriculum from foot_placement_wide's gait at "
                              "sigma 0.1",
           "exptrack_placement": "the ExpTrack start with foot_placement_wide's law: 60 "
                                 "generations at sigma 0.03, then 40 at 0.1",
           "glut_med_wrap": "glut_med over a cylinder at the hip that keeps its abduction "
                            "moment arm near 4.5 cm in adduction (model option glut_med_wrap)",
           "track_bound": "a bound, not an arm: ExpTrack 4 on the optimum from glut_med_wrap's "
                          "gait at sigma 0.1, 200 generations",
           "wrap_placement": "the start: glut_med_wrap's gait, on its model, with "
                             "foot_placement_wide's law (gains from 0)",
           "exptrack_balance": "the ExpTrack start learns foot_placement_wide's law alone under "
                               "1 % motor noise (30 generations), then every parameter at "
                               "sigma 0.1 (40)",
           "exptrack_wrap": "the ExpTrack start on glut_med_wrap's model",
           "exptrack_robust": "not the protocol: exptrack_balance's gait through a robust "
                              "stage, 30 generations of 20 s walks under 2 draws of 1 % "
                              "motor noise",
           "exptrack_noise": "not the protocol: exptrack_balance's gait through motor noise "
                             "growing in stages, 0.4 % and 0.7 % (10 s walks), then "
                             "exptrack_robust's 1 % stage",
           "trunk_roll": "not the protocol: Song & Geyer's stance abduction (a trunk-roll PD "
                         "on the stance glut_med and add_mag) in exptrack_noise's 1 % stage",
           "exptrack_horizon": "not the protocol: exptrack_balance's gait through 20 s and 30 s "
                               "walks without noise, then exptrack_robust's 1 % stage",
           "exptrack_noise10": "not the protocol: exptrack_noise's 0.7 % gait through 100 "
                               "generations of 10 s walks under 2 draws of 1 % motor noise",
           "exptrack_long20": "not the protocol: exptrack_noise10's gait through 40 "
                              "generations of 20 s walks under 2 draws of 1 % motor noise",
           "exptrack_staged": "not the protocol: exptrack_noise10's gait through the robust "
                              "gait's stages in full: 300 more generations of 10 s walks, "
                              "400 of 20 s, 400 of 30 s, under 1 % motor noise",
           "exptrack_quiet60": "not the protocol: exptrack_staged's 20 s gait through 400 "
                               "generations of 60 s walks without noise",
           "abductors_rescaled": "glut_med's max isometric force x 1.3 from the robust gait "
                                 "with its glut_med gains divided by 1.3 "
                                 "(starts/glut_med_x1_3.par): the same forces at less "
                                 "activation",
           "baseline_seed2": "baseline on CMA-ES seed 2",
           "abductors_rescaled_seed2": "abductors_rescaled on CMA-ES seed 2",
           "abductors_pelvis": "pelvis_anneal's curriculum on abductors_rescaled's model and "
                               "start",
           "abductors_long": "abductors_rescaled at 8x the budget: 4 seeds x 200 generations",
           "ankle_roll": "Hyfydy's ankle off axes alone (model option off_axis: ankle), reached "
                         "from 2000 Nm/rad down to 500 in five stages",
           "pelvis_target": "the stance pelvis-list reflexes' target (P0) moved from level to "
                            "the reference's stance-side-up list, -0.065 rad, in five stages",
           "hip_slant": "a stance reflex of glut_med and add_mag on the stance hip's adduction "
                        "(target 0.11 rad, the reference's single-stance mean), gains from 0",
           "hip_slant_pelvis": "hip_slant's law in pelvis_anneal's curriculum",
           "hip_slant_forced": "hip_slant's law with fixed gains raised in five stages "
                               "(glut_med KP -k, add_mag KP +k, k 0.05 to 0.3)",
           "hip_slant_forced2": "not the protocol: hip_slant_forced continued, k 0.5 to 2.0 "
                                "in five more stages (3,400 evaluations in all)",
           "glut_med_preload": "a constant excitation (C0) of glut_med and add_mag in the "
                               "Landing state, terminal swing, from 0",
           "lumbar_list": "the lumbar motor also answers the pelvis's list (lumbar_bending "
                          "from pelvis_list, KP 10 to 70 Nm/rad in five stages)",
           "liftoff_early": "Liftoff also by the trailing leg's position (liftoff_threshold "
                            "-0.44 to -0.36 leg lengths in five stages; H1922's: never)",
           "lumbar_list2": "not the protocol: lumbar_list from its 50 Nm/rad stage, 56 to 80 "
                           "Nm/rad in five more stages (3,400 evaluations in all)",
           "lumbar_pelvis": "not the protocol: pelvis_anneal's curriculum from lumbar_list2's "
                            "gait, its lumbar term at 80 Nm/rad",
           "lumbar_list3": "not the protocol: lumbar_list2 continued, 84 to 110 Nm/rad in "
                           "five more stages",
           "lumbar_slant": "not the protocol: lumbar_list2's lumbar term at 80 Nm/rad with "
                           "hip_slant_forced's law, its k 0.02 to 0.5 in five stages",
           "lumbar_pelvis_long": "not the protocol: lumbar_pelvis's gait through 100 more "
                                 "generations of the optimum alone",
           "lumbar_pelvis_seed2": "not the protocol: lumbar_pelvis on CMA-ES seed 2",
           "hip_slant_forced_seed2": "hip_slant_forced on CMA-ES seed 2",
           "slant_lumbar": "not the protocol: from hip_slant_forced's gait, the lumbar term "
                           "on the list raised from 10 to 70 Nm/rad in five stages",
           "slant_lumbar_pelvis": "not the protocol: pelvis_anneal's curriculum from "
                                  "slant_lumbar's gait, both laws held",
           "slant_lumbar2": "not the protocol: slant_lumbar continued, 80 to 130 Nm/rad in "
                            "five more stages",
           "double_support": "not the protocol: pelvis_anneal's curriculum from "
                             "slant_lumbar_pelvis's gait with frontal laws of the two legs in "
                             "double support (Liftoff, EarlyStance) on the list, gains from 0",
           "preswing_forced": "a constant bifemsh excitation in Liftoff (the trailing knee in "
                              "double support), fixed and raised from 0.1 to 0.6 in five "
                              "stages",
           "preswing_knee": "a constant bifemsh and gastroc excitation in Liftoff, from 0",
           "landing_vasti": "a constant vasti excitation in the Landing state, terminal swing, "
                            "from 0",
           "slant_lumbar_pelvis_seed2": "not the protocol: slant_lumbar_pelvis on CMA-ES seed 2",
           "slant_lumbar_noise": "not the protocol: slant_lumbar_pelvis's optimum through 100 "
                                 "generations under 1 % motor noise (2 draws)",
           "double_support_seed2": "not the protocol: double_support on CMA-ES seed 2",
           "double_support_long": "not the protocol: double_support's gait through 100 more "
                                  "generations of the optimum alone",
           "double_support_noise": "not the protocol: double_support's optimum through 100 "
                                   "generations under 1 % motor noise (2 draws)",
           "double_support_preswing": "not the protocol: preswing_forced's constant on "
                                      "double_support's gait, 0.05 to 0.3 in five stages",
           "preswing_forced2": "not the protocol: preswing_forced continued, 0.7 to 1.0 in "
                               "four more stages (3,060 evaluations in all)",
           "double_support_knee": "not the protocol: preswing_knee's constants on "
                                  "double_support's gait, from 0",
           "double_support_long20": "not the protocol: double_support_noise's gait through 50 "
                                    "generations of 20 s walks under 1 % motor noise",
           "late_vasti_forced": "a negative constant on the vasti in LateStance, fixed and "
                                "lowered from -0.03 to -0.15 in five stages",
           "late_vasti": "a constant on the vasti in LateStance, from 0",
           "double_support_long20b": "not the protocol: double_support_long20 continued, 350 "
                                     "more generations of 20 s walks under 1 % motor noise",
           "double_support_knee_noise": "not the protocol: double_support_knee's optimum "
                                        "through 100 generations under 1 % motor noise "
                                        "(2 draws)",
           "double_support_knee_long20": "not the protocol: double_support_knee_noise's gait "
                                         "through 50 generations of 20 s walks under 1 % "
                                         "motor noise",
           "double_support_knee_long20b": "not the protocol: double_support_knee_long20 "
                                          "continued, 100 more generations of 20 s walks "
                                          "under 1 % motor noise",
           "knee_track": "not the protocol: from the shipped gait, ExpTrack 4 on the knee "
                         "angle alone (50 generations), then the optimum alone (50)",
           "knee_ankle_track": "not the protocol: knee_track with the ankle angle tracked "
                               "too",
           "knee_track_strong": "not the protocol: knee_track at ExpTrack 20 and sigma 0.1 in "
                                "its tracking stage",
           "activation_hyfydy": "not the protocol: Hyfydy's activation law (model option "
                                "activation: hyfydy, the study's) from the shipped gait: 4 s "
                                "walks (30 generations), then 10 s (70)",
           "activation_hyfydy_long": "not the protocol: activation_hyfydy's 10 s stage "
                                     "continued for 150 generations",
           "scone_hyfydy": "SCONE's own parameters as the start, on Hyfydy's activation law: "
                           "4 s walks (30 generations), then 10 s (70)",
           "scone_opensim": "scone_hyfydy's control: the same start and stages on the default "
                            "activation law",
           "activation_mix": "not the protocol: from the shipped gait, OpenSim's activation "
                             "law blended into Hyfydy's (model option activation_mix) in twelve "
                             "stages, 0.05 to 1",
           "activation_mix2": "not the protocol: from activation_mix's 0.4 gait, activation_mix "
                              "0.45 to 1 in twelve stages of 0.05",
           "activation_mix3": "not the protocol: from activation_mix2's 0.75 gait, "
                              "activation_mix 0.78 to 1 in eight stages",
           "gate_limit": "not the protocol: from the shipped gait, the knee gate (20 "
                         "generations), then the knee limit at 4 deg (40) and 5 deg (40)",
           "gate_limit_mix": "not the protocol: gate_limit's gait through activation_mix 0.1 "
                             "to 0.5 in five stages, the gate and the 5 deg limit held",
           "gate_limit_track": "not the protocol: gate_limit's gait through knee_track's "
                               "curriculum, the gate and the 5 deg limit held",
           "gate_limit_robust": "not the protocol: gate_limit_track's gait through 100 "
                                "generations of 10 s and 150 of 20 s walks under 1 % motor "
                                "noise (2 draws)",
           "gate_limit_mix2": "not the protocol: gate_limit_mix's 0.1 gait through "
                              "activation_mix 0.14 to 0.3 in five stages",
           "gate_limit_mix_robust": "not the protocol: gate_limit_mix2's 0.3 gait through "
                                    "gate_limit_robust's noisy stages",
           "gate_limit_robust2": "not the protocol: gate_limit_robust's 20 s stage "
                                 "continued for 100 generations, the noise from another seed",
           "gate_limit_robust3": "not the protocol: gate_limit_robust2 continued for 100 "
                                 "generations, the noise from a third seed",
           "robust_mix": "not the protocol: gate_limit_robust3's gait through activation_mix "
                         "0.1 and 0.2 in two stages of 20 s walks under 1 % motor noise",
           "robust_mix2": "not the protocol: robust_mix's 0.1 gait through activation_mix "
                          "0.12 to 0.2 in five stages of 20 s walks under 1 % motor noise",
           "robust_mix_long": "not the protocol: robust_mix2's 0.16 gait through 100 "
                              "generations of 20 s walks under 1 % motor noise",
           "robust_mix_track": "not the protocol: robust_mix2's 0.16 gait through "
                               "knee_track's curriculum in 20 s walks under 1 % motor noise",
           "slack_speed": "not the protocol: gate_limit_robust3's gait through the model "
                          "option slack_speed, 0.07 to 0.5 in nine stages",
           "slack_robust050": "not the protocol: slack_speed's 0.5 gait through "
                              "gate_limit_robust's noisy stages",
           "robust_slack": "not the protocol: gate_limit_robust3's gait through slack_speed "
                           "0.07 to 0.2 in five stages of 20 s walks under 1 % motor noise",
           "slack_noise_ramp": "not the protocol: slack_speed's 0.3 gait through 10 s walks "
                               "under 0.25 to 1 % motor noise in four stages, then 20 s walks",
           "robust_slack_fine": "not the protocol: robust_slack's 0.07 gait through "
                                "slack_speed 0.08 to 0.13 in six stages of 0.01, 20 s walks "
                                "under 1 % motor noise",
           "slack_horizon": "not the protocol: slack_speed's 0.13 gait through 20 s and 30 s "
                            "walks without noise, then 10 s and 20 s walks under 1 % motor "
                            "noise",
           "fine_hold011": "not the protocol: robust_slack_fine's 0.11 gait, slack_speed "
                           "held, through 100 generations of 20 s walks under 3 draws of 1 % "
                           "motor noise",
           "fine_hold012": "not the protocol: fine_hold011's recipe from robust_slack_fine's "
                           "0.12 gait",
           "fine_hold011b": "not the protocol: fine_hold011 continued, 80 more generations",
           "fine_hold012b": "not the protocol: fine_hold012 continued, 80 more generations",
           "fine_hold011c": "not the protocol: fine_hold011b's gait through 40 generations of "
                            "30 s walks under 2 draws of 1 % motor noise",
           "fine_hold011d": "not the protocol: fine_hold011c's gait through 40 generations of "
                            "30 s walks under 3 draws of 1 % motor noise",
           "fine_hold012c": "not the protocol: fine_hold012b continued, 80 more generations",
           "fine_step013": "not the protocol: fine_hold012c's gait at slack_speed 0.13, 80 "
                           "generations of 20 s walks under 3 draws, draw 0 without noise",
           "fine_lumbar": "not the protocol: fine_hold012c's gait, its lumbar term on the "
                          "pelvis's list raised from 70 to 80 and 90 Nm/rad, 20 s walks under "
                          "3 draws, draw 0 without noise",
           "knee_pelvis_track": "not the protocol: fine_hold012c's gait through pelvis_anneal's "
                                "curriculum (obliquity and hip adduction tracked, then the "
                                "optimum alone) under fine_lumbar's noisy 20 s walks",
           "knee_track_all": "not the protocol: fine_hold012c's gait through exptrack_anneal's "
                             "curriculum (every variable tracked, then the optimum alone) "
                             "under fine_lumbar's noisy 20 s walks",
           "knee_com_stance": "not the protocol: fine_hold012c's gait with a stance law on the "
                              "lateral COM velocity on glut_med and add_mag, gains from 0, 80 "
                              "generations of fine_lumbar's noisy 20 s walks",
           "knee_com_forced": "not the protocol: fine_hold012c's gait with the stance law on "
                              "the lateral COM velocity on glut_med fixed at KV 0.1 to 0.5, 20 "
                              "generations of fine_lumbar's noisy 20 s walks each",
           "knee_com_fast": "not the protocol: knee_com_forced's law with a 10 ms delay, "
                            "fixed at KV 0.1 to 0.3 (20 generations each), then held at 0.3 "
                            "(40), fine_lumbar's noisy 20 s walks",
           "scone_hyfydy_long": "not the protocol: scone_hyfydy's 10 s stage continued for 200 "
                                "generations",
           "scone_opensim_long": "not the protocol: scone_opensim's 10 s stage continued for "
                                 "200 generations"}
HORIZON = 10.0  # s, the protocol's walks
FEATURES = ("knee_loading_peak", "knee_loading_peak_timing", "knee_midstance_mean",
            "pelvis_obliquity_single_stance", "hip_adduction_moment_single_stance",
            "grf_braking_peak", "knee_swing_peak", "step_width", "pelvis_tilt_range",
            "grf_propulsive_peak", "ankle_pushoff_power")  # every named feature of the report


def _stages(folder: Path) -> list[dict]:
    """A staged arm's stages (summary.json), [] for a single run."""
    if not (folder / "stages.json").is_file():
        return []
    return json.loads((folder / "summary.json").read_text())["stages"]


def files_record(folder: Path) -> dict:
    """What an arm's files say without simulating: its budget, outcome and wall time."""
    stages = _stages(folder)
    last = folder / stages[-1]["folder"] if stages else folder  # a continuation's last stage
    s = json.loads((last / "summary.json").read_text())
    evaluations = sum(json.loads((folder / st["folder"] / "summary.json").read_text())
                      ["evaluations"] for st in stages) if stages else s["evaluations"]
    walls = folder / "wall_s.txt"  # arms.sh: one line per try
    wall = sum(int(x) for x in walls.read_text().split()) if walls.is_file() else None
    return {"name": folder.name, "change": CHANGES.get(folder.name, ""),
            "folder": folder.relative_to(ROOT).as_posix(),
            "scenario": f"experiments/gait_region/arm_{folder.name}.yaml",
            "evaluations": evaluations, "stages": [st["folder"] for st in stages],
            "walks_10s": not s["fell"], "end_time": s["end_time"],
            "objective": s["fitness"], "speed": s["speed"], "wall_s": wall}


def scores(folder: Path, every_variable: bool = False) -> dict:
    """A run folder's recorded walk as the report scores it: the features, GPS and r, None
    where the walk is too short to score. every_variable: r over all 19 variables, not over
    those the run's scenario scores (a tracking stage's evaluation.exclude)."""
    from gaitopt.evaluation.config import EvaluationConfig
    from gaitopt.evaluation.scoring import json_number
    from gaitopt.report.clinical import clinical
    from gaitopt.report.load import load_run
    run = load_run(folder, config=EvaluationConfig() if every_variable else None)
    ev, cl = run.evaluation, clinical(run)
    head = cl.headline() if cl is not None else {"features": {}, "gps_deg": None}
    r = {k: json_number(ev.variables[v].r) if ev.ok else None for k, v in (
        ("pelvis_obliquity_r", "pelvis_list"), ("hip_adduction_r", "hip_adduction"),
        ("knee_moment_r", "knee_flexion_moment"))}
    return {"features": {k: head["features"].get(k) for k in FEATURES},
            "gps": head["gps_deg"], "overall_r": json_number(ev.overall_r) if ev.ok else None, **r}


def stage_scores(arm: str, every_variable: bool = False) -> list[dict]:
    """Every stage of a staged arm: what its files say and its recorded walk's scores
    (every_variable: as `scores`)."""
    out = []
    for st in _stages(ARMS / arm):
        folder = ARMS / arm / st["folder"]
        s = json.loads((folder / "summary.json").read_text())
        out.append({"arm": arm, "stage": st["folder"], "walks_10s": not s["fell"],
                    "end_time": s["end_time"], "objective": s["fitness"],
                    **scores(folder, every_variable)})
    return out


def knee_stages_markdown(recs: list[dict]) -> str:
    """Every stage of the KNEE_STAGED arms: the knee, the pelvis, r over every variable and
    the stage's own objective (its tracking term included)."""
    rows = ["| arm / stage | walks 10 s | knee LR peak [deg] (at %) | knee 25-45 % [deg] | "
            "pelvic obliquity [deg] | obliquity r | hip adduction r | overall r | "
            "the stage's objective |", "|" + "---|" * 9]
    for r in recs:
        val = _values(r)
        rows.append(f"| {r['arm']}/{r['stage']} | {_walks(r)} "
                    f"| {_f(val['knee_loading_peak'], 1)} "
                    f"({_f(val['knee_loading_peak_timing'], 0)}) "
                    f"| {_f(val['knee_midstance_mean'], 1)} "
                    f"| {_f(val['pelvis_obliquity_single_stance'], 1)} "
                    f"| {_f(r['pelvis_obliquity_r'])} | {_f(r['hip_adduction_r'])} "
                    f"| {_f(r['overall_r'])} | {_f(r['objective'], 4)} |")
    return "\n".join(rows)


def arm_record(folder: Path) -> dict:
    """One finished arm: files_record and the scores of its last stage's recorded walk."""
    stages = _stages(folder)
    return {**files_record(folder), **scores(folder / stages[-1]["folder"] if stages else folder)}


def _values(rec: dict) -> dict:
    """A scored record's feature values, None where the walk was too short to score."""
    return {k: (v or {}).get("value") for k, v in rec["features"].items()}


def _walks(rec: dict) -> str:
    """The "walks 10 s" cell of a record."""
    return "yes" if rec["walks_10s"] else f"falls at {rec['end_time']:.1f} s"


def _f(x: object, nd: int = 3) -> str:
    return "n/a" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{nd}f}"


def markdown(doc: dict) -> str:
    """The tables of docs/gait-region.md: the arms', their other features, one per path,
    the CoT by muscle, the sensitivity, the noise, the stages, the frontal load, the stages
    scored, the double support, the shipped gait."""
    from double_support import markdown as double_support_markdown
    from frontal import markdown as frontal_markdown
    from path import markdown as path_markdown
    return "\n\n".join([arms_markdown(doc), features_markdown(doc),
                         *(path_markdown(p["points"])
                                               for p in doc.get("paths", [])),
                         cost_markdown(doc["muscle_cost"]),
                         sensitivity_markdown(doc["sensitivity"]),
                         noise_markdown(doc["noise"]), stages_markdown(doc["stages"]),
                         frontal_markdown(doc["frontal"]),
                         stage_scores_markdown(doc["stage_scores"]),
                         double_support_markdown(doc["double_support"]),
                         shipped_markdown(doc["shipped"]),
                         knee_stages_markdown(doc["knee_stages"]),
                         stage_checks_markdown(doc["stage_checks"])])


def stage_scores_markdown(recs: list[dict]) -> str:
    """Every stage of the STAGE_SCORED arms, as the arms table scores a run."""
    rows = ["| arm / stage | walks 10 s | pelvic obliquity [deg] | stance hip moment [Nm/kg] | "
            "step width [m] | obliquity r | hip adduction r | overall r | objective |",
            "|" + "---|" * 9]
    for r in recs:
        val, walks = _values(r), _walks(r)
        rows.append(f"| {r['arm']}/{r['stage']} | {walks} "
                    f"| {_f(val['pelvis_obliquity_single_stance'], 1)} "
                    f"| {_f(val['hip_adduction_moment_single_stance'], 2)} "
                    f"| {_f(val['step_width'])} | {_f(r['pelvis_obliquity_r'])} "
                    f"| {_f(r['hip_adduction_r'])} | {_f(r['overall_r'])} "
                    f"| {_f(r['objective'], 4)} |")
    return "\n".join(rows)


def sensitivity_markdown(recs: list[dict]) -> str:
    """How many one-parameter steps of one prior SD fell each arm's gait, and how."""
    rows = ["| arm | parameters | steps of +-1 prior SD | fall | of them sideways | "
            "median prior SD / \\|mean\\| |", "|" + "---|" * 6]
    rows += [f"| {r['arm']} | {r['params']} | {r['steps']} | {r['falls']} | {r['sideways']} "
             f"| {100 * r['median_std_over_mean']:.1f} % |" for r in recs]
    return "\n".join(rows)


def cost_markdown(cost: dict[str, dict[str, float]]) -> str:
    """The CoT by muscle, J/(kg m), the largest difference from the first arm first."""
    first, *others = cost
    parts = sorted(cost[first], key=lambda k: -(cost[others[0]][k] - cost[first][k]))
    rows = ["| part | " + " | ".join(cost) + f" | {others[0]} - {first} |",
            "|" + "---|" * (len(cost) + 2)]
    for k in [*parts, "total"]:
        v = [sum(c.values()) if k == "total" else c[k] for c in cost.values()]
        rows.append(f"| {k} | " + " | ".join(f"{x:.3f}" for x in v) + f" | {v[1] - v[0]:+.3f} |")
    return "\n".join(rows)


def arms_markdown(doc: dict) -> str:
    """The arms table of docs/gait-region.md."""
    head = ("| arm | walks 10 s | knee LR peak [deg] (at %) | knee 25-45 % [deg] | "
            "pelvic obliquity [deg] | stance hip moment [Nm/kg] | braking AP GRF [BW] | "
            "GPS [deg] | obliquity r | hip adduction r | overall r | objective | evaluations | "
            "wall [s] |")
    rows = [head, "|" + "---|" * 14]
    for a in doc["arms"]:
        val, walks = _values(a), _walks(a)
        rows.append(
            f"| {a['name']} | {walks} "
            f"| {_f(val['knee_loading_peak'], 1)} ({_f(val['knee_loading_peak_timing'], 0)}) "
            f"| {_f(val['knee_midstance_mean'], 1)} "
            f"| {_f(val['pelvis_obliquity_single_stance'], 1)} "
            f"| {_f(val['hip_adduction_moment_single_stance'], 2)} "
            f"| {_f(val['grf_braking_peak'])} | {_f(a['gps'], 2)} "
            f"| {_f(a['pelvis_obliquity_r'])} | {_f(a['hip_adduction_r'])} "
            f"| {_f(a['overall_r'])} | {_f(a['objective'], 4)} | {a['evaluations']} "
            f"| {a['wall_s'] if a['wall_s'] is not None else 'n/a'} |")
    return "\n".join(rows)


def features_markdown(doc: dict) -> str:
    """The arms' named features that the arms table leaves out, the reference's row first."""
    keys = ("knee_swing_peak", "step_width", "pelvis_tilt_range", "grf_propulsive_peak",
            "ankle_pushoff_power")
    digits = (1, 3, 1, 3, 2)
    rows = ["| arm | peak swing knee [deg] | step width [m] | pelvic tilt range [deg] | "
            "propulsive AP GRF [BW] | ankle push-off power [W/kg] | knee moment r |",
            "|" + "---|" * 7]
    ref = next(a["features"] for a in doc["arms"] if a["features"].get("step_width"))
    rows.append("| reference | " + " | ".join(_f(ref[k]["reference"], d)
                                              for k, d in zip(keys, digits)) + " | |")
    for a in doc["arms"]:
        val = _values(a)
        rows.append(f"| {a['name']} | " + " | ".join(_f(val[k], d) for k, d in zip(keys, digits))
                    + f" | {_f(a['knee_moment_r'])} |")
    return "\n".join(rows)


# straight lines in parameter space between a flexed-knee arm and the stiff-knee one (path.py)
PATHS = (("exptrack_start", "baseline"), ("exptrack_wide", "baseline"))
# arms whose CoT is split by muscle (muscle_cost): the stiff knee, then the flexed ones
COST_ARMS = ("baseline", "exptrack_start", "exptrack_long")
# arms whose neighbourhood sensitivity.py measures: the robust gait's re-optimised, with the
# glut_med wrap, with the two foot-placement laws and from the wider one, with the wrap and a
# law; the flexed-knee start
SENSITIVITY_ARMS = ("baseline", "glut_med_wrap", "foot_placement", "foot_placement_wide",
                    "placement_sigma", "wrap_placement", "exptrack_start")


# staged arms whose every stage is scored ("stage_scores"): the continuations that change the
# model or the controller in steps, and the curricula whose stages the text compares
STAGE_SCORED = ("abductors", "knee_limit", "off_axis", "pelvis_anneal", "abductors_pelvis",
                "ankle_roll", "pelvis_target", "hip_slant_pelvis", "hip_slant_forced",
                "hip_slant_forced2", "liftoff_early", "lumbar_list", "lumbar_list2",
                "lumbar_list3", "lumbar_slant", "lumbar_pelvis", "lumbar_pelvis_seed2",
                "hip_slant_forced_seed2", "slant_lumbar", "slant_lumbar_pelvis",
                "slant_lumbar2", "double_support", "preswing_forced",
                "slant_lumbar_pelvis_seed2", "double_support_seed2",
                "double_support_preswing", "preswing_forced2", "late_vasti_forced")
# runs whose stance-leg frontal load frontal.py measures: the stiff knee, the flexed one, the
# cheaper abductors (and at 8x the budget), the pelvis tracked on both models, tracking's
# bound, foot placement, the ankle's roll at its softest walking stage, the hip-slant law
# searched (and tracked) and forced at k 1, the lumbar term at 80 Nm/rad
FRONTAL_RUNS = ("baseline", "exptrack_start", "abductors_rescaled", "abductors_long",
                "pelvis_anneal/01_track", "abductors_pelvis/01_track", "track_bound",
                "foot_placement_wide", "ankle_roll/03_k1000", "hip_slant",
                "hip_slant_pelvis/01_track", "hip_slant_forced2/03_k100", "lumbar_list2/05_k80")
# runs whose first double support double_support.py measures: the stiff knee, the flexed one,
# the best objective before the double-support laws and with them, the trailing knee forced
DOUBLE_SUPPORT_RUNS = ("baseline", "exptrack_start", "slant_lumbar_pelvis", "double_support",
                       "preswing_knee", "preswing_forced", "preswing_forced2",
                       "double_support_preswing", "double_support_knee")


def _quiet(rec: dict) -> str:
    """A noise record's walk without noise, as the tables give it."""
    end = rec["noise_free_end"]
    return "walks" if end >= rec["duration"] else f"falls at {end:.1f} s"


def _walk_10s(rec: dict) -> int:
    """How many of a noise record's draws walk the protocol's 10 s."""
    return sum(t >= HORIZON for t in rec["end_time"])


def noise_markdown(recs: list[dict]) -> str:
    """How many fresh draws of motor noise each arm's gait walks 10 s (the protocol's
    horizon; the first 10 s of a draw's 20 s walk are its 10 s walk) and 20 s (the issue's
    bar: 18 of 20), beside its 20 s walk without noise."""
    rows = ["| arm | without noise, 20 s | draws of 1 % motor noise | walk 10 s | walk 20 s | "
            "falls sideways | first fall [s] |", "|" + "---|" * 7]
    for r in recs:
        falls = [t for t in r["end_time"] if t < r["duration"]]
        rows.append(f"| {r['arm']} | {_quiet(r)} | {r['draws']} "
                    f"| {_walk_10s(r)} | {r['walked']} "
                    f"| {r['sideways']} of {len(falls)} | {_f(min(falls) if falls else None, 2)} |")
    return "\n".join(rows)


def muscle_cost(folder: Path) -> dict[str, float]:
    """An arm's CoT split by muscle (both legs together) and basal, in J/(kg m): the
    objective's own sum (gaitopt.problem.objectives.cost_of_transport) over its 10 s walk."""
    from gaitopt.model import load_model
    from gaitopt.problem.objectives import BASAL, _alive_dt, distance, metabolic_power
    from gaitopt.problem.scenario import load_scenario
    from gaitopt.runfolder import RunFolder
    model = load_model(load_scenario(folder / "scenario.yaml").model)
    traj = RunFolder(folder).read_trajectory()
    p = metabolic_power(model, traj.excitation, traj.activation, traj.fiber_length,
                        traj.fiber_velocity)[0]
    per = (p * _alive_dt(traj)[0][:, None]).sum(axis=0) / (
        model.body_mass * distance(traj)[0])
    out: dict[str, float] = {}
    for name, e in zip(model.muscle_names, per):
        out[name[:-2]] = out.get(name[:-2], 0.0) + float(e)
    out["basal"] = float(BASAL * _alive_dt(traj)[0].sum() / distance(traj)[0])
    return out


# staged arms whose every finished stage is recorded (stage_records), begun or finished,
# each after the arm its first stage starts from
STAGED = {"exptrack_staged": "exptrack_noise10"}
# staged arms whose every stage the knee table scores: the knee tracked alone from the
# shipped gait, Hyfydy's activation law (at once, by continuation, from SCONE's start), the
# knee gate with the study's knee limit, and from there the activation law under noise and
# the slack fibre's speed
KNEE_STAGED = ("knee_track", "knee_ankle_track", "knee_track_strong", "activation_hyfydy",
               "activation_mix", "activation_mix2", "activation_mix3", "scone_hyfydy",
               "scone_opensim", "gate_limit", "gate_limit_mix", "gate_limit_track",
               "gate_limit_robust", "gate_limit_mix2", "gate_limit_mix_robust",
               "gate_limit_robust2", "gate_limit_robust3", "robust_mix", "robust_mix2",
               "robust_mix_long", "robust_mix_track", "slack_speed", "slack_robust050",
               "robust_slack", "slack_noise_ramp", "robust_slack_fine", "slack_horizon",
               "fine_hold011", "fine_hold012", "fine_hold011b", "fine_hold012b",
               "fine_hold011c", "fine_hold011d", "fine_hold012c", "fine_step013",
               "fine_lumbar", "knee_pelvis_track", "knee_track_all", "knee_com_stance",
               "knee_com_forced", "knee_com_fast")


# arms whose every stage's gait is also walked 10 s without noise and under noise.py's 20
# draws (stage_checks): the robust knee gait and the arms after it (the activation law under
# noise, the slack fibre)
CHECKED = KNEE_STAGED[KNEE_STAGED.index("gate_limit_robust3"):]


def stage_checks(arms: tuple[str, ...] = CHECKED) -> list[dict]:
    """Each finished stage of `arms`: its gait's 10 s walk without noise scored (quiet_scores)
    and noise.py's draws of it."""
    from noise import noise_of
    return [{"stage": f"{a}/{st['folder']}", "quiet_10s": quiet_scores(ARMS / a / st["folder"]),
             "noise": noise_of(ARMS / a / st["folder"], f"{a}/{st['folder']}")}
            for a in arms if (ARMS / a / "summary.json").is_file() for st in _stages(ARMS / a)]


def stage_checks_markdown(recs: list[dict]) -> str:
    """The CHECKED arms' stages: each gait without noise (<= 10 s) and under noise."""
    rows = ["| arm / stage | without noise, 20 s | knee LR peak [deg] (at %) | knee 25-45 % [deg] "
            "| pelvic obliquity [deg] | obliquity r | hip adduction r | overall r | GPS [deg] "
            "| motor-noise draws walking 20 s |", "|" + "---|" * 10]
    for r in recs:
        q, n = r["quiet_10s"], r["noise"]
        val = _values(q)
        rows.append(f"| {r['stage']} | {_quiet(n)} | {_f(val['knee_loading_peak'], 1)} "
                    f"({_f(val['knee_loading_peak_timing'], 0)}) "
                    f"| {_f(val['knee_midstance_mean'], 1)} "
                    f"| {_f(val['pelvis_obliquity_single_stance'], 1)} "
                    f"| {_f(q['pelvis_obliquity_r'])} | {_f(q['hip_adduction_r'])} "
                    f"| {_f(q['overall_r'])} | {_f(q['gps'], 2)} | {n['walked']} of {n['draws']} |")
    return "\n".join(rows)


WINDOW = 50  # generations: a stage's first and last, for the share of its walks that fell


def stage_files_record(folder: Path, name: str) -> dict:
    """What a finished stage's files say: its generations, the share of a generation's
    walks (candidates x draws) that fell, as the mean over its first and last WINDOW, the
    best so far at its first and last generation (of every seed), and how often the final
    choice fell in its fresh draws."""
    from gaitopt.report.convergence import seed_histories
    s = json.loads((folder / "summary.json").read_text())
    h = seed_histories(folder).values()  # a seed may stop early
    last = max(x["generation"][-1] for x in h)
    if last < 2 * WINDOW:
        raise ValueError(f"{folder}: {last:g} generations, too few for two windows of {WINDOW}")
    first50 = [f for x in h for g, f in zip(x["generation"], x["fell"]) if g <= WINDOW]
    last50 = [f for x in h for g, f in zip(x["generation"], x["fell"]) if g > last - WINDOW]
    v = s.get("validation")
    chosen = next(c for c in v["candidates"] if c["candidate"] == v["chosen"]["candidate"]
                  and c["seed"] == v["chosen"]["seed"]) if v else None
    return {"name": name, "generations": int(last),
            "fell_first50": round(float(sum(first50) / len(first50)), 3),
            "fell_last50": round(float(sum(last50) / len(last50)), 3),
            "best_first": min(float(x["best_so_far"][0]) for x in h),
            "best_last": min(float(x["best_so_far"][-1]) for x in h),
            "validation": None if v is None else {
                "draws": v["draws"], "chosen": v["chosen"]["candidate"],
                "falls": round(chosen["fell"] * v["draws"])}}


@contextlib.contextmanager
def quiet_walk(folder: Path) -> Iterator[Path]:
    """A temporary run folder: a run's best.par walked HORIZON s without noise (`gaitopt
    simulate`), or until it falls."""
    from gaitopt.cli import main as gaitopt
    with tempfile.TemporaryDirectory() as tmp, contextlib.redirect_stdout(io.StringIO()):
        out = Path(tmp) / "walk"
        if gaitopt(["simulate", str(folder / "scenario.yaml"), "--params",
                    str(folder / "best.par"), "--duration", f"{HORIZON:g}", "--set",
                    "objective.noise={motor: 0.0}", "--set", "objective.draws=1", "--out",
                    str(out), "--quiet"]) != 0:
            raise RuntimeError(f"{folder}: gaitopt simulate failed")
        yield out


def quiet_scores(folder: Path) -> dict:
    """quiet_walk scored as `scores` scores a recorded walk (None without the report's
    cycles)."""
    with quiet_walk(folder) as out:
        return scores(out)


def stage_runs(arm: str, start: str) -> list[tuple[Path, str]]:
    """(folder, name) of the run a staged arm starts from, then of each finished stage."""
    from sensitivity import last_stage
    names = json.loads((ARMS / arm / "stages.json").read_text())["stages"]
    return [(last_stage(start), start)] + [(ARMS / arm / n, f"{arm}/{n}") for n in names
                                           if (ARMS / arm / n / "summary.json").is_file()]


def stage_records(arm: str, start: str, known: dict[str, dict] | None = None) -> list[dict]:
    """stage_runs' every run: stage_files_record, its best.par's 10 s walk without noise
    scored, and noise.py's draws of it (``known``: records already made, by name)."""
    from noise import noise_of
    known = known or {}
    return [{**stage_files_record(f, name), "quiet_10s": quiet_scores(f),
             "noise": known.get(name) or noise_of(f, name)} for f, name in stage_runs(arm, start)]


def stages_markdown(recs: list[dict]) -> str:
    """The staged arms' table: each finished stage's search and its gait's noise bar."""
    rows = ["| run | generations | fell, first 50 | fell, last 50 | best so far, first -> "
            "last | final choice falls | without noise, 20 s | walk 10 s | walk 20 s | "
            "without noise, <= 10 s: knee LR peak [deg] (at %) | knee 25-45 % [deg] | "
            "overall r |", "|" + "---|" * 12]
    for r in recs:
        n, v = r["noise"], r["validation"]
        q = {k: (x or {}).get("value") for k, x in r["quiet_10s"]["features"].items()}
        chosen = "n/a" if v is None else f"{v['falls']} of {v['draws']} ({v['chosen']})"
        rows.append(f"| {r['name']} | {r['generations']} | {r['fell_first50']:.2f} "
                    f"| {r['fell_last50']:.2f} | {r['best_first']:.2f} -> {r['best_last']:.2f} "
                    f"| {chosen} | {_quiet(n)} | {_walk_10s(n)} of {n['draws']} "
                    f"| {n['walked']} of {n['draws']} "
                    f"| {_f(q['knee_loading_peak'], 1)} ({_f(q['knee_loading_peak_timing'], 0)}) "
                    f"| {_f(q['knee_midstance_mean'], 1)} | {_f(r['quiet_10s']['overall_r'])} |")
    return "\n".join(rows)


def record() -> dict:
    from double_support import double_support
    from frontal import frontal
    from noise import noise as noise_of_arm
    from path import path
    from sensitivity import sensitivity
    arms = [arm_record(ARMS / n) for n in CHANGES if (ARMS / n / "summary.json").is_file()]
    paths = [{"from": a, "to": b, "points": path(a, b)} for a, b in PATHS]
    cost = {a: muscle_cost(ARMS / a) for a in COST_ARMS}
    noise = [noise_of_arm(a["name"]) for a in arms if a["walks_10s"]]
    return {"protocol": PROTOCOL, "arms": arms, "paths": paths, "muscle_cost": cost,
            "sensitivity": [sensitivity(a) for a in SENSITIVITY_ARMS],
            "noise": noise,
            "stages": [r for a, start in STAGED.items()
                       for r in stage_records(a, start, {n["arm"]: n for n in noise})],
            "frontal": [frontal(r) for r in FRONTAL_RUNS],
            "stage_scores": [r for a in STAGE_SCORED for r in stage_scores(a)],
            "double_support": [double_support(r) for r in DOUBLE_SUPPORT_RUNS],
            "knee_stages": knee_stages(), "stage_checks": stage_checks(),
            "shipped": shipped()}


def shipped() -> dict:
    """SHIPPED with its 10 s walk's scores and those of the gait shipped before it
    (noise-free walks, as `gaitopt report` scores them)."""
    return {**SHIPPED, "scores": scores(ROOT / SHIPPED["walk"]),
            "before_scores": scores(ROOT / SHIPPED["before"])}


def shipped_markdown(rec: dict) -> str:
    """The shipped gait beside the one before it, with the issue's bars; the noise rows are
    their robustness.json's (the before's in its check/)."""
    gaits = [(rec["before_scores"], Path(rec["before"]).parent / "check" / "robustness.json"),
             (rec["scores"], Path(rec["robustness"]))]
    names = [Path(rec["before"]).parent.name, Path(rec["walk"]).parent.name]
    rows = ["| | " + " | ".join(f"`{n}`" for n in names) + " | the issue's bar |",
            "|" + "---|" * 4]

    def row(label: str, cell, bar: str = "") -> None:
        rows.append(f"| {label} | " + " | ".join(cell(*g) for g in gaits) + f" | {bar} |")

    def feat(sc: dict, k: str, nd: int = 1) -> str:
        return _f(sc["features"][k]["value"], nd)

    def rob(path: Path) -> dict:
        return json.loads((ROOT / path).read_text())

    row("overall r", lambda sc, _: _f(sc["overall_r"]), ">= 0.68")
    row("pelvic obliquity r / hip adduction r",
        lambda sc, _: f"{_f(sc['pelvis_obliquity_r'], 2)} / {_f(sc['hip_adduction_r'], 2)}",
        ">= 0 / >= 0")
    row("knee flexion moment r", lambda sc, _: _f(sc["knee_moment_r"], 2))
    row("knee 25-45 % [deg]", lambda sc, _: feat(sc, "knee_midstance_mean"), ">= 5")
    row("knee loading peak [deg]", lambda sc, _: f"{feat(sc, 'knee_loading_peak')} at "
        f"{feat(sc, 'knee_loading_peak_timing', 0)} %", "10-25")
    row("pelvic obliquity in single stance [deg]",
        lambda sc, _: feat(sc, "pelvis_obliquity_single_stance"))
    row("GPS [deg]", lambda sc, _: _f(sc["gps"], 2))
    before, ours = ({k: rob(p)[k]["duration"] for k in ("motor_noise", "long")} for _, p in gaits)
    if before != ours:
        raise ValueError(f"{rec['robustness']}: its checks' durations differ from the before's")
    m, long = (rob(gaits[1][1])[k] for k in ("motor_noise", "long"))  # the labels: its checks'
    row(f"{100 * m['motor_noise']:g} % motor-noise draws walking {m['duration']:g} s",
        lambda _, p: "{walked} of {draws}".format(**rob(p)["motor_noise"]), ">= 18")
    row(f"walks {long['duration']:g} s without noise",
        lambda _, p: "yes" if rob(p)["long"]["walked"] else "no", "yes")
    return "\n".join(rows)


def knee_stages() -> list[dict]:
    """Every stage of each finished KNEE_STAGED arm, scored over every variable."""
    return [r for a in KNEE_STAGED if (ARMS / a / "summary.json").is_file()
            for r in stage_scores(a, every_variable=True)]


def add(names: list[str]) -> dict:
    """The JSON with the named arms' rows (and their noise draws, where they walk 10 s)
    scored anew and every other record as it was: what `record` would write for them."""
    from noise import noise as noise_of_arm
    doc = json.loads(JSON.read_text())
    arms = {a["name"]: a for a in doc["arms"]}
    noise = {n["arm"]: n for n in doc["noise"]}
    for n in names:
        if n not in CHANGES:
            raise SystemExit(f"analyse.py: {n}: not an arm of CHANGES")
        arms[n] = arm_record(ARMS / n)
        if arms[n]["walks_10s"]:
            noise[n] = noise_of_arm(n)
    doc["arms"] = [arms[n] for n in CHANGES if n in arms]
    doc["noise"] = [noise[a["name"]] for a in doc["arms"] if a["walks_10s"]]
    doc["knee_stages"] = knee_stages()
    redo = tuple(a for a in CHECKED if a in names)
    kept = [r for r in doc.get("stage_checks", []) if r["stage"].split("/")[0] not in redo]
    doc["stage_checks"] = sorted(kept + stage_checks(redo), key=lambda r: (
        CHECKED.index(r["stage"].split("/")[0]), r["stage"]))
    return {k: doc[k] for k in [*(k for k in doc if k != "shipped"), "shipped"]}


def main() -> None:
    if "--tables" in sys.argv[1:]:
        print(markdown(json.loads(JSON.read_text())))
        return
    if sys.argv[1:2] == ["--add"]:
        doc = add(sys.argv[2:])
        JSON.write_text(json.dumps(doc, indent=1) + "\n")
        print(markdown(doc))
        return
    doc = record()
    JSON.write_text(json.dumps(doc, indent=1) + "\n")
    print(markdown(doc))


if __name__ == "__main__":
    main()
