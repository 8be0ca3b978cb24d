"""Find and load result folders: `gaitopt run` folders and `gaitopt sweep` folders."""

from __future__ import annotations

import csv
import dataclasses
from pathlib import Path
from typing import Any

from gaitopt.errors import DataError, GaitoptError
from gaitopt.evaluation import Evaluation, EvaluationConfig
from gaitopt.runfolder import RunFolder
from gaitopt.simulation.trajectory import Trajectory

__all__ = ["RunResult", "Sweep", "is_run", "is_sweep", "load_results", "load_run"]

MSG_NOT_RESULT = ("{path}: not a gaitopt result folder (a run folder has summary.json and "
                  "trajectory.npz, a sweep folder sweep.csv and runs/); give a folder written by "
                  "`gaitopt run` or `gaitopt sweep`")
MSG_BAD_YAML = "{file}: not valid YAML ({err})"
MSG_EMPTY_SWEEP = "{path}: sweep folder has no runs/<run_id>/ with summary.json and trajectory.npz"


@dataclasses.dataclass(frozen=True)
class RunResult:
    """One run folder, loaded and scored (world 0 of its trajectory)."""

    label: str
    path: Path
    summary: dict[str, Any]
    trajectory: Trajectory
    evaluation: Evaluation
    model_path: Path | None


@dataclasses.dataclass(frozen=True)
class Sweep:
    """A sweep folder: its table (rows of sweep.csv) and its runs."""

    label: str
    path: Path
    table: list[dict[str, str]]
    runs: list[RunResult]


def is_run(path: Path) -> bool:
    return RunFolder(path).is_result()


def is_sweep(path: Path) -> bool:
    return (path / "sweep.csv").is_file() and (path / "runs").is_dir()


def _config(path: Path, override: EvaluationConfig | None) -> EvaluationConfig:
    if override is not None:
        return override
    folder = RunFolder(path)
    file = folder.scenario_file
    if not file.is_file():
        return EvaluationConfig()
    try:
        scenario = folder.read_scenario()
    except GaitoptError as e:
        raise DataError(MSG_BAD_YAML.format(file=file, err=str(e).removeprefix(f"{file}: "))
                        ) from None
    return EvaluationConfig.from_mapping(scenario.get("evaluation"), where=f"{file}: evaluation",
                                         base_dir=path)


def load_run(path: Path, *, label: str | None = None,
             config: EvaluationConfig | None = None) -> RunResult:
    """Load a run folder and evaluate its trajectory (world 0).

    The scores come from `RunFolder.evaluate`, the same as the sweep's cached
    evaluation.json; a cache made with other settings or rules is brought up to date.
    """
    folder = RunFolder(path)
    if not folder.is_result():
        raise DataError(MSG_NOT_RESULT.format(path=path))
    summary = folder.read_summary()
    traj = folder.read_trajectory()
    cfg = _config(path, config)
    ev = folder.evaluate(cfg, traj=traj)
    if folder.evaluation_file.is_file() and folder.cached_evaluation(cfg) is None:
        folder.keep_evaluation(ev)  # a sweep run's stale cache: the report's scores win
    model = folder.model_file
    return RunResult(label=label or path.name, path=path, summary=summary, trajectory=traj,
                     evaluation=ev, model_path=model if model.is_file() else None)


def _load_sweep(path: Path, *, config: EvaluationConfig | None) -> Sweep:
    with open(path / "sweep.csv", newline="", encoding="utf-8") as f:
        table = list(csv.DictReader(f))
    runs = [load_run(p, label=f"{path.name}/{p.name}", config=config)
            for p in sorted((path / "runs").iterdir()) if is_run(p)]
    if not runs:
        raise DataError(MSG_EMPTY_SWEEP.format(path=path))
    return Sweep(label=path.name, path=path, table=table, runs=runs)


def load_results(paths: list[Path], *, config: EvaluationConfig | None = None
                 ) -> tuple[list[RunResult], list[Sweep]]:
    """All runs (sweep runs flattened, in order) and the sweeps among ``paths``.

    Raises:
      DataError: a path that is neither a run nor a sweep folder.
    """
    runs: list[RunResult] = []
    sweeps: list[Sweep] = []
    for p in map(Path, paths):
        if is_run(p):
            runs.append(load_run(p, config=config))
        elif is_sweep(p):
            sweeps.append(_load_sweep(p, config=config))
            runs.extend(sweeps[-1].runs)
        else:
            raise DataError(MSG_NOT_RESULT.format(path=p))
    seen: dict[str, int] = {}
    unique = []
    for r in runs:  # two folders with the same name get a suffix
        n = seen[r.label] = seen.get(r.label, 0) + 1
        unique.append(r if n == 1 else dataclasses.replace(r, label=f"{r.label} ({n})"))
    return unique, sweeps
