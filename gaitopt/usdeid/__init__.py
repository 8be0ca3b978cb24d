"""USDEID: planar SSP gait prediction by inverse dynamics without forward integration.

Reproduces Rahmati, Rostami & Beigzadeh (2018), Technol Health Care 26(6):889-907, with the
reconstruction of ``shared/spec/usdeid-facts.md`` section 1.4 (see ``docs/usdeid.md``).
CLI entry points: ``is_usdeid``, ``run``, ``is_usdeid_result``, ``report``.
"""

from __future__ import annotations

import json
from pathlib import Path

__all__ = ["is_usdeid", "run", "is_usdeid_result", "report"]


def __getattr__(name: str) -> object:
    """`run` and `report` are imported on first use: they load scipy, CasADi and pyplot
    (about 1.6 s), which a reflex command must not pay just to learn it is not USDEID."""
    if name not in ("run", "report"):
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    import importlib
    fn = getattr(importlib.import_module(f"{__name__}.{name}"), name)
    globals()[name] = fn  # replaces the submodule the import bound to the same name
    return fn


def is_usdeid(mapping: dict) -> bool:
    """True when a loaded scenario mapping selects ``method: usdeid``."""
    return isinstance(mapping, dict) and mapping.get("method") == "usdeid"


def is_usdeid_result(path: Path) -> bool:
    """True when ``path`` is a result folder written by ``run`` (``summary.json`` marker)."""
    summary = Path(path) / "summary.json"
    if not summary.is_file():
        return False
    try:
        return json.loads(summary.read_text()).get("method") == "usdeid"
    except (OSError, ValueError, AttributeError):
        return False
