"""The `gaitopt` command line: the parser and `main`, the only code that exits or reads argv.

The commands themselves are in gaitopt.commands.

User errors (GaitoptError, and argparse's) print one line and exit 2; a fault of the
machine (a full disk, a read-only or unwritable folder: errors.MachineFault) prints one line
and exits 74; an interrupt exits 130 and says what was saved; anything else is a bug and
shows its traceback (`GAITOPT_DEBUG=1` shows tracebacks for the others too).
"""

from __future__ import annotations

import argparse
import math
import os
import signal
import sys
from typing import NoReturn

from gaitopt.commands import (
    cmd_bench,
    cmd_convert_checkpoint,
    cmd_model,
    cmd_report,
    cmd_robustness,
    cmd_run,
    cmd_simulate,
    cmd_sweep,
    cmd_view,
    err,
)
from gaitopt.errors import (
    FAULT_EXIT,
    STORAGE_ERRNOS,
    GaitoptError,
    MachineFault,
    is_interrupt,
)
from gaitopt.tools.bench import MODELS as BENCH_MODELS

__all__ = ["main"]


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
                    "hunt_crossley contact against their analytic laws (gaitopt.tools.calibration)")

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
    sp.add_argument("--out", help="folder for robustness.json and robustness.png (survival "
                    "curves of the draws)")
    sp.add_argument("--seed", type=int, default=1_000_003, help="noise seed of the draws")
    sp.add_argument("--checks", default="long,half_timestep,motor_noise,param_noise",
                    help="the checks to run, comma-separated (default: all four)")
    sp.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a scenario key")

    sp = add("run", cmd_run, "Optimise a scenario with CMA-ES (seeds in lockstep).")
    sp.add_argument("scenario", nargs="?")
    sp.add_argument("--seeds", type=_positive_int, help="number of seeds (optimizer.seeds)")
    sp.add_argument("--generations", type=_positive_int,
                    help="max generations (optimizer.generations); the one setting "
                    "--resume may change")
    sp.add_argument("--init", help="SCONE .par for the initial means (optimizer.init_file)")
    sp.add_argument("--out", help="results folder (default runs/<scenario>/<date.time>)")
    sp.add_argument("--resume", metavar="DIR", help="continue a run folder from its checkpoint")
    sp.add_argument("--stages-from", metavar="SCENARIO", help="with --resume of a staged run: "
                    "add the stages this scenario lists after the run's own, then continue "
                    "(with --out NEW: in a copy of the run, leaving it as it is)")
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
    sp.add_argument("--muscles", nargs="+", choices=list(BENCH_MODELS),
                    default=["rigid"], help="models to measure (rigid: the shipped gait; "
                    "compliant: the same with compliant tendons; default: the default model "
                    "on its own walk; predictive, predictive_ds: the predictive gaits without "
                    "and with the double-support terms; predictive_knee: with the knee gate, "
                    "limit and slack fibre too; other than rigid: this checkout, 1 thread)")
    sp.add_argument("--physics", action="store_true", help="engine settings by cost against "
                    "error instead (the first --worlds value, e.g. --worlds 17, and the "
                    "first --muscles model)")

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
    sp.add_argument("--workers", type=_positive_int, metavar="N", help="with --executor dask "
                    "and no --scheduler: worker processes of the LocalCluster started here, "
                    "one thread each (default 1)")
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
        err("gaitopt: " + " ".join(ln.strip() for ln in str(e).splitlines()))  # one line
        return 2
    except (MachineFault, OSError) as e:
        if debug or not (isinstance(e, MachineFault) or e.errno in STORAGE_ERRNOS):
            raise
        err(f"gaitopt: {e if isinstance(e, MachineFault) else MachineFault(e)}")
        return FAULT_EXIT
    except (KeyboardInterrupt, SystemError) as e:
        if not is_interrupt(e):
            raise
        saved = getattr(e, "saved", None)
        if saved is None:  # stopped before anything was checkpointed
            saved = ("no checkpoint was written (nothing to resume; start the run again)"
                     if args.command == "run" else "nothing was saved")
        err(f"gaitopt: interrupted; {saved}")
        if argv is None:  # the command itself: leave now, with everything on disk, as
            sys.stdout.flush()  # interpreter shutdown after an interrupted MuJoCo batch
            os._exit(130)  # can crash (1 in 6 SIGTERMs ended in SIGSEGV instead of 130)
        return 130
    except BrokenPipeError:  # output piped into e.g. `head`: stop quietly
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
