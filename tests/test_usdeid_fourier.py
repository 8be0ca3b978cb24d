"""Fourier parameterisation: derivatives, fitting, squared forces."""

import numpy as np

from gaitopt.usdeid.fourier import make_basis, squared_force


def test_derivatives_match_finite_differences():
    rng = np.random.default_rng(0)
    coef = rng.normal(size=(3, 9))
    t_ssp, h = 0.5, 1e-5
    s = np.linspace(0.1, 0.9, 7)
    _, dg, ddg = make_basis(s, harmonics=4).evaluate(coef, duration=t_ssp)
    gp, dgp, _ = make_basis(s + h / t_ssp, harmonics=4).evaluate(coef, duration=t_ssp)
    gm, dgm, _ = make_basis(s - h / t_ssp, harmonics=4).evaluate(coef, duration=t_ssp)
    assert np.allclose((gp - gm) / (2 * h), dg, rtol=1e-6, atol=1e-6 * np.abs(dg).max())
    assert np.allclose((dgp - dgm) / (2 * h), ddg, rtol=1e-6, atol=1e-6 * np.abs(ddg).max())


def test_time_scaling_keeps_path_and_scales_derivatives():
    coef = np.array([[0.1, 0.3, -0.2, 0.05, 0.1]])
    b = make_basis(np.linspace(0, 1, 24), harmonics=2)
    g1, d1, dd1 = b.evaluate(coef, duration=0.552)
    g2, d2, dd2 = b.evaluate(coef, duration=0.552 * 1.55 / 4.07)
    k = 4.07 / 1.55
    assert np.allclose(g1, g2) and np.allclose(d2, k * d1) and np.allclose(dd2, k**2 * dd1)


def test_half_range_window_does_not_force_equal_ends_and_fit_reproduces():
    s = np.linspace(0, 1, 24)
    b = make_basis(s, harmonics=5, window=2.0)
    ramp = np.column_stack([np.sin(s), s**2 - 0.3])
    fitted = b.b0 @ b.fit(ramp).T
    assert np.max(np.abs(fitted - ramp)) < 1e-3


def test_squared_force_is_nonnegative_with_consistent_rate():
    rng = np.random.default_rng(1)
    coef = rng.normal(size=(4, 7))
    fmax = np.array([1000.0, 2000.0, 500.0, 3000.0])
    s, h, t = np.linspace(0, 1, 30), 1e-6, 0.3
    f, df = squared_force(make_basis(s, harmonics=3), coef, fmax, duration=t)
    fp, _ = squared_force(make_basis(s + h / t, harmonics=3), coef, fmax, duration=t)
    fm, _ = squared_force(make_basis(s - h / t, harmonics=3), coef, fmax, duration=t)
    assert f.min() >= 0.0
    assert np.allclose((fp - fm) / (2 * h), df, rtol=1e-6, atol=1e-6 * np.abs(df).max())
