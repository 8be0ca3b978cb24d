"""Convergence diagnostics of a `LockstepCMA` run: a seed's verdict and its summary record
(docs/optimiser.md, "Convergence diagnostics and verdicts")."""

from __future__ import annotations

from gaitopt.optimiser import GenerationLog, LockstepCMA, StopReason

__all__ = ["CONVERGED", "STALL", "verdict", "seed_diagnostics"]

CONVERGED = 0.1  # a seed whose median coordinate std shrank to this fraction of its start
STALL = 100  # generations without a new best that make a seed at its limit 'stalled'


def seed_diagnostics(opt: LockstepCMA, s: int) -> dict[str, object]:
    """Seed s of `opt` for summary.json: best, stop reason, verdict, generations,
    evaluations and the last generation's convergence diagnostics."""
    h = opt.history[s]
    last = h[-1] if h else None
    out: dict[str, object] = {"best": opt.best_f[s], "stop": opt.stop_reason[s].value,
                              "verdict": verdict(opt.stop_reason[s], last),
                              "generations": len(h), "evaluations": len(h) * opt.lam}
    if last is not None:
        out.update(sigma=last.sigma, axis_ratio=last.axis_ratio, std_ratio=last.std_ratio,
                   shrink=last.shrink, fell=last.fell, since_best=last.since_best)
    return out


def verdict(reason: StopReason, last: GenerationLog | None) -> str:
    """A seed's one word (docs/optimiser.md, "Verdicts"): 'converged' (pycma's own
    criteria stopped it, or its median coordinate std shrank to CONVERGED of its start:
    a distribution that collapsed), 'stalled'
    (the progress rule stopped it, or it reached its generation limit STALL or more
    generations after its last new best), 'budget' (the limit stopped it while it still
    improved), 'raced' (ranked out), 'running'.

    >>> log = GenerationLog(1, 50, 2.0, 3.0, 2.0, 0.1, 850, 0, 1.5, 0.01, 0.2, 3, 0.5)
    >>> verdict(StopReason.MAX_GENERATIONS, log), verdict(StopReason.NO_PROGRESS, log)
    ('budget', 'stalled')
    >>> import dataclasses
    >>> verdict(StopReason.MAX_GENERATIONS, dataclasses.replace(log, shrink=0.05))
    'converged'

    """
    if reason is StopReason.RACED:
        return "raced"
    if reason is StopReason.CMA or (last is not None and 0 <= last.shrink <= CONVERGED):
        return "converged"
    if reason is StopReason.NO_PROGRESS:
        return "stalled"
    if reason is StopReason.MAX_GENERATIONS:
        return "stalled" if last is not None and last.since_best >= STALL else "budget"
    return "running"
