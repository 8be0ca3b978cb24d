"""Files of a run folder: atomic writes, and the file paths a folder stores.

Every file is written to a temporary ``<name>.tmp``, flushed and renamed, so a killed
run never leaves a half-written file (a resume removes the temporaries). File paths in
a stored scenario or override are kept relative (to the run folder, or to the scenario
file an override applies to), so a folder moved to another machine still resumes.
"""

from __future__ import annotations

import copy
import os
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

import yaml

from gaitopt.fingerprint import fingerprint

if TYPE_CHECKING:
    from gaitopt.trajectory import Trajectory

__all__ = ["TMP_SUFFIX", "write_text", "write_npz", "clean_temporaries", "versions",
           "map_paths", "relative_path", "absolute_path", "stored_overrides"]

TMP_SUFFIX = ".tmp"
BUILTIN_MODEL = "h1922"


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


def versions() -> dict[str, object]:
    """versions.json: the package versions and the platform (gaitopt.fingerprint)."""
    return fingerprint()


# ------------------------------------------------------------------ stored paths
def _is_path(key: tuple[str, ...], value: object) -> bool:
    """Whether a scenario value at ``key`` is a file path (not a built-in or packaged name)."""
    if not isinstance(value, str) or not value:
        return False
    if key in (("model",), ("model", "name")):
        return value != BUILTIN_MODEL
    if key == ("optimizer", "init_file"):
        return True
    if key[0] != "evaluation":
        return False
    return key[1:] == ("reference_csv",) or (  # a source is a packaged name or a CSV file
        len(key) == 3 and key[1] in ("sources", "sd_sources") and value.endswith(".csv"))


def map_paths(d: dict, fn: Callable[[str], str]) -> dict:
    """A copy of a scenario mapping with ``fn`` applied to every stored file path."""
    d = copy.deepcopy(d)
    for section in ("model", "optimizer", "evaluation"):
        node = d.get(section)
        if _is_path((section,), node):
            d[section] = fn(node)
        if not isinstance(node, dict):
            continue
        for k, v in node.items():
            if _is_path((section, k), v):
                node[k] = fn(v)
            elif isinstance(v, dict):
                for var, src in v.items():
                    if _is_path((section, k, var), src):
                        v[var] = fn(src)
    return d


def relative_path(path: str | Path, base: Path) -> str:
    """``path`` relative to the folder ``base`` (relative paths are kept as they are)."""
    if not Path(path).is_absolute():
        return str(path)
    return os.path.relpath(Path(path).resolve(), base.resolve())


def absolute_path(path: str, base: Path) -> str:
    return path if Path(path).is_absolute() else str((base / path).resolve())


def stored_overrides(overrides: list[str], scenario: Path) -> list[str]:
    """Overrides as stored: file paths relative to the folder of the scenario they apply to."""
    base = Path(scenario).resolve().parent
    return [_override(o, base) for o in overrides]


def _override(o: str, base: Path) -> str:
    """An override `key=value` with an absolute file path made relative to ``base``."""
    key, sep, val = o.partition("=")
    if not sep:
        return o
    try:
        value = yaml.safe_load(val)
    except yaml.YAMLError:
        return o
    parts = tuple(key.split("."))
    if _is_path(parts, value) and Path(value).is_absolute():
        return f"{key}={relative_path(value, base)}"
    return o
