"""The methods: what a scenario's ``method:`` names and a result's summary.json records.

`METHODS` maps the name users type to what runs and reports that method. Each entry
imports its modules only when called, so a reflex run never imports USDEID (scipy's
optimisers, CasADi, pyplot) and a USDEID solve never imports MuJoCo's simulation loop.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence
from pathlib import Path

from gaitopt.errors import ResumeError, ScenarioError, did_you_mean
from gaitopt.runfolder import RunFolder

__all__ = ["Method", "RunOptions", "METHODS", "DEFAULT", "scenario_method", "result_method",
           "results_method"]

DEFAULT = "reflex"
MSG_UNKNOWN = "{where}: method: unknown method {name!r}{hint}"
MSG_MIXED = ("gaitopt report: the results come from different methods ({found}); report each "
             "method's results separately")


@dataclasses.dataclass(frozen=True)
class RunOptions:
    """How to run a scenario (from `gaitopt run`)."""

    overrides: tuple[str, ...] = ()
    out_dir: Path | None = None  # None: results/<scenario>/<date.time>
    log: Callable[[str], None] = print
    executor: str = "local"  # local | dask (reflex: seed groups on a Dask cluster)
    scheduler: str | None = None
    security: str | None = None
    seed_group: int = 5


@dataclasses.dataclass(frozen=True)
class Method:
    """One method: how its scenarios run and its results are reported.

    run: (scenario file, options) -> summary.
    resume: (run folder, log, generations) -> summary.
    report: (result folders, out_dir, log, video) -> {"files": [...], ...}.
    headline: summary -> the one line `gaitopt run` prints.
    """

    name: str
    run: Callable[[Path, RunOptions], dict]
    resume: Callable[..., dict]
    report: Callable[..., dict]
    headline: Callable[[dict], str]


def _run_reflex(path: Path, opts: RunOptions) -> dict:
    overrides = list(opts.overrides)
    if opts.executor == "dask":
        from gaitopt.sweep import run_seed_groups
        out = opts.out_dir or RunFolder.fresh(Path("runs"), path.stem).path  # made once valid
        return run_seed_groups(path.resolve(), overrides=overrides, out_dir=out,
                               group_size=opts.seed_group, address=opts.scheduler,
                               security=opts.security, log=opts.log)
    from gaitopt.problem.scenario import load_scenario
    from gaitopt.runfolder.run import default_out_dir, run_loaded
    from gaitopt.runfolder.stages import run_stages
    scenario = load_scenario(path, overrides)
    out = opts.out_dir or default_out_dir(scenario)
    run = run_stages if scenario.stages else run_loaded  # a staged run: its stages' runner
    return run(scenario, overrides=overrides, out_dir=out, log=opts.log)


def _resume_reflex(folder: Path, *, log: Callable[[str], None], generations: int | None
                   ) -> dict:
    from gaitopt.runfolder.run import resume_run
    from gaitopt.runfolder.stages import is_staged, resume_stages
    if is_staged(folder):
        if generations is not None:
            raise ResumeError(f"{folder}: --generations sets one stage's limit; resume the "
                              "stage's own folder with it, or edit the stage list")
        return resume_stages(folder, log=log)
    return resume_run(folder, log=log, generations=generations)


def _report_reflex(paths: list[Path], *, out_dir: Path, log: Callable[[str], None],
                   video: bool) -> dict:
    from gaitopt.report import report
    return report(paths, out_dir=out_dir, log=log, video=video)


def _headline_reflex(s: dict) -> str:
    fall = "fell" if s["fell"] else "no fall"
    last = Path(s["out_dir"]) / s.get("final_stage", "")  # a staged run: its last stage
    return (f"best seed {s['best_seed']}: fitness {s['fitness']:.4f}, {s['distance']:.2f} m at "
            f"{s['speed']:.2f} m/s, {fall} ({s['generations']} generations) -> {s['out_dir']}\n"
            f"next: gaitopt report {last}\n"
            f"replay: gaitopt simulate {last / 'scenario.yaml'} --params {last / 'best.par'}")


def _run_usdeid(path: Path, opts: RunOptions) -> dict:
    from gaitopt.usdeid.run import run
    return run(path, overrides=list(opts.overrides), out_dir=opts.out_dir, log=opts.log)


def _resume_usdeid(folder: Path, *, log: Callable[[str], None], generations: int | None
                   ) -> dict:
    raise ResumeError(f"{folder}: a USDEID result has no checkpoint (its solves do not "
                      "resume); run its scenario again")


def _report_usdeid(paths: list[Path], *, out_dir: Path, log: Callable[[str], None],
                   video: bool) -> dict:
    from gaitopt.usdeid.report import report
    return report(paths[0], out_dir=out_dir)


METHODS: dict[str, Method] = {
    "reflex": Method("reflex", _run_reflex, _resume_reflex, _report_reflex, _headline_reflex),
    "usdeid": Method("usdeid", _run_usdeid, _resume_usdeid, _report_usdeid,
                     lambda s: f"usdeid: results in {s['out_dir']}\n"
                               f"next: gaitopt report {s['out_dir']}"),
}


def scenario_method(mapping: dict, *, where: str | Path) -> Method:
    """The method a loaded scenario mapping names (``method:``, default reflex)."""
    name = mapping.get("method", DEFAULT) if isinstance(mapping, dict) else DEFAULT
    if not isinstance(name, str) or name not in METHODS:
        raise ScenarioError(MSG_UNKNOWN.format(where=where, name=name,
                                               hint=did_you_mean(str(name), METHODS)))
    return METHODS[name]


def result_method(path: Path) -> Method:
    """The method that wrote a result folder (its summary.json); a sweep folder is reflex's."""
    folder = RunFolder(path)
    name = folder.method() if folder.is_finished() else DEFAULT
    if name not in METHODS:
        raise ScenarioError(MSG_UNKNOWN.format(where=folder.summary_file, name=name,
                                               hint=did_you_mean(str(name), METHODS)))
    return METHODS[name]


def results_method(paths: Sequence[Path]) -> Method:
    """The one method of all ``paths`` (a report shows one method's results)."""
    found = list(dict.fromkeys(result_method(p).name for p in paths))
    if len(found) > 1:
        raise ScenarioError(MSG_MIXED.format(found=", ".join(found)))
    return METHODS[found[0]]
