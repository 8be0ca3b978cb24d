"""A small USDEID optimisation (12 nodes, 2 harmonics) that converges in CI time, end to end."""

import json
from pathlib import Path

import numpy as np
import pytest

from gaitopt.methods import METHODS, result_method
from gaitopt.usdeid.model import load_model
from gaitopt.usdeid.problem import Problem, violation
from gaitopt.usdeid.report import report
from gaitopt.usdeid.run import run
from gaitopt.usdeid.scenario import load_scenario
from gaitopt.usdeid.solve import jacobian

TINY = Path(__file__).resolve().parent / "data" / "usdeid_tiny.yaml"
# IPOPT (the default solver) on 10 nodes and 3 harmonics, the same SSP duration as TINY
SMALL_IPOPT = ["optimizer.method=ipopt", "optimizer.max_iter=300", "optimizer.fallback=none",
               "timing.nodes=10", "timing.intervals=9", "timing.reference_interval=0.0614",
               "fourier.harmonics=3"]


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("usdeid") / "run"
    lines: list[str] = []
    summary = run(TINY, overrides=SMALL_IPOPT, out_dir=out, log=lines.append)
    return summary, lines, out


def test_small_optimisation_converges_to_a_feasible_gait(tiny_run):
    summary, lines, out = tiny_run
    row = summary["speeds"][0]
    # IPOPT ends on its own convergence test
    assert row["stop"] == "converged" and row["message"] == "Optimal Solution Found"
    assert row["kkt"]["inf_du"] < 1e-6 and row["kkt"]["return_status"] == "Solve_Succeeded"
    assert row["kkt"]["phase1_status"] == "Solve_Succeeded"
    assert any("phase 1 (feasibility)" in s for s in lines)
    assert row["max_violation"] < 1e-6 and row["feasible"]
    assert row["route"] == ["cold"]
    # time scaling: the speed sets T only; the hip travel follows from the end postures
    assert 0.3 < row["mean_speed_m_s"] * row["ssp_duration_s"] < 0.7
    assert row["mse_definition"] == "range" and row["mse_alt"]["definition"] == "relative"
    assert row["grf_vertical_max_bw"] > 0.5
    trace = np.load(out / summary["files"][0])["trace"]
    assert trace[-1, 1] < trace[0, 1]  # the cost went down
    assert any("max violation" in s for s in lines)
    sc = json.loads((out / "summary.json").read_text())
    assert sc["method"] == "usdeid" and sc["out_dir"] == str(out)
    assert (out / "scenario.yaml").is_file() and result_method(out) is METHODS["usdeid"]


def test_report_writes_figures_and_tables(tiny_run, tmp_path):
    _, _, out = tiny_run
    rep = report(out, out_dir=tmp_path / "rep")
    names = {Path(f).name for f in rep["files"]}
    assert {"joint_angles.png", "grf.png", "joint_torques.png", "activations.png",
            "vertical_positions.png", "trends.png", "index.md", "metrics.csv"} <= names
    assert rep["headline"]["speed"] == 1.55
    assert "joint_angles.png" in (tmp_path / "rep" / "index.md").read_text()


def test_speed_rule_hip_mean_adds_the_speed_equality():
    sc, _ = load_scenario(TINY, overrides=["timing.speed_rule=hip_mean"])
    p = Problem(load_model(), sc, speed=1.55)
    p.evaluate(p.initial_guess())
    assert "speed" in [b[0] for b in p.blocks]
    sc, _ = load_scenario(TINY, overrides=["timing.ssp_fraction=0.5"])
    p2 = Problem(load_model(), sc, speed=3.10)
    p2.evaluate(p2.initial_guess())
    assert "speed" not in [b[0] for b in p2.blocks]  # default rule: time scaling only
    assert abs(p2.duration - 0.5 * 11 * 0.0502 * 1.55 / 3.10) < 1e-12


def test_muscle_columns_of_the_jacobian_match_full_evaluation():
    sc, _ = load_scenario(TINY)
    p = Problem(load_model(), sc, speed=1.55)
    x = p.initial_guess()
    _, jac = jacobian(p, x, step=1e-6)
    i = p.n_kin + 3  # a muscle parameter: kinematics reused inside jacobian()
    xi = x.copy()
    xi[i] += 1e-6
    ev0, ev1 = p.evaluate(x), p.evaluate(xi)
    full = (np.concatenate([[ev1.cost], ev1.ineq, ev1.eq])
            - np.concatenate([[ev0.cost], ev0.ineq, ev0.eq])) / 1e-6
    assert np.allclose(jac[:, i], full)
    assert violation(ev0) > 0.0  # the Winter start is not feasible; the solver must work


def test_slsqp_stays_available_and_reports_its_own_stop(tmp_path):
    over = ["optimizer.method=slsqp", "optimizer.max_iter=2", "optimizer.restore_iter=0",
            "optimizer.fallback=none", "timing.nodes=8", "timing.intervals=7",
            "fourier.harmonics=2"]
    row = run(TINY, overrides=over, out_dir=tmp_path / "run", log=lambda m: None)["speeds"][0]
    assert row["stop"] == "iteration limit" and row["message"] == "Iteration limit reached"
    assert row["kkt"] == {}  # KKT measures come from IPOPT only
