"""The run folder: one owner of its layout, its files and its state.

A run folder (`gaitopt run`, `gaitopt simulate --out`, a sweep run, a Dask seed group,
a stage, a USDEID solve) holds::

    scenario.yaml    the resolved scenario (paths relative to this folder)
    source.txt       the scenario file it came from (relative to this folder)
    overrides.txt    the overrides (paths relative to the folder of the scenario they apply
                     to: source.txt's, or this folder without one)
    versions.json    the platform: CPU, libc, package versions (gaitopt.runfolder.fingerprint)
    checkpoint.json  the optimiser's state (data only: gaitopt.optimiser.checkpoint)
    seeds/NNN/       history.csv and best.par per seed
    run.log          one line per generation
    and, when finished: summary.json (with its `method`), best.par, trajectory.npz,
    coordinates.sto, model.xml; evaluation.json once scored.

Every path stored inside is relative, so a folder moved or copied to another machine
still resumes and reports; `read_scenario` gives them back as absolute paths.
"""

from __future__ import annotations

import contextlib
import dataclasses
import datetime
import enum
import json
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

import yaml

from gaitopt.errors import DataError, ResumeError
from gaitopt.optimiser import LockstepCMA
from gaitopt.optimiser.state import load as load_checkpoint
from gaitopt.problem.paths import absolute_path, map_paths, relative_path, stored_overrides
from gaitopt.runfolder.files import versions, write_npz, write_text
from gaitopt.runfolder.lock import LOCK, hold

if TYPE_CHECKING:
    from gaitopt.evaluation import Evaluation, EvaluationConfig
    from gaitopt.model import Model
    from gaitopt.simulation.trajectory import Trajectory

__all__ = ["RunFolder", "Status", "EVALUATOR"]

EVALUATOR = 2  # scoring-rule version of a cached evaluation (2: heel strikes need min_swing_s)
MSG_EXISTS = "{path}: holds a finished run (summary.json); give a new --out folder"
MSG_BAD_JSON = "{file}: not valid JSON ({err}); rerun `gaitopt run` to rewrite it"
class Status(enum.StrEnum):
    """Where a run folder stands."""

    PENDING = "pending"  # no folder yet
    STARTED = "started"  # a folder, no checkpoint yet
    INTERRUPTED = "interrupted"  # a checkpoint, no summary
    DONE = "done"  # summary.json written


def _within_cwd(path: str) -> str:
    """``path`` relative to the working directory if inside it, else as given.

    >>> _within_cwd(os.path.join(os.getcwd(), "runs", "a")), _within_cwd("/elsewhere/a")
    ('runs/a', '/elsewhere/a')
    """
    p = Path(path)
    try:
        return str(p.resolve().relative_to(Path.cwd().resolve())) if p.is_absolute() else path
    except ValueError:
        return path


# ------------------------------------------------------------------ the folder
@dataclasses.dataclass(frozen=True)
class RunFolder:
    """A run folder's files, by name, and the reads and writes that go with them."""

    path: Path

    SCENARIO: ClassVar[str] = "scenario.yaml"
    SOURCE: ClassVar[str] = "source.txt"
    OVERRIDES: ClassVar[str] = "overrides.txt"
    VERSIONS: ClassVar[str] = "versions.json"
    CHECKPOINT: ClassVar[str] = "checkpoint.json"
    SUMMARY: ClassVar[str] = "summary.json"
    TRAJECTORY: ClassVar[str] = "trajectory.npz"
    EVALUATION: ClassVar[str] = "evaluation.json"
    BEST_PAR: ClassVar[str] = "best.par"
    MODEL: ClassVar[str] = "model.xml"
    COORDINATES: ClassVar[str] = "coordinates.sto"
    CHANNELS: ClassVar[str] = "channels.csv"
    LOG: ClassVar[str] = "run.log"
    SEEDS: ClassVar[str] = "seeds"
    LOCK: ClassVar[str] = LOCK
    STAGES: ClassVar[str] = "stages.json"

    def __post_init__(self) -> None:
        object.__setattr__(self, "path", Path(self.path))

    def __truediv__(self, name: str) -> Path:
        return self.path / name

    # the files
    scenario_file = property(lambda self: self.path / self.SCENARIO)
    summary_file = property(lambda self: self.path / self.SUMMARY)
    trajectory_file = property(lambda self: self.path / self.TRAJECTORY)
    checkpoint_file = property(lambda self: self.path / self.CHECKPOINT)
    evaluation_file = property(lambda self: self.path / self.EVALUATION)
    best_par = property(lambda self: self.path / self.BEST_PAR)
    model_file = property(lambda self: self.path / self.MODEL)
    log_file = property(lambda self: self.path / self.LOG)

    # ---------------------------------------------------------------- create
    @classmethod
    def fresh(cls, root: Path, name: str) -> RunFolder:
        """`root/<name>/<YYMMDD.HHMMSS>`, a folder that does not exist yet (not created:
        the run creates it once its scenario is valid)."""
        stamp = datetime.datetime.now().strftime("%y%m%d.%H%M%S")
        base = Path(root) / name / stamp
        path, n = base, 1
        while path.exists():
            path, n = base.with_name(f"{base.name}.{n}"), n + 1
        return cls(path)

    @classmethod
    def create(cls, root: Path, name: str) -> RunFolder:
        """A new folder `root/<name>/<YYMMDD.HHMMSS>`, created, never an existing one."""
        folder = cls.fresh(root, name)
        folder.path.mkdir(parents=True)
        return folder

    @classmethod
    def open_new(cls, path: Path) -> RunFolder:
        """The folder ``path`` (created) for a new run; refused if it holds a finished one."""
        folder = cls(path)
        if folder.is_finished():
            raise ResumeError(MSG_EXISTS.format(path=folder.path))
        folder.path.mkdir(parents=True, exist_ok=True)
        return folder

    # ---------------------------------------------------------------- state
    def is_finished(self) -> bool:
        return self.summary_file.is_file()

    def is_result(self) -> bool:
        """A finished run with a trajectory (what `gaitopt report` reads)."""
        return self.summary_file.is_file() and self.trajectory_file.is_file()

    def has_checkpoint(self) -> bool:
        return self.checkpoint_file.is_file()

    def write_checkpoint(self, data: LockstepCMA | bytes) -> None:
        """checkpoint.json: an optimiser's state (or its `dumps()` bytes), written whole."""
        write_text(self.checkpoint_file, data if isinstance(data, bytes) else data.dumps())

    def read_checkpoint(self) -> LockstepCMA:
        """The optimiser of checkpoint.json (data only: gaitopt.optimiser.state)."""
        return load_checkpoint(self.checkpoint_file)

    def stage_names(self) -> list[str]:
        """The stage folders a staged run's stages.json lists ([] for a plain run)."""
        try:
            d = json.loads((self / self.STAGES).read_text())
        except (OSError, ValueError):
            return []
        names = d.get("stages") if isinstance(d, dict) else None
        return [n for n in names if isinstance(n, str)] if isinstance(names, list) else []

    def status(self) -> Status:
        """DONE (a staged run: every stage it lists too), else INTERRUPTED where it (or a
        stage or Dask seed group inside) has a checkpoint, else STARTED where the folder
        exists, else PENDING."""
        if self.is_finished() and all(RunFolder(self / s).is_finished()
                                      for s in self.stage_names()):
            return Status.DONE
        parts = (f"*/{self.CHECKPOINT}", f"groups/*/{self.CHECKPOINT}")  # stages, seed groups
        if self.has_checkpoint() or any(p for g in parts for p in self.path.glob(g)):
            return Status.INTERRUPTED
        return Status.STARTED if self.path.is_dir() else Status.PENDING

    # ---------------------------------------------------------------- writer's lock
    def lock(self) -> contextlib.AbstractContextManager[None]:
        """Hold the folder as its one writer (gaitopt.runfolder.lock.hold)."""
        return hold(self.path, self.LOCK)

    # ---------------------------------------------------------------- header
    def write_header(self, mapping: dict, overrides: list[str], *,
                     source: Path | None = None) -> None:
        """The resolved scenario, the source scenario's path, the overrides and versions."""
        self.write_scenario(mapping)
        if source is not None:
            self.write_source(source)
        stored = stored_overrides(overrides, source or self.scenario_file)
        write_text(self / self.OVERRIDES, "".join(o + "\n" for o in stored))
        write_text(self / self.VERSIONS, json.dumps(versions(), indent=2) + "\n")

    def write_source(self, source: Path) -> None:
        write_text(self / self.SOURCE, relative_path(Path(source).resolve(), self.path) + "\n")

    def write_scenario(self, mapping: dict) -> None:
        """scenario.yaml, its file paths relative to this folder."""
        rel = map_paths(mapping, lambda p: relative_path(p, self.path))
        write_text(self.scenario_file, yaml.safe_dump(rel, sort_keys=False, width=100))

    def add_override(self, override: str) -> None:
        old = (self / self.OVERRIDES).read_text() if (self / self.OVERRIDES).is_file() else ""
        write_text(self / self.OVERRIDES, old + override + "\n")

    def read_scenario(self) -> dict:
        """scenario.yaml as a mapping, its file paths absolute (safe_load; one-line errors)."""
        path = self.scenario_file
        try:
            d = yaml.safe_load(path.read_text())
        except (yaml.YAMLError, UnicodeDecodeError, RecursionError) as e:
            mark = getattr(e, "problem_mark", None)
            at = f" at line {mark.line + 1}" if mark else ""
            raise ResumeError(f"{path}: malformed YAML{at}: {getattr(e, 'problem', None) or e}"
                              ) from None
        except OSError as e:
            raise ResumeError(f"{path}: cannot read ({e.strerror})") from None
        if not isinstance(d, dict):
            raise ResumeError(f"{path}: expected a mapping of sections, got {type(d).__name__}")
        if "include" in d:
            raise ResumeError(f"{path}: include: a saved scenario is resolved and has no includes")
        return map_paths(d, lambda p: absolute_path(p, self.path))

    def source(self) -> Path:
        """The scenario file the run came from (it only names the run); scenario.yaml if none."""
        src = self / self.SOURCE
        try:
            text = src.read_text().strip() if src.is_file() else ""
        except (OSError, UnicodeDecodeError):
            raise ResumeError(f"{src}: unreadable") from None
        return Path(os.path.normpath(self.path / text)) if Path(text).name else self.scenario_file

    # ---------------------------------------------------------------- results
    def write_trajectory(self, traj: Trajectory) -> None:
        write_npz(self.trajectory_file, traj)

    def write_model(self, model: Model) -> None:
        """model.xml: the compiled model with its options (compliant, ...), for the video."""
        from gaitopt.model import model_xml
        write_text(self.model_file, model_xml(model))

    def write_summary(self, summary: dict, *, method: str = "reflex") -> dict:
        """summary.json, with the method that made it first; the written mapping. Its
        `out_dir` is stored relative to the working directory when the folder lies inside
        it, so a folder made under a checkout names no path of that machine."""
        d = {"method": method, **summary}
        if isinstance(d.get("out_dir"), str):
            d["out_dir"] = _within_cwd(d["out_dir"])
        write_text(self.summary_file, json.dumps(d, indent=2) + "\n")
        return d

    def read_summary(self) -> dict[str, Any]:
        file = self.summary_file
        try:
            d = json.loads(file.read_text(encoding="utf-8"))
        except json.JSONDecodeError as e:
            raise DataError(MSG_BAD_JSON.format(file=file, err=e)) from None
        except (OSError, UnicodeDecodeError) as e:
            raise DataError(f"{file}: cannot read ({type(e).__name__})") from None
        if not isinstance(d, dict):
            raise DataError(f"{file}: expected a JSON object, got {type(d).__name__}")
        return d

    def read_trajectory(self) -> Trajectory:
        from gaitopt.simulation.trajectory import Trajectory
        return Trajectory.load(self.trajectory_file)

    def method(self) -> str:
        """The method that wrote the run: summary.json's `method`; older summaries have
        none: USDEID's are told by their per-speed `speeds` and `files`, the rest are reflex."""
        d = self.read_summary()
        m = d.get("method")
        if isinstance(m, str):
            return m
        return "usdeid" if {"speeds", "files"} <= d.keys() else "reflex"

    # ---------------------------------------------------------------- evaluation
    def evaluate(self, config: EvaluationConfig, *, traj: Trajectory | None = None
                 ) -> Evaluation:
        """The trajectory (world 0; ``traj`` if already read) scored against the reference:
        the one scoring of a run, for the sweep's cache and the report alike."""
        from gaitopt.evaluation import evaluate
        traj = self.read_trajectory() if traj is None else traj
        return evaluate(traj, config=config, world=0)

    def cached_evaluation(self, config: EvaluationConfig) -> dict[str, Any] | None:
        """evaluation.json when made with ``config`` and the current `EVALUATOR`, else None."""
        try:
            d = json.loads(self.evaluation_file.read_text())
        except (OSError, ValueError):
            return None
        if (isinstance(d, dict) and d.get("evaluator") == EVALUATOR
                and d.get("config") == config.to_mapping()):
            return d
        return None

    def keep_evaluation(self, ev: Evaluation) -> dict[str, Any]:
        """Write evaluation.json (curves left out) from a fresh score; its mapping."""
        d = {**ev.to_dict(curves=False), "evaluator": EVALUATOR}
        write_text(self.evaluation_file, json.dumps(d, indent=1, allow_nan=False) + "\n")
        return d

    def evaluation(self, config: EvaluationConfig) -> dict[str, Any]:
        """The run's evaluation (curves left out), computed once and kept as evaluation.json.

        The cache is used only if it was made with the same settings and `EVALUATOR`
        version (bumped whenever the scoring rules change); otherwise it is rewritten.
        """
        cached = self.cached_evaluation(config)
        return cached if cached is not None else self.keep_evaluation(self.evaluate(config))
