"""User-facing errors: one line, exit code 2 (see cli.main)."""

from __future__ import annotations

import contextlib
import difflib
from collections.abc import Callable, Iterable, Iterator

__all__ = [
    "GaitoptError",
    "ScenarioError",
    "ModelError",
    "DataError",
    "ResumeError",
    "LockedError",
    "Interrupted",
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
