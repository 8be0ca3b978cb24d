"""A scenario as an optimisation problem: parameters, batch simulation, fitness.

`build_problem` compiles the model and the reflex table once; `Problem.simulate`
runs any (K x P) batch of parameter vectors in one lockstep simulation, and
`Problem.score` turns the trajectory of K candidates into the cost the optimiser
minimises; `Problem.cost` is the two in one, the optimiser's callable. With
``objective.draws`` > 1 every candidate is simulated once per noise draw, as extra worlds of
the same batch (`simulate_draws`), and the draws' fitness is aggregated (gaitopt.controller.noise).
"""

from __future__ import annotations

import dataclasses
import functools

import mujoco
import numpy as np

from gaitopt.controller import ReflexController, ReflexTable, build_table
from gaitopt.controller.noise import NoiseSpec, NoisyController, aggregate, initial_perturbation
from gaitopt.controller.params import ParamSpec, read_par
from gaitopt.errors import ScenarioError
from gaitopt.evaluation import exptrack_cost
from gaitopt.model import Model, load_model
from gaitopt.problem.objectives import Fitness, fitness, fitness_channels
from gaitopt.problem.scenario import Scenario, check_dof_names
from gaitopt.simulation import initial_state, run_groups, simulate, world_groups
from gaitopt.simulation.config import SimConfig
from gaitopt.simulation.trajectory import Trajectory

__all__ = ["Problem", "build_problem"]


@dataclasses.dataclass(frozen=True, eq=False)
class Problem:
    """Everything needed to simulate and score parameter vectors of one scenario."""

    scenario: Scenario
    model: Model
    table: ReflexTable
    params: ParamSpec  # the table's parameters, with an init file applied
    skipped: tuple[str, ...]  # names in the init file that the scenario does not have

    def initial_qpos(self, theta: np.ndarray, draw: np.ndarray | None = None
                     ) -> tuple[np.ndarray, np.ndarray]:
        """Initial (qpos, qvel) for each parameter vector, (K x nv) each.

        ``draw`` (K) gives each world's noise draw for the initial-state perturbation.
        """
        ist = self.scenario.initial_state
        offsets = np.zeros((theta.shape[0], self.model.mj.nv))
        for j, ix in enumerate(self.table.offset_params):
            if ix >= 0:
                offsets[:, j] = theta[:, ix]
        for dof, v in ist.offsets.items():  # fixed offsets
            if isinstance(v, float):
                offsets[:, self.model.dof(dof)] = v
        noise = self.scenario.objective.noise
        if noise.initial > 0:
            m = self.model.mj
            hinges = m.jnt_dofadr[m.jnt_type == mujoco.mjtJoint.mjJNT_HINGE]
            offsets += initial_perturbation(noise, _draws(draw, len(theta)), hinges, m.nv)
        return initial_state(self.model, ist.positions, ist.velocities, theta.shape[0], offsets)

    def simulate(self, theta: np.ndarray, *, duration: float | None = None,
                 record_rate: float | None = None, draw: np.ndarray | None = None,
                 channels: tuple[str, ...] | None = None) -> Trajectory:
        """Simulate K parameter vectors (K x P) in one batch.

        ``draw`` (K) is each world's noise draw (default 0); without noise in the
        objective it changes nothing. ``channels``: record only these (default all).
        """
        theta = np.atleast_2d(np.asarray(theta, float))
        if theta.shape[1] != len(self.params):
            raise ScenarioError(f"simulate(): params: trailing dimension must be "
                                f"{len(self.params)}, got {theta.shape[1]}")
        sim = self.scenario.simulation
        changes = {k: v for k, v in (("duration", duration), ("record_rate", record_rate))
                   if v is not None}
        sim = dataclasses.replace(sim, **changes) if changes else sim
        groups = world_groups(len(theta), sim)
        if len(groups) > 1:  # one engine thread per group
            sim = dataclasses.replace(sim, nthread=1)
        draws = _draws(draw, len(theta))
        noise = self.scenario.objective.noise

        def group(rows: np.ndarray) -> Trajectory:
            ctrl = ReflexController(self.model, self.table, theta[rows],
                                    control_rate=sim.control_rate)
            if noise.motor > 0 or noise.motor_base > 0:
                ctrl = NoisyController(ctrl, noise, draws[rows],
                                       nstep=round(sim.duration * sim.control_rate),
                                       nmuscle=self.model.nmuscle)
            qpos, qvel = self.initial_qpos(theta[rows], draws[rows])
            return simulate(self.model, ctrl, qpos, qvel, config=sim, channels=channels)

        return Trajectory.concat(run_groups(group, groups))

    def fitness(self, traj: Trajectory) -> Fitness:
        scn = self.scenario
        return fitness(self.model, traj, config=scn.objective, duration=scn.simulation.duration,
                       exptrack=functools.partial(exptrack_cost, config=scn.evaluation))

    def simulate_draws(self, theta: np.ndarray, *, channels: tuple[str, ...] | None = None
                       ) -> Trajectory:
        """Every (candidate, draw) world of K candidates (K x P): K x N worlds,
        candidate-major, N = ``objective.draws``. ``channels``: as for `simulate`."""
        theta = np.atleast_2d(np.asarray(theta, float))
        n = self.scenario.objective.draws
        return self.simulate(np.repeat(theta, n, axis=0), draw=np.tile(np.arange(n), len(theta)),
                             channels=channels)

    def draw_fitness(self, theta: np.ndarray) -> Fitness:
        """Fitness of every (candidate, draw) world: K x N worlds, candidate-major.

        Only the channels the objective reads are recorded.
        """
        return self.fitness(self.simulate_draws(
            theta, channels=fitness_channels(self.scenario.objective)))

    def cost(self, theta: np.ndarray, *, generation: int = 0
             ) -> tuple[np.ndarray, np.ndarray, dict[str, np.ndarray]]:
        """The optimiser's callable: `score` of the candidates' `simulate_draws`, recording
        only the channels the objective reads. ``generation`` (0-based) picks the noise of
        an objective with ``noise.reseed: generation``, whose extras then carry
        ``noise_seed``, the seed that reproduces the cost with fixed draws."""
        noise = self.scenario.objective.noise
        prob = self.with_noise(noise.for_generation(generation))
        cost, failed, extras = prob.score(prob.simulate_draws(
            theta, channels=fitness_channels(self.scenario.objective)))
        if noise.reseed != "never":
            extras["noise_seed"] = np.full(len(cost), float(prob.scenario.objective.noise.seed))
        return cost, failed, extras

    def with_noise(self, noise: NoiseSpec) -> Problem:
        """The same problem whose objective has the noise ``noise`` (and its ``draws``)."""
        scn = self.scenario
        if noise == scn.objective.noise:
            return self
        objective = dataclasses.replace(scn.objective, noise=noise, draws=noise.draws)
        return dataclasses.replace(self, scenario=dataclasses.replace(scn, objective=objective))

    def score(self, traj: Trajectory) -> tuple[np.ndarray, np.ndarray, dict[str, np.ndarray]]:
        """(cost (K,), failed (K,), extras of (K,) arrays) of K candidates from their K x N
        worlds (`simulate_draws`).

        The cost is the scenario's aggregate of the draws; a candidate failed if every
        draw diverged; the extras are means over the draws (``fell``: the fraction that
        fell).
        """
        obj = self.scenario.objective
        n = obj.draws
        fit = self.fitness(traj)
        extras = {"speed": fit.speed, "end_time": fit.end_time, "fell": fit.fell.astype(float),
                  **{f"J.{k}": v for k, v in fit.terms.items()}}
        if n == 1:  # unchanged layout and dtypes for the noise-free objective
            return fit.total, fit.diverged, {**extras, "fell": fit.fell}
        cost = aggregate(fit.total, n, obj.aggregate, q=obj.quantile)
        failed = fit.diverged.reshape(-1, n).all(axis=1)
        return cost, failed, {k: v.reshape(-1, n).mean(axis=1) for k, v in extras.items()}


def _draws(draw: np.ndarray | None, k: int) -> np.ndarray:
    return np.zeros(k, int) if draw is None else np.asarray(draw, int)


def build_problem(scenario: Scenario, *, init_file: str | None = None,
                  use_init: bool = True) -> Problem:
    """Compile the scenario's model and controller; apply the optimiser's init file.

    use_init=False ignores `optimizer.init_file` (a resumed run takes its state from the
    checkpoint, so the file need not exist any more).
    """
    model = load_model(scenario.model)
    check_dof_names(scenario, model.dof_names)
    sim: SimConfig = scenario.simulation
    sim.substeps(sim.engine_model(model.mj).opt.timestep)
    if sim.cone == "pyramidal" and (model.mj.pair_solreffriction != 0).any():
        raise ScenarioError(f"{scenario.path}: simulation.cone: pyramidal drops the contact "
                            "pairs' fitted friction creep (solreffriction acts on elliptic "
                            "cones only); use elliptic, or model contact: mujoco")
    try:
        table = build_table(model, scenario.controller, control_rate=sim.control_rate,
                            initial_offsets=scenario.initial_state.offsets)
    except ScenarioError as e:  # name the file
        raise ScenarioError(f"{scenario.path}: {e}") from None
    spec, skipped = table.params, []
    opt = scenario.optimizer
    path = init_file or (opt.init_file if use_init else "")
    if path:
        spec, skipped = spec.with_init(read_par(path), use_best=opt.init_use_best,
                                       std_factor=opt.init_std_factor, std=opt.init_std)
    return Problem(scenario=scenario, model=model, table=table, params=spec,
                   skipped=tuple(skipped))
