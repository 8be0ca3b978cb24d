"""Noise in the objective: motor noise, initial-state perturbations and repeated draws.

A robust gait must walk under noise, so the objective can simulate each candidate
``draws`` times, each draw with its own noise, as extra worlds of the same batch, and
aggregate the draws' fitness into one value per candidate.

- **Motor noise** (SCONE's ``NoiseController``, ``base_noise 0, proportional_noise 0.01``
  in the stock Gait3D scenario; docs/facts.md 2.2): every control step,
  each muscle's excitation u gets N(0, (base + proportional x u)^2) added, and the sum is
  clamped to SCONE's muscle input range [0.01, 1].
- **Initial-state perturbation**: N(0, initial^2) [rad] added to every hinge coordinate's
  initial position (the pelvis translations are left alone; the height is re-placed on
  the ground anyway).
- **A quiet draw** (``quiet: true``): draw 0 of every candidate, and of the validation,
  has neither noise, so the cost holds the walk without noise beside the noisy ones (a
  gait can keep its draws and lose its quiet walk, or the other way round).
- **Seeds**: the noise of a world depends only on ``noise_seed`` and its draw index,
  through `numpy.random.SeedSequence(noise_seed, spawn_key=(draw, stream))`. Every
  candidate meets the same draws (common random numbers), so CMA-ES ranks candidates on
  equal terms, and a candidate's fitness is a deterministic function of its parameters:
  the best candidate's ``.par`` reproduces its fitness in ``gaitopt simulate``.

By default (``reseed: never``) the draws are fixed for a whole optimisation. With
``reseed: generation`` every generation meets new draws: its noise seed is derived from
``seed`` and the generation number (`NoiseSpec.for_generation`), so a candidate cannot be
selected for surviving the same few noise sequences, at the price of a noisier ranking.
The run is still reproducible, and the best candidate's fitness is reproduced by a
scenario with the derived seed and ``reseed: never`` (run.py records it). The robustness
check draws fresh seeds (another ``noise_seed``), so a gait cannot pass it by fitting to
its training draws.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from gaitopt.config import setting
from gaitopt.controller.protocol import Controller, Observation

__all__ = ["AGGREGATES", "NoiseSpec", "NoisyController", "aggregate", "initial_perturbation"]

AGGREGATES = ("mean", "worst", "quantile")
_MOTOR, _INITIAL = 0, 1  # spawn-key streams
_GENERATION = 2**31 - 1  # spawn key of the per-generation seeds (no draw index reaches it)
_STAGE = 2**31 - 2  # spawn key of the per-stage base seeds
_VALIDATE = 2**31 - 3  # spawn key of the validation draws' seed (gaitopt.optimiser.validation)
RESEED = ("never", "generation")
EXCITATION_RANGE = (0.01, 1.0)  # SCONE's clamp of a muscle input


@dataclasses.dataclass(frozen=True)
class NoiseSpec:
    """The noise of one objective evaluation.

    Attributes:
      motor: proportional motor-noise SD [fraction of the excitation], e.g. 0.01.
      motor_base: excitation-independent motor-noise SD [-].
      initial: SD of the initial hinge-coordinate perturbation [rad].
      seed: the base seed of every draw.
      reseed: ``never`` (the same draws in every generation) or ``generation``.
      validate: fresh draws on which a finished run re-scores its best candidates and
        CMA-ES means to choose its best.par (0: off; gaitopt.optimiser.validation).
      quiet: draw 0 has no noise (the walk without noise, among the draws).
      draws: simulations per candidate (>= 1).
    """

    motor: float = setting(0.0, lo=0, what="a number >= 0")
    motor_base: float = setting(0.0, lo=0, what="a number >= 0")
    initial: float = setting(0.0, lo=0, what="a number >= 0")
    seed: int = setting(0, lo=0, what="an integer >= 0")
    reseed: str = setting("never", choices=RESEED)  # never | generation (new draws each)
    validate: int = setting(0, lo=0, what="an integer >= 0")
    quiet: bool = setting(False)
    draws: int = 1  # objective.draws, not a key of `noise:`

    @property
    def first_noisy(self) -> int:
        """The first draw with noise: 1 where draw 0 is `quiet`, else 0."""
        return int(self.quiet)

    @property
    def active(self) -> bool:
        return self.motor > 0 or self.motor_base > 0 or self.initial > 0

    def for_generation(self, generation: int) -> NoiseSpec:
        """The noise that generation ``generation`` (0-based) meets: itself unless
        ``reseed: generation``, else fixed draws with a seed derived from (seed, generation).

        >>> a = NoiseSpec(motor=0.01, reseed="generation")
        >>> a.for_generation(3) == a.for_generation(3), a.for_generation(3).seed == a.seed
        (True, False)
        """
        if self.reseed == "never":
            return self
        return dataclasses.replace(self, seed=self._derived(_GENERATION, generation),
                                   reseed="never")

    def stage_seed(self, stage: int) -> int:
        """The base seed of stage ``stage`` (0-based) of a staged run: `seed` for the first
        stage and for fixed draws, else derived from (seed, stage), so that a later stage,
        whose generations count from 0 again, does not meet the first stage's draws.

        >>> a = NoiseSpec(motor=0.01, seed=5, reseed="generation")
        >>> a.stage_seed(0), a.stage_seed(1) == a.stage_seed(1) != 5
        (5, True)
        """
        if self.reseed == "never" or stage == 0:
            return self.seed
        return self._derived(_STAGE, stage)

    def validation(self) -> NoiseSpec:
        """The ``validate`` fixed draws of the final choice (gaitopt.optimiser.validation):
        their seed is derived from `seed` alone, so no generation and no training draw meets them.

        >>> a = NoiseSpec(motor=0.01, validate=20).validation()
        >>> a.draws, a.reseed, a.seed != 0
        (20, 'never', True)
        """
        return dataclasses.replace(self, seed=self._derived(_VALIDATE, 0), reseed="never",
                                   draws=self.validate)

    def _derived(self, stream: int, index: int) -> int:
        """A 32-bit seed drawn from (seed, stream, index)."""
        seq = np.random.SeedSequence(self.seed, spawn_key=(stream, index))
        return int(seq.generate_state(1)[0])

    def rng(self, draw: int, stream: int) -> np.random.Generator:
        return np.random.default_rng(np.random.SeedSequence(self.seed, spawn_key=(draw, stream)))


class NoisyController:
    """Adds motor noise to another controller's excitations, per world and control step.

    The standard normals of all draws are drawn once, at construction, as a
    (draws x steps x muscles) table; each step gathers its K rows by the worlds' draw
    indices, so no Python code runs per world.

    Args:
      inner: the controller whose excitations get the noise.
      spec: the noise.
      draw: (K) draw index of every world.
      nstep: control steps of the simulation (the table holds nstep + 1 rows).
      nmuscle: muscles.
    """

    def __init__(self, inner: Controller, spec: NoiseSpec, draw: np.ndarray, *, nstep: int,
                 nmuscle: int) -> None:
        self.inner, self.spec, self.draw = inner, spec, np.asarray(draw, int)
        # a quiet draw's zeros add 0 x sd: u stays u (the controller's output is in range)
        self._z = np.zeros((spec.draws, nstep + 1, nmuscle))
        for d in range(spec.first_noisy, spec.draws):
            self._z[d] = spec.rng(d, _MOTOR).standard_normal((nstep + 1, nmuscle))
        self._n = 0

    @property
    def gait_state(self) -> np.ndarray | None:
        return self.inner.gait_state

    def _noisy(self, out: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
        u, tau = out
        z = self._z[self.draw, min(self._n, self._z.shape[1] - 1)]
        sd = self.spec.motor_base + self.spec.motor * u
        return np.clip(u + sd * z, *EXCITATION_RANGE), tau

    def reset(self, obs: Observation) -> tuple[np.ndarray, np.ndarray]:
        self._n = 0
        return self._noisy(self.inner.reset(obs))

    def step(self, obs: Observation) -> tuple[np.ndarray, np.ndarray]:
        self._n += 1
        return self._noisy(self.inner.step(obs))


def initial_perturbation(spec: NoiseSpec, draw: np.ndarray, hinges: np.ndarray,
                         nv: int) -> np.ndarray:
    """(K x nv) initial-position offsets: N(0, initial^2) on the ``hinges`` columns.

    >>> spec = NoiseSpec(initial=0.01, draws=2)
    >>> d = initial_perturbation(spec, np.array([0, 1, 0]), np.array([3, 4]), 6)
    >>> bool((d[0] == d[2]).all() and (d[0] != d[1]).any() and (d[:, :3] == 0).all())
    True
    """
    table = np.zeros((spec.draws, nv))
    for d in range(spec.first_noisy, spec.draws):
        table[d, hinges] = spec.initial * spec.rng(d, _INITIAL).standard_normal(len(hinges))
    return table[np.asarray(draw, int)]


def aggregate(values: np.ndarray, draws: int, how: str, *, q: float = 0.75) -> np.ndarray:
    """One value per candidate from (C x draws) values laid out candidate-major.

    ``mean`` averages the draws; ``worst`` takes the largest (fitness is minimised);
    ``quantile`` takes quantile ``q`` (linear interpolation, numpy's default).

    >>> v = np.array([1., 3., 2., 10.])
    >>> [aggregate(v, 2, h).tolist() for h in ("mean", "worst")]
    [[2.0, 6.0], [3.0, 10.0]]
    >>> aggregate(v, 2, "quantile", q=0.5).tolist()
    [2.0, 6.0]
    """
    v = np.asarray(values, float).reshape(-1, draws)
    if how == "mean":
        return v.mean(axis=1)
    if how == "worst":
        return v.max(axis=1)
    if how == "quantile":
        return np.quantile(v, q, axis=1)
    raise ValueError(f"aggregate: unknown '{how}'; expected one of {', '.join(AGGREGATES)}")
