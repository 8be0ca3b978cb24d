"""`gaitopt run`: optimise a scenario with lockstep CMA-ES into a results folder.

Composes problem -> optimiser -> results. Progress goes to a `log` callable (the
CLI prints it to stderr) and to `run.log` in the folder. Finished work is never
lost: checkpoints every N generations and on Ctrl-C; `resume` continues from one.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from pathlib import Path

import numpy as np

from gaitopt.controller.noise import aggregate
from gaitopt.controller.params import write_par
from gaitopt.errors import (
    GaitoptError,
    Interrupted,
    ResumeError,
    ScenarioError,
    on_fault,
    on_interrupt,
)
from gaitopt.optimiser import LockstepCMA
from gaitopt.optimiser import validation as selection
from gaitopt.optimiser.diagnostics import seed_diagnostics
from gaitopt.optimiser.progress import Progress
from gaitopt.problem import Problem, build_problem
from gaitopt.problem.scenario import Scenario, load_scenario, scenario_from_mapping
from gaitopt.runfolder import RunFolder
from gaitopt.runfolder.files import clean_temporaries
from gaitopt.runfolder.output import open_resume, write_seed_files, write_sto

__all__ = ["run_scenario", "run_loaded", "resume_run", "finish", "default_out_dir",
           "open_optimiser", "after_fault"]


def after_fault(folder: Path) -> str:
    """What to do once a fault of the machine (a full disk ...) stopped a run in folder:
    its checkpoint is written whole or not at all (gaitopt.runfolder.files)."""
    if RunFolder(folder).has_checkpoint():
        return f"its last checkpoint is kept: {{fix}}, then gaitopt run --resume {folder}"
    return f"no checkpoint was written ({folder}): {{fix}}, then start the run again"


def _start(problem: Problem, scenario: Scenario) -> LockstepCMA:
    spec = problem.params
    return LockstepCMA(spec.mean, spec.std, spec.lower, spec.upper, config=scenario.optimizer)


def open_optimiser(folder: Path, scenario: Scenario, problem: Problem, overrides: list[str]
                   ) -> tuple[LockstepCMA, str]:
    """The optimiser of a run folder that its caller holds (RunFolder.lock): resumed from
    its checkpoint (half-written files removed), or new, with the folder's header
    written; and a line saying which. A sweep's runs and Dask seed groups start here."""
    rf = RunFolder(folder)
    if rf.has_checkpoint():
        clean_temporaries(folder)
        opt = rf.read_checkpoint()
        return opt, f"resuming {folder} at generation {opt.generation}"
    RunFolder.open_new(folder).write_header(scenario.mapping, overrides, source=scenario.path)
    return _start(problem, scenario), f"starting {folder}"


def finish(problem: Problem, opt: LockstepCMA, folder: Path) -> dict:
    """Write per-seed files, the best seed's .par, trajectory and summary.json (after the
    checkpoint: an interrupt here says that resuming writes them)."""
    def say() -> None:
        raise Interrupted(f"while writing the results; the checkpoint was written (continue "
                          f"with --resume {folder} to write them)")
    with on_interrupt(say):
        return _write_results(problem, opt, folder)


@dataclasses.dataclass(frozen=True)
class _Final:
    """The candidate a finished run keeps."""

    seed: int
    x: np.ndarray
    record: float  # its fitness as recorded by the optimiser or the validation
    problem: Problem  # the problem that reproduces that fitness
    reproduce: list[str]  # the `simulate --set` settings that do the same
    choice: selection.Choice | None = None  # the validation's, if one ran


def _final_choice(problem: Problem, opt: LockstepCMA) -> _Final:
    """The best seed's best candidate, or the validation's choice (objective.noise.validate)."""
    train = problem.scenario.objective
    s = opt.best_seed
    if train.noise.validate:  # the best on fresh draws of every seed's best and CMA-ES mean
        choice = selection.choose(problem, opt)
        noise = choice.problem.scenario.objective.noise
        return _Final(choice.seed, choice.x, choice.fitness, choice.problem, [
            f"objective.noise.seed={noise.seed}", "objective.noise.reseed=never",
            f"objective.draws={noise.draws}", "objective.noise.validate=0"], choice)
    if train.noise.reseed != "never":  # the fixed draws of the generation of the best
        seed = int(opt.best_extras[s]["noise_seed"])
        fixed = problem.with_noise(dataclasses.replace(train.noise, seed=seed, reseed="never"))
        return _Final(s, opt.best_x[s], opt.best_f[s], fixed, [
            f"objective.noise.seed={seed}", "objective.noise.reseed=never"])
    return _Final(s, opt.best_x[s], opt.best_f[s], problem, [])


def _write_results(problem: Problem, opt: LockstepCMA, folder: Path) -> dict:
    spec = problem.params
    rf = RunFolder(folder)
    write_seed_files(folder, opt, spec)
    train = problem.scenario.objective
    final = _final_choice(problem, opt)
    s, x, problem, choice = final.seed, final.x, final.problem, final.choice
    write_par(rf.best_par, spec, x)
    traj = problem.simulate(x[None])
    fit = problem.fitness(traj)
    rf.write_trajectory(traj)
    write_sto(rf / rf.COORDINATES, traj)
    rf.write_model(problem.model)
    summary = {
        "scenario": problem.scenario.name, "best_seed": s, "fitness": float(fit.total[0]),
        "terms": {k: float(v[0]) for k, v in fit.terms.items()},
        "criteria": {k: float(v[0]) for k, v in fit.raw.items()},
        "distance": float(fit.distance[0]), "speed": float(fit.speed[0]),
        "fell": bool(fit.fell[0]), "end_time": float(fit.end_time[0]),
        "duration": problem.scenario.simulation.duration,
        "generations": opt.generation,
        "evaluations": opt.lam * sum(len(h) for h in opt.history.values()),
        "failed_simulations": opt.failed_total,
        "seeds": {str(k): seed_diagnostics(opt, k) for k in opt.seeds},
        "skipped_init_names": list(problem.skipped),
        "out_dir": str(folder),
    }
    if problem.scenario.simulation.assist is not None:  # the curriculum's help, per walk
        summary["assist"] = {"mean_force_N": float(traj.assist_force[0]),
                             "mean_list_moment_Nm": float(traj.assist_moment[0])}
    if train.noise.reseed != "never":  # each seed's best.par: its generation's draws
        for k in opt.seeds:
            if "noise_seed" in opt.best_extras[k]:
                summary["seeds"][str(k)]["noise_seed"] = int(opt.best_extras[k]["noise_seed"])
    if final.reproduce:  # `simulate --set` each of these reproduces the fitness
        summary["noise_seed"] = problem.scenario.objective.noise.seed
        summary["reproduce"] = final.reproduce
    if choice:
        summary["validation"] = choice.summary()
    obj = problem.scenario.objective
    if obj.draws > 1:  # the fitness aggregates the draws; the trajectory is draw 0
        fd = problem.draw_fitness(x[None])
        summary["fitness"] = float(aggregate(fd.total, obj.draws, obj.aggregate,
                                             q=obj.quantile)[0])
        summary["draws"] = {"n": obj.draws, "aggregate": obj.aggregate,
                            "fitness": fd.total.tolist(), "end_time": fd.end_time.tolist(),
                            "fell": fd.fell.tolist(), "trajectory": "draw 0"}
    summary["simulations"] = summary["evaluations"] * train.draws
    if not math.isclose(summary["fitness"], final.record, rel_tol=1e-9, abs_tol=1e-9):
        summary["note"] = ("re-simulated fitness differs from the validation's record" if choice
                           else "re-simulated fitness differs from the optimiser's record")
    return rf.write_summary(summary)


def _optimise(problem: Problem, opt: LockstepCMA, folder: Path, log: Callable[[str], None]
              ) -> dict:
    rf = RunFolder(folder)
    progress = Progress(opt, rf.log_file, log, problem.scenario.simulation.duration)
    had_checkpoint = rf.has_checkpoint()
    written: list[int] = []

    def save(data: bytes) -> None:
        RunFolder(folder).write_checkpoint(data)
        written.append(1)

    try:
        try:
            opt.run(lambda X: problem.cost(X, generation=opt.generation), on_generation=progress,
                    checkpoint=save)
            progress.verdicts()
        finally:
            write_seed_files(folder, opt, problem.params)
            progress.close()
    except KeyboardInterrupt:
        if written:
            raise Interrupted(f"the checkpoint was written (continue with --resume {folder})"
                              ) from None
        if had_checkpoint:
            raise Interrupted(f"the checkpoint is unchanged (continue with --resume {folder})"
                              ) from None
        raise Interrupted(f"no checkpoint was written ({folder} cannot be resumed; start "
                          "the run again)") from None
    return finish(problem, opt, folder)


def run_scenario(path: Path, *, overrides: list[str], out_root: Path | None = None,
                 out_dir: Path | None = None, log: Callable[[str], None] = print) -> dict:
    """Optimise a single-stage scenario into a new results folder; returns the summary.
    (`gaitopt run` dispatches staged scenarios to gaitopt.runfolder.stages: methods.py.)"""
    scenario = load_scenario(path, overrides)
    if scenario.stages:
        raise ScenarioError(f"{path}: stages: a staged scenario runs with "
                            "gaitopt.runfolder.stages.run_stages")
    out_dir = out_dir or default_out_dir(scenario, out_root)
    return run_loaded(scenario, overrides=overrides, out_dir=out_dir, log=log)


def default_out_dir(scenario: Scenario, root: Path | None = None) -> Path:
    """`runs/<scenario>/<date.time>/` (git-ignored), not yet created."""
    return RunFolder.fresh(root or Path("runs"), scenario.name).path


def run_loaded(scenario: Scenario, *, overrides: list[str], out_dir: Path,
               log: Callable[[str], None] = print) -> dict:
    """Optimise a loaded scenario into ``out_dir``; returns the summary."""
    problem = build_problem(scenario)
    with on_fault(lambda: after_fault(out_dir)):
        rf = RunFolder.open_new(out_dir)
        with rf.lock():
            return _start_run(problem, scenario, rf, overrides, log)


def _start_run(problem: Problem, scenario: Scenario, rf: RunFolder, overrides: list[str],
               log: Callable[[str], None]) -> dict:
    rf.write_header(scenario.mapping, overrides, source=scenario.path)
    opt = _start(problem, scenario)
    log(f"{scenario.path}: {len(problem.params)} parameters, {len(opt.seeds)} seeds x "
        f"lambda {opt.lam}, up to {scenario.optimizer.generations} generations -> {rf.path}")
    if problem.skipped:
        log(f"init file: skipped {len(problem.skipped)} unknown names: "
            + ", ".join(problem.skipped))
    return _optimise(problem, opt, rf.path, log)


def resume_run(folder: Path, *, log: Callable[[str], None] = print,
               generations: int | None = None) -> dict:
    """Continue an interrupted run from its checkpoint; same result as uninterrupted.

    generations: a new generation limit (the only setting a resume may change). The
    folder is held as its one writer (RunFolder.lock) from the first read on.
    """
    if generations is not None and (type(generations) is not int or generations < 1):
        raise ResumeError(f"--generations: expected a positive integer, got {generations!r}")
    if not Path(folder).is_dir():
        raise ResumeError(f"{folder}: no such results folder")
    with on_fault(lambda: after_fault(folder)), RunFolder(folder).lock():
        return _resume(folder, log, generations)


def _resume(folder: Path, log: Callable[[str], None], generations: int | None) -> dict:
    if (folder / RunFolder.STAGES).is_file():
        raise ResumeError(f"{folder}: a staged run; resume it with `gaitopt run --resume`")
    mapping, source, opt = open_resume(folder)
    rf = RunFolder(folder)
    saved = rf.scenario_file
    try:
        scenario_from_mapping(mapping, path=saved)  # errors name the file they are in
    except GaitoptError as e:
        raise ResumeError(str(e)) from None
    scenario = scenario_from_mapping(mapping, path=source)
    ours = dataclasses.replace(scenario.optimizer, generations=opt.config.generations,
                               init_file=opt.config.init_file)  # unused on resume; moves
    if ours != opt.config:
        key = next(f.name for f in dataclasses.fields(ours)
                   if getattr(ours, f.name) != getattr(opt.config, f.name))
        raise ResumeError(f"{saved}: optimizer.{key}: {getattr(ours, key)!r} differs from the "
                          f"checkpoint's {getattr(opt.config, key)!r}")
    left = clean_temporaries(folder)
    if left:
        log(f"removed {len(left)} half-written files a stopped run left: "
            + ", ".join(str(p.relative_to(folder)) for p in left))
    if generations is not None:
        if not isinstance(mapping.get("optimizer"), dict):
            mapping["optimizer"] = {}
        mapping["optimizer"]["generations"] = generations
        rf.write_scenario(mapping)
        rf.add_override(f"optimizer.generations={generations}")
        opt.extend(generations)
    problem = build_problem(scenario, use_init=False)
    log(f"resuming {folder} at generation {opt.generation}")
    return _optimise(problem, opt, folder, log)
