"""Files of a run folder, written atomically: each goes to a temporary ``<name>.tmp``, is
flushed and renamed, so a killed run never leaves a half-written file (a resume removes
the temporaries). The paths a folder stores: gaitopt.problem.paths.
"""

from __future__ import annotations

import os
from collections.abc import Callable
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


def _atomic(path: Path, write: Callable[[Path], None]) -> None:
    """write(tmp), then flush and rename it to path. On any failure (a full disk, an
    interrupt) the temporary is removed, so the old file stays whole and nothing is left."""
    tmp = _tmp(path)
    try:
        write(tmp)
        _fsync_replace(tmp, path)
    except BaseException as e:
        tmp.unlink(missing_ok=True)
        if isinstance(e, OSError) and e.errno is not None and e.filename is None:
            e.filename = str(path)  # a write's ENOSPC names no file
        raise


def write_text(path: Path, text: str | bytes) -> None:
    """Write a file atomically: a temporary `<name>.tmp`, flushed to disk, then renamed."""
    data = text if isinstance(text, bytes) else text.encode()
    _atomic(path, lambda tmp: tmp.write_bytes(data))


def write_npz(path: Path, traj: Trajectory) -> None:
    """`Trajectory.save`, atomically (np.savez writes to an open file, then rename)."""
    def save(tmp: Path) -> None:
        with open(tmp, "wb") as f:
            traj.save(f)
    _atomic(path, save)


def clean_temporaries(folder: Path) -> list[Path]:
    """Remove the `*.tmp` files a killed run left in its folder; returns them."""
    left = [p for p in folder.rglob("*" + TMP_SUFFIX) if p.is_file()]
    for p in left:
        p.unlink()
    return left


def versions() -> dict[str, object]:
    """versions.json: the package versions and the platform (gaitopt.runfolder.fingerprint)."""
    return fingerprint()
