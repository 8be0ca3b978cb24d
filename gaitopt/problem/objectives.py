"""Objective terms over K recorded worlds, and the fitness J of a candidate batch.

Each criterion is a pure function of a `Trajectory` returning a raw cost (K,);
`fitness` applies the normalisation, weights and penalties in one place (SCONE's
Measure split). Criteria (the study's section 2.3; Veerkamp et al. 2021):

- CoT: Umberger metabolic energy (Uchida 2016 form, docs/facts.md section 4.3)
  integrated over time / (distance x body mass) [J/(kg m)].
- MusAct: integral of the sum of squared activations / distance [s/m].
- HeadStab: integral of |a_x| + |a_y| + |a_z| at the head centre / distance [m/s / m].
- FGImpact: integral of the summed |dGRF/dt| of both feet, 3 axes, in body weights
  / distance [BW/m].
- ExpTrack: mean RMSE/SD against the reference curves. This module knows no reference
  curves: the caller passes the criterion in (`exptrack`, e.g. gaitopt.evaluation's
  `exptrack_cost` with the scenario's evaluation section, as gaitopt.problem does).

Distance is the forward COM displacement while alive, at least `min_distance`
(SCONE's EffortMeasure default 1 m), so a fall at the start cannot divide by ~0.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from importlib import resources

import numba
import numpy as np

from gaitopt.config import build, setting, split_at, values
from gaitopt.controller.noise import AGGREGATES, NoiseSpec
from gaitopt.errors import ScenarioError, did_you_mean
from gaitopt.model import Model, active_force, fibre_force_length
from gaitopt.simulation.trajectory import Trajectory

__all__ = ["ObjectiveConfig", "CRITERIA", "criteria", "fitness", "fitness_channels", "Fitness",
           "knee_limit_moment", "metabolic_power",
           "cost_of_transport", "muscle_activity", "head_stability", "foot_ground_impact",
           "default_normalisation"]

SPECIFIC_TENSION = 0.25e6  # Pa (SCONE EffortMeasure)
MUSCLE_DENSITY = 1059.7  # kg/m^3
BASAL = 1.2  # W/kg (Uchida 2016)


def default_normalisation() -> dict[str, float]:
    """The study's normalisation factors (packaged objective-normalisation.csv)."""
    text = (resources.files("gaitopt") / "data" / "objective-normalisation.csv").read_text()
    rows = [line.split(",") for line in text.strip().splitlines()[1:]]
    return {r[0]: float(r[1]) for r in rows}


def _weights(v: object, where: str) -> dict[str, float]:
    """A mapping of criterion to a number >= 0 (objective.weights, objective.normalisation)."""
    if not isinstance(v, dict):
        raise ScenarioError(f"{where}: expected a mapping of criterion to number")
    for c, w in v.items():
        if c not in CRITERIA:
            raise ScenarioError(f"{where}.{c}: unknown criterion{did_you_mean(str(c), CRITERIA)}")
        if isinstance(w, bool) or not isinstance(w, int | float) or w < 0:
            raise ScenarioError(f"{where}.{c}: expected a number >= 0, got {w!r}")
    return {c: float(w) for c, w in v.items()}


def _aggregate(v: object, where: str) -> str:
    if v not in AGGREGATES:
        raise ScenarioError(f"{where}: unknown aggregate {v!r}; expected one of "
                            f"{', '.join(AGGREGATES)}")
    return str(v)


def _noise(v: object, where: str) -> NoiseSpec:
    if not isinstance(v, dict):
        raise ScenarioError(f"{where}: expected a mapping with keys motor, motor_base, "
                            "initial, seed, reseed, validate, quiet")
    # draws: objective.draws
    keys = ("motor", "motor_base", "initial", "seed", "reseed", "validate", "quiet")
    for k in v:
        if k not in keys:
            raise ScenarioError(f"{where}.{k}: unknown key{did_you_mean(str(k), keys)}")
    return build(NoiseSpec, v, **split_at(where))


@dataclasses.dataclass(frozen=True)
class ObjectiveConfig:
    """Scenario section `objective`: weights of the criteria and the penalties."""

    weights: dict[str, float] = setting(factory=lambda: {"CoT": 1.0}, parse=_weights)
    # the given factors over the study's (default_normalisation)
    normalisation: dict[str, float] = setting(factory=default_normalisation, parse=_weights)
    fall_penalty: float = 100.0  # x fraction of the duration missed by a fall
    min_speed: float = 0.75  # m/s
    speed_penalty: float = 100.0  # x relative shortfall below min_speed
    # > 0: min_speed applies to the speed of the walk's last speed_window seconds [s]
    speed_window: float = setting(0.0, lo=0, what="a number >= 0 (seconds; 0: the whole walk)")
    ankle_limit: float = 60.0  # deg, |ankle_angle| beyond this is penalised
    ankle_penalty: float = 0.1  # x time-mean of the squared excess [deg^2] (SCONE DofKnee1)
    # KneeExt: x time-mean of the knee limit moment's magnitude [Nm], mean of both knees
    # (SCONE DofKnee1's knee term, Veerkamp 2021's knee-ligament use; 0 in the study)
    knee_penalty: float = setting(0.0, lo=0, what="a number >= 0")
    failure_fitness: float = 1000.0  # a diverged simulation
    min_distance: float = 1.0  # m
    slow_twitch_ratio: float = 0.5
    # simulations per candidate, each with its own noise (gaitopt.controller.noise)
    draws: int = setting(1, lo=1, what="an integer >= 1")
    # of the draws' fitness: mean | worst | quantile
    aggregate: str = setting("mean", parse=_aggregate)
    # the quantile of `aggregate: quantile`
    quantile: float = setting(0.75, lo=0, hi=1, what="a number between 0 and 1")
    # `noise: {motor, motor_base, initial, seed, reseed, validate, quiet}`
    noise: NoiseSpec = setting(NoiseSpec(), parse=_noise)

    @classmethod
    def from_mapping(cls, d: dict, *, where: str) -> ObjectiveConfig:
        kw = values(cls, d, **split_at(where))
        if "normalisation" in kw:
            kw["normalisation"] = {**default_normalisation(), **kw["normalisation"]}
        out = cls(**kw)
        out = dataclasses.replace(out, noise=dataclasses.replace(out.noise, draws=out.draws))
        missing = [c for c in out.weights if c != "ExpTrack" and c not in out.normalisation]
        if missing:
            raise ScenarioError(f"{where}.normalisation: no factor for {missing[0]}")
        if out.noise.validate and not out.noise.active:
            raise ScenarioError(f"{where}.noise.validate: fresh draws need noise (motor, "
                                "motor_base or initial > 0)")
        if out.noise.quiet and out.draws < 2:
            raise ScenarioError(f"{where}.noise.quiet: draw 0 without noise needs noisy "
                                f"draws beside it (draws >= 2), got draws {out.draws}")
        return out


def knee_limit_moment(traj: Trajectory) -> np.ndarray:
    """(K,) time-mean over the walk of |knee limit moment| [Nm], averaged over both knees.

    The model's knee has no passive moment but its range limits, so `passive_moment` on the
    knee DOFs is the limit moment (in stance, the extension limit's).
    """
    k = [traj.dof_names.index(f"knee_angle_{s}") for s in "rl"]
    return _time_mean(traj, np.abs(traj.passive_moment[:, :, k]).mean(-1))


def _alive_dt(traj: Trajectory) -> np.ndarray:
    """(K x T) integration weights: dt for alive samples, 0 after a world stopped."""
    dt = np.diff(traj.time, prepend=traj.time[0])
    return dt[None, :] * traj.alive


def _time_mean(traj: Trajectory, x: np.ndarray) -> np.ndarray:
    """(K,) time-mean of the (K x T) samples x over each world's walk."""
    w = _alive_dt(traj)
    return (x * w).sum(1) / np.maximum(w.sum(1), 1e-9)


def distance(traj: Trajectory, *, min_distance: float = 1.0) -> np.ndarray:
    """Forward COM displacement while alive [m] (K,), at least min_distance."""
    x = traj.com_pos[:, :, 0]
    last = np.maximum(traj.alive.sum(axis=1) - 1, 0)
    d = x[np.arange(traj.nworld), last] - x[:, 0]
    return np.maximum(d, min_distance)


def final_speed(traj: Trajectory, window: float) -> np.ndarray:
    """Forward COM speed over each world's last ``window`` seconds while alive [m/s] (K,):
    the whole walk if it was shorter. A walk that coasts down from a fast start has a
    mean speed above its final one.

    >>> import types
    >>> x = np.array([[0.0, 1.0, 2.0, 2.5, 3.0, 3.0]])  # 1 m/s, then 0.5 m/s, then stopped
    >>> tr = types.SimpleNamespace(time=np.arange(6.0), com_pos=x[..., None],
    ...     alive=np.array([[True] * 5 + [False]]), nworld=1)
    >>> final_speed(tr, 2.0).tolist(), final_speed(tr, 10.0).tolist()
    ([0.5], [0.75])
    """
    k = np.arange(traj.nworld)
    last = np.maximum(traj.alive.sum(axis=1) - 1, 0)
    first = np.minimum(np.searchsorted(traj.time, traj.time[last] - window - 1e-9),
                       np.maximum(last - 1, 0))  # at least one sample interval
    x = traj.com_pos[:, :, 0]
    span = traj.time[last] - traj.time[first]
    return (x[k, last] - x[k, first]) / np.maximum(span, 1e-9)


@numba.vectorize(["float64(float64, float64)"], cache=True)
def _slow_twitch_recruitment(u: float, r: float) -> float:
    """Uchida's slow-twitch share of the recruited fibres at excitation u (libm's sin and
    cos per element: numpy's SIMD forms round per CPU, see controller_kernels)."""
    s, c = r * math.sin(0.5 * math.pi * u), (1.0 - r) * (1.0 - math.cos(0.5 * math.pi * u))
    return s / max(s + c, 1e-12)


@numba.vectorize(["float64(float64, float64)"], cache=True)
def _pow(x: float, y: float) -> float:
    """x ** y by libm's pow per element (numpy's SIMD power rounds per CPU)."""
    return x ** y


def metabolic_power(model: Model, u: np.ndarray, a: np.ndarray, L: np.ndarray, V: np.ndarray,
                    *, slow_twitch_ratio: float = 0.5) -> np.ndarray:
    """Umberger/Uchida 2016 metabolic power of each muscle [W] (... x 22).

    u excitation, a activation, L fibre length [l_opt], V fibre velocity [l_opt/s,
    lengthening positive]. Basal metabolism is not included.
    """
    S, r = 1.5, slow_twitch_ratio
    mass = model.fmax / SPECIFIC_TENSION * MUSCLE_DENSITY * model.lopt
    A = np.where(u > a, u, 0.5 * (u + a))
    rr = _slow_twitch_recruitment(u, r)
    vmax = 10.0
    alpha_s, alpha_f = 100.0 / (vmax / 2.5), 153.0 / vmax
    fl = fibre_force_length(model, L)  # MuJoCo's curve, or Millard's (compliant)
    long = L > 1.0
    am = S * _pow(A, 0.6) * (128.0 * (1.0 - rr) + 25.0)
    am = np.where(long, am * (0.4 + 0.6 * fl), am)
    short = S * A ** 2 * (np.minimum(-alpha_s * V, 100.0) * rr - alpha_f * V * (1.0 - rr))
    lengthen = S * A * 4.0 * alpha_s * V
    sh = np.where(V <= 0.0, short, lengthen)
    sh = np.where(long, sh * fl, sh)
    work = -active_force(model, a, L, V) * V * model.lopt / mass
    sh = np.where(am + sh + work < 0.0, -am - work, sh)
    heat = np.maximum(am + sh, 1.0)
    return (heat + work) * mass


def cost_of_transport(model: Model, traj: Trajectory, *, slow_twitch_ratio: float = 0.5,
                      min_distance: float = 1.0) -> np.ndarray:
    """CoT [J/(kg m)] (K,), basal rate included."""
    alive = traj.alive
    if alive.all():
        p = metabolic_power(model, traj.excitation, traj.activation, traj.fiber_length,
                            traj.fiber_velocity, slow_twitch_ratio=slow_twitch_ratio).sum(axis=2)
    else:  # the same values at the samples that count, none computed for stopped worlds
        p = np.zeros(alive.shape)
        p[alive] = metabolic_power(model, traj.excitation[alive], traj.activation[alive],
                                   traj.fiber_length[alive], traj.fiber_velocity[alive],
                                   slow_twitch_ratio=slow_twitch_ratio).sum(axis=1)
    energy = ((p + BASAL * model.body_mass) * _alive_dt(traj)).sum(axis=1)
    return energy / (model.body_mass * distance(traj, min_distance=min_distance))


def muscle_activity(traj: Trajectory, *, min_distance: float = 1.0) -> np.ndarray:
    """MusAct: integral of the sum of squared activations / distance (K,)."""
    a2 = (traj.activation ** 2).sum(axis=2)
    return (a2 * _alive_dt(traj)).sum(axis=1) / distance(traj, min_distance=min_distance)


def head_stability(traj: Trajectory, *, min_distance: float = 1.0) -> np.ndarray:
    """HeadStab: integral of |a_x|+|a_y|+|a_z| of the head centre / distance (K,)."""
    a = np.abs(traj.head_acc).sum(axis=2)
    return (a * _alive_dt(traj)).sum(axis=1) / distance(traj, min_distance=min_distance)


def foot_ground_impact(traj: Trajectory, *, min_distance: float = 1.0) -> np.ndarray:
    """FGImpact: integral of sum |dGRF/dt| (2 feet x 3 axes) in BW / distance (K,).

    The integral of |dF/dt| over a sampled signal is the sum of |Delta F|.
    """
    grf = traj.grf.reshape(traj.grf.shape[0], traj.grf.shape[1], 6) / traj.body_weight
    dF = np.abs(np.diff(grf, axis=1)).sum(axis=2) * traj.alive[:, 1:]
    return dF.sum(axis=1) / distance(traj, min_distance=min_distance)


CRITERIA = ("CoT", "MusAct", "HeadStab", "FGImpact", "ExpTrack")
Criterion = Callable[[Trajectory], np.ndarray]  # traj -> raw cost (K,)
# Trajectory channels each criterion reads; `fitness` itself reads qpos (the ankle) and
# com_pos (distance). ExpTrack reads many (gait events, joint angles, moments): all.
_CHANNELS = {"CoT": ("excitation", "activation", "fiber_length", "fiber_velocity"),
             "MusAct": ("activation",), "HeadStab": ("head_acc",), "FGImpact": ("grf",)}


def fitness_channels(config: ObjectiveConfig) -> tuple[str, ...] | None:
    """The channels `fitness` needs for this objective (None: all of them)."""
    names = [c for c, w in config.weights.items() if w > 0]
    if any(c not in _CHANNELS for c in names):
        return None
    own = ["qpos", "com_pos"] + (["passive_moment"] if config.knee_penalty > 0 else [])
    return tuple(dict.fromkeys(own + [x for c in names for x in _CHANNELS[c]]))


def _no_exptrack(traj: Trajectory) -> np.ndarray:
    raise ValueError("criteria: ExpTrack is weighted but no `exptrack` criterion was given")


def criteria(model: Model, traj: Trajectory, names: tuple[str, ...], *, config: ObjectiveConfig,
             exptrack: Criterion = _no_exptrack) -> dict[str, np.ndarray]:
    """Raw values of the named criteria (each (K,)); `exptrack(traj)` is ExpTrack's."""
    md = config.min_distance
    fns: dict[str, Callable[[], np.ndarray]] = {
        "CoT": lambda: cost_of_transport(model, traj, slow_twitch_ratio=config.slow_twitch_ratio,
                                         min_distance=md),
        "MusAct": lambda: muscle_activity(traj, min_distance=md),
        "HeadStab": lambda: head_stability(traj, min_distance=md),
        "FGImpact": lambda: foot_ground_impact(traj, min_distance=md),
        "ExpTrack": lambda: exptrack(traj),
    }
    return {n: fns[n]() for n in names}


@dataclasses.dataclass(frozen=True)
class Fitness:
    """Fitness of K worlds: total J and its parts, each (K,)."""

    total: np.ndarray
    terms: dict[str, np.ndarray]  # weighted, normalised criteria and penalties
    raw: dict[str, np.ndarray]  # raw criterion values
    speed: np.ndarray
    distance: np.ndarray
    fell: np.ndarray
    diverged: np.ndarray
    end_time: np.ndarray


def fitness(model: Model, traj: Trajectory, *, config: ObjectiveConfig, duration: float,
            exptrack: Criterion = _no_exptrack) -> Fitness:
    """J = penalties + sum_i w_i criterion_i / normalisation_i, per world (K,).

    exptrack: traj -> (K,), the ExpTrack criterion (needed only when it is weighted).
    """
    names = tuple(c for c, w in config.weights.items() if w > 0)
    raw = criteria(model, traj, names, config=config, exptrack=exptrack)
    terms = {c: config.weights[c] * raw[c] / config.normalisation.get(c, 1.0) for c in names}
    dist = distance(traj, min_distance=0.0)
    speed = dist / np.maximum(traj.end_time, 1e-9)
    terms["fall"] = config.fall_penalty * np.clip(1.0 - traj.end_time / duration, 0.0, 1.0)
    judged = speed if config.speed_window <= 0 else final_speed(traj, config.speed_window)
    terms["speed"] = config.speed_penalty * np.maximum(0.0, 1.0 - judged / config.min_speed)
    ankle = np.degrees(np.stack([traj.dof("ankle_angle_r"), traj.dof("ankle_angle_l")], -1))
    excess = np.maximum(np.abs(ankle) - config.ankle_limit, 0.0) ** 2
    terms["ankle"] = config.ankle_penalty * _time_mean(traj, excess.sum(-1))
    if config.knee_penalty > 0:
        terms["knee"] = config.knee_penalty * knee_limit_moment(traj)
    total = sum(terms.values())
    total = np.where(traj.diverged | ~np.isfinite(total), config.failure_fitness, total)
    return Fitness(total=total, terms=terms, raw=raw, speed=speed, distance=dist,
                   fell=traj.fell.copy(), diverged=traj.diverged.copy(),
                   end_time=traj.end_time.copy())
