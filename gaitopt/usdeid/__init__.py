"""USDEID: planar SSP gait prediction by inverse dynamics without forward integration.

Reproduces Rahmati, Rostami & Beigzadeh (2018), Technol Health Care 26(6):889-907, with the
reconstruction of ``shared/spec/usdeid-facts.md`` section 1.4 (see ``docs/usdeid.md``).
Entry points: ``run`` and ``report``, reached through `gaitopt.methods.METHODS`.
"""

from __future__ import annotations

__all__ = ["run", "report"]


def __getattr__(name: str) -> object:
    """`run` and `report` are imported on first use: they load scipy, CasADi and pyplot
    (about 1.6 s)."""
    if name not in ("run", "report"):
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    import importlib
    fn = getattr(importlib.import_module(f"{__name__}.{name}"), name)
    globals()[name] = fn  # replaces the submodule the import bound to the same name
    return fn
