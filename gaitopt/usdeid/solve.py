"""Solvers for the USDEID NLP: IPOPT with exact derivatives (default, ``ipopt.py``), SciPy
SLSQP / trust-constr with finite-difference Jacobians that reuse the kinematic part for muscle
parameters, and CMA-ES (pycma) on a penalty.
"""

from __future__ import annotations

import dataclasses
import enum
import time
from collections.abc import Callable

import numpy as np
from scipy import optimize

from gaitopt.usdeid.ipopt import solve_ipopt
from gaitopt.usdeid.problem import Evaluation, IterLog, Problem, violation

__all__ = ["Stop", "SolveResult", "solve", "jacobian"]


class Stop(enum.Enum):
    """Why the solver stopped."""

    CONVERGED = "converged"
    ACCEPTABLE = "converged to acceptable level"
    MAX_ITER = "iteration limit"
    INFEASIBLE = "locally infeasible"
    FAILED = "solver failure"


@dataclasses.dataclass(frozen=True)
class SolveResult:
    """Solution vector, its evaluation, the stop reason and message, the iteration trace."""

    x: np.ndarray
    evaluation: Evaluation
    stop: Stop
    message: str
    iterations: int
    evaluations: int
    seconds: float
    trace: tuple
    kkt: dict = dataclasses.field(default_factory=dict)


def _vector(ev: Evaluation) -> np.ndarray:
    return np.concatenate([[ev.cost], ev.ineq, ev.eq])


def jacobian(problem: Problem, x: np.ndarray, *, step: float) -> tuple[np.ndarray, np.ndarray]:
    """Value (1 + M) and forward-difference Jacobian ((1 + M) x P) of [cost, ineq, eq].

    Muscle parameters do not move the skeleton, so their columns reuse the kinematics at x.
    """
    base = problem.evaluate(x)
    f0 = _vector(base)
    jac = np.empty((f0.size, x.size))
    for i in range(x.size):
        xi = x.copy()
        h = step * max(1.0, abs(x[i]))
        xi[i] += h
        kin = None if i < problem.n_kin else base.kin
        jac[:, i] = (_vector(problem.evaluate(xi, kin=kin)) - f0) / h
    return f0, jac


class _Cache:
    """Memoises value and Jacobian at the last x (SciPy asks for them separately)."""

    def __init__(self, problem: Problem, step: float) -> None:
        self.problem, self.step = problem, step
        self.x: np.ndarray | None = None
        self.xj: np.ndarray | None = None
        self.n_eval = 0
        n_i = problem.evaluate(problem.initial_guess()).ineq.size
        self.split = (1, 1 + n_i)

    def value(self, x: np.ndarray) -> np.ndarray:
        if self.x is None or not np.array_equal(x, self.x):
            self.x, self.v = x.copy(), _vector(self.problem.evaluate(x))
            self.n_eval += 1
        return self.v

    def jac(self, x: np.ndarray) -> np.ndarray:
        if self.xj is None or not np.array_equal(x, self.xj):
            self.xj = x.copy()
            self.v, self.j = jacobian(self.problem, x, step=self.step)
            self.x = x.copy()
            self.n_eval += x.size + 1
        return self.j


def solve(problem: Problem, x0: np.ndarray, *, log: Callable[[str], None],
          label: str = "") -> SolveResult:
    """Minimise the cost subject to the constraints from ``x0`` with the configured solver."""
    opt = problem.sc.optimizer
    t0 = time.perf_counter()
    trace: list[IterLog] = []
    kkt: dict = {}
    if opt.method == "ipopt":  # IPOPT has its own feasibility restoration phase
        x, name, msg, nit, nev, kkt = solve_ipopt(problem, x0, trace, log, label)
        stop = Stop[name]
    else:
        if opt.restore_iter and violation(problem.evaluate(x0)) > opt.restore_tol:
            x0 = restore(problem, x0, log=log, label=label)
        if opt.method == "cma":
            x, stop, msg, nit, nev = _solve_cma(problem, x0, trace, log, label)
        else:
            x, stop, msg, nit, nev = _solve_scipy(problem, x0, trace, log, label)
    ev = problem.evaluate(x)
    trace.append(IterLog(nit, ev.cost, violation(ev)))
    return SolveResult(x=x, evaluation=ev, stop=stop, message=msg, iterations=nit,
                       evaluations=nev, seconds=time.perf_counter() - t0, trace=tuple(trace),
                       kkt=kkt)


_SKELETAL = ("unilateral_mtp", "unilateral_heel", "friction", "rom", "clearance", "posture",
             "pitch", "heel_off", "speed", "swing_contact")


def _rows(problem: Problem, names: tuple | None) -> tuple[np.ndarray, np.ndarray]:
    ineq, eq = [], []
    for name, size, kind in problem.blocks:
        (ineq if kind == "ineq" else eq).append(np.full(size, names is None or name in names))
    return np.concatenate(ineq), np.concatenate(eq)


def restore(problem: Problem, x0: np.ndarray, *, log: Callable[[str], None],
            label: str = "") -> np.ndarray:
    """Feasibility restoration in two stages before the constrained solver.

    SLSQP fails from a grossly infeasible start ("inequality constraints incompatible"). So
    least squares on the violations ``min(ineq, 0)`` and ``eq`` (``scipy.optimize
    .least_squares``, trust-region reflective) is run first on the skeletal constraints over the
    kinematic parameters, then on all constraints over the muscle parameters.
    """
    opt = problem.sc.optimizer
    lo, hi = problem.bounds()
    x = np.clip(x0, lo, hi)
    base = problem.evaluate(x)
    for stage, cols, names in (("skeletal", slice(0, problem.n_kin), _SKELETAL),
                               ("muscular", slice(problem.n_kin, problem.n_params), None)):
        m_i, m_e = _rows(problem, names)
        kin = base.kin if stage == "muscular" else None

        def full(xc: np.ndarray, cols: slice = cols, x: np.ndarray = x) -> np.ndarray:
            xx = x.copy()
            xx[cols] = xc
            return xx

        def fun(xc: np.ndarray, m_i: np.ndarray = m_i, m_e: np.ndarray = m_e,
                kin: object = kin) -> np.ndarray:
            ev = problem.evaluate(full(xc), kin=kin)
            return np.concatenate([np.minimum(ev.ineq[m_i], 0.0), ev.eq[m_e]])

        res = optimize.least_squares(fun, x[cols], bounds=(lo[cols], hi[cols]), method="trf",
                                     max_nfev=opt.restore_iter, diff_step=opt.fd_step ** 0.5)
        x = full(res.x)
        base = problem.evaluate(x)
        log(f"{label} restoration ({stage}): {res.nfev} steps, cost {base.cost:.6g}, "
            f"max violation {violation(base):.3e}")
    return x


def _record(problem: Problem, x: np.ndarray, trace: list, log: Callable, label: str,
            every: int = 10) -> None:
    ev = problem.evaluate(x)
    it = len(trace) + 1
    trace.append(IterLog(it, ev.cost, violation(ev)))
    if it == 1 or it % every == 0:
        log(f"{label} iter {it:4d}  cost {ev.cost:.6g}  max violation {violation(ev):.3e}")


def _solve_scipy(problem: Problem, x0: np.ndarray, trace: list, log: Callable,
                 label: str) -> tuple:
    opt = problem.sc.optimizer
    cache = _Cache(problem, opt.fd_step)
    a, b = cache.split
    lo, hi = problem.bounds()
    bounds = optimize.Bounds(lo, hi)
    cons = [
        {"type": "ineq", "fun": lambda x: cache.value(x)[a:b], "jac": lambda x: cache.jac(x)[a:b]},
        {"type": "eq", "fun": lambda x: cache.value(x)[b:], "jac": lambda x: cache.jac(x)[b:]},
    ]
    fun, jac = (lambda x: cache.value(x)[0]), (lambda x: cache.jac(x)[0])
    if opt.method == "slsqp":
        res = optimize.minimize(
            fun, x0, jac=jac, method="SLSQP", bounds=bounds, constraints=cons,
            options={"maxiter": opt.max_iter, "ftol": opt.tol},
            callback=lambda xk: _record(problem, xk, trace, log, label))
        stop = Stop.CONVERGED if res.status == 0 else (
            Stop.MAX_ITER if res.status == 9 else Stop.FAILED)
        return res.x, stop, str(res.message), int(res.nit), cache.n_eval
    nl = [optimize.NonlinearConstraint(lambda x: cache.value(x)[a:b], 0.0, np.inf,
                                       jac=lambda x: cache.jac(x)[a:b]),
          optimize.NonlinearConstraint(lambda x: cache.value(x)[b:], 0.0, 0.0,
                                       jac=lambda x: cache.jac(x)[b:])]
    res = optimize.minimize(
        fun, x0, jac=jac, method="trust-constr", bounds=bounds, constraints=nl,
        hess=optimize.BFGS(), options={"maxiter": opt.max_iter, "gtol": opt.tol,
                                       "xtol": opt.tol * 1e-2},
        callback=lambda xk, state=None: _record(problem, xk, trace, log, label))
    stop = Stop.CONVERGED if res.status in (1, 2) else (
        Stop.MAX_ITER if res.status == 0 else Stop.FAILED)
    return res.x, stop, str(res.message), int(res.nit), cache.n_eval


def _solve_cma(problem: Problem, x0: np.ndarray, trace: list, log: Callable,
               label: str) -> tuple:
    import cma

    opt = problem.sc.optimizer
    lo, hi = problem.bounds()
    rng = np.random.default_rng(opt.seed)
    opts = {"bounds": [list(lo), list(hi)], "maxiter": opt.max_iter, "verbose": -9,
            "seed": opt.seed, "randn": lambda *shape: rng.standard_normal(shape),
            "tolfun": opt.tol}
    if opt.cma_popsize:
        opts["popsize"] = opt.cma_popsize
    es = cma.CMAEvolutionStrategy(list(x0), opt.cma_sigma, opts)

    def penalised(x: np.ndarray) -> float:
        ev = problem.evaluate(np.asarray(x))
        pen = np.sum(np.minimum(ev.ineq, 0.0) ** 2) + np.sum(ev.eq**2)
        value = ev.cost + opt.penalty * pen
        return float(value) if np.isfinite(value) else 1e30  # never tell NaN

    nev = 0
    while not es.stop():
        xs = es.ask()
        es.tell(xs, [penalised(np.asarray(x)) for x in xs])
        nev += len(xs)
        _record(problem, np.asarray(es.result.xbest), trace, log, label)
    stop = Stop.MAX_ITER if "maxiter" in es.stop() else Stop.CONVERGED
    return np.asarray(es.result.xbest), stop, str(dict(es.stop())), es.countiter, nev
