"""Tests of gaitopt.sweep: enumeration, config errors, a tiny sweep locally and on Dask,
resume after interrupts, and the sweep report."""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest
import yaml

from gaitopt.cli import main
from gaitopt.errors import ScenarioError
from gaitopt.sweep import (
    enumerate_runs,
    load_sweep_config,
    plan_sweep,
    run_sweep,
    sweep_config_from_mapping,
)
from gaitopt.sweep.engine import MSG_CHANGED
from gaitopt.sweep.table import read_table

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"
TINY = {"scenario": "h1922.yaml", "criteria": ["MusAct"], "weights": [0.5],
        "single_criteria": True, "exptrack": False, "max_parallel_runs": 3,
        "set": {"optimizer.init_file": "init/H1922GaitRS2Hfd5.par", "optimizer.seeds": 2,
                "optimizer.generations": 2, "optimizer.popsize": 4,
                "simulation.duration": 0.3}}
TINY_IDS = ["CoT1", "MusAct1", "CoT1+MusAct0.5"]


def tiny_plan(**changes):
    cfg = sweep_config_from_mapping({**TINY, **changes}, where="tiny.yaml", base_dir=SCENARIOS)
    return plan_sweep(cfg)


def test_a_sweep_refuses_new_draws_every_generation_when_planned():
    with pytest.raises(ScenarioError, match=r"objective\.noise\.reseed: a sweep simulates"):
        tiny_plan(set={**TINY["set"], "objective.noise.motor": 0.01,
                       "objective.noise.reseed": "generation"})


def csv_text(folder: Path) -> str:
    return (folder / "sweep.csv").read_text()


# ---------------------------------------------------------------- enumeration and config
def test_default_sweep_has_the_studys_215_cot_based_runs():
    runs = enumerate_runs(load_sweep_config(SCENARIOS / "sweep_weights.yaml"))
    kinds = [r.kind for r in runs]
    assert (kinds.count("single"), kinds.count("combination"), kinds.count("tracking")) \
        == (4, 215, 1)
    assert len({r.run_id for r in runs}) == len(runs) == 220
    ids = [r.run_id for r in runs]
    assert ids[:5] == ["CoT1", "MusAct1", "HeadStab1", "FGImpact1", "CoT1+MusAct0.1"]
    assert ids[-2:] == ["CoT1+MusAct5+HeadStab5+FGImpact5", "ExpTrack1"]
    assert "CoT1+MusAct0.25+HeadStab5" in ids
    forms = {r.form for r in runs if r.kind == "combination"}
    assert len(forms) == 7 and all(f.startswith("CoT+") for f in forms)
    assert all(r.weights["CoT"] == 1.0 for r in runs if r.kind == "combination")
    assert len(enumerate_runs(load_sweep_config(None))) == 220  # built-in defaults


def test_custom_weight_set_and_criteria():
    cfg = sweep_config_from_mapping({"criteria": ["MusAct", "FGImpact"], "weights": [1, 5],
                                     "base_weight": 2, "exptrack": False},
                                    where="my.yaml", base_dir=SCENARIOS)
    runs = enumerate_runs(cfg)
    assert [r.run_id for r in runs] == [
        "CoT1", "MusAct1", "FGImpact1",
        "CoT2+MusAct1", "CoT2+MusAct5", "CoT2+FGImpact1", "CoT2+FGImpact5",
        "CoT2+MusAct1+FGImpact1", "CoT2+MusAct1+FGImpact5", "CoT2+MusAct5+FGImpact1",
        "CoT2+MusAct5+FGImpact5"]
    assert runs[-1].weights == {"CoT": 2.0, "MusAct": 5.0, "FGImpact": 5.0}
    only = sweep_config_from_mapping({"single_criteria": False, "exptrack": False,
                                      "criteria": ["HeadStab"], "weights": [0.1]},
                                     where="x", base_dir=SCENARIOS)
    assert [r.run_id for r in enumerate_runs(only)] == ["CoT1+HeadStab0.1"]


def test_the_study_config_grids_one_criterion_and_lists_the_larger_forms():
    runs = enumerate_runs(load_sweep_config(SCENARIOS / "sweep_study.yaml"))
    kinds = [r.kind for r in runs]
    assert (len(runs), kinds.count("single"), kinds.count("tracking")) == (28, 4, 1)
    ids = [r.run_id for r in runs]
    assert ids[4:9] == [f"CoT1+MusAct{w}" for w in ("0.1", "0.25", "1", "1.5", "5")]
    assert "CoT1+MusAct0.25+HeadStab5" not in ids  # beyond grid_up_to: only the listed ones
    optimum = runs[ids.index("CoT1+MusAct1.5+HeadStab1.5+FGImpact1")]
    assert optimum.form == "CoT+MusAct+HeadStab+FGImpact"
    assert optimum.weights == {"CoT": 1.0, "MusAct": 1.5, "HeadStab": 1.5, "FGImpact": 1.0}


def test_listed_weightings_take_the_criteria_order_and_skip_grid_repeats():
    cfg = sweep_config_from_mapping({"criteria": ["MusAct", "FGImpact"], "weights": [1],
                                     "grid_up_to": 1, "single_criteria": False,
                                     "exptrack": False,
                                     "weightings": [{"FGImpact": 2, "MusAct": 0.5},
                                                    {"MusAct": 1}]},
                                    where="my.yaml", base_dir=SCENARIOS)
    assert [r.run_id for r in enumerate_runs(cfg)] == [
        "CoT1+MusAct1", "CoT1+FGImpact1", "CoT1+MusAct0.5+FGImpact2"]
    close = sweep_config_from_mapping({"weights": [1.5], "weightings": [{"MusAct": 1.5000001}]},
                                      where="my.yaml", base_dir=SCENARIOS)
    with pytest.raises(ScenarioError, match="two weightings share the run id 'CoT1\\+MusAct1.5'"):
        enumerate_runs(close)


@pytest.mark.parametrize("mapping, message", [
    ({"weigths": [1]}, "my.yaml: weigths: unknown key (did you mean 'weights'?)"),
    ({"criteria": ["MusAkt"]}, "my.yaml: criteria[0]: unknown criterion 'MusAkt' "
                               "(did you mean 'MusAct'?)"),
    ({"weights": [1, -2]}, "my.yaml: weights[1]: expected a number > 0, got -2"),
    ({"weights": [1, 1]}, "my.yaml: weights: '1.0' is listed twice"),
    ({"max_parallel_runs": 0}, "my.yaml: max_parallel_runs: expected a positive integer, got 0"),
    ({"exptrack": "yes"}, "my.yaml: exptrack: expected true or false, got 'yes'"),
    ({"weightings": [{"MusAkt": 1}]}, "my.yaml: weightings[0]: unknown criterion 'MusAkt' "
                                      "(did you mean 'MusAct'?)"),
    ({"weightings": [{"MusAct": 0}]}, "my.yaml: weightings[0].MusAct: expected a finite "
                                      "number > 0, got 0"),
    ({"weightings": [{"MusAct": math.inf}]}, "my.yaml: weightings[0].MusAct: expected a "
                                             "finite number > 0, got inf"),
    ({"weightings": [{"CoT": 2, "MusAct": 1}]}, "my.yaml: weightings[0]: 'CoT' is the base "
                                                "criterion (added at base_weight); list only "
                                                "the added ones"),
    ({"criteria": ["MusAct"], "weightings": [{"HeadStab": 1}]},
     "my.yaml: weightings[0]: 'HeadStab' is not one of criteria ['MusAct']"),
])
def test_config_errors_name_file_and_key(mapping, message):
    with pytest.raises(ScenarioError) as e:
        sweep_config_from_mapping(mapping, where="my.yaml", base_dir=SCENARIOS)
    assert str(e.value) == message


def test_bad_override_in_set_is_a_scenario_error():
    with pytest.raises(ScenarioError, match="optimizer.seedz: unknown key"):
        tiny_plan(set={"optimizer.seedz": 2})


def test_dry_run_lists_runs_and_does_nothing_else(tmp_path, capsys):
    out = tmp_path / "sw"
    rc = main(["sweep", "weights", "--config", str(SCENARIOS / "sweep_weights.yaml"),
               "--out", str(out), "--dry-run", "--json"])
    assert rc == 0
    res = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert res["count"] == 220
    assert res["counts"] == {"single": 4, "combination": 215, "tracking": 1}
    assert res["runs"][5]["run_id"] == "CoT1+MusAct0.25"
    assert not out.exists()


def test_cli_user_errors_exit_2(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("weigths: [1]\n")
    assert main(["sweep", "weights", "--config", str(bad), "--dry-run"]) == 2
    assert f"{bad}: weigths: unknown key" in capsys.readouterr().err
    assert main(["sweep", "weights", "--dry-run", "--scheduler", "tcp://127.0.0.1:1"]) == 2


# ---------------------------------------------------------------- tiny sweep, end to end
@pytest.fixture(scope="module")
def tiny_sweep(tmp_path_factory):
    """The tiny sweep (3 runs) with all runs sharing one batch."""
    out = tmp_path_factory.mktemp("sweep") / "tiny"
    res = run_sweep(tiny_plan(), out_dir=out)
    return out, res


def test_tiny_sweep_table_and_folders(tiny_sweep):
    out, res = tiny_sweep
    rows = read_table(out)
    assert [r["run_id"] for r in rows] == TINY_IDS
    assert all(r["status"] == "done" for r in rows)
    assert {"kind", "form", "w_CoT", "w_MusAct", "fitness", "overall_r", "overall_rmse_sd",
            "kinematics_r", "grf_rmse_sd", "speed_m_s", "fell"} <= set(rows[0])
    assert rows[2]["form"] == "CoT+MusAct" and rows[2]["w_MusAct"] == "0.5"
    # each row carries its best seed's verdict: after 2 generations, stopped by the budget
    for r in rows:
        summary = json.loads((out / "runs" / r["run_id"] / "summary.json").read_text())
        assert r["verdict"] == summary["seeds"][str(summary["best_seed"])]["verdict"]
    assert [r["verdict"] for r in rows] == ["budget"] * 3
    assert "verdicts of the best seeds: " in (out / "sweep.md").read_text()
    sel = json.loads((out / "selection.json").read_text())
    assert set(sel["best_per_form"]) == {"CoT", "MusAct", "CoT+MusAct"}
    assert sel["best"]["run_id"] in TINY_IDS and sel["done"] == 3
    for run_id in TINY_IDS:
        folder = out / "runs" / run_id
        summary = json.loads((folder / "summary.json").read_text())
        assert summary["generations"] == 2 and summary["out_dir"] == str(folder)
        assert (folder / "evaluation.json").is_file()
        weights = yaml.safe_load((folder / "scenario.yaml").read_text())["objective"]["weights"]
        assert run_id.startswith("+".join(weights).split("+")[0])
    assert res["done"] == 3


def test_a_sweep_run_equals_gaitopt_run(tiny_sweep, tmp_path):
    """A run folder of the sweep is the same as `gaitopt run` with its overrides."""
    out, _ = tiny_sweep
    folder = out / "runs" / "CoT1+MusAct0.5"
    sets = [a for o in (folder / "overrides.txt").read_text().split() for a in ("--set", o)]
    from gaitopt.runfolder.run import run_scenario
    summary = run_scenario(SCENARIOS / "h1922.yaml", overrides=sets[1::2],
                           out_dir=tmp_path / "alone", log=lambda m: None)
    assert summary["fitness"] == json.loads((folder / "summary.json").read_text())["fitness"]


def test_runs_alone_give_the_same_table(tiny_sweep, tmp_path):
    out, _ = tiny_sweep
    run_sweep(tiny_plan(max_parallel_runs=1), out_dir=tmp_path / "alone")
    assert csv_text(tmp_path / "alone") == csv_text(out)


class _StopAt:
    """A log that interrupts the sweep at the n-th line starting with ``prefix``."""

    def __init__(self, prefix: str, n: int = 1, *, numba: bool = False) -> None:
        self.prefix, self.n, self.numba = prefix, n, numba

    def __call__(self, line: str) -> None:
        if line.startswith(self.prefix):
            self.n -= 1
            if self.n == 0 and self.numba:  # a Ctrl-C as numba reports it
                raise SystemError("returned a result with an exception set"
                                  ) from KeyboardInterrupt()
            if self.n == 0:
                raise KeyboardInterrupt


def test_resume_after_interrupts_gives_the_same_table(tiny_sweep, tmp_path):
    out, _ = tiny_sweep
    sw = tmp_path / "sw"
    plan = tiny_plan(max_parallel_runs=2)
    with pytest.raises(KeyboardInterrupt):  # mid-run: after generation 1 of runs 1 and 2
        run_sweep(plan, out_dir=sw, log=_StopAt("batch:"))
    rows = read_table(sw)
    assert [r["status"] for r in rows] == ["interrupted", "interrupted", "pending"]
    assert rows[0]["generations"] == "1"
    mid = tmp_path / "mid"  # a copy to resume with `gaitopt run --resume`
    shutil.copytree(sw / "runs" / "CoT1", mid)
    with pytest.raises(KeyboardInterrupt):  # after the first run finished
        run_sweep(plan, out_dir=sw, log=_StopAt("CoT1: finished", numba=True))
    assert [r["status"] for r in read_table(sw)] == ["done", "interrupted", "pending"]
    res = run_sweep(plan, out_dir=sw)
    assert res["done"] == 3
    assert csv_text(sw) == csv_text(out)
    assert main(["run", "--resume", str(mid), "--quiet"]) == 0
    fit = json.loads((mid / "summary.json").read_text())["fitness"]
    assert fit == json.loads((out / "runs" / "CoT1" / "summary.json").read_text())["fitness"]


def test_changed_settings_are_refused(tiny_sweep, tmp_path):
    out, _ = tiny_sweep
    sw = tmp_path / "sw"
    shutil.copytree(out, sw)
    plan = tiny_plan(set={**TINY["set"], "simulation.duration": 0.4})
    with pytest.raises(ScenarioError) as e:
        run_sweep(plan, out_dir=sw)
    assert str(e.value) == MSG_CHANGED.format(folder=sw / "runs" / "CoT1", run_id="CoT1")


@pytest.fixture(scope="module")
def cluster_address():
    from gaitopt.sweep.distributed import local_cluster
    with local_cluster() as address:
        yield address


def test_tiny_sweep_on_a_dask_local_cluster(tiny_sweep, cluster_address, tmp_path):
    out, _ = tiny_sweep
    assert cluster_address.startswith("tcp://127.0.0.1:")
    plan = tiny_plan(max_parallel_runs=2)  # two tasks: 2 runs, then 1
    res = run_sweep(plan, out_dir=tmp_path / "dask", executor="dask", scheduler=cluster_address)
    assert res["done"] == 3
    assert csv_text(tmp_path / "dask") == csv_text(out)
    summary = json.loads((tmp_path / "dask" / "runs" / "CoT1" / "summary.json").read_text())
    assert summary["out_dir"] == str(tmp_path / "dask" / "runs" / "CoT1")
    a = np.load(tmp_path / "dask" / "runs" / "MusAct1" / "trajectory.npz")["qpos"]
    b = np.load(out / "runs" / "MusAct1" / "trajectory.npz")["qpos"]
    np.testing.assert_array_equal(a, b)


def test_seed_groups_of_one_run_on_dask_equal_the_lockstep_run(cluster_address, tmp_path):
    from gaitopt.runfolder.run import run_scenario
    from gaitopt.sweep.seeds import run_seed_groups
    ov = [f"{k}={v}" for k, v in TINY["set"].items() if k != "optimizer.seeds"]
    ov += ["optimizer.seeds=3", "objective.weights={CoT: 1}"]
    scn = SCENARIOS / "h1922.yaml"
    alone = run_scenario(scn, overrides=ov, out_dir=tmp_path / "alone", log=lambda m: None)
    split = run_seed_groups(scn, overrides=ov, out_dir=tmp_path / "split", group_size=2,
                            address=cluster_address)
    for k in ("fitness", "best_seed", "seeds", "generations", "evaluations", "terms"):
        assert split[k] == alone[k]
    for seed in ("001", "002", "003"):
        h = Path("seeds", seed, "history.csv")
        assert (tmp_path / "split" / h).read_text() == (tmp_path / "alone" / h).read_text()
    assert main(["run", "--resume", str(tmp_path / "split"), "--generations", "3",
                 "--quiet"]) == 0


# ---------------------------------------------------------------- report
def test_report_of_a_weight_sweep_draws_the_studys_figures(tmp_path):
    from gaitopt.report import report
    from tests.walks import make_run
    sw = tmp_path / "sw"
    ids = {"CoT1": ("single", "CoT", 0.0), "MusAct1": ("single", "MusAct", 0.2),
           "CoT1+MusAct1": ("combination", "CoT+MusAct", 0.1),
           "ExpTrack1": ("tracking", "ExpTrack", 0.05)}
    for run_id, (_, _, err) in ids.items():
        make_run(sw / "runs" / run_id, knee_error=err, model=False)
    (sw / "sweep.csv").write_text("run_id,kind,form\n" + "".join(
        f"{k},{v[0]},{v[1]}\n" for k, v in ids.items()))
    pick = {"run_id": "CoT1+MusAct1"}
    (sw / "selection.json").write_text(json.dumps({
        "best_per_form": {"CoT": {"run_id": "CoT1"}, "MusAct": {"run_id": "MusAct1"},
                          "CoT+MusAct": pick}, "best": pick,
        "exptrack": {"run_id": "ExpTrack1"}}))
    res = report([sw], out_dir=tmp_path / "rep", log=lambda s: None, video=False)
    names = {Path(f).name for f in res["files"]}
    for part in ("single_overall", "single_r", "single_rmse_sd", "forms_overall", "forms_r",
                 "forms_rmse_sd", "best_vs_exptrack_kinematics", "best_vs_exptrack_overall"):
        assert f"sweep_sw_{part}.png" in names
    assert "Fig. 1" in (tmp_path / "rep" / "index.md").read_text()


def test_report_of_the_tiny_sweep_notes_unscored_runs(tiny_sweep, tmp_path):
    from gaitopt.report import report
    out, _ = tiny_sweep
    res = report([out], out_dir=tmp_path / "rep", log=lambda s: None, video=False)
    assert any("single criteria: no scored run" in n for n in res["notes"])


def test_a_cached_evaluation_is_used_only_for_the_same_rules(tmp_path):
    from gaitopt.evaluation import EvaluationConfig
    from gaitopt.runfolder import EVALUATOR, RunFolder
    run = tmp_path / "CoT1"
    run.mkdir()
    src = Path(__file__).resolve().parents[1] / "results" / "sweep_subset" / "runs" / "CoT1"
    for f in ("trajectory.npz", "evaluation.json"):
        shutil.copy(src / f, run / f)
    config = EvaluationConfig(skip_cycles=1, average_cycles=1)
    fresh = RunFolder(run).evaluation(config)
    assert fresh["evaluator"] == EVALUATOR
    cache = json.loads((run / "evaluation.json").read_text())
    cache["overall"]["r"] = 99.0  # a marker: kept only while the cache is valid
    (run / "evaluation.json").write_text(json.dumps(cache))
    assert RunFolder(run).evaluation(config)["overall"]["r"] == 99.0
    for stale in ({**cache, "evaluator": EVALUATOR - 1},
                  {**cache, "config": {**cache["config"], "min_swing_s": 0.0}}):
        (run / "evaluation.json").write_text(json.dumps(stale))
        assert RunFolder(run).evaluation(config)["overall"]["r"] == fresh["overall"]["r"]


def test_shipped_sweep_caches_are_current():
    """A stale shipped evaluation.json would be rewritten by the first report that loads it."""
    from gaitopt.report.load import _config  # the settings `load_run` checks it against
    from gaitopt.runfolder import RunFolder
    runs = sorted((Path(__file__).resolve().parents[1] / "results" / "sweep_subset" /
                   "runs").iterdir())
    assert len(runs) == 12
    for run in runs:
        assert RunFolder(run).cached_evaluation(_config(run, None)) is not None, run.name
