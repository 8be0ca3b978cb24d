"""Result folders: atomic writes, per-seed histories, .par, .sto, summary, resume.

A run folder is self-contained: `scenario.yaml` (resolved), `overrides.txt`,
`versions.json`, `checkpoint.json`, `seeds/<seed>/history.csv` and `best.par`,
and, when finished, `best.par`, `summary.json`, `trajectory.npz`, `model.xml`,
`coordinates.sto` and `run.log`.
"""

from __future__ import annotations

import csv
import datetime
import io
import json
import os
import platform
from importlib import metadata
from pathlib import Path

import numpy as np
import yaml

from gaitopt.errors import ResumeError
from gaitopt.optimiser import LEGACY_CHECKPOINT, LockstepCMA
from gaitopt.params import ParamSpec, write_par
from gaitopt.trajectory import Trajectory

__all__ = ["new_run_dir", "write_text", "write_npz", "write_run_header", "write_seed_files",
           "write_sto", "write_channels_csv", "versions", "open_resume", "clean_temporaries",
           "read_saved_scenario", "convert_legacy_checkpoint", "CHECKPOINT"]

CHECKPOINT = "checkpoint.json"  # data only: gaitopt.checkpoint
TMP_SUFFIX = ".tmp"


def _tmp(path: Path) -> Path:
    return path.with_name(path.name + TMP_SUFFIX)


def _fsync_replace(tmp: Path, path: Path) -> None:
    with open(tmp, "rb+") as f:
        os.fsync(f.fileno())
    os.replace(tmp, path)


def write_text(path: Path, text: str | bytes) -> None:
    """Write a file atomically: a temporary `<name>.tmp`, flushed to disk, then renamed."""
    tmp = _tmp(path)
    if isinstance(text, bytes):
        tmp.write_bytes(text)
    else:
        tmp.write_text(text)
    _fsync_replace(tmp, path)


def write_npz(path: Path, traj: Trajectory) -> None:
    """`Trajectory.save`, atomically (np.savez writes to an open file, then rename)."""
    tmp = _tmp(path)
    with open(tmp, "wb") as f:
        traj.save(f)
    _fsync_replace(tmp, path)


def clean_temporaries(folder: Path) -> list[Path]:
    """Remove the `*.tmp` files a killed run left in its folder; returns them."""
    left = [p for p in folder.rglob("*" + TMP_SUFFIX) if p.is_file()]
    for p in left:
        p.unlink()
    return left


def new_run_dir(root: Path, name: str) -> Path:
    """`root/<name>/<YYMMDD.HHMMSS>`, never an existing folder."""
    stamp = datetime.datetime.now().strftime("%y%m%d.%H%M%S")
    base = root / name / stamp
    path, n = base, 1
    while path.exists():
        path, n = base.with_name(f"{base.name}.{n}"), n + 1
    path.mkdir(parents=True)
    return path


def versions() -> dict[str, str]:
    out = {"python": platform.python_version()}
    for pkg in ("gaitopt", "mujoco", "cma", "numpy"):
        try:
            out[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            out[pkg] = "unknown"
    return out


def write_run_header(path: Path, mapping: dict, overrides: list[str], *,
                     source: Path | None = None) -> None:
    """The resolved scenario, the overrides, package versions and the scenario's source."""
    write_text(path / "scenario.yaml", yaml.safe_dump(mapping, sort_keys=False, width=100))
    if source is not None:
        write_text(path / "source.txt", str(source) + "\n")
    write_text(path / "overrides.txt", "".join(o + "\n" for o in overrides))
    write_text(path / "versions.json", json.dumps(versions(), indent=2) + "\n")


def write_seed_files(path: Path, opt: LockstepCMA, spec: ParamSpec) -> None:
    """Per seed: history.csv and best.par (SCONE format)."""
    for s in opt.seeds:
        d = path / "seeds" / f"{s:03d}"
        d.mkdir(parents=True, exist_ok=True)
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(["generation", "best", "median", "best_so_far", "sigma", "evaluations",
                    "failed"])
        for h in opt.history[s]:
            w.writerow([h.generation, f"{h.best:.10g}", f"{h.median:.10g}",
                        f"{h.best_so_far:.10g}", f"{h.sigma:.6g}", h.evaluations, h.failed])
        write_text(d / "history.csv", buf.getvalue())
        es = opt.es[s]
        write_par(d / "best.par", spec, opt.best_x[s], mean=np.asarray(es.result.xfavorite),
                  std=np.asarray(es.result.stds))


def write_sto(path: Path, traj: Trajectory, *, world: int = 0) -> None:
    """OpenSim storage (.sto) of the coordinates of one world (rad, m)."""
    alive = traj.alive[world]
    t, q = traj.time[alive], traj.qpos[world, alive]
    lines = ["gaitopt coordinates", "version=1", f"nRows={len(t)}",
             f"nColumns={1 + len(traj.dof_names)}", "inDegrees=no", "endheader",
             "\t".join(("time",) + traj.dof_names)]
    lines += ["\t".join([f"{ti:.5f}"] + [f"{v:.8g}" for v in row]) for ti, row in zip(t, q)]
    write_text(path, "\n".join(lines) + "\n")


def write_channels_csv(path: Path, traj: Trajectory, *, world: int = 0) -> None:
    """All recorded channels of one world as CSV (one column per scalar channel)."""
    alive = traj.alive[world]
    cols: dict[str, np.ndarray] = {"time": traj.time[alive]}
    for i, n in enumerate(traj.dof_names):
        cols[f"{n}"] = traj.qpos[world, alive, i]
        cols[f"{n}_u"] = traj.qvel[world, alive, i]
    for f in ("excitation", "activation", "force", "fiber_length", "fiber_velocity"):
        for i, m in enumerate(traj.muscle_names):
            cols[f"{m}.{f}"] = getattr(traj, f)[world, alive, i]
    for j, foot in enumerate(("r", "l")):
        for a, ax in enumerate("xyz"):
            cols[f"grf_{foot}_{ax}"] = traj.grf[world, alive, j, a]
    for f in ("head_acc", "com_pos", "com_vel"):
        for a, ax in enumerate("xyz"):
            cols[f"{f}_{ax}"] = getattr(traj, f)[world, alive, a]
    for f in ("actuator_moment", "passive_moment"):
        for i, n in enumerate(traj.dof_names):
            cols[f"{n}.{f}"] = getattr(traj, f)[world, alive, i]
    for j, leg in enumerate(("r", "l")):
        cols[f"gait_state_{leg}"] = traj.gait_state[world, alive, j]
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(cols)
    for row in zip(*cols.values()):
        w.writerow([f"{v:.7g}" for v in row])
    write_text(path, buf.getvalue())


def read_saved_scenario(path: Path) -> dict:
    """A run folder's scenario.yaml as a mapping (safe_load; one-line errors)."""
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
    return d


def open_resume(path: Path) -> tuple[dict, Path, LockstepCMA]:
    """The resolved scenario, its source path and the checkpoint of a run folder.

    The source path only names the scenario: the saved scenario.yaml is used.
    """
    if not path.is_dir():
        raise ResumeError(f"{path}: no such results folder")
    scn = path / "scenario.yaml"
    if not scn.is_file():
        raise ResumeError(f"{path}: not a gaitopt run folder (no scenario.yaml)")
    mapping = read_saved_scenario(scn)
    src = path / "source.txt"
    try:
        source = Path(src.read_text().strip()) if src.is_file() else scn
    except (OSError, UnicodeDecodeError):
        raise ResumeError(f"{src}: unreadable") from None
    if not source.name:
        source = scn
    return mapping, source, LockstepCMA.load(path / CHECKPOINT)


def convert_legacy_checkpoint(folder: Path) -> Path:
    """Rewrite a trusted `checkpoint.pkl` of an earlier gaitopt as `checkpoint.json`; its path.

    Unpickling runs whatever code the file names: the caller vouches for the file
    (`gaitopt convert-checkpoint --trusted`). The new file is read back and must encode
    to the same bytes before the pickle is removed.
    """
    old, new = folder / LEGACY_CHECKPOINT, folder / CHECKPOINT
    if not old.is_file():
        raise ResumeError(f"{old}: no pickle checkpoint to convert")
    import pickle
    try:
        with open(old, "rb") as f:
            opt = pickle.load(f)  # noqa: S301 (trusted by the caller, see above)
    except Exception as e:  # noqa: BLE001 (any failure of a foreign pickle is the file's)
        raise ResumeError(f"{old}: unreadable pickle ({type(e).__name__}: {e})") from None
    if not isinstance(opt, LockstepCMA):
        raise ResumeError(f"{old}: not a gaitopt checkpoint")
    data = opt.dumps()
    if LockstepCMA.loads(data, where=new).dumps() != data:
        raise ResumeError(f"{old}: the converted checkpoint does not read back identically")
    write_text(new, data)
    old.unlink()
    return new
