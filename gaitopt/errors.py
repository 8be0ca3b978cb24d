"""User-facing errors: one line, exit code 2 for bad input and 74 for a fault of the
machine (see cli.main)."""

from __future__ import annotations

import contextlib
import difflib
import errno
import os
from collections.abc import Callable, Iterable, Iterator

__all__ = [
    "GaitoptError",
    "ScenarioError",
    "ModelError",
    "DataError",
    "ResumeError",
    "LockedError",
    "Interrupted",
    "MachineFault",
    "FAULT_EXIT",
    "is_fault",
    "on_fault",
    "did_you_mean",
    "is_interrupt",
    "on_interrupt",
    "is_file",
]


class GaitoptError(Exception):
    """Bad input from the user. The CLI prints only the message and exits 2."""


class ScenarioError(GaitoptError):
    """A malformed scenario, override or parameter file."""


class ModelError(GaitoptError):
    """A missing or malformed model file, or an unknown model name."""


class DataError(GaitoptError):
    """Missing or malformed data (reference curves, trajectories, results)."""


class LockedError(GaitoptError):
    """A run folder that another writer holds (gaitopt.runfolder.RunFolder.lock)."""


class ResumeError(GaitoptError):
    """A results folder that cannot be resumed."""


class Interrupted(KeyboardInterrupt):
    """Ctrl-C or SIGTERM, saying what was saved, so that the CLI's message is true.

    saved: e.g. "the checkpoint was written (continue with --resume DIR)".
    """

    def __init__(self, saved: str) -> None:
        super().__init__(saved)
        self.saved = saved


# the exit code of a fault of the machine: EX_IOERR of BSD's sysexits.h
FAULT_EXIT = 74
# what a full disk, a quota, a read-only or unwritable folder, or an --out that cannot be made
# raise inside a writer's `on_fault` block; any other OSError is a bug and keeps its traceback
FAULT_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EACCES, errno.EPERM,
                          errno.ENOENT, errno.ENOTDIR, errno.EFBIG})
# the faults that are the storage's wherever they are raised (the CLI's last resort): a
# missing or forbidden path outside a writer may be a read, or a bug, and keeps its traceback
STORAGE_ERRNOS = frozenset({errno.ENOSPC, errno.EDQUOT, errno.EROFS, errno.EFBIG})


def is_fault(e: BaseException) -> bool:
    """An OSError of the machine's storage (FAULT_ERRNOS), not of the program.

    >>> is_fault(OSError(errno.ENOSPC, "No space left on device", "x")), is_fault(OSError())
    (True, False)
    """
    return isinstance(e, OSError) and e.errno in FAULT_ERRNOS


# what the user does about each kind of fault: FIX stands for it in a MachineFault's advice
FIX = "{fix}"
_FIXES = {errno.ENOSPC: "free space", errno.EDQUOT: "free space", errno.EFBIG: "free space",
          errno.EROFS: "make the folder writable", errno.EACCES: "make the folder writable",
          errno.EPERM: "make the folder writable", errno.ENOENT: "create the folder",
          errno.ENOTDIR: "create the folder"}


class MachineFault(Exception):
    """A write refused by the machine (full disk, read-only or unwritable folder): the CLI
    prints one line, the path, the cause and what to do next, and exits FAULT_EXIT.

    then: what was kept and how to go on, FIX standing for the fault's remedy, e.g.
    "its last checkpoint is kept: {fix}, then gaitopt run --resume DIR".

    >>> str(MachineFault(OSError(errno.EROFS, "Read-only file system", "/mnt/r")))
    'cannot write /mnt/r: Read-only file system (EROFS); make the folder writable or choose another'
    >>> str(MachineFault(OSError(errno.ENOSPC, "No space left on device", "/d/c"),
    ...                  "it is kept: {fix}, then resume"))
    'cannot write /d/c: No space left on device (ENOSPC); it is kept: free space, then resume'
    """

    def __init__(self, cause: OSError, then: str = "") -> None:
        self.cause, self.then = cause, then
        name = errno.errorcode.get(cause.errno or 0, "?")
        where = cause.filename if cause.filename is not None else "a file"
        fix = _FIXES.get(cause.errno or 0, "fix the folder")
        advice = then.replace(FIX, fix) if then else f"{fix} or choose another"
        super().__init__(f"cannot write {where}: {cause.strerror} ({name}); {advice}")


@contextlib.contextmanager
def on_fault(then: Callable[[], str] | str, under: str | os.PathLike | None = None
             ) -> Iterator[None]:
    """Turn a fault of the machine (`is_fault`) raised in the block into a `MachineFault`
    saying ``then`` (a string, or a callable asked once the fault happened); a
    MachineFault from an inner block keeps its own advice. With ``under``, only a fault on
    a path in that folder (the writer's output; a missing input is not a fault)."""
    try:
        yield
    except OSError as e:
        if not is_fault(e) or under is not None and not _inside(e.filename, under):
            raise
        raise MachineFault(e, then() if callable(then) else then) from None


def _inside(path: object, folder: str | os.PathLike) -> bool:
    """path is folder, or in it, or one of the folders above it that a write creates."""
    if path is None:
        return False
    p, f = os.path.abspath(os.fsdecode(path)), os.path.abspath(folder)
    return os.path.commonpath([p, f]) in (p, f)


def is_file(path: object) -> bool:
    """Path(path).is_file(), False also for a name the OS refuses (too long, NUL, ...)."""
    from pathlib import Path
    try:
        return Path(str(path)).is_file()
    except (OSError, ValueError):
        return False


def did_you_mean(name: str, choices: Iterable[str]) -> str:
    """Suffix suggesting the closest valid name, or listing the choices.

    >>> did_you_mean('solues', ['soleus', 'vasti'])
    " (did you mean 'soleus'?)"
    """
    choices = list(choices)
    close = difflib.get_close_matches(name, choices, n=1, cutoff=0.6)
    if close:
        return f" (did you mean '{close[0]}'?)"
    if len(choices) <= 12:
        return " (valid: " + ", ".join(choices) + ")"
    return ""


def is_interrupt(e: BaseException) -> bool:
    """Ctrl-C or SIGTERM: a KeyboardInterrupt, or the SystemError that numba makes of one
    raised while a compiled function was calling back into Python.

    >>> try:
    ...     raise SystemError("returned a result with an exception set") from KeyboardInterrupt()
    ... except SystemError as err:
    ...     is_interrupt(err), is_interrupt(SystemError("other"))
    (True, False)
    """
    seen: set[int] = set()
    while e is not None and id(e) not in seen:
        if isinstance(e, KeyboardInterrupt):
            return True
        if not isinstance(e, SystemError):
            return False
        seen.add(id(e))
        e = e.__cause__ or e.__context__
    return False


@contextlib.contextmanager
def on_interrupt(action: Callable[[], None]) -> Iterator[None]:
    """Run ``action`` (e.g. write a checkpoint, or raise an `Interrupted` that says what was
    saved) when the block is stopped by Ctrl-C or SIGTERM (`is_interrupt`), then go on
    stopping as a KeyboardInterrupt; any other error passes untouched."""
    try:
        yield
    except (KeyboardInterrupt, SystemError) as e:
        if not is_interrupt(e):
            raise
        action()
        if isinstance(e, KeyboardInterrupt):
            raise
        raise KeyboardInterrupt from e
