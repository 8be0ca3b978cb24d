"""Files of a run folder, written atomically: each goes to a temporary ``<name>.tmp``, is
flushed and renamed, so a killed run never leaves a half-written file (a resume removes
the temporaries). The paths a folder stores: gaitopt.problem.paths.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

from gaitopt.runfolder.fingerprint import fingerprint

if TYPE_CHECKING:
    from gaitopt.simulation.trajectory import Trajectory

__all__ = ["TMP_SUFFIX", "write_text", "write_npz", "clean_temporaries", "versions"]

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


def versions() -> dict[str, object]:
    """versions.json: the package versions and the platform (gaitopt.runfolder.fingerprint)."""
    return fingerprint()
