"""The scenario's ``optimizer`` section: CMA-ES settings and seed racing, as frozen records."""

from __future__ import annotations

import dataclasses
import math

from gaitopt.config import build, check, setting, split_at
from gaitopt.errors import ScenarioError

__all__ = ["OptimizerConfig", "RacingConfig", "MAX_SEEDS"]

MAX_SEEDS = 100_000


@dataclasses.dataclass(frozen=True)
class RacingConfig:
    """`optimizer.racing`: successive halving of the seeds. At each generation of `at`,
    the running seeds are ranked and the best `keep` fraction (at least `min_seeds`)
    run on; the others stop as 'raced'. rank 'best': best fitness so far; 'recent': the
    mean of each generation's best over the last `window` generations."""

    at: tuple[int, ...] = setting(lo=1, shape="a non-empty list of generations")
    keep: float = setting(0.5, gt=0, lt=1, what="between 0 and 1")
    rank: str = setting("best", choices=("best", "recent"), what="'best' or 'recent'")
    window: int = setting(10, lo=1)
    min_seeds: int = setting(1, lo=1)

    def __post_init__(self) -> None:
        check(self, "optimizer.racing", name_types=True)
        if list(self.at) != sorted(set(self.at)):
            raise ScenarioError(f"optimizer.racing.at: expected increasing generations, got "
                                f"{list(self.at)}")


@dataclasses.dataclass(frozen=True)
class OptimizerConfig:
    """Scenario section `optimizer` (built by gaitopt.config)."""

    seeds: int = setting(30, lo=1)
    first_seed: int = setting(1, lo=0, what=">= 0")  # seeds are first_seed, first_seed + 1, ...
    generations: int = setting(2000, lo=1)
    popsize: int = 0  # 0: 4 + floor(3 ln P)
    sigma: float = 1.0  # multiplies the per-parameter std
    init_file: str = ""  # a SCONE .par: means (and stds) for the parameters
    init_use_best: bool = False  # use the .par's best column instead of its mean
    # 'scenario': keep scenario stds; 'par': .par std x factor
    init_std: str = setting("scenario", choices=("scenario", "par"), what="'scenario' or 'par'")
    init_std_factor: float = setting(1.0, gt=0, what="> 0")
    stop_window: int = setting(500, lo=1)  # generations over which progress is measured
    # stop when relative improvement per generation is below
    min_progress: float = setting(1e-5, lo=0, what=">= 0")
    checkpoint_every: int = setting(10, lo=1)  # generations
    racing: RacingConfig | None = None  # successive halving of the seeds (None: off)

    def __post_init__(self) -> None:
        check(self, "optimizer", name_types=True)
        if self.popsize < 0 or self.sigma <= 0:
            raise ScenarioError("optimizer: popsize must be >= 0 and sigma > 0")
        for k, ok, want in (("popsize", self.popsize != 1, "0 (automatic) or >= 2"),
                            ("seeds", self.seeds <= MAX_SEEDS, f"<= {MAX_SEEDS}")):
            if not ok:
                raise ScenarioError(f"optimizer.{k}: expected {want}, got {getattr(self, k)!r}")

    @classmethod
    def from_mapping(cls, d: dict, *, where: str) -> OptimizerConfig:
        return build(cls, d, **split_at(where), name_types=True)

    def lam(self, nparam: int) -> int:
        return self.popsize or 4 + int(math.floor(3 * math.log(nparam)))
