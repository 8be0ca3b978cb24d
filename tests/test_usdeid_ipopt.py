"""IPOPT path: CasADi dynamics against MuJoCo, the symbolic NLP against the numpy one, exact
derivatives against finite differences, convergence on a tiny problem, solver-name errors."""

from pathlib import Path

import casadi as ca
import mujoco
import numpy as np
import pytest

from gaitopt import cli
from gaitopt.errors import ScenarioError
from gaitopt.usdeid.model import load_model
from gaitopt.usdeid.nlp import build_nlp, parameters
from gaitopt.usdeid.problem import Problem
from gaitopt.usdeid.run import run
from gaitopt.usdeid.scenario import load_scenario
from gaitopt.usdeid.symbolic import inverse_dynamics_function

TINY = Path(__file__).resolve().parent / "data" / "usdeid_tiny.yaml"
IPOPT = ["optimizer.method=ipopt", "optimizer.max_iter=300", "optimizer.fallback=none"]


@pytest.fixture(scope="module")
def pm():
    return load_model()


@pytest.fixture(scope="module")
def tiny_problem(pm):
    sc, _ = load_scenario(TINY, overrides=IPOPT)
    p = Problem(pm, sc, speed=1.55)
    return p, build_nlp(p)


def test_casadi_inverse_dynamics_equals_mj_inverse(pm):
    rng = np.random.default_rng(11)
    f = inverse_dynamics_function(pm)
    d = mujoco.MjData(pm.model)
    for _ in range(5):
        q, v, a = rng.normal(size=9), 3 * rng.normal(size=9), 30 * rng.normal(size=9)
        d.qpos[:], d.qvel[:], d.qacc[:] = q, v, a
        mujoco.mj_inverse(pm.model, d)
        ours = f(q, v, a).full().ravel()
        assert np.allclose(ours, d.qfrc_inverse, rtol=1e-10, atol=1e-8)
    assert np.abs(d.qfrc_inverse).max() > 100.0  # a real dynamic load, not a static one


def test_symbolic_nlp_equals_numpy_evaluation(tiny_problem):
    p, nlp = tiny_problem
    f = ca.Function("f", [nlp.x, nlp.p], [nlp.cost, nlp.g])
    rng = np.random.default_rng(5)
    x0 = p.initial_guess()
    for x in (x0, x0 + 0.01 * rng.normal(size=x0.size)):
        ev = p.evaluate(x)
        cost, g = f(x, parameters(p))
        ref = np.concatenate([ev.ineq, ev.eq])
        assert nlp.blocks == tuple(p.blocks)
        assert np.isclose(float(cost), ev.cost, rtol=1e-9)
        assert np.allclose(g.full().ravel(), ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())


def test_exact_jacobian_matches_central_differences(tiny_problem):
    p, nlp = tiny_problem
    jac = ca.Function("j", [nlp.x, nlp.p], [ca.jacobian(ca.vertcat(nlp.cost, nlp.g), nlp.x)])
    rng = np.random.default_rng(9)
    x = p.initial_guess() + 0.01 * rng.normal(size=p.n_params)
    j = jac(x, parameters(p)).full()

    def vec(xx):
        ev = p.evaluate(xx)
        return np.concatenate([[ev.cost], ev.ineq, ev.eq])

    for _ in range(3):  # directional derivatives: J d against (F(x + h d) - F(x - h d)) / 2h
        d = rng.normal(size=p.n_params)
        h = 1e-6
        fd = (vec(x + h * d) - vec(x - h * d)) / (2 * h)
        scale = np.abs(fd) + np.abs(vec(x)) * 1e-6 + 1.0
        assert np.max(np.abs(j @ d - fd) / scale) < 1e-4


def test_iteration_limit_is_a_reported_result(tmp_path):
    over = ["optimizer.method=ipopt", "optimizer.max_iter=3", "optimizer.fallback=none",
            "optimizer.feasibility_phase=false", "timing.nodes=8", "timing.intervals=7",
            "fourier.harmonics=2"]
    summary = run(TINY, overrides=over, out_dir=tmp_path / "run", log=lambda m: None)
    row = summary["speeds"][0]
    assert row["stop"] == "iteration limit" and row["iterations"] == 3
    assert row["message"] == "Maximum Number of Iterations Exceeded"


def test_unknown_solver_names_the_valid_ones(tmp_path, capsys):
    msg = (f"{TINY}: optimizer.method: unknown value 'ipopd' (did you mean 'ipopt'?); "
           "valid: ipopt, slsqp, trust-constr, cma")
    with pytest.raises(ScenarioError) as e:
        load_scenario(TINY, overrides=["optimizer.method=ipopd"])
    assert str(e.value) == msg
    rc = cli.main(["run", str(TINY), "--set", "optimizer.method=ipopd",
                   "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip().splitlines()
    assert rc == 2 and err == [f"gaitopt: {msg}"]


def test_missing_ipopt_is_a_one_line_error_when_a_run_starts(monkeypatch, tmp_path):
    """The scenario loads without probing the solver; the run says it is missing."""
    import gaitopt.usdeid.run as usdeid_run
    monkeypatch.setattr(usdeid_run, "installed", lambda: False)
    load_scenario(TINY, overrides=["optimizer.method=ipopt"])  # the schema does not probe
    with pytest.raises(ScenarioError) as e:
        usdeid_run.run(TINY, overrides=["optimizer.method=ipopt"], out_dir=tmp_path / "o",
                       log=lambda m: None)
    assert str(e.value) == (
        f"{TINY}: optimizer.method: solver 'ipopt' is not installed (needs casadi with its "
        "IPOPT plugin: pip install casadi); valid: ipopt, slsqp, trust-constr, cma")
    assert not (tmp_path / "o").exists()  # nothing written
