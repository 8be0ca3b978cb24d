"""`gaitopt bench`: walking worlds, engine and controller time, baselines."""

import json
import os

import pytest

from gaitopt.errors import DataError
from gaitopt.tools.bench import run_bench
from tests.shared import ROOT

TICKS = os.sysconf("SC_CLK_TCK")  # per second


def test_bench_times_walking_worlds_and_compares_a_checkout(tmp_path):
    res = run_bench(worlds=[4], seconds=0.05, nthreads=[1, 2], baseline=str(ROOT))
    assert [(r["worlds"], r["nthread"], r["mode"]) for r in res["rows"]] == [
        (4, 1, "pool"), (4, 2, "groups"), (4, 2, "pool")]
    for r in res["rows"] + res["baseline"]:
        assert r["alive"] == 4  # the shipped gait's worlds walk, none fell
        assert r["engine_s"] > 0 and r["controller_s"] > 0
        assert r["total_s"] > r["engine_s"] + r["controller_s"]  # plus observation, recording
        # os.times() counts whole clock ticks: a 0.05 s run's CPU time is off by up to two
        assert r["cpu_s"] <= (r["nthread"] + 1) * r["total_s"] + 2 / TICKS  # + Python's thread
    assert "thread_speedup" in res["rows"][1] and "speedup_vs_baseline" in res["rows"][0]
    base = tmp_path / "base.json"
    base.write_text(json.dumps(res) + "\n")
    again = run_bench(worlds=[4], seconds=0.05, nthreads=[1], baseline=str(base),
                      muscles=("rigid", "compliant"))
    assert again["baseline"][0]["total_s"] == res["rows"][0]["total_s"]
    rigid, compliant = again["rows"]
    assert compliant["muscles"] == "compliant" and compliant["engine_s"] > 0
    assert "speedup_vs_baseline" in rigid and "speedup_vs_baseline" not in compliant


def test_bench_rejects_bad_baselines_before_measuring(tmp_path):
    with pytest.raises(DataError, match="baseline file not found"):
        run_bench(worlds=[1], baseline=str(tmp_path / "missing.json"))
    old = tmp_path / "old.json"
    old.write_text(json.dumps({"rows": [{"worlds": 1, "closed_loop_s_per_10s": 0.1}]}))
    with pytest.raises(DataError, match="not a `gaitopt bench --json` output"):
        run_bench(worlds=[1], baseline=str(old))
    with pytest.raises(DataError, match="not a gaitopt source checkout"):
        run_bench(worlds=[1], baseline=str(tmp_path))


def test_physics_table_measures_cost_and_deviation():
    from gaitopt.tools.bench_physics import physics_table
    res = physics_table(worlds=2, seconds=0.1, gait_duration=0.5,
                        settings={"shipped": {}, "5 ms": {"timestep": 0.005}})
    same, coarse = res["rows"]
    assert same["max_dev_shipped_deg"] == 0.0 and same["gait_fitness_change"] == 0.0
    assert coarse["max_dev_shipped_deg"] > 0.0 and coarse["max_dev_ref_deg"] > 0.0
    assert same["us_per_world_step_cpu"] > 0 and coarse["timestep"] == 0.005


def test_physics_rows_leave_out_the_default_models_own_cone():
    import mujoco

    from gaitopt.model import load_model
    from gaitopt.tools.bench_physics import SETTINGS, settings_for
    cone = load_model("h1922").mj.opt.cone
    assert cone == mujoco.mjtCone.mjCONE_ELLIPTIC  # so an "elliptic cone" row would be a copy
    assert "elliptic cone" in settings_for("rigid")
    assert "elliptic cone" not in settings_for("default")
    assert len(settings_for("default")) == len(SETTINGS) - 1


def test_bench_needs_a_checkout_not_the_package_folder(tmp_path):
    """The shipped scenario is found in the working directory (or the given root), never
    next to the installed package."""
    from gaitopt.tools.bench import SCENARIO, checkout
    assert checkout(ROOT) == ROOT
    with pytest.raises(DataError) as e:
        checkout(tmp_path)
    assert str(e.value) == (f"{tmp_path}: no {SCENARIO} here; run this in a gaitopt checkout "
                            "(it uses the shipped scenarios and results)")


def test_bench_measures_each_predictive_gait_on_its_own_controller():
    from gaitopt.tools.bench import measure
    rows = [measure(2, seconds=0.05, nthread=1, muscles=m)
            for m in ("predictive", "predictive_ds", "predictive_knee")]
    # each walks its own gait: every free parameter read from its best.par (93 and 93 + 13;
    # the knee gait's gate, limit and slack fibre add none)
    assert [(r["muscles"], r["parameters"], r["parameters_from_gait"], r["alive"])
            for r in rows] == [("predictive", 93, 93, 2), ("predictive_ds", 106, 106, 2),
                               ("predictive_knee", 106, 106, 2)]
