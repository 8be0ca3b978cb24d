"""File paths a scenario names (the model, the init file, reference CSVs), and how a run
folder stores them: relative to the folder, or to the scenario an override applies to, so
that a folder moved to another machine still resumes (gaitopt.runfolder)."""

from __future__ import annotations

import copy
import os
from collections.abc import Callable
from pathlib import Path

import yaml

__all__ = ["BUILTIN_MODEL", "map_paths", "rebase_paths", "relative_path", "absolute_path",
           "stored_overrides"]

BUILTIN_MODEL = "h1922"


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


def rebase_paths(d: dict, src: Path, dst: Path) -> dict:
    """A copy of an included scenario mapping whose relative file paths, written from the
    folder ``src``, name the same files from the folder ``dst`` (the including file's).

    >>> rebase_paths({"optimizer": {"init_file": "../results/a.par"}}, Path("scenarios"),
    ...              Path("experiments/x"))["optimizer"]["init_file"]
    '../../results/a.par'
    """
    return map_paths(d, lambda p: p if Path(p).is_absolute() else Path(
        os.path.relpath(src / p, dst)).as_posix())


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
