"""IPOPT (through CasADi) on the USDEID NLP, with exact first and second derivatives.

The solver ends on its own convergence test. Its return status is mapped to ``Stop`` as IPOPT
words it ("Optimal Solution Found", "Solved To Acceptable Level", ...); a run that does not
converge is a result with that stop reason, never an exception. The final dual infeasibility
(``inf_du``, IPOPT's KKT stationarity error of its scaled problem), the primal infeasibility
(``inf_pr``) and the barrier parameter are kept for the summary.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from gaitopt.usdeid.problem import Problem

__all__ = ["installed", "solve_ipopt", "STATUS"]

# IPOPT return status -> (Stop name, IPOPT's own wording)
STATUS = {
    "Solve_Succeeded": ("CONVERGED", "Optimal Solution Found"),
    "Solved_To_Acceptable_Level": ("ACCEPTABLE", "Solved To Acceptable Level"),
    "Maximum_Iterations_Exceeded": ("MAX_ITER", "Maximum Number of Iterations Exceeded"),
    "Infeasible_Problem_Detected": ("INFEASIBLE", "Converged to a point of local infeasibility"),
}


def installed() -> bool:
    """True when CasADi imports and ships the IPOPT plugin."""
    try:
        import casadi
    except ImportError:
        return False
    return bool(casadi.has_nlpsol("ipopt"))


def _options(opt) -> dict:
    return {"print_time": False,
            "ipopt": {"max_iter": opt.max_iter, "tol": opt.tol, "print_level": 0, "sb": "yes",
                      "acceptable_tol": opt.acceptable_tol, "acceptable_iter": 15,
                      "linear_solver": "mumps", "hessian_approximation": opt.hessian}}


_SOLVERS: dict = {}  # structure key -> (SymbolicNLP, IPOPT instance); building one takes seconds


def _solver(problem: Problem) -> tuple:
    """The NLP and its IPOPT instance, shared by every speed and phase of one scenario."""
    import casadi as ca

    from gaitopt.usdeid.nlp import build_nlp

    key = (dataclasses.replace(problem.sc, speeds=()), problem.pm.model.nq,
           tuple(problem.pm.fmax))
    if key not in _SOLVERS:
        nlp = build_nlp(problem)
        solver = ca.nlpsol("usdeid", "ipopt", {"x": nlp.x, "p": nlp.p, "f": nlp.cost,
                                               "g": nlp.g}, _options(problem.sc.optimizer))
        if len(_SOLVERS) >= 4:
            _SOLVERS.pop(next(iter(_SOLVERS)))
        _SOLVERS[key] = (nlp, solver)
    return _SOLVERS[key]


def _run(problem: Problem, weight: float,
         x0: np.ndarray) -> tuple[np.ndarray, dict]:
    from gaitopt.usdeid.nlp import parameters

    nlp, solver = _solver(problem)
    lbx, ubx = problem.bounds()
    sol = solver(x0=x0, p=parameters(problem, weight=weight), lbx=lbx, ubx=ubx, lbg=nlp.lbg,
                 ubg=nlp.ubg)
    return sol["x"].full().ravel(), dict(solver.stats())


def solve_ipopt(problem: Problem, x0: np.ndarray, trace: list,
                log: Callable[[str], None], label: str) -> tuple:
    """Solve ``problem`` from ``x0`` in two IPOPT phases of up to ``max_iter`` iterations each.

    Phase 1 (only when ``x0`` violates the constraints by more than
    ``optimizer.feasibility_tol``) has a zero cost: IPOPT looks for a feasible point. Phase 2
    minimises the cost from there. Reason: IPOPT fixes its objective scaling from the gradient at
    the start point; from Winter's start the activations reach 1e3 and the cost 1e8, the scaled
    objective becomes negligible and IPOPT stops "optimal" at a poor point.

    Returns:
        (x, stop name, message, iterations, objective evaluations, info) with ``info`` the final
        IPOPT measures of phase 2 (``inf_du``, ``inf_pr``, ``mu``) and the phase-1 outcome.
    """
    from gaitopt.usdeid.problem import IterLog, violation

    opt = problem.sc.optimizer
    info: dict = {"phase1_status": "skipped", "phase1_iterations": 0}
    nit, nev = 0, 0
    if opt.feasibility_phase and violation(problem.evaluate(x0)) > opt.feasibility_tol:
        x0, st = _run(problem, 0.0, x0)
        nit, nev = int(st["iter_count"]), int(st.get("n_call_nlp_g", 0))
        info.update(phase1_status=st["return_status"], phase1_iterations=nit)
        log(f"{label} phase 1 (feasibility): {st['return_status']} after {nit} iterations")
    x, stats = _run(problem, 1.0, x0)
    its = stats["iterations"]
    for k, (obj, inf_pr) in enumerate(zip(its["obj"], its["inf_pr"], strict=True)):
        trace.append(IterLog(nit + k, float(obj), float(inf_pr)))
        if k % 25 == 0:
            log(f"{label} iter {nit + k:4d}  cost {obj:.6g}  inf_pr {inf_pr:.3e}  "
                f"inf_du {its['inf_du'][k]:.3e}")
    status = stats["return_status"]
    stop, message = STATUS.get(status, ("FAILED", status.replace("_", " ")))
    info.update(return_status=status, inf_du=float(its["inf_du"][-1]),
                inf_pr=float(its["inf_pr"][-1]), mu=float(its["mu"][-1]),
                n_variables=int(x.size), n_constraints=len(_solver(problem)[0].lbg))
    nev += int(stats.get("n_call_nlp_f", 0))
    return x, stop, message, nit + int(stats["iter_count"]), nev, info
