"""The report's convergence figure reads what an optimisation wrote for each seed."""

import numpy as np
import pytest

from gaitopt.controller.params import Param, ParamSpec
from gaitopt.optimiser import LockstepCMA, OptimizerConfig
from gaitopt.report.convergence import convergence_figure, seed_histories
from gaitopt.report.load import load_run
from gaitopt.runfolder.output import write_seed_files
from tests.walks import make_run


def _sphere(X):
    return (X ** 2).sum(axis=1), np.zeros(len(X), bool), {"fell": X[:, 0] > 0.5}


def test_seed_histories_are_the_optimisers_and_the_figure_is_drawn(tmp_path):
    folder = make_run(tmp_path / "run")
    opt = LockstepCMA(np.full(4, 1.0), np.full(4, 0.3), np.full(4, -5.0), np.full(4, 5.0),
                      config=OptimizerConfig(seeds=2, generations=8))
    opt.run(_sphere)
    spec = ParamSpec(tuple(Param(f"p{i}", 1.0, 0.3, -5.0, 5.0) for i in range(4)))
    write_seed_files(folder, opt, spec)
    hist = seed_histories(folder)
    assert sorted(hist) == [1, 2]
    for s in (1, 2):
        h = opt.history[s]
        np.testing.assert_array_equal(hist[s]["generation"], [g.generation for g in h])
        np.testing.assert_allclose(hist[s]["best_so_far"], [g.best_so_far for g in h], rtol=1e-9)
        np.testing.assert_allclose(hist[s]["axis_ratio"], [g.axis_ratio for g in h], rtol=1e-5)
        np.testing.assert_allclose(hist[s]["fell"], [g.fell for g in h], rtol=1e-3)
        assert hist[s]["shrink"][0] == pytest.approx(h[0].shrink, rel=1e-5)
    out = convergence_figure([load_run(folder)], tmp_path / "c.png")
    assert out == tmp_path / "c.png" and out.stat().st_size > 10_000
    assert convergence_figure([load_run(make_run(tmp_path / "bare"))], tmp_path / "n.png") is None
