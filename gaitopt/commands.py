"""The `gaitopt` commands: one `cmd_<name>(args) -> exit code` each, called by gaitopt.cli.

With gaitopt.cli, the only code that prints. Every command prints a human-readable
summary and, with ``--json``, one JSON object as its last line; heavy modules are
imported inside the command that needs them, so `gaitopt --help` stays fast.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from gaitopt.errors import GaitoptError, on_fault

__all__ = ["emit", "err", "cmd_model", "cmd_simulate", "cmd_robustness", "cmd_run", "cmd_bench",
           "cmd_report", "cmd_sweep", "cmd_view", "cmd_convert_checkpoint", "simulation_summary"]


def err(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def emit(args: argparse.Namespace, human: str, data: dict) -> None:
    if not getattr(args, "quiet", False) or not args.json:
        print(human)
    if args.json:
        print(json.dumps(data, default=_jsonable))


def _jsonable(o: object) -> object:
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, Path):
        return str(o)
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")


def _scenario_overrides(args: argparse.Namespace, extra: list[str]) -> list[str]:
    return list(getattr(args, "set", None) or []) + extra


# ---------------------------------------------------------------- model
def cmd_model(args: argparse.Namespace) -> int:
    if args.check:
        from gaitopt.tools.calibration import run_check
        return run_check(args, emit)
    from gaitopt.model import default_init_state, load_model, model_facts, read_zml_state
    model = load_model(args.model)
    pos, _ = read_zml_state(args.init) if args.init else default_init_state()
    facts = model_facts(model, pos)
    lines = [f"model {facts['model']}: {facts['ndof']} DOF, {facts['nmuscle']} muscles, "
             f"mass {facts['body_mass']:.2f} kg, leg length {facts['leg_length']:.3f} m", "",
             "DOF                 type    limit-spring range [rad or m]"]
    for d in facts["dofs"]:
        rng = d["limit_spring_range"]
        rng = f"[{rng[0]:.3f}, {rng[-1]:.3f}]" if rng else "free (or spring about 0)"
        lines.append(f"  {d['name']:<18}{d['type']:<8}{rng}")
    lines += ["", "muscle           Fmax[N]  lopt[m] lslack[m] pen[rad]  L/lopt  "
              "moment arms at the initial pose [m]"]
    for m in facts["muscles"]:
        arms = ", ".join(f"{k} {v:+.4f}" for k, v in m["moment_arms"].items())
        lines.append(f"  {m['name']:<14}{m['fmax']:8.0f} {m['lopt']:8.4f} {m['lslack']:8.4f} "
                     f"{m['pennation']:8.4f} {m['fibre_length_norm']:7.3f}  {arms}")
    emit(args, "\n".join(lines), facts)
    return 0


# ---------------------------------------------------------------- simulate
def _state_sequence(states: np.ndarray) -> list[str]:
    from gaitopt.controller import GaitState
    seq: list[int] = []
    for s in states:
        if s >= 0 and (not seq or seq[-1] != s):
            seq.append(int(s))
    return [GaitState(s).name for s in seq]


def simulation_summary(traj, fit) -> dict:  # noqa: ANN001 (Trajectory, Fitness)
    """Summary of world 0: time, fall, distance, speed, steps, gait states."""
    alive = traj.alive[0]
    gs = traj.gait_state[0, alive]
    legs = {leg: _state_sequence(gs[:, j]) for j, leg in enumerate(("right", "left"))}
    steps = sum(seq.count("EARLY_STANCE") for seq in legs.values())
    return {"simulated_time": float(traj.end_time[0]), "fell": bool(traj.fell[0]),
            "fall_time": float(traj.end_time[0]) if traj.fell[0] else None,
            "diverged": bool(traj.diverged[0]), "distance": float(fit.distance[0]),
            "speed": float(fit.speed[0]), "steps": steps, "fitness": float(fit.total[0]),
            "terms": {k: float(v[0]) for k, v in fit.terms.items()}, "gait_states": legs}


def _theta(problem, path: str | None) -> tuple[np.ndarray, list[str]]:  # noqa: ANN001 (Problem)
    """A .par file's best values as the parameter vector (means where it has none)."""
    from gaitopt.controller.params import read_par
    theta = problem.params.mean.copy()
    if not path:
        return theta, []
    par = read_par(path)
    names = problem.params.names
    for i, n in enumerate(names):
        if n in par.best:
            theta[i] = par.best[n]
    skipped = [n for n in par.names if n not in names]
    missing = [n for n in names if n not in par.best]
    if skipped:
        err(f"{path}: skipped {len(skipped)} unknown parameters: {', '.join(skipped)}")
    if missing:
        err(f"{path}: {len(missing)} scenario parameters not in the file use their "
             f"means: {', '.join(missing)}")
    return theta, skipped


def cmd_simulate(args: argparse.Namespace) -> int:
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from gaitopt.runfolder import RunFolder
    from gaitopt.runfolder.output import write_channels_csv, write_sto
    scn = load_scenario(args.scenario, _scenario_overrides(args, []))
    problem = build_problem(scn)
    theta, skipped = _theta(problem, args.params)
    if args.params:
        from gaitopt.runfolder.fingerprint import platform_note
        note = platform_note(Path(args.params).resolve().parent)
        if note:
            err(note)
    traj = problem.simulate(theta[None], duration=args.duration)
    fit = problem.fitness(traj)
    s = simulation_summary(traj, fit)
    s["skipped_parameters"] = skipped
    obj = scn.objective
    if obj.noise.reseed != "never" or obj.noise.validate:
        why = ("objective.noise.reseed: generation: simulated with the draws of seed "
               f"{obj.noise.seed}, which no generation met" if obj.noise.reseed != "never" else
               f"objective.noise.validate: a run's best.par was chosen on {obj.noise.validate} "
               "fresh draws")
        err(f"{args.scenario}: {why}; to reproduce a run's fitness, add --set KEY=VALUE for "
            "each entry of its summary.json 'reproduce'")
    if obj.draws > 1 and args.duration is None:  # the optimiser's fitness: all the draws
        from gaitopt.controller.noise import aggregate
        fd = problem.draw_fitness(theta[None])
        s["draws"] = {"n": obj.draws, "aggregate": obj.aggregate, "fitness": fd.total.tolist(),
                      "end_time": fd.end_time.tolist(), "fell": fd.fell.tolist(),
                      "objective": float(aggregate(fd.total, obj.draws, obj.aggregate,
                                                   q=obj.quantile)[0])}
    if args.out:
        with on_fault("", under=args.out):  # "FIX or choose another"
            out = RunFolder.open_new(Path(args.out))
            write_channels_csv(out / out.CHANNELS, traj)
            write_sto(out / out.COORDINATES, traj)
            out.write_trajectory(traj)
            out.write_model(problem.model)  # for the report's video
            out.write_summary(s)
        s["out"] = str(out.path)
    fall = f"fell at {s['fall_time']:.2f} s" if s["fell"] else "did not fall"
    lines = [f"simulated {s['simulated_time']:.2f} s: {fall}; distance {s['distance']:.2f} m, "
             f"mean speed {s['speed']:.2f} m/s, {s['steps']} steps, fitness {s['fitness']:.3f}"]
    for leg, seq in s["gait_states"].items():
        lines.append(f"  {leg:5} leg states: {' > '.join(seq)}")
    if "draws" in s:
        d = s["draws"]
        lines.append(f"  the trajectory is draw 0 of {d['n']}; objective over the draws "
                     f"({d['aggregate']}): {d['objective']:.3f}, {sum(d['fell'])} fell")
    if args.out:
        lines.append(f"  wrote channels.csv, coordinates.sto, trajectory.npz, model.xml to "
                     f"{args.out}")
    emit(args, "\n".join(lines), s)
    return 0


ROBUSTNESS_JSON, ROBUSTNESS_PNG = "robustness.json", "robustness.png"


def cmd_robustness(args: argparse.Namespace) -> int:
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    from gaitopt.tools.robustness import CHECKS, standard_checks
    checks = tuple(c.strip() for c in args.checks.split(",") if c.strip())
    if not checks or any(c not in CHECKS for c in checks):
        raise GaitoptError(f"gaitopt robustness: --checks: expected some of {','.join(CHECKS)}"
                           f" (comma-separated), got '{args.checks}'")
    for key in ("long", "noisy", "perturbed", "level"):
        v = getattr(args, key)
        if not (np.isfinite(v) and (v > 0 or key == "level" and v == 0)):
            raise GaitoptError(f"gaitopt robustness: --{key}: expected a positive number, "
                               f"got {v}")
    if args.draws < 1:
        raise GaitoptError(f"gaitopt robustness: --draws: expected an integer >= 1, "
                           f"got {args.draws}")
    out = Path(args.out) if args.out else None
    if out and out.exists() and not out.is_dir():
        raise GaitoptError(f"{out}: not a folder; give a folder for --out")
    held = [n for n in (ROBUSTNESS_JSON, ROBUSTNESS_PNG) if out and (out / n).exists()]
    if held:
        raise GaitoptError(f"{out}: holds a robustness check ({', '.join(held)}); give a new "
                           "--out folder")
    problem = build_problem(load_scenario(args.scenario, _scenario_overrides(args, [])))
    theta, _ = _theta(problem, args.params)
    res = standard_checks(problem, theta, long=args.long, noisy=args.noisy,
                          perturbed=args.perturbed, draws=args.draws, level=args.level,
                          seed=args.seed, checks=checks)
    pct = f"{100 * args.level:g} %"
    lines = []
    for key, what in (("long", "long run, no noise"),
                      ("half_timestep", "the same at half the timestep")):
        if key not in res:
            continue
        r = res[key]
        lines.append(f"{what} ({1e3 * r.timestep:g} ms): {'walked' if r.walked[0] else 'fell at'}"
                     f" {r.end_time[0]:.2f} of {r.duration:g} s at {r.speed[0]:.2f} m/s")
    for key, what in (("motor_noise", "motor noise"), ("param_noise", "parameter noise")):
        if key not in res:
            continue
        r = res[key]
        lines.append(f"{what} {pct}: {int(r.walked.sum())} of {len(r.walked)} draws walked "
                     f"{r.duration:g} s (median end {np.median(r.end_time):.2f} s, seed {r.seed})")
    summary = {k: r.summary() for k, r in res.items()}
    if out:
        with on_fault("the checks were not saved: {fix}, then run them again", under=out):
            _write_robustness(out, args, res, summary)
        lines.append(f"wrote {ROBUSTNESS_JSON} and {ROBUSTNESS_PNG} to {out}")
    emit(args, "\n".join(lines), summary)
    return 0


def _write_robustness(out: Path, args: argparse.Namespace, res: dict, summary: dict) -> None:
    from gaitopt.report.robustness_figure import survival_figure
    from gaitopt.runfolder.files import write_text
    out.mkdir(parents=True, exist_ok=True)
    record = {"scenario": str(args.scenario), "params": args.params,
              "overrides": list(args.set or []), **summary}
    named = Path(args.params or args.scenario)
    survival_figure(res, out / ROBUSTNESS_PNG, f"{named.parent.name}/{named.name}")
    write_text(out / ROBUSTNESS_JSON, json.dumps(record, indent=1) + "\n")  # last: complete


# ---------------------------------------------------------------- run
def _refuse_on_resume(args: argparse.Namespace) -> None:
    """--resume continues a run as it was: only --generations may change, and --out names a
    copy to extend with --stages-from (docs/reliability.md)."""
    flags = (("SCENARIO", args.scenario), ("--set", args.set), ("--seeds", args.seeds),
             ("--init", args.init), ("--out", args.out and not args.stages_from),
             ("--executor dask", args.executor == "dask"), ("--scheduler", args.scheduler),
             ("--security", args.security))
    given = [flag for flag, v in flags if v]
    if given:
        raise GaitoptError(f"gaitopt run --resume {args.resume}: {', '.join(given)} cannot "
                           "change a run being resumed (its scenario.yaml and checkpoint fix "
                           "it); only --generations may be given; start a new run instead")


def cmd_run(args: argparse.Namespace) -> int:
    from gaitopt.methods import RunOptions, result_method, scenario_method
    log = (lambda m: None) if args.quiet else err
    if args.stages_from and not args.resume:
        raise GaitoptError("--stages-from: only with --resume RUN (a staged run to extend)")
    if args.resume:
        _refuse_on_resume(args)
        method = result_method(Path(args.resume))
        if args.stages_from:
            from gaitopt.runfolder.stages import extend_stages
            if method.name != "reflex":
                raise GaitoptError(f"--stages-from: a {method.name} run has no stages")
            if args.generations is not None:
                raise GaitoptError("--stages-from: the scenario sets the new stages' "
                                   "generations; give no --generations")
            summary = extend_stages(Path(args.resume), Path(args.stages_from), log=log,
                                    into=Path(args.out) if args.out else None)
        else:
            summary = method.resume(Path(args.resume), log=log, generations=args.generations)
    else:
        if not args.scenario:
            raise GaitoptError("gaitopt run: give a SCENARIO or --resume DIR")
        if (args.scheduler or args.security) and args.executor != "dask":
            raise GaitoptError("--scheduler and --security: only with --executor dask")
        if args.security and not args.scheduler:
            raise GaitoptError("--security: only with --scheduler")
        extra = []
        if args.seeds is not None:
            extra.append(f"optimizer.seeds={args.seeds}")
        if args.generations is not None:
            extra.append(f"optimizer.generations={args.generations}")
        if args.init:
            extra.append(f"optimizer.init_file={Path(args.init).resolve()}")
        from gaitopt.config import load_mapping
        method = scenario_method(load_mapping(args.scenario), where=args.scenario)
        summary = method.run(Path(args.scenario), RunOptions(
            overrides=tuple(_scenario_overrides(args, extra)),
            out_dir=Path(args.out) if args.out else None, log=log, executor=args.executor,
            scheduler=args.scheduler, security=args.security, seed_group=args.seed_group))
    emit(args, method.headline(summary), summary)
    return 0


# ---------------------------------------------------------------- bench, report
def cmd_bench(args: argparse.Namespace) -> int:
    from gaitopt.tools.bench import format_bench, run_bench
    if args.physics:
        from gaitopt.tools.bench_physics import format_physics, physics_table
        res = physics_table(worlds=args.worlds[0], seconds=args.seconds,
                            model=args.muscles[0])
        emit(args, format_physics(res), res)
        return 0
    res = run_bench(worlds=args.worlds, seconds=args.seconds, nthreads=args.threads,
                    baseline=args.baseline, muscles=tuple(args.muscles))
    emit(args, format_bench(res), res)
    return 0


def _check_npz_files(paths: list[Path]) -> None:
    """Every .npz a report reads opens and passes its CRC check (else one line naming it)."""
    import zipfile
    import zlib
    for p in paths:
        for f in sorted({*p.glob("*.npz"), *p.glob("runs/*/*.npz")}):
            try:
                with zipfile.ZipFile(f) as z:
                    bad = z.testzip()
            except (zipfile.BadZipFile, zlib.error, EOFError, OSError) as e:
                raise GaitoptError(f"{f}: truncated or damaged .npz file ({e})") from None
            if bad is not None:
                raise GaitoptError(f"{f}: damaged .npz file (bad CRC in {bad})")


def cmd_report(args: argparse.Namespace) -> int:
    from gaitopt.methods import results_method
    paths = [Path(p) for p in args.results]
    _check_npz_files(paths)
    out = Path(args.out) if args.out else paths[0] / "report"
    with on_fault("the report is not complete: {fix}, then run gaitopt report again",
                  under=out):
        res = results_method(paths).report(paths, out_dir=out, log=err,
                                           video=not args.no_video)
    files = res.get("files", [])
    emit(args, f"report: {len(files)} files in {out}", res)
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from gaitopt.sweep import cli_sweep
    res, human = cli_sweep(args, log=(lambda m: None) if args.quiet else err)
    emit(args, human, res)
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    from gaitopt.report.view import view
    return view(Path(args.target), scenario=Path(args.scenario) if args.scenario else None,
                speed=args.speed, close_after=args.close_after,
                log=(lambda m: None) if args.quiet else err)


def cmd_convert_checkpoint(args: argparse.Namespace) -> int:
    from gaitopt.runfolder.output import convert_legacy_checkpoint
    done = [str(convert_legacy_checkpoint(Path(f))) for f in args.folders]
    emit(args, "\n".join(f"wrote {p}" for p in done), {"converted": done})
    return 0
