"""One writer per run folder: an exclusive, advisory lock that dies with its process."""

from __future__ import annotations

import contextlib
import datetime
import json
import os
import socket
import threading
from collections.abc import Iterator
from pathlib import Path

from gaitopt.errors import LockedError

__all__ = ["hold", "LOCK", "MSG_LOCKED"]

LOCK = "writer.lock"
MSG_LOCKED = ("{path}: another writer holds it (pid {pid} on {host}, since {since}); wait for "
              "it to finish or stop it")
try:  # POSIX advisory locks: the kernel drops them when their process dies, even by kill -9
    import fcntl
except ImportError:  # pragma: no cover (Windows: no writer lock)
    fcntl = None  # type: ignore[assignment]
_HELD: dict[Path, int] = {}  # the folders this process holds: their lock's depth
_HELD_GUARD = threading.Lock()


@contextlib.contextmanager
def hold(folder: Path, name: str = LOCK) -> Iterator[None]:
    """Hold the folder as its one writer (created if missing): a second writer, in
    another process, gets LockedError naming the holder (pid, host, start time).

    The lock is `flock` on `writer.lock`, which the kernel releases when its process
    ends however it ends, so a folder left by a killed run is taken over at once. The
    file holds the holder's pid, host and start time and is removed on release.
    Nested holds in one process (a staged run and its stages) are one lock. Readers
    take no lock: every file is written whole and renamed (gaitopt.runfolder.files).
    """
    key = Path(folder).resolve()
    with _HELD_GUARD:
        if key in _HELD:
            _HELD[key] += 1
            reentered = True
        else:
            reentered = False
    if reentered:
        try:
            yield
        finally:
            with _HELD_GUARD:
                _HELD[key] -= 1
        return
    Path(folder).mkdir(parents=True, exist_ok=True)
    fd = _acquire(Path(folder), name) if fcntl is not None else None
    with _HELD_GUARD:
        _HELD[key] = 1
    try:
        yield
    finally:
        with _HELD_GUARD:
            del _HELD[key]
        if fd is not None:
            with contextlib.suppress(OSError):
                os.unlink(Path(folder) / name)
            fcntl.flock(fd, fcntl.LOCK_UN)
            os.close(fd)


def _acquire(folder: Path, name: str) -> int:
    """flock `writer.lock` (the file at the path now, not one a releaser unlinked)."""
    path = folder / name
    while True:
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            holder = _read_holder(fd)
            os.close(fd)
            raise LockedError(MSG_LOCKED.format(path=folder, **holder)) from None
        try:
            same = os.path.samestat(os.fstat(fd), os.stat(path))
        except FileNotFoundError:
            same = False
        if same:
            break
        os.close(fd)  # released and removed between our open and our flock: again
    info = {"pid": os.getpid(), "host": socket.gethostname(),
            "since": datetime.datetime.now().isoformat(timespec="seconds")}
    os.ftruncate(fd, 0)
    os.write(fd, (json.dumps(info) + "\n").encode())
    return fd


def _read_holder(fd: int) -> dict[str, object]:
    """The pid, host and start time a held `writer.lock` names ('?' where unreadable)."""
    try:
        d = json.loads(os.pread(fd, 4096, 0).decode())
    except (OSError, ValueError):
        d = {}
    d = d if isinstance(d, dict) else {}
    return {k: d.get(k, "?") for k in ("pid", "host", "since")}
