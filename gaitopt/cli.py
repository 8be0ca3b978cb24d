"""The `gaitopt` command line: the only module that prints, exits or reads argv.

User errors (GaitoptError, and argparse's) print one line and exit 2; an interrupt
exits 130 and says what was saved; anything else is a bug and shows its traceback
(`GAITOPT_DEBUG=1` shows tracebacks for user errors too).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import signal
import sys
from pathlib import Path
from typing import NoReturn

import numpy as np

from gaitopt.errors import GaitoptError

__all__ = ["main"]


def _err(msg: str) -> None:
    print(msg, file=sys.stderr, flush=True)


def _emit(args: argparse.Namespace, human: str, data: dict) -> None:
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
        from gaitopt.checks import run_check
        return run_check(args, _emit)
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
                     f"{m['pennation']:8.4f} {m['fiber_length_norm']:7.3f}  {arms}")
    _emit(args, "\n".join(lines), facts)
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
    from gaitopt.params import read_par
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
        _err(f"{path}: skipped {len(skipped)} unknown parameters: {', '.join(skipped)}")
    if missing:
        _err(f"{path}: {len(missing)} scenario parameters not in the file use their "
             f"means: {', '.join(missing)}")
    return theta, skipped


def cmd_simulate(args: argparse.Namespace) -> int:
    from gaitopt.problem import build_problem
    from gaitopt.results import write_channels_csv, write_sto
    from gaitopt.runfolder import RunFolder
    from gaitopt.scenario import load_scenario
    scn = load_scenario(args.scenario, _scenario_overrides(args, []))
    problem = build_problem(scn)
    theta, skipped = _theta(problem, args.params)
    traj = problem.simulate(theta[None], duration=args.duration)
    fit = problem.fitness(traj)
    s = simulation_summary(traj, fit)
    s["skipped_parameters"] = skipped
    obj = scn.objective
    if obj.draws > 1 and args.duration is None:  # the optimiser's fitness: all the draws
        from gaitopt.noise import aggregate
        fd = problem.draw_fitness(theta[None])
        s["draws"] = {"n": obj.draws, "aggregate": obj.aggregate, "fitness": fd.total.tolist(),
                      "end_time": fd.end_time.tolist(), "fell": fd.fell.tolist(),
                      "objective": float(aggregate(fd.total, obj.draws, obj.aggregate,
                                                   q=obj.quantile)[0])}
    if args.out:
        out = RunFolder.open_new(Path(args.out))
        write_channels_csv(out / out.CHANNELS, traj)
        write_sto(out / out.COORDINATES, traj)
        out.write_trajectory(traj)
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
        lines.append(f"  wrote channels.csv, coordinates.sto, trajectory.npz to {args.out}")
    _emit(args, "\n".join(lines), s)
    return 0


def cmd_robustness(args: argparse.Namespace) -> int:
    from gaitopt.problem import build_problem
    from gaitopt.robustness import standard_checks
    from gaitopt.scenario import load_scenario
    for key in ("long", "noisy", "perturbed", "level"):
        v = getattr(args, key)
        if not (np.isfinite(v) and (v > 0 or key == "level" and v == 0)):
            raise GaitoptError(f"gaitopt robustness: --{key}: expected a positive number, "
                               f"got {v}")
    if args.draws < 1:
        raise GaitoptError(f"gaitopt robustness: --draws: expected an integer >= 1, "
                           f"got {args.draws}")
    problem = build_problem(load_scenario(args.scenario, _scenario_overrides(args, [])))
    theta, _ = _theta(problem, args.params)
    res = standard_checks(problem, theta, long=args.long, noisy=args.noisy,
                          perturbed=args.perturbed, draws=args.draws, level=args.level,
                          seed=args.seed)
    pct = f"{100 * args.level:g} %"
    lr = res["long"]
    lines = [f"long run, no noise: {'walked' if lr.walked[0] else 'fell at'} "
             f"{lr.end_time[0]:.2f} of {lr.duration:g} s at {lr.speed[0]:.2f} m/s"]
    for key, what in (("motor_noise", "motor noise"), ("param_noise", "parameter noise")):
        r = res[key]
        lines.append(f"{what} {pct}: {int(r.walked.sum())} of {len(r.walked)} draws walked "
                     f"{r.duration:g} s (median end {np.median(r.end_time):.2f} s, seed {r.seed})")
    _emit(args, "\n".join(lines), {k: r.summary() for k, r in res.items()})
    return 0


# ---------------------------------------------------------------- run
def _refuse_on_resume(args: argparse.Namespace) -> None:
    """--resume continues a run as it was: only --generations may change (docs/reliability.md)."""
    given = [flag for flag, v in (("SCENARIO", args.scenario), ("--set", args.set),
                                  ("--seeds", args.seeds), ("--init", args.init),
                                  ("--out", args.out), ("--executor dask",
                                                        args.executor == "dask"),
                                  ("--scheduler", args.scheduler), ("--security",
                                                                    args.security))
             if v]
    if given:
        raise GaitoptError(f"gaitopt run --resume {args.resume}: {', '.join(given)} cannot "
                           "change a run being resumed (its scenario.yaml and checkpoint fix "
                           "it); only --generations may be given; start a new run instead")


def cmd_run(args: argparse.Namespace) -> int:
    from gaitopt.methods import RunOptions, result_method, scenario_method
    log = (lambda m: None) if args.quiet else _err
    if args.resume:
        _refuse_on_resume(args)
        method = result_method(Path(args.resume))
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
    _emit(args, method.headline(summary), summary)
    return 0


# ---------------------------------------------------------------- bench, report
def cmd_bench(args: argparse.Namespace) -> int:
    from gaitopt.bench import format_bench, run_bench
    if args.physics:
        from gaitopt.bench_physics import format_physics, physics_table
        res = physics_table(worlds=args.worlds[0], seconds=args.seconds)
        _emit(args, format_physics(res), res)
        return 0
    res = run_bench(worlds=args.worlds, seconds=args.seconds, nthreads=args.threads,
                    baseline=args.baseline, muscles=tuple(args.muscles))
    _emit(args, format_bench(res), res)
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
    res = results_method(paths).report(paths, out_dir=out, log=_err, video=not args.no_video)
    files = res.get("files", [])
    _emit(args, f"report: {len(files)} files in {out}", res)
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from gaitopt.sweep import cli_sweep
    res, human = cli_sweep(args, log=(lambda m: None) if args.quiet else _err)
    _emit(args, human, res)
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    from gaitopt.view import view
    return view(Path(args.target), scenario=Path(args.scenario) if args.scenario else None,
                speed=args.speed, close_after=args.close_after,
                log=(lambda m: None) if args.quiet else _err)


# ---------------------------------------------------------------- parser
def cmd_convert_checkpoint(args: argparse.Namespace) -> int:
    from gaitopt.results import convert_legacy_checkpoint
    done = [str(convert_legacy_checkpoint(Path(f))) for f in args.folders]
    _emit(args, "\n".join(f"wrote {p}" for p in done), {"converted": done})
    return 0


def _positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return v


def _positive_float(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(f"expected a positive finite number, got {text!r}")
    return v


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit 2), like every other gaitopt error."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"gaitopt: {self.prog}: {message} (see {self.prog} --help)\n")


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="gaitopt", description="Predictive gait simulation: "
                                "H1922-like model in MuJoCo, reflex controller, CMA-ES.")
    sub = p.add_subparsers(dest="command", required=True)

    def add(name: str, fn, help: str) -> argparse.ArgumentParser:  # noqa: ANN001, A002
        sp = sub.add_parser(name, help=help, description=help)
        sp.set_defaults(fn=fn)
        sp.add_argument("--json", action="store_true",
                        help="print one JSON object as the last output line")
        sp.add_argument("--quiet", action="store_true", help="no progress output")
        return sp

    sp = add("model", cmd_model, "Show a model: DOFs, muscles, mass, fibre lengths and "
             "moment arms at the initial pose.")
    sp.add_argument("model", nargs="?", default="h1922", help="MJCF path or 'h1922' (default)")
    sp.add_argument("--init", help="SCONE .zml initial state (default InitStateH1922Gait10)")
    sp.add_argument("--check", action="store_true", help="measure the compliant muscle and "
                    "hunt_crossley contact against their analytic laws (gaitopt.checks)")

    sp = add("simulate", cmd_simulate, "Simulate a scenario from its parameter means or a "
             ".par file's best values and summarise the gait.")
    sp.add_argument("scenario")
    sp.add_argument("--params", help="SCONE .par file (its best values are used)")
    sp.add_argument("--duration", type=_positive_float, help="override simulation.duration [s]")
    sp.add_argument("--out", help="folder for channels.csv, coordinates.sto, trajectory.npz")
    sp.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a scenario key")

    sp = add("robustness", cmd_robustness, "Robustness of a gait: a long run without noise, "
             "and draws of motor noise and of parameter noise (fresh seeds).")
    sp.add_argument("scenario")
    sp.add_argument("--params", help="SCONE .par file (its best values are used)")
    sp.add_argument("--long", type=float, default=30.0, help="long-run duration [s]")
    sp.add_argument("--noisy", type=float, default=20.0, help="motor-noise draw duration [s]")
    sp.add_argument("--perturbed", type=float, default=10.0,
                    help="parameter-noise draw duration [s]")
    sp.add_argument("--draws", type=int, default=20, help="draws per noisy check")
    sp.add_argument("--level", type=float, default=0.01, help="noise SD, relative (0.01 = 1 %%)")
    sp.add_argument("--seed", type=int, default=1_000_003, help="noise seed of the draws")
    sp.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a scenario key")

    sp = add("run", cmd_run, "Optimise a scenario with CMA-ES (seeds in lockstep).")
    sp.add_argument("scenario", nargs="?")
    sp.add_argument("--seeds", type=_positive_int, help="number of seeds (optimizer.seeds)")
    sp.add_argument("--generations", type=_positive_int,
                    help="max generations (optimizer.generations); the one setting "
                    "--resume may change")
    sp.add_argument("--init", help="SCONE .par for the initial means (optimizer.init_file)")
    sp.add_argument("--out", help="results folder (default results/<scenario>/<date.time>)")
    sp.add_argument("--resume", metavar="DIR", help="continue a run folder from its checkpoint")
    sp.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a scenario key")
    sp.add_argument("--executor", choices=["local", "dask"], default="local",
                    help="dask: seed groups as tasks on a Dask cluster")
    sp.add_argument("--scheduler", help="Dask scheduler address (default: a LocalCluster on "
                    "127.0.0.1)")
    sp.add_argument("--seed-group", type=_positive_int, default=5, help="seeds per Dask task")
    sp.add_argument("--security", metavar="YAML", help="Dask TLS settings for --scheduler "
                    "(a YAML of distributed.Security arguments: tls_ca_file, "
                    "tls_client_cert, tls_client_key, require_encryption); see "
                    "docs/reliability.md")

    sp = add("bench", cmd_bench, "Cost of simulating walking worlds: engine vs closed loop, "
             "per world count and thread count (docs/performance.md).")
    sp.add_argument("--worlds", type=int, nargs="+", default=[1, 17, 102, 510])
    sp.add_argument("--seconds", type=float, default=1.0, help="simulated seconds per measurement")
    sp.add_argument("--threads", type=int, nargs="+", default=[1, 2], help="engine thread counts")
    sp.add_argument("--baseline", help="a gaitopt source checkout to measure beside this one, "
                    "or JSON from an earlier `gaitopt bench --json`")
    sp.add_argument("--muscles", nargs="+", choices=["rigid", "compliant"], default=["rigid"],
                    help="muscle models to measure (compliant: this checkout, 1 thread)")
    sp.add_argument("--physics", action="store_true", help="engine settings by cost against "
                    "error instead (the first --worlds value, e.g. --worlds 17)")

    sp = add("report", cmd_report, "Evaluate results against experimental data: tables, "
             "figures, index page, video.")
    sp.add_argument("results", nargs="+", help="run or sweep folders")
    sp.add_argument("--out", help="output folder (default <first result>/report)")
    sp.add_argument("--no-video", action="store_true", help="skip the video")

    sp = add("view", cmd_view, "Play a result folder or a .par back in MuJoCo's viewer "
             "(muscles coloured by activation, GRF); keys in docs/report-video.md.")
    sp.add_argument("target", metavar="RESULT_OR_PAR", help="run folder, or a SCONE .par file")
    sp.add_argument("--scenario", help="scenario for a .par (default: scenario.yaml beside it)")
    sp.add_argument("--speed", type=float, default=1.0, help="playback speed (1 = real time)")
    sp.add_argument("--close-after", type=float, help="close after this many wall seconds")

    sp = add("sweep", cmd_sweep, "Objective-weight sweep of the study (see README).")
    sp.add_argument("what", choices=["weights"])
    sp.add_argument("scenario", nargs="?", default=None)
    sp.add_argument("--config", help="sweep YAML (weights, criteria, seeds, generations)")
    sp.add_argument("--out", help="sweep folder")
    sp.add_argument("--dry-run", action="store_true", help="list the runs and stop")
    sp.add_argument("--executor", choices=["local", "dask"], default="local")
    sp.add_argument("--scheduler", help="Dask scheduler address, e.g. tcp://127.0.0.1:8786")
    sp.add_argument("--security", metavar="YAML", help="Dask TLS settings for --scheduler "
                    "(see `gaitopt run --help`)")
    sp.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a scenario key")

    sp = add("convert-checkpoint", cmd_convert_checkpoint, "Rewrite the checkpoint.pkl of run "
             "folders made by earlier gaitopt versions as checkpoint.json. Reading a pickle "
             "can run code: only for folders you made yourself or fully trust.")
    sp.add_argument("folders", nargs="+", metavar="DIR")
    sp.add_argument("--trusted", action="store_true", required=True,
                    help="required: you trust these pickles not to run code")
    return p


def _interrupt_on_signals() -> None:
    """SIGTERM (and SIGINT where a background shell ignored it) stop a run like Ctrl-C:
    the checkpoint is written (once the optimisation has started) and the exit code is
    130."""
    def handler(signum: int, frame: object) -> None:
        raise KeyboardInterrupt
    signal.signal(signal.SIGTERM, handler)
    if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    _interrupt_on_signals()
    debug = os.environ.get("GAITOPT_DEBUG") == "1"
    try:
        return args.fn(args)
    except GaitoptError as e:
        if debug:
            raise
        _err("gaitopt: " + " ".join(ln.strip() for ln in str(e).splitlines()))  # one line
        return 2
    except KeyboardInterrupt as e:
        saved = getattr(e, "saved", None)
        if saved is None:  # stopped before anything was checkpointed
            saved = ("no checkpoint was written (nothing to resume; start the run again)"
                     if args.command == "run" else "nothing was saved")
        _err(f"gaitopt: interrupted; {saved}")
        if argv is None:  # the command itself: leave now, with everything on disk, as
            sys.stdout.flush()  # interpreter shutdown after an interrupted MuJoCo batch
            os._exit(130)  # can crash (1 in 6 SIGTERMs ended in SIGSEGV instead of 130)
        return 130
    except BrokenPipeError:  # output piped into e.g. `head`: stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
