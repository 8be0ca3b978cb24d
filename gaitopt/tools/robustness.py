"""How robust is a gait: one parameter vector simulated under fresh noise, all draws in one batch.

`check` answers the questions of a robust gait (issue 12): does it keep walking well
beyond its horizon (no noise, a long duration), does it survive motor noise (N draws of
proportional motor noise, with seeds the optimisation never saw), how sensitive is it
to its own parameters (N draws of a relative perturbation of every parameter), and does
its long walk survive half the integration timestep (a walk that needs the engine's
discretisation error is not a property of the model). A draw "walks" when it neither falls
nor diverges before the end of the simulation.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from gaitopt.controller.noise import NoiseSpec
from gaitopt.problem import Problem

__all__ = ["CHECKS", "CHECK_SEED", "RobustnessResult", "check", "check_problem",
           "engine_timestep", "standard_checks", "survival"]

CHECK_SEED = 1_000_003  # noise seed of the check: unlike any optimisation's default (0)
CHECKS = ("long", "half_timestep", "motor_noise", "param_noise")  # of `standard_checks`


@dataclasses.dataclass(frozen=True)
class RobustnessResult:
    """The draws of one check, each (N,)."""

    duration: float
    motor_noise: float
    param_noise: float
    seed: int
    timestep: float  # the engine's [s]
    end_time: np.ndarray
    walked: np.ndarray
    speed: np.ndarray
    fitness: np.ndarray

    def summary(self) -> dict:
        n, k = len(self.walked), int(self.walked.sum())
        return {"draws": n, "walked": k, "duration": self.duration,
                "motor_noise": self.motor_noise, "param_noise": self.param_noise,
                "seed": self.seed, "timestep": self.timestep, "end_time": self.end_time.tolist(),
                "median_end_time": float(np.median(self.end_time)),
                "speed": self.speed.tolist(), "fitness": self.fitness.tolist()}


def engine_timestep(problem: Problem) -> float:
    """The integration timestep [s] the problem's simulations use."""
    return float(problem.scenario.simulation.engine_model(problem.model.mj).opt.timestep)


def survival(result: RobustnessResult, n: int = 201) -> tuple[np.ndarray, np.ndarray]:
    """(times (n,), fraction of the draws still walking at each): a step curve from 1 at 0 s
    to ``walked / draws`` at the end of the check.

    >>> r = RobustnessResult(duration=4.0, motor_noise=0.01, param_noise=0.0, seed=1,
    ...     timestep=0.0025, end_time=np.array([1.0, 3.0, 4.0, 4.0]),
    ...     walked=np.array([False, False, True, True]), speed=np.zeros(4), fitness=np.zeros(4))
    >>> t, f = survival(r, n=5)
    >>> f.tolist()
    [1.0, 0.75, 0.75, 0.5, 0.5]
    """
    t = np.linspace(0.0, result.duration, n)
    standing = result.walked[None, :] | (result.end_time[None, :] > t[:, None])
    return t, standing.mean(axis=1)


def check_problem(problem: Problem, *, duration: float, draws: int = 1,
                  motor_noise: float = 0.0, seed: int = CHECK_SEED,
                  timestep: float | None = None) -> Problem:
    """``problem`` as a check walks it: ``duration`` seconds, its objective's noise replaced
    by ``draws`` draws of proportional motor noise ``motor_noise`` seeded from ``seed``
    (none at 0), and ``timestep`` [s] (default: the engine's)."""
    noisy = problem.with_noise(NoiseSpec(motor=motor_noise, seed=seed, draws=draws))
    scn = noisy.scenario
    sim = dataclasses.replace(scn.simulation, duration=duration,
                              timestep=timestep or scn.simulation.timestep)
    return dataclasses.replace(noisy, scenario=dataclasses.replace(scn, simulation=sim))


def check(problem: Problem, theta: np.ndarray, *, duration: float, draws: int = 1,
          motor_noise: float = 0.0, param_noise: float = 0.0, seed: int = CHECK_SEED,
          timestep: float | None = None) -> RobustnessResult:
    """Simulate ``draws`` noisy copies of ``theta`` (P) for ``duration`` seconds.

    Motor noise replaces the scenario's own objective noise (proportional SD
    ``motor_noise``, draws seeded from ``seed``). ``param_noise`` multiplies every
    parameter by (1 + param_noise x N(0, 1)), clipped to its bounds; draw 0 of a check
    without noise is the unperturbed gait. ``timestep`` [s] replaces the engine's.
    """
    prob = check_problem(problem, duration=duration, draws=draws, motor_noise=motor_noise,
                         seed=seed, timestep=timestep)
    X = np.repeat(np.asarray(theta, float)[None], draws, axis=0)
    if param_noise > 0:
        z = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(2,))).standard_normal(
            X.shape)
        spec = problem.params
        X = np.clip(X * (1.0 + param_noise * z), spec.lower, spec.upper)
    traj = prob.simulate(X, draw=np.arange(draws))
    fit = prob.fitness(traj)
    walked = ~traj.fell & ~traj.diverged
    return RobustnessResult(duration=duration, motor_noise=motor_noise, param_noise=param_noise,
                            seed=seed, timestep=engine_timestep(prob),
                            end_time=traj.end_time.copy(), walked=walked,
                            speed=fit.speed, fitness=fit.total)


def standard_checks(problem: Problem, theta: np.ndarray, *, long: float = 30.0,
                    noisy: float = 20.0, perturbed: float = 10.0, draws: int = 20,
                    level: float = 0.01, seed: int = CHECK_SEED,
                    checks: tuple[str, ...] = CHECKS) -> dict[str, RobustnessResult]:
    """The checks of a robust gait (issue 12), those named in ``checks`` (`CHECKS`, in
    that order): a long run without noise, the long run again at half the engine's
    timestep, ``draws`` draws of motor noise at ``level`` for ``noisy`` seconds and
    ``draws`` draws of a relative parameter perturbation at ``level`` for ``perturbed``
    seconds."""
    unknown = sorted(set(checks) - set(CHECKS))
    if unknown:
        raise ValueError(f"unknown check(s) {', '.join(unknown)}; expected some of "
                         f"{', '.join(CHECKS)}")
    run = {"long": lambda: check(problem, theta, duration=long, seed=seed),
           "half_timestep": lambda: check(problem, theta, duration=long, seed=seed,
                                          timestep=engine_timestep(problem) / 2),
           "motor_noise": lambda: check(problem, theta, duration=noisy, draws=draws,
                                        motor_noise=level, seed=seed),
           "param_noise": lambda: check(problem, theta, duration=perturbed, draws=draws,
                                        param_noise=level, seed=seed)}
    return {k: run[k]() for k in CHECKS if k in checks}
