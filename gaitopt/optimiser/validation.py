"""The final choice of a noisy optimisation: its candidates re-scored on fresh draws.

Under noise the optimiser's best candidate is partly the luckiest one: with fixed draws it
is the one that fits those draws best, and with ``reseed: generation`` the best of the
generation whose draws were kindest. With ``objective.noise.validate: N`` a finished run
re-scores, for every seed, its best candidate and its CMA-ES mean (pycma's ``xfavorite``,
the centre of the final distribution, pycma's recommendation for noisy problems) on N
fixed draws that no generation met (`NoiseSpec.validation`), all in one batch, and keeps
the lowest aggregate (the scenario's ``aggregate``) as the run's best.par. summary.json
records every candidate's score; `simulate` with the ``reproduce`` settings of the summary
gives the chosen one's fitness.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from gaitopt.optimiser import LockstepCMA
from gaitopt.problem import Problem

__all__ = ["Choice", "choose", "validation_problem"]

CANDIDATES = ("best", "mean")  # per seed, in this order (the first wins a tie)


@dataclasses.dataclass(frozen=True, eq=False)
class Choice:
    """The chosen candidate and the scores of all."""

    seed: int
    candidate: str  # best | mean
    x: np.ndarray
    fitness: float  # its aggregate over the validation draws
    problem: Problem  # with the validation draws: problem.cost(x) gives `fitness`
    scores: list[dict]  # per candidate: seed, candidate, fitness, fell, end_time

    def summary(self) -> dict:
        noise = self.problem.scenario.objective.noise
        return {"draws": noise.draws, "seed": noise.seed,
                "simulations": len(self.scores) * noise.draws,
                "chosen": {"seed": self.seed, "candidate": self.candidate,
                           "fitness": self.fitness},
                "candidates": self.scores}


def validation_problem(problem: Problem) -> Problem:
    """``problem`` with its objective's ``validate`` fixed validation draws."""
    return problem.with_noise(problem.scenario.objective.noise.validation())


def choose(problem: Problem, opt: LockstepCMA) -> Choice:
    """Score every seed's best candidate and CMA-ES mean on the validation draws; the
    lowest wins."""
    labels = [(k, c) for k in opt.seeds for c in CANDIDATES]
    state = {k: opt.seed_state(k) for k in opt.seeds}
    X = np.array([state[k].best_x if c == "best" else state[k].mean for k, c in labels])
    vp = validation_problem(problem)
    cost, _, extras = vp.cost(X)
    scores = [{"seed": k, "candidate": c, "fitness": float(cost[i]),
               "fell": float(extras["fell"][i]), "end_time": float(extras["end_time"][i])}
              for i, (k, c) in enumerate(labels)]
    i = int(np.argmin(cost))
    return Choice(seed=labels[i][0], candidate=labels[i][1], x=X[i], fitness=float(cost[i]),
                  problem=vp, scores=scores)
