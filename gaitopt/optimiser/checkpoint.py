"""Checkpoints that hold data only: JSON, versioned, with a SHA-256 of the content.

A pickle names classes and functions and calls them when it is read, so a shared
`checkpoint.pkl` could run code. This format names nothing that is ever called:

- `init` holds what `LockstepCMA.__init__` needs (the optimiser settings, the initial
  means, stds and bounds), validated like a scenario. Loading builds a fresh
  optimiser from it, the *twin*: every object (pycma's strategy, sampler, step-size
  adaptation, ...) is made by our own code, never by the file.
- `state` is the twin's object graph as data: numbers, strings, lists, dicts, numeric
  arrays (base64 of their bytes, so every double is exact), RNG states. Loading
  writes each value into the twin at the same place. A value stored for an object
  must name the twin's class there; a stored function or class must be the one the
  twin already holds there. The only objects the file may add are
  `GenerationLog` rows and `StopReason` members, built from checked numbers.
- pycma's options (`CMAOptions`, whose strings pycma may `eval`) are never read:
  the twin's, made from `init`, stay. Objects of the `unstored` classes (pycma's
  data logger, which holds the absolute path of a working directory) are stored by
  class only.
- Version 2 stores no state of `unstored` objects (version 1 did; it is read and
  ignored) and may hold candidates asked and not yet told (`LockstepCMA.asked`).
- `sha256` covers `version`, `init` and `state` and is checked before anything is
  decoded.

See docs/reliability.md.
"""

from __future__ import annotations

import base64
import copyreg
import dataclasses
import enum
import hashlib
import json
import types
from typing import Any

import numpy as np

FORMAT = "gaitopt-checkpoint"
VERSION = 2
READS = (1, 2)  # the versions this gaitopt reads
MAX_BYTES = 1 << 30  # a checkpoint larger than this is refused unread
MAX_PARAMS = 5000  # an optimiser with more parameters is refused (memory ~ P^2)


class CheckpointFormatError(ValueError):
    """The checkpoint's content is malformed or does not match its optimiser."""


# classes that moved since a checkpoint was written: its name -> the name now
RENAMED = {"gaitopt.optimiser.OptimizerConfig": "gaitopt.optimiser.config.OptimizerConfig"}


def _qualname(o: object) -> str:
    t = o if isinstance(o, type) else type(o)
    return f"{t.__module__}.{t.__qualname__}"


def _ref_name(o: object) -> str:
    return f"{getattr(o, '__module__', '?')}.{getattr(o, '__qualname__', type(o).__name__)}"


def _is_code(o: object) -> bool:
    return isinstance(o, type | types.FunctionType | types.BuiltinFunctionType
                      | types.MethodType) or type(o).__name__ == "_ArrayFunctionDispatcher"


def _reduce_state(o: object) -> tuple[Any, list | None, list | None]:
    """(state, list items, dict items) of an object as pickle stores it; plain objects only."""
    r = o.__reduce_ex__(4)
    if not (isinstance(r, tuple) and r[0] is copyreg.__newobj__ and r[1] == (type(o),)):
        raise TypeError(f"checkpoint: cannot store a {_qualname(o)}")
    state = r[2] if len(r) > 2 else None
    litems = list(r[3]) if len(r) > 3 and r[3] is not None else None
    ditems = list(r[4]) if len(r) > 4 and r[4] is not None else None
    return state, litems, ditems


class _Encoder:
    def __init__(self, unstored: tuple[type, ...]) -> None:
        self.unstored = unstored
        self.ids: dict[int, int] = {}
        self.keep: list[object] = []  # keeps encoded objects alive, so ids stay unique

    def _mark(self, o: object) -> int | None:
        """None for a new object (now numbered), else the number of the earlier one."""
        if id(o) in self.ids:
            return self.ids[id(o)]
        self.ids[id(o)] = len(self.ids)
        self.keep.append(o)
        return None

    def __call__(self, o: object) -> Any:
        if o is None or isinstance(o, bool | int | float | str) and type(o) in (
                bool, int, float, str):
            return o
        if isinstance(o, enum.Enum):
            return {"$": "enum", "c": _qualname(o), "v": o.value}
        if _is_code(o):
            return {"$": "ref", "n": _ref_name(o)}
        if type(o) is range:
            return {"$": "range", "v": [o.start, o.stop, o.step]}
        if isinstance(o, np.generic):
            return {"$": "np", "d": o.dtype.str, "b": base64.b64encode(o.tobytes()).decode()}
        seen = self._mark(o)
        if seen is not None:
            return {"$": "alias", "i": seen}
        i = self.ids[id(o)]
        if isinstance(o, np.ndarray):
            if o.dtype.kind not in "biuf":
                raise TypeError(f"checkpoint: cannot store an array of {o.dtype}")
            rec = {"$": "nd", "i": i, "d": o.dtype.str, "s": list(o.shape)}
            if o.flags.f_contiguous and not o.flags.c_contiguous:  # kept: BLAS sums by it
                rec["o"] = "F"
            return {**rec, "b": base64.b64encode(o.tobytes(order=rec.get("o", "C"))).decode()}
        if isinstance(o, np.random.Generator):
            return {"$": "rng", "i": i, "state": self(o.bit_generator.state)}
        if type(o) in (set, frozenset):
            return {"$": type(o).__name__, "i": i, "v": [self(v) for v in o]}
        if type(o) in (list, tuple):
            return {"$": type(o).__name__, "i": i, "v": [self(v) for v in o]}
        if type(o) is dict:
            return {"$": "dict", "i": i, "k": [self(k) for k in o], "v": [self(v) for v in
                                                                           o.values()]}
        state, litems, ditems = _reduce_state(o)
        rec = {"$": "obj", "i": i, "c": _qualname(o), "a": self(state)}
        if isinstance(o, self.unstored):  # numbered as in version 1, then left out
            return {"$": "obj", "i": i, "c": rec["c"]}
        if litems is not None:
            rec["list"] = [self(v) for v in litems]
        if ditems is not None:
            rec["items"] = self(dict(ditems))
        return rec


def encode(init: dict, obj: object, *, unstored: tuple[type, ...] = ()) -> bytes:
    """The checkpoint file's bytes for an optimiser `obj` built from `init`; objects of the
    `unstored` classes (which the reader keeps as built) are stored by class only."""
    body = {"version": VERSION, "init": init, "state": _Encoder(unstored)(obj)}
    digest = hashlib.sha256(_canonical(body)).hexdigest()
    return json.dumps({"format": FORMAT, **body, "sha256": digest},
                      separators=(",", ":")).encode() + b"\n"


def _canonical(body: dict) -> bytes:
    return json.dumps(body, sort_keys=True, separators=(",", ":")).encode()


def read(data: bytes) -> tuple[int, dict, dict]:
    """(version, init, state) of checkpoint bytes, after the format, version and checksum
    checks."""
    if len(data) > MAX_BYTES:
        raise CheckpointFormatError(f"larger than {MAX_BYTES} bytes")
    if data[:1] == b"\x80":
        raise CheckpointFormatError("a pickle, not a gaitopt checkpoint")
    try:
        d = json.loads(data)
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as e:
        raise CheckpointFormatError(f"not a gaitopt checkpoint ({type(e).__name__})") from None
    if not isinstance(d, dict) or d.get("format") != FORMAT:
        raise CheckpointFormatError("not a gaitopt checkpoint")
    if d.get("version") not in READS or type(d.get("version")) is not int:
        raise CheckpointFormatError(f"format version {d.get('version')!r}; this gaitopt "
                                    f"reads versions {', '.join(map(str, READS))}")
    body = {k: d.get(k) for k in ("version", "init", "state")}
    if hashlib.sha256(_canonical(body)).hexdigest() != d.get("sha256"):
        raise CheckpointFormatError("checksum mismatch (the file was changed or damaged)")
    if not isinstance(body["init"], dict) or not isinstance(body["state"], dict):
        raise CheckpointFormatError("missing 'init' or 'state'")
    return body["version"], body["init"], body["state"]


def _array(rec: dict) -> np.ndarray:
    dt = np.dtype(str(rec.get("d")))
    if dt.kind not in "biuf" or dt.itemsize > 16:
        raise CheckpointFormatError(f"array of {dt} not allowed")
    raw = base64.b64decode(str(rec.get("b", "")), validate=True)
    shape = tuple(int(n) for n in rec.get("s", ()))
    if any(n < 0 for n in shape) or int(np.prod(shape)) * dt.itemsize != len(raw):
        raise CheckpointFormatError("array size does not match its shape")
    order = "F" if rec.get("o") == "F" else "C"
    return np.frombuffer(raw, dt).reshape(shape, order=order).copy(order=order)


def _plain_equal(a: list, b: list) -> bool:
    """Equal lists of plain values (None, numbers, strings, lists of them), same types."""
    return len(a) == len(b) and all(
        type(x) is type(y) and (_plain_equal(x, y) if type(x) is list else
                                x is None or type(x) in (bool, int, float, str) and x == y)
        for x, y in zip(a, b))


def _same_kind(twin: object, value: object) -> bool:
    """A stored plain value may replace the twin's: numbers by numbers, a bool by a
    bool, a string by a string; any value may replace None, None any plain value."""
    if value is None:
        return type(twin) in (bool, int, float, str) or isinstance(twin, np.generic)
    if isinstance(twin, bool) or isinstance(value, bool):
        return isinstance(twin, bool | np.bool_) and isinstance(value, bool)
    if isinstance(twin, int | float | np.integer | np.floating):
        return type(value) in (int, float)
    return type(twin) is type(value)


class Decoder:
    """Writes a decoded `state` into a twin built by our own code (see module doc).

    data_classes: classes the file may create, with their attribute names; their
    attributes must all be numbers.
    enums: enum classes whose members the file may name. keep: classes whose state is
    never read (the twin's stays).
    """

    def __init__(self, data_classes: dict[type, set[str]], enums: tuple[type, ...],
                 keep: tuple[type, ...]) -> None:
        self.data = {_qualname(c): (c, keys) for c, keys in data_classes.items()}
        self.enums = {_qualname(c): c for c in enums}
        self.keep = keep
        self.memo: dict[int, object] = {}

    def _fail(self, what: str) -> CheckpointFormatError:
        return CheckpointFormatError(what)

    def __call__(self, twin: object, rec: Any) -> Any:  # noqa: C901 (one case per record)
        if rec is None or type(rec) in (bool, int, float, str):
            if twin is not None and not _same_kind(twin, rec):
                raise self._fail(f"a {type(rec).__name__} where the optimiser has a "
                                 f"{type(twin).__name__}")
            return rec
        if not isinstance(rec, dict) or "$" not in rec:
            raise self._fail("malformed state record")
        kind = rec["$"]
        if kind == "alias":
            i = rec.get("i")
            if i not in self.memo or self.memo[i] is None:
                raise self._fail("alias to an unknown object")
            return self.memo[i]
        if kind == "ref":  # a function or class: the twin's own, never the file's
            if twin is None or not _is_code(twin) or _ref_name(twin) != rec.get("n"):
                raise self._fail(f"names code ({rec.get('n')!r}) where the optimiser has none")
            return twin
        if kind == "enum":
            cls = self.enums.get(rec.get("c"))
            if cls is None:
                raise self._fail(f"enum {rec.get('c')!r} not allowed")
            try:
                return cls(rec.get("v"))
            except ValueError:
                raise self._fail(f"{rec.get('c')}: no member {rec.get('v')!r}") from None
        if kind == "range":
            v = rec.get("v")
            if not (isinstance(v, list) and len(v) == 3 and all(type(x) is int for x in v)
                    and v[2] != 0):
                raise self._fail("malformed range")
            return range(*v)
        if kind == "np":
            dt = np.dtype(str(rec.get("d")))
            if dt.kind not in "biuf":
                raise self._fail(f"scalar of {dt} not allowed")
            return _array({"d": rec["d"], "b": rec.get("b"), "s": []})[()]
        i = rec.get("i")
        if not isinstance(i, int) or i in self.memo:
            raise self._fail("malformed object number")
        if kind == "nd":  # the twin's own array where equal, so that sharing stays as built
            out = _array(rec)
            if (isinstance(twin, np.ndarray) and twin.dtype == out.dtype
                    and twin.shape == out.shape and twin.tobytes() == out.tobytes()):
                out = twin
            self.memo[i] = out
            return out
        if kind == "rng":
            if not isinstance(twin, np.random.Generator):
                raise self._fail("an RNG where the optimiser has none")
            self.memo[i] = twin
            state = self(None, rec.get("state"))
            try:
                twin.bit_generator.state = state
            except (TypeError, ValueError, KeyError) as e:
                raise self._fail(f"bad RNG state ({e})") from None
            return twin
        if kind in ("set", "frozenset"):
            vals = rec.get("v")
            if not isinstance(vals, list) or not all(
                    v is None or type(v) in (bool, int, float, str) for v in vals):
                raise self._fail(f"malformed {kind}")
            out_s = set(vals) if kind == "set" else frozenset(vals)
            self.memo[i] = out_s
            return out_s
        if kind in ("list", "tuple"):
            vals = rec.get("v")
            if not isinstance(vals, list):
                raise self._fail(f"malformed {kind}")
            tw = twin if isinstance(twin, list | tuple) and len(twin) == len(vals) else None
            if kind == "tuple":
                out = tuple(self(tw[j] if tw else None, v) for j, v in enumerate(vals))
                self.memo[i] = out
                return out
            lst: list = []
            self.memo[i] = lst
            lst.extend(self(tw[j] if tw else None, v) for j, v in enumerate(vals))
            if type(twin) is list and _plain_equal(lst, twin):  # keep sharing as built
                self.memo[i] = lst = twin
            return lst
        if kind == "dict":
            out_d: dict = {}
            self.memo[i] = out_d
            self._fill(out_d, twin if isinstance(twin, dict) else None, rec)
            return out_d
        if kind == "obj":
            return self._object(twin, rec, i)
        raise self._fail(f"unknown record {kind!r}")

    def _fill(self, out: dict, twin: dict | None, rec: dict) -> None:
        keys, vals = rec.get("k"), rec.get("v")
        if not isinstance(keys, list) or not isinstance(vals, list) or len(keys) != len(vals):
            raise self._fail("malformed dict")
        for k, v in zip(keys, vals):
            key = self(None, k)
            try:
                t = twin.get(key) if twin is not None else None
            except TypeError:
                raise self._fail("unhashable dict key") from None
            out[key] = self(t, v)

    def _object(self, twin: object, rec: dict, i: int) -> object:
        name = RENAMED.get(rec.get("c"), rec.get("c"))
        if twin is None and name in self.data:  # a record of numbers, e.g. a GenerationLog
            cls, keys = self.data[name]
            self.memo[i] = None
            attrs = self(None, rec.get("a"))
            # fields added since (with defaults) may be missing from an older file
            defaults = {f.name: f.default for f in dataclasses.fields(cls)
                        if f.default is not dataclasses.MISSING} if dataclasses.is_dataclass(
                            cls) else {}
            if (not isinstance(attrs, dict) or not set(attrs) <= keys
                    or not keys - set(attrs) <= set(defaults)
                    or not all(type(v) in (int, float) for v in attrs.values())):
                raise self._fail(f"{name}: expected the numbers {sorted(keys)}")
            out = object.__new__(cls)
            out.__dict__.update(attrs)
            out.__dict__.update({k: v for k, v in defaults.items() if k not in attrs})
            self.memo[i] = out
            return out
        if twin is None or _qualname(twin) != name:
            got = "nothing" if twin is None else _qualname(twin)
            raise self._fail(f"object {name!r} where the optimiser has {got}")
        self.memo[i] = twin
        if isinstance(twin, self.keep):
            state, _, ditems = _reduce_state(twin)
            self._bind(state, rec.get("a"))
            if ditems is not None:
                self._bind(dict(ditems), rec.get("items"))
            return twin
        state, litems, ditems = _reduce_state(twin)
        new = self(state, rec.get("a"))
        if (state is None) != (new is None) or (new is not None and not isinstance(new, dict)):
            raise self._fail(f"{name}: malformed attributes")
        if new is not None:
            twin.__dict__.clear()
            twin.__dict__.update(new)
        if (litems is not None) != ("list" in rec) or (ditems is not None) != ("items" in rec):
            raise self._fail(f"{name}: malformed items")
        if litems is not None:
            vals = self(litems, {"$": "list", "i": -1 - i, "v": rec["list"]})
            list.clear(twin)
            list.extend(twin, vals)
        if ditems is not None:
            if not isinstance(rec["items"], dict):
                raise self._fail(f"{name}: malformed items")
            d = self(dict(ditems), rec["items"])
            dict.clear(twin)
            dict.update(twin, d)
        return twin

    def _bind(self, twin: object, rec: Any) -> None:
        """Number the records of a kept object as the twin's own values, for aliases."""
        if not isinstance(rec, dict) or "i" not in rec or rec.get("$") == "alias":
            return
        kind = rec.get("$")
        if kind in ("obj", "rng") and not isinstance(twin, self.keep):
            self(twin, rec)  # live state inside (e.g. the RNG): restored in place
            return
        self.memo[rec["i"]] = twin
        if kind in ("list", "tuple") and isinstance(twin, list | tuple):
            vals = rec.get("v") or []
            for t, v in zip(twin, vals) if len(twin) == len(vals) else ():
                self._bind(t, v)
        elif kind == "dict" and isinstance(twin, dict):
            for k, v in zip(rec.get("k") or [], rec.get("v") or []):
                if k is None or type(k) in (bool, int, float, str):
                    self._bind(twin.get(k), v)
        elif kind == "obj" and _qualname(twin) == RENAMED.get(rec.get("c"), rec.get("c")):
            state, _, ditems = _reduce_state(twin)
            self._bind(state, rec.get("a"))
            if ditems is not None:
                self._bind(dict(ditems), rec.get("items"))
