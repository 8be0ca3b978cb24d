"""The ``stages:`` section of a scenario: a staged run's restarts, as frozen records.

A scenario's ``stages:`` section lists the stages in order (docs/robustness.md, "Stages")::

    stages:
      - name: survive             # [a-z0-9_]+, names the stage folder
        generations: 60
        set: {simulation.duration: 4.0, optimizer.sigma: 1.0}   # dotted overrides
      - name: walk
        generations: 600
      - name: robust
        generations: 300
        from: walk                # restart from another finished stage (default: the last)
        set: {objective.draws: 4, objective.noise: {motor: 0.01}}

The runner is gaitopt.runfolder.stages.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import re

import yaml

from gaitopt.errors import ScenarioError, did_you_mean

__all__ = ["Stage", "parse_stages", "fingerprint"]

_NAME = re.compile(r"[a-z0-9_]+")
_KEYS = ("name", "generations", "set", "from")


@dataclasses.dataclass(frozen=True)
class Stage:
    """One restart of a staged run."""

    name: str
    generations: int
    set: tuple[tuple[str, object], ...] = ()  # dotted override key, YAML value
    start: str = ""  # the stage whose best starts this one; "" = the previous one

    def overrides(self) -> list[str]:
        return [f"{k}={_yaml(v)}" for k, v in self.set] + [
            f"optimizer.generations={self.generations}"]


def _yaml(v: object) -> str:
    return yaml.safe_dump(v, default_flow_style=True, width=10_000).strip().removesuffix(
        "\n...").strip()


def parse_stages(value: object, *, where: str) -> tuple[Stage, ...]:
    """Check the structure of a ``stages`` list (values are checked per stage at run start).

    >>> parse_stages([{"name": "a", "generations": 5, "set": {"optimizer.sigma": 0.3}}],
    ...              where="s")[0].overrides()
    ['optimizer.sigma=0.3', 'optimizer.generations=5']
    """
    if value is None:
        return ()
    if not isinstance(value, list) or not value:
        raise ScenarioError(f"{where}: expected a non-empty list of stages")
    out: list[Stage] = []
    for i, st in enumerate(value):
        at = f"{where}[{i}]"
        if not isinstance(st, dict):
            raise ScenarioError(f"{at}: expected a mapping with keys {', '.join(_KEYS)}")
        for k in st:
            if k not in _KEYS:
                raise ScenarioError(f"{at}.{k}: unknown key{did_you_mean(str(k), _KEYS)}")
        name, gens = st.get("name"), st.get("generations")
        if not isinstance(name, str) or not _NAME.fullmatch(name):
            raise ScenarioError(f"{at}.name: expected a name of a-z, 0-9 and _, got {name!r}")
        if name in {s.name for s in out}:
            raise ScenarioError(f"{at}.name: '{name}' names an earlier stage too")
        if isinstance(gens, bool) or not isinstance(gens, int) or gens < 1:
            raise ScenarioError(f"{at}.generations: expected an integer >= 1, got {gens!r}")
        sets = st.get("set") or {}
        if not isinstance(sets, dict) or not all(isinstance(k, str) for k in sets):
            raise ScenarioError(f"{at}.set: expected a mapping of dotted keys to values")
        if any(k.split(".")[0].split("[")[0] == "stages" for k in sets):
            raise ScenarioError(f"{at}.set: a stage cannot set 'stages'")
        start = st.get("from", "")
        if start and start not in {s.name for s in out}:
            raise ScenarioError(f"{at}.from: '{start}' is not an earlier stage")
        out.append(Stage(name, gens, tuple(sets.items()), start))
    return tuple(out)


def fingerprint(stages_mapping: object) -> str:
    return hashlib.sha256(json.dumps(stages_mapping, sort_keys=True).encode()).hexdigest()


