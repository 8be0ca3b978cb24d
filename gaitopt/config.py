"""The config toolkit: YAML with includes, `a.b[2].c=value` overrides, one strict builder.

Every scenario section (simulation, controller, objective, optimizer, evaluation,
sweep, USDEID) is a frozen dataclass. Its fields carry their checks as metadata
(`setting(default, lo=, hi=, gt=, choices=, what=, ...)`), and `build` reads a YAML
mapping into it strictly: an unknown key names the closest valid one, a value of
the wrong type or outside its range names the file and the dotted key, as
`<file>: <dotted.key>: expected <what>, got <value>`. Cross-field checks live in
the class's `__post_init__`; their messages start at the section's key and the
builder puts the file in front.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import re
import types
import typing
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

import yaml

from gaitopt.errors import ScenarioError, did_you_mean, is_file

__all__ = ["setting", "build", "values", "check", "at", "split_at", "number", "flag", "merge",
           "load_mapping", "load_yaml", "apply_overrides", "check_finite"]

# Words for "expected <what>" when a field's metadata gives no `what`.
SPOKEN = {bool: "true or false", int: "an integer", float: "a number", str: "a string"}
TYPE_NAMES = {bool: "bool", int: "int", float: "float", str: "str"}  # name_types=True
MSG_EXPECTED = "{at}: expected {what}, got {value!r}"
MSG_UNKNOWN_KEY = "{at}: unknown key{hint}"
MSG_UNKNOWN_VALUE = "{at}: unknown value {value!r}{hint}"
MSG_OVERRIDE = "{where}: override '{text}': expected {usage}"
MSG_OVERRIDE_KEY = ("{where}: override '{text}': expected key=value with a dotted key such "
                    "as optimizer.sigma or controller.reflexes[2].delay")


def setting(default: Any = dataclasses.MISSING, *, factory: Callable[[], Any] | None = None,
            lo: float | None = None, hi: float | None = None, gt: float | None = None,
            lt: float | None = None, choices: Iterable[str] | None = None,
            what: str | None = None, shape: str | None = None, length: int | None = None,
            parse: Callable[[Any, str], Any] | None = None) -> Any:
    """A dataclass field with its checks.

    lo/hi: closed bounds, gt/lt: open bounds (of each item of a tuple field).
    choices: the valid strings. what: the "expected ..." text (else derived from the
    bounds, or the type's word). shape, length: a tuple field's text and its length.
    parse(value, at) -> value: a reader of its own for a structured field.
    """
    meta = {k: v for k, v in dict(lo=lo, hi=hi, gt=gt, lt=lt, what=what, shape=shape,
                                  length=length, parse=parse).items() if v is not None}
    if choices is not None:
        meta["choices"] = tuple(choices)
    if factory is not None:
        return dataclasses.field(default_factory=factory, metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


def at(where: str, key: str) -> str:
    """The location of a key in errors: `<file>: <dotted.key>`.

    >>> at("walk.yaml", "optimizer.sigma"), at("", "init.config.seeds")
    ('walk.yaml: optimizer.sigma', 'init.config.seeds')
    """
    return f"{where}: {key}" if where else key


def split_at(where: str) -> dict[str, str]:
    """`build`'s where and key from a section's location, for `from_mapping(d, where=...)`.

    >>> split_at("walk.yaml: optimizer"), split_at("init.config")
    ({'where': 'walk.yaml', 'key': 'optimizer'}, {'where': '', 'key': 'init.config'})
    """
    file, sep, key = where.rpartition(": ")
    return {"where": file, "key": key} if sep else {"where": "", "key": where}


def _join(key: str, name: str) -> str:
    return f"{key}.{name}" if key else name


def number(v: object, where: str, *, what: str = "a number") -> float:
    """A YAML number (not a bool) as float; `where` is the key's location."""
    if isinstance(v, bool) or not isinstance(v, int | float):
        raise ScenarioError(MSG_EXPECTED.format(at=where, what=what, value=v))
    return float(v)


def flag(v: object, where: str) -> bool:
    if not isinstance(v, bool):
        raise ScenarioError(MSG_EXPECTED.format(at=where, what="true or false", value=v))
    return v


def _bounds_text(meta: dict, kind: type) -> str:
    """The text of a field's bounds, e.g. 'a number in [0, 4096]' or 'a positive integer'."""
    noun = "an integer" if kind is int else "a number"
    lo, hi, gt, lt = (meta.get(k) for k in ("lo", "hi", "gt", "lt"))
    if lo is not None and hi is not None:
        return f"a number in [{lo:g}, {hi:g}]"
    if gt == 0 and lt is None and hi is None or kind is int and lo == 1 and hi is None:
        return f"a positive {noun.split()[-1]}"
    if kind is int and lo == 0 and hi is None and lt is None:
        return "a non-negative integer"
    parts = [f"{op} {b:g}" for op, b in ((">=", lo), (">", gt), ("<=", hi), ("<", lt))
             if b is not None]
    return " ".join([noun, " and ".join(parts)]) if parts else SPOKEN[kind]


def _scalar(kind: type, v: object, meta: dict, where: str, name_types: bool) -> object:
    """One bool, int, float or str value checked against its metadata."""
    bounded = any(k in meta for k in ("lo", "hi", "gt", "lt"))
    what = meta.get("what") or (_bounds_text(meta, kind) if bounded else SPOKEN[kind])
    type_what = TYPE_NAMES[kind] if name_types else what
    ok = (isinstance(v, bool) if kind is bool else type(v) is int if kind is int
          else isinstance(v, str) if kind is str else
          isinstance(v, int | float) and not isinstance(v, bool))
    if not ok:
        raise ScenarioError(MSG_EXPECTED.format(at=where, what=type_what, value=v))
    if kind is str and "choices" in meta and v not in meta["choices"]:
        if "what" in meta:
            raise ScenarioError(MSG_EXPECTED.format(at=where, what=what, value=v))
        raise ScenarioError(MSG_UNKNOWN_VALUE.format(at=where, value=v,
                                                     hint=did_you_mean(v, meta["choices"])))
    if kind in (int, float):
        if not math.isfinite(v):
            raise ScenarioError(MSG_EXPECTED.format(at=where, what="a finite number", value=v))
        lo, hi, gt, lt = (meta.get(k) for k in ("lo", "hi", "gt", "lt"))
        if ((lo is not None and v < lo) or (hi is not None and v > hi)
                or (gt is not None and v <= gt) or (lt is not None and v >= lt)):
            raise ScenarioError(MSG_EXPECTED.format(at=where, what=what, value=v))
        return float(v) if kind is float else v
    return v


def _value(hint: Any, v: object, meta: dict, where: str, key: str, *, name_types: bool) -> object:
    """A field's value read by its type hint (key: its dotted key, for nested sections)."""
    loc = at(where, key)
    if "parse" in meta:
        return meta["parse"](v, loc)
    args = typing.get_args(hint)
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        if v is None and type(None) in args:
            return None
        hint = next(a for a in args if a is not type(None))
        args = typing.get_args(hint)
    if dataclasses.is_dataclass(hint):
        return build(hint, v, where=where, key=key, name_types=name_types)
    if typing.get_origin(hint) is tuple:
        shape = meta.get("shape", "a non-empty list")
        n = meta.get("length")
        if not isinstance(v, list | tuple) or not v or (n is not None and len(v) != n):
            raise ScenarioError(MSG_EXPECTED.format(at=loc, what=shape, value=v))
        return tuple(_scalar(args[0], x, meta, at(where, f"{key}[{i}]"), name_types)
                     for i, x in enumerate(v))
    return _scalar(hint, v, meta, loc, name_types)


def values(cls: type, mapping: object, *, where: str, key: str = "", skip: Iterable[str] = (),
           name_types: bool = False) -> dict[str, Any]:
    """The checked keyword arguments of `cls` from a mapping (keys in `skip` are known
    but left to the caller). name_types: type errors name the Python type ('int')."""
    if not isinstance(mapping, dict):
        raise ScenarioError(MSG_EXPECTED.format(at=at(where, key or "<top>"), what="a mapping",
                                                value=mapping))
    fields = {f.name: f for f in dataclasses.fields(cls)}
    skip = tuple(skip)
    for k in mapping:
        if k not in fields and k not in skip:
            names = [*fields, *(s for s in skip if s not in fields)]
            raise ScenarioError(MSG_UNKNOWN_KEY.format(at=at(where, _join(key, str(k))),
                                                       hint=did_you_mean(str(k), names)))
    hints = typing.get_type_hints(cls)
    return {k: _value(hints[k], v, dict(fields[k].metadata), where, _join(key, k),
                      name_types=name_types)
            for k, v in mapping.items() if k not in skip}


def build(cls: type, mapping: object, *, where: str, key: str = "",
          name_types: bool = False) -> Any:
    """A frozen `cls` from a YAML mapping, strictly: `where` is the file, `key` the
    section's dotted key. The class's own checks (`__post_init__`) get the file too."""
    kw = values(cls, mapping, where=where, key=key, name_types=name_types)
    try:
        return cls(**kw)
    except ScenarioError as e:
        raise ScenarioError(at(where, str(e))) from None


def check(obj: object, key: str, *, name_types: bool = False) -> None:
    """Check a constructed record's fields against their metadata (for `__post_init__`,
    so that a record made in code is held to the rules a scenario file is)."""
    hints = typing.get_type_hints(type(obj))
    for f in dataclasses.fields(obj):
        if f.metadata and "parse" not in f.metadata:
            _value(hints[f.name], getattr(obj, f.name), dict(f.metadata), "",
                   _join(key, f.name), name_types=name_types)


def check_finite(d: object, where: str, key: str = "") -> None:
    """Every number in a scenario mapping is finite: NaN or inf is never a setting.

    >>> check_finite({"optimizer": {"sigma": float("nan")}}, where="s.yaml")
    Traceback (most recent call last):
    gaitopt.errors.ScenarioError: s.yaml: optimizer.sigma: expected a finite number, got nan
    """
    if isinstance(d, float) and not math.isfinite(d):
        raise ScenarioError(f"{where}: {key}: expected a finite number, got {d}")
    if isinstance(d, dict):
        for k, v in d.items():
            check_finite(v, where, f"{key}.{k}" if key else str(k))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            check_finite(v, where, f"{key}[{i}]")


# ------------------------------------------------------------------ files and overrides
def merge(base: dict, top: dict) -> dict:
    """`top` over `base`, mappings merged key by key (a copy)."""
    out = copy.deepcopy(base)
    for k, v in top.items():
        out[k] = merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def load_yaml(path: Path, what: str = "scenario file") -> object:
    """One YAML file, its read and parse errors as one-line ScenarioErrors."""
    if not is_file(path):
        raise ScenarioError(f"{path}: {what} not found")
    try:
        return yaml.safe_load(path.read_text())
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f" at line {mark.line + 1}" if mark else ""
        raise ScenarioError(f"{path}: malformed YAML{line}: {getattr(e, 'problem', e)}") from None
    except UnicodeDecodeError:
        raise ScenarioError(f"{path}: not a text file (a YAML scenario is UTF-8 text)") from None
    except RecursionError:
        raise ScenarioError(f"{path}: malformed YAML: nested too deeply") from None
    except OSError as e:
        raise ScenarioError(f"{path}: cannot read ({e.strerror})") from None


def load_mapping(path: str | Path, rebase: Callable[[dict, Path, Path], dict] | None = None,
                 _seen: tuple[Path, ...] = ()) -> dict:
    """Read a YAML scenario with its `include:` files (relative to it) merged underneath;
    this file wins. ``rebase(mapping, from_dir, to_dir)`` moves the relative file paths of
    an included mapping from its own folder to the including file's, so that every path
    resolves from the file that names it."""
    path = Path(path)
    if path.resolve() in _seen:
        raise ScenarioError(f"{path}: include cycle")
    d = load_yaml(path)
    if not isinstance(d, dict):
        raise ScenarioError(f"{path}: expected a mapping of sections, got {type(d).__name__}")
    inc = d.pop("include", [])
    inc = [inc] if isinstance(inc, str) else inc
    if not isinstance(inc, list) or not all(isinstance(f, str) and f for f in inc):
        raise ScenarioError(f"{path}: include: expected a file name or a list of file names, "
                            f"got {inc!r}")
    base: dict = {}
    for f in inc:
        sub = load_mapping(path.parent / f, rebase, _seen + (path.resolve(),))
        if rebase is not None:
            sub = rebase(sub, (path.parent / f).parent, path.parent)
        base = merge(base, sub)
    return merge(base, d)


_KEY = re.compile(r"([^.\[\]]+)|\[(\d+)\]")


def apply_overrides(d: dict, overrides: Iterable[str], *, where: str,
                    usage: str = "key=value") -> dict:
    """A copy of `d` with `a.b[2].c=value` overrides applied (values read as YAML).

    >>> apply_overrides({"a": [{"b": 1}]}, ["a[0].b=2", "c.d=x"], where="s.yaml")
    {'a': [{'b': 2}], 'c': {'d': 'x'}}
    """
    d = copy.deepcopy(d)
    for o in overrides:
        if "=" not in o:
            raise ScenarioError(MSG_OVERRIDE.format(where=where, text=o, usage=usage))
        key, val = o.split("=", 1)
        parts = [m[0] or int(m[1]) for m in _KEY.findall(key)]
        if not parts or "".join(str(p) for p in parts) != re.sub(r"[.\[\]]", "", key):
            raise ScenarioError(MSG_OVERRIDE_KEY.format(where=where, text=o))
        try:
            value = yaml.safe_load(val)
        except yaml.YAMLError as e:
            raise ScenarioError(f"{where}: override '{key}': cannot read the value {val!r} "
                                f"({getattr(e, 'problem', None) or 'malformed YAML'})") from None
        node = d
        for i, p in enumerate(parts):
            if isinstance(p, int) or (isinstance(node, list) and p.isdigit()):
                p = int(p)
                if not isinstance(node, list) or p >= len(node):
                    raise ScenarioError(f"{where}: override '{key}': no item [{p}]")
            elif not isinstance(node, dict):
                raise ScenarioError(f"{where}: override '{key}': '{p}' is not a section")
            if i == len(parts) - 1:
                node[p] = value
            else:
                if isinstance(node, dict) and p not in node:
                    node[p] = {}
                node = node[p]
    return d
