"""Scenario files, parameters and SCONE .par files."""

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from gaitopt.config import load_mapping
from gaitopt.controller.params import parse_param, read_par, write_par
from gaitopt.errors import ScenarioError
from gaitopt.problem import build_problem
from gaitopt.problem.scenario import load_scenario
from tests.shared import ROOT, SCENARIO, SCONE_PAR


@pytest.fixture(scope="module")
def problem():
    return build_problem(load_scenario(SCENARIO))


def test_shipped_scenario_has_93_parameters_with_scone_names(problem):
    names = problem.params.names
    assert len(names) == 93
    assert names[:3] == ("pelvis_tilt.offset", "pelvis_list.offset", "pelvis_rotation.offset")
    for n in ("S00011.vasti.KF", "lumbar_joints.lumbar_extension-torso.KP",
              "hip_flexion_r.offset", "stance_load_threshold", "S11100.add_mag-femur_o.C0",
              "S00011.glut_med-pelvis_list.KV"):
        assert n in names


def test_scone_par_file_maps_one_to_one(problem):
    par = read_par(SCONE_PAR)
    assert len(par.names) == 93
    assert set(par.names) == set(problem.params.names)
    spec, skipped = problem.params.with_init(par)
    assert skipped == []
    assert spec.mean[spec.index("S00011.vasti.KF")] == pytest.approx(0.9197125)


def test_unknown_par_names_are_reported(problem, tmp_path):
    f = tmp_path / "x.par"
    f.write_text("S00011.vasti.KF 0.9 0.9 0.01\nS00011.vasti.KX 1 1 0.1\n")
    _, skipped = problem.params.with_init(read_par(f))
    assert skipped == ["S00011.vasti.KX"]


def test_par_round_trip(problem, tmp_path):
    spec = problem.params
    best = spec.mean + 0.001
    write_par(tmp_path / "a.par", spec, best, mean=spec.mean, std=spec.std)
    par = read_par(tmp_path / "a.par")
    assert par.names == spec.names
    assert np.allclose([par.best[n] for n in spec.names], best, rtol=1e-9)
    assert np.allclose([par.std[n] for n in spec.names], spec.std, rtol=1e-9)


def test_parameter_syntax():
    p = parse_param("-0.04~0.01<-1,1>", "x", where="w")
    assert (p.mean, p.std, p.lo, p.hi) == (-0.04, 0.01, -1.0, 1.0)
    p = parse_param({"mean": 2.0, "min": 0, "max": 4}, "x", where="w", auto_std_factor=0.1)
    assert (p.mean, p.std) == (2.0, pytest.approx(0.2))
    assert parse_param(3, "x", where="w") == 3.0
    with pytest.raises(ScenarioError, match=r"w: mean 5.0 outside its bounds \[0.0, 1.0\]"):
        parse_param("~5<0,1>", "x", where="w")


BAD = [
    ("controller:\n  reflexes:\n    - {target: solues, delay: 0.01, KL: 1}\n",
     "x.yaml: controller.reflexes[0].target: unknown muscle 'solues' (did you mean 'soleus'?)"),
    ("controller:\n  reflexes:\n    - {target: soleus, delay: 0.01, KLL: 1}\n",
     "x.yaml: controller.reflexes[0].KLL: unknown key for a muscle reflex (did you mean 'KL'?)"),
    ("controller:\n  reflexes:\n    - {target: soleus, KL: 1}\n",
     "x.yaml: controller.reflexes[0].delay: missing; the neural delay in seconds"),
    ("controller:\n  reflexes:\n    - {states: [Swimg], target: soleus, delay: 0.01, KL: 1}\n",
     "x.yaml: controller.reflexes[0].states: unknown gait state 'Swimg' (did you mean 'Swing'?)"),
    ("controller:\n  extra_reflexes:\n    - {type: com, source: pelvis, target: glut_med, "
     "delay: 0.05, KV: 1}\n",
     "x.yaml: controller.extra_reflexes[0].source: unknown com source 'pelvis'"),
    ("controller:\n  trunk:\n    - {type: com, target: lumbar_bending, delay: 0.0, KP: 1}\n",
     "x.yaml: controller.trunk[0].type: a com reflex drives a leg muscle"),
    ("simulaton: {duration: 1}\n",
     "x.yaml: simulaton: unknown section (did you mean 'simulation'?)"),
    ("simulation: {duraton: 1}\n",
     "x.yaml: simulation.duraton: unknown key (did you mean 'duration'?)"),
    ("optimizer: {seeds: -3}\n", "x.yaml: optimizer.seeds: expected a positive integer, got -3"),
    ("objective: {weights: {CoTT: 1}}\n",
     "x.yaml: objective.weights.CoTT: unknown criterion (did you mean 'CoT'?)"),
    ("controller: [1, 2\n", "x.yaml: malformed YAML at line 2"),
]


@pytest.mark.parametrize("text,message", BAD)
def test_malformed_scenarios(tmp_path, text, message):
    f = tmp_path / "x.yaml"
    f.write_text(text)
    with pytest.raises(ScenarioError) as e:
        load_scenario(f)
    assert str(e.value).replace(str(tmp_path) + "/", "").startswith(message)
    r = subprocess.run([sys.executable, "-m", "gaitopt.cli", "simulate", str(f)],
                       capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 2 and r.stderr.count("\n") == 1
    assert message.split(": ", 1)[1][:30] in r.stderr


def test_unknown_dof_in_initial_state(tmp_path):
    f = tmp_path / "x.yaml"
    f.write_text(f"include: {SCENARIO}\ninitial_state:\n  positions: {{knee_angel_r: 0.1}}\n")
    with pytest.raises(ScenarioError, match=r"initial_state.positions.knee_angel_r: unknown DOF "
                                            r"\(did you mean 'knee_angle_r'\?\)"):
        build_problem(load_scenario(f))


def test_include_and_overrides(tmp_path):
    f = tmp_path / "v.yaml"
    f.write_text(f"include: {SCENARIO}\nsimulation: {{duration: 2.0}}\n")
    s = load_scenario(f, ["optimizer.seeds=4", "controller.reflexes[0].KL=0.5"])
    assert s.simulation.duration == 2.0 and s.simulation.control_rate == 200.0
    assert s.optimizer.seeds == 4 and s.controller.reflexes[0].gains["KL"] == 0.5
    with pytest.raises(ScenarioError, match=r"^.*v\.yaml: override 'optimizer\.seeds': "
                                            r"expected key=value$"):
        load_scenario(f, ["optimizer.seeds"])


def test_an_included_files_paths_resolve_from_that_file(tmp_path):
    """A scenario elsewhere that includes a shipped one gets the shipped file's init_file
    (`../results/...`, written from scenarios/), and a path of its own from itself."""
    predictive = ROOT / "scenarios" / "h1922_predictive.yaml"
    (tmp_path / "study").mkdir()
    f = tmp_path / "study" / "mine.yaml"
    f.write_text(f"include: {predictive}\n")
    robust = (ROOT / "results" / "h1922_gait_robust" / "best.par").resolve()
    written = load_mapping(predictive)["optimizer"]["init_file"]
    assert written == "../results/h1922_gait_robust/best.par"
    assert Path(load_scenario(f).optimizer.init_file) == robust
    (tmp_path / "start.par").write_text("")
    f.write_text(f"include: {predictive}\noptimizer: {{init_file: ../start.par}}\n")
    assert Path(load_scenario(f).optimizer.init_file) == (tmp_path / "start.par").resolve()


def test_every_shipped_scenario_and_sweep_config_loads():
    from gaitopt.methods import scenario_method
    from gaitopt.runfolder.stages import _stage_scenarios
    from gaitopt.sweep import plan_sweep
    from gaitopt.sweep.config import load_sweep_config
    from gaitopt.usdeid.scenario import scenario_from_mapping as usdeid_scenario

    root = SCENARIO.parent
    assert len(list(root.glob("*.yaml"))) <= 16  # the product; studies live in experiments/
    staged = {}
    for path in sorted(root.glob("*.yaml")) + sorted((ROOT / "experiments").glob("*/*.yaml")):
        mapping = load_mapping(path)
        if path.stem.startswith("sweep_"):
            plan = plan_sweep(load_sweep_config(path))
            assert plan.runs, path
        elif scenario_method(mapping, where=path).name == "usdeid":
            usdeid_scenario(mapping, file=str(path))
        else:
            s = load_scenario(path)
            staged[path.stem] = len(_stage_scenarios(s.mapping, s.path, s.stages))
            if s.optimizer.init_file:
                assert Path(s.optimizer.init_file).is_file(), path
    quick = load_scenario(root / "quickstart.yaml")
    assert Path(quick.optimizer.init_file).samefile(
        ROOT / "results" / "h1922_gait_robust" / "best.par")
    assert quick.model == "h1922"  # the default model
    assert quick.optimizer.init_use_best and quick.optimizer.generations == 4
    assert staged == {"h1922": 0, "h1922_curriculum": 6, "h1922_gait": 3, "h1922_gait_robust": 4,
                      "h1922_gait_track": 2, "h1922_gait_track_r": 1, "h1922_rigid": 0,
                      "h1922_predictive": 0, "h1922_predictive_ds": 0,
                      "h1922_predictive_knee": 0, "quickstart": 0,
                      # experiments/
                      "h1922_compliant": 6, "h1922_gait_exptrack": 3,
                      "h1922_gait_exptrack_robust": 7, "h1922_gait_placement": 4,
                      "h1922_robust": 2, "h1922_robust_calm03": 2, "h1922_robust_compliant": 2,
                      "h1922_robust_long": 1, "h1922_robust_long_calm": 2,
                      "h1922_robust_reseed": 2, "h1922_robust_steady": 2,
                      "h1922_gait_knee": 2, "h1922_gait_track_terms": 1,
                      "arm_baseline": 0, "arm_knee_gate": 0, "arm_foot_placement": 0,
                      "arm_knee_gate_placement": 0, "assist_curriculum": 4, "arm_abductors": 5,
                      "arm_knee_limit": 2, "arm_exptrack_start": 0, "arm_exptrack_wide": 0,
                      "arm_toes": 0, "arm_foot_placement_wide": 0, "arm_exptrack_anneal": 2,
                      "arm_exptrack_long": 0, "arm_off_axis": 5,
                      "arm_pelvis_anneal": 2, "arm_placement_sigma": 0, "arm_placement_pelvis": 2,
                      "arm_placement_track": 2, "arm_exptrack_placement": 2,
                      "arm_glut_med_wrap": 0, "arm_track_bound": 0,
                      "arm_wrap_placement": 0, "arm_exptrack_balance": 2,
                      "arm_exptrack_wrap": 0, "arm_exptrack_robust": 0,
                      "arm_exptrack_noise": 3, "arm_trunk_roll": 0,
                      "arm_exptrack_horizon": 3, "arm_exptrack_noise10": 0,
                      "arm_exptrack_long20": 0, "arm_exptrack_staged": 3,
                      "arm_exptrack_quiet60": 0, "arm_abductors_rescaled": 0,
                      "arm_baseline_seed2": 0, "arm_abductors_rescaled_seed2": 0,
                      "arm_abductors_pelvis": 2, "arm_abductors_long": 0,
                      "arm_ankle_roll": 5, "arm_pelvis_target": 5,
                      "arm_hip_slant": 0, "arm_hip_slant_pelvis": 2,
                      "arm_hip_slant_forced": 5, "arm_hip_slant_forced2": 5,
                      "arm_glut_med_preload": 0, "arm_lumbar_list": 5,
                      "arm_liftoff_early": 5, "arm_lumbar_list2": 5,
                      "arm_lumbar_pelvis": 2, "arm_lumbar_list3": 5, "arm_lumbar_slant": 5,
                      "arm_lumbar_pelvis_long": 0, "arm_lumbar_pelvis_seed2": 2,
                      "arm_hip_slant_forced_seed2": 5, "arm_slant_lumbar": 5,
                      "arm_slant_lumbar_pelvis": 2, "arm_slant_lumbar2": 5,
                      "arm_double_support": 2, "arm_preswing_forced": 5,
                      "arm_preswing_knee": 0, "arm_landing_vasti": 0,
                      "arm_slant_lumbar_pelvis_seed2": 2, "arm_slant_lumbar_noise": 0,
                      "arm_double_support_seed2": 2, "arm_double_support_long": 0,
                      "arm_double_support_noise": 0, "arm_double_support_preswing": 5,
                      "arm_preswing_forced2": 4, "arm_double_support_knee": 0,
                      "arm_double_support_long20": 0, "arm_late_vasti_forced": 5,
                      "arm_late_vasti": 0, "arm_double_support_long20b": 0,
                      "arm_double_support_knee_noise": 0,
                      "arm_double_support_knee_long20": 0,
                      "arm_double_support_knee_long20b": 0,
                      "arm_knee_track": 2, "arm_knee_ankle_track": 2, "arm_knee_track_strong": 2,
                      "arm_activation_hyfydy": 2, "arm_activation_hyfydy_long": 0,
                      "arm_scone_hyfydy": 2, "arm_scone_opensim": 2, "arm_activation_mix": 12,
                      "arm_activation_mix2": 12, "arm_activation_mix3": 8, "arm_gate_limit": 3,
                      "arm_gate_limit_mix": 5, "arm_gate_limit_track": 2,
                      "arm_gate_limit_robust": 2, "arm_gate_limit_mix2": 5,
                      "arm_gate_limit_mix_robust": 2,
                      "arm_gate_limit_robust2": 1, "arm_gate_limit_robust3": 1,
                      "arm_robust_mix": 2, "arm_robust_mix2": 5, "arm_robust_mix_long": 1,
                      "arm_slack_speed": 9, "arm_slack_robust050": 2, "arm_robust_slack": 5,
                      "arm_slack_noise_ramp": 5, "arm_robust_slack_fine": 6,
                      "arm_slack_horizon": 4, "arm_fine_hold011": 1,
                      "arm_fine_hold012": 1, "arm_fine_hold011b": 1,
                      "arm_fine_hold012b": 1, "arm_fine_hold011c": 1,
                      "arm_fine_hold011d": 1, "arm_fine_hold012c": 1,
                      "arm_fine_step013": 1, "arm_fine_lumbar": 2,
                      "arm_knee_pelvis_track": 2, "arm_knee_track_all": 2,
                      "arm_knee_com_stance": 1, "arm_knee_com_forced": 5,
                      "arm_knee_com_fast": 4,
                      "arm_robust_mix_track": 2,
                      "arm_scone_hyfydy_long": 0,
                      "arm_scone_opensim_long": 0,
                      "robust_best": 2, "robust_best_knee": 2}
