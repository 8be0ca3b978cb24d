"""The scenario's `controller` section, read into frozen `ControllerSpec` records.

Each reflex names its gait states, type, target, source, delay and its gains and
offsets. A number is fixed; `{mean, std, min, max}` or SCONE's `~mean<min,max>`
makes it a free parameter (see params.parse_param). Defaults follow SCONE's
MuscleReflex / DofReflex / BodyOrientationReflex (docs/facts.md section 2.2).
The `com` type is not SCONE's: a foot-placement term on the body's centre of mass
(its position relative to the other foot, KP, and its velocity, KV), as in SIMBICON
(Yin et al. 2007) and Song & Geyer's 3D reflex model (2015); README.md, "Controller
and scenario files".
"""

from __future__ import annotations

import dataclasses

from gaitopt.config import flag, number, split_at, values
from gaitopt.controller.params import Param, parse_param
from gaitopt.errors import ScenarioError, did_you_mean
from gaitopt.model.h1922 import LUMBAR_DOFS, MUSCLE_BASE_NAMES

__all__ = ["ReflexSpec", "GateSpec", "ControllerSpec", "STATE_NAMES"]

STATE_NAMES = ("EarlyStance", "LateStance", "Liftoff", "Swing", "Landing")
_GROUPS = {"all": 0b11111, "stance": 0b00011, "swing": 0b11100}
_GAINS = {"muscle": ("KF", "KL", "KV", "C0"), "dof": ("KP", "KV", "C0"),
          "body": ("KP", "KV", "C0"), "com": ("KP", "KV", "C0")}
_OFFSETS = {"muscle": {"F0": 0.0, "L0": 1.0, "V0": 0.0}, "dof": {"P0": 0.0, "V0": 0.0},
            "body": {"P0": 0.0, "V0": 0.0}, "com": {"P0": 0.0, "V0": 0.0}}
_FLAGS = {"muscle": {"allow_neg_F": True, "allow_neg_L": True, "allow_neg_V": False},
          "dof": {"mirror_left": False}, "body": {}, "com": {}}
# reflex lists, in parameter order; `extra_reflexes` adds to an included controller's list
_SECTIONS = ("reflexes", "trunk", "extra_reflexes")
_COMMON = ("states", "type", "target", "source", "delay", "axis", "scope")
SOURCE_BODIES = ("torso", "pelvis", "femur", "femur_o", "tibia", "tibia_o")
SOURCE_DOFS = ("pelvis_tilt", "pelvis_list", "pelvis_rotation", "hip_flexion", "hip_adduction",
               "hip_rotation", "knee_angle", "ankle_angle") + LUMBAR_DOFS


@dataclasses.dataclass(frozen=True)
class ReflexSpec:
    """One reflex of the scenario (created once per leg unless it targets a DOF)."""

    kind: str  # muscle | dof | body | com
    target: str  # muscle base name, or a lumbar DOF for the trunk
    source: str | None
    delay: float  # [s]
    mask: int  # 5-bit gait-state mask, bit 0 EarlyStance ... bit 4 Landing
    scope: str  # parameter prefix, e.g. 'S00011' or 'lumbar_joints'
    gains: dict[str, Param | float]
    offsets: dict[str, Param | float]
    allow_neg: dict[str, bool]  # muscle reflexes: per channel F, L, V
    mirror_left: bool = False
    axis: str = "z"


@dataclasses.dataclass(frozen=True)
class GateSpec:
    """A gate on a muscle's feedback, as Geyer & Herr's (2010) knee-overextension term on the
    vasti and SCONE's ConditionalMuscleReflex: the KF, KL and KV terms of the muscle reflexes
    of `target` from `source` are off while the leg's `dof` is above `above` [rad] and still
    rising (for knee_angle: within -above of full extension and extending), both read with
    each term's own delay. C0 stays."""

    target: str
    source: str  # the muscle whose feedback is gated (default: the target's own)
    dof: str  # a leg DOF without its side, e.g. knee_angle
    above: float


@dataclasses.dataclass(frozen=True)
class ControllerSpec:
    """The gait state machine settings and the reflex list."""

    reflexes: tuple[ReflexSpec, ...]
    gates: tuple[GateSpec, ...] = ()
    stance_load_threshold: Param | float = 0.1
    swing_load_threshold: float | None = None  # None: same as stance
    late_stance_threshold: float = 0.0  # leg lengths
    liftoff_threshold: float = -1.0
    landing_threshold: float = 0.0
    symmetric: bool = True
    auto_std_factor: float = 0.1
    auto_std_minimum: float = 0.01

    @classmethod
    def from_mapping(cls, d: dict, *, where: str) -> ControllerSpec:
        kw = values(cls, d, skip=_SECTIONS + ("stance_load_threshold", "gates"),
                    **split_at(where))
        factor, minimum = kw.get("auto_std_factor", 0.1), kw.get("auto_std_minimum", 0.01)
        if factor < 0 or minimum <= 0:
            raise ScenarioError(f"{where}: auto_std_factor must be >= 0 and auto_std_minimum > 0")
        reflexes = []
        for section in _SECTIONS:
            items = d.get(section, [])
            if not isinstance(items, list):
                raise ScenarioError(f"{where}.{section}: expected a list of reflexes")
            for i, r in enumerate(items):
                reflexes.append(_reflex(r, where=f"{where}.{section}[{i}]",
                                        trunk=section == "trunk", factor=factor,
                                        minimum=minimum))
        thr = parse_param(d.get("stance_load_threshold", 0.1), "stance_load_threshold",
                          where=f"{where}.stance_load_threshold", auto_std_factor=factor,
                          auto_std_minimum=minimum)
        gates = _gates(d.get("gates", []), reflexes, where=f"{where}.gates")
        return cls(reflexes=tuple(reflexes), gates=gates, stance_load_threshold=thr, **kw)


_LEG_DOFS = ("hip_flexion", "hip_adduction", "hip_rotation", "knee_angle", "ankle_angle")


def _gates(items: object, reflexes: list[ReflexSpec], *, where: str) -> tuple[GateSpec, ...]:
    if not isinstance(items, list):
        raise ScenarioError(f"{where}: expected a list of gates")
    out = []
    for i, g in enumerate(items):
        at = f"{where}[{i}]"
        if not isinstance(g, dict):
            raise ScenarioError(f"{at}: expected a mapping with target, dof and above")
        for k in g:
            if k not in ("target", "source", "dof", "above"):
                raise ScenarioError(f"{at}.{k}: unknown key for a gate"
                                    f"{did_you_mean(str(k), ['target', 'source', 'dof', 'above'])}")
        for k in ("target", "dof", "above"):
            if k not in g:
                raise ScenarioError(f"{at}.{k}: missing")
        target, source = g["target"], g.get("source", g["target"])
        if g["dof"] not in _LEG_DOFS:
            raise ScenarioError(f"{at}.dof: unknown leg DOF '{g['dof']}'"
                                f"{did_you_mean(str(g['dof']), _LEG_DOFS)}")
        if not any(r.kind == "muscle" and r.target == target and (r.source or target) == source
                   for r in reflexes):
            raise ScenarioError(f"{at}: no muscle reflex of {target} from {source} to gate")
        out.append(GateSpec(target=target, source=source, dof=g["dof"],
                            above=number(g["above"], f"{at}.above")))
    return tuple(out)


def _mask(states: object, where: str) -> int:
    if isinstance(states, str) and states in _GROUPS:
        return _GROUPS[states]
    names = states.split() if isinstance(states, str) else states
    if not isinstance(names, list) or not names:
        raise ScenarioError(f"{where}: expected all, stance, swing or a list of gait states")
    mask = 0
    for s in names:
        if s not in STATE_NAMES:
            raise ScenarioError(f"{where}: unknown gait state '{s}'"
                                f"{did_you_mean(str(s), STATE_NAMES + tuple(_GROUPS))}")
        mask |= 1 << STATE_NAMES.index(s)
    return mask


def _reflex(r: object, *, where: str, trunk: bool, factor: float, minimum: float) -> ReflexSpec:
    if not isinstance(r, dict):
        raise ScenarioError(f"{where}: expected a mapping")
    kind = r.get("type", "muscle")
    if kind not in _GAINS:
        raise ScenarioError(f"{where}.type: unknown reflex type '{kind}'"
                            f"{did_you_mean(str(kind), tuple(_GAINS))}")
    valid = set(_COMMON) | set(_GAINS[kind]) | set(_OFFSETS[kind]) | set(_FLAGS[kind])
    for k in r:
        if k not in valid:
            raise ScenarioError(f"{where}.{k}: unknown key for a {kind} reflex"
                                f"{did_you_mean(k, sorted(valid))}")
    if "target" not in r:
        raise ScenarioError(f"{where}.target: missing; the muscle (or lumbar DOF) it drives")
    target = r["target"]
    targets = LUMBAR_DOFS if trunk else MUSCLE_BASE_NAMES
    if target not in targets:
        what = "lumbar DOF" if trunk else "muscle"
        raise ScenarioError(f"{where}.target: unknown {what} '{target}'"
                            f"{did_you_mean(str(target), targets)}")
    source = r.get("source")
    sources = {"muscle": MUSCLE_BASE_NAMES, "dof": SOURCE_DOFS, "body": SOURCE_BODIES,
               "com": ("com",)}[kind]
    if kind == "com":
        if trunk:
            raise ScenarioError(f"{where}.type: a com reflex drives a leg muscle (it reads the "
                                "other foot), not the trunk")
        source = r.get("source", "com")
    if kind != "muscle" and source is None:
        raise ScenarioError(f"{where}.source: a {kind} reflex needs a source")
    if source is not None and source not in sources:
        raise ScenarioError(f"{where}.source: unknown {kind} source '{source}'"
                            f"{did_you_mean(str(source), sources)}")
    if "delay" not in r:
        raise ScenarioError(f"{where}.delay: missing; the neural delay in seconds")
    delay = number(r["delay"], f"{where}.delay")
    if delay < 0:
        raise ScenarioError(f"{where}.delay: expected a delay >= 0 s, got {delay}")
    mask = 0b11111 if trunk else _mask(r.get("states", "all"), f"{where}.states")
    scope = r.get("scope", "lumbar_joints" if trunk else f"S{mask:05b}")
    axis = r.get("axis", "z")
    if axis not in ("x", "y", "z"):
        raise ScenarioError(f"{where}.axis: expected x, y or z, got {axis!r}")
    par = lambda k, v: parse_param(v, k, where=f"{where}.{k}", auto_std_factor=factor,  # noqa: E731
                                   auto_std_minimum=minimum)
    gains = {k: par(k, r[k]) for k in _GAINS[kind] if k in r}
    if not gains:
        raise ScenarioError(f"{where}: no gain given; expected one of {', '.join(_GAINS[kind])}")
    offsets = {k: par(k, r.get(k, v)) for k, v in _OFFSETS[kind].items()}
    flags = {k: flag(r.get(k, v), f"{where}.{k}") for k, v in _FLAGS[kind].items()}
    allow = {c: flags.get(f"allow_neg_{c}", True) for c in "FLV"}
    return ReflexSpec(kind=kind, target=target, source=source, delay=delay, mask=mask,
                      scope=scope, gains=gains, offsets=offsets, allow_neg=allow,
                      mirror_left=flags.get("mirror_left", False), axis=axis)
