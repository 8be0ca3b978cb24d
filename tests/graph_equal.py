"""Deep equality of two object graphs, bit for bit (a test helper).

Numbers must have the same type and bits, arrays the same dtype, shape and bytes,
objects the same class and state; a shared (aliased) mutable value in one graph
must be shared at the same places in the other. Arrays must also have the same
memory order, C or Fortran (BLAS sums by it). The state of pycma's data logger, which checkpoints
do not store (gaitopt never logs with it), is not compared.
"""

import copyreg
import enum
import math
import types

import numpy as np


def _code(o):
    return isinstance(o, type | types.FunctionType | types.BuiltinFunctionType
                      | types.MethodType) or type(o).__name__ == "_ArrayFunctionDispatcher"


def _fortran(a):
    return a.flags.f_contiguous and not a.flags.c_contiguous


def graph_diff(a, b, path="", pairs=None):
    """None if equal, else the path of the first difference."""
    pairs = {} if pairs is None else pairs
    if type(a) is not type(b):
        return f"{path}: {type(a).__name__} vs {type(b).__name__}"
    if isinstance(a, enum.Enum):
        return None if a is b else f"{path}: {a} vs {b}"
    if isinstance(a, range | set | frozenset):
        return None if a == b else f"{path}: {a} vs {b}"
    if a is None or isinstance(a, bool | int | str | bytes) or _code(a):
        return None if (a == b if not _code(a) else a is b) else f"{path}: {a!r} vs {b!r}"
    if isinstance(a, float):
        same = a == b or (math.isnan(a) and math.isnan(b))
        return None if same and math.copysign(1, a) == math.copysign(1, b) else f"{path}"
    if isinstance(a, np.generic):
        return None if a.tobytes() == b.tobytes() else f"{path}: {a} vs {b}"
    if id(a) in pairs:
        return None if pairs[id(a)][1] is b else f"{path}: aliasing differs"
    pairs[id(a)] = (a, b)  # both kept alive, so that no id is reused
    if isinstance(a, np.ndarray):
        ok = (a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes()
              and _fortran(a) == _fortran(b))
        return None if ok else f"{path}: arrays differ"
    if isinstance(a, np.random.Generator):
        return graph_diff(a.bit_generator.state, b.bit_generator.state, path + ".rng", pairs)
    if type(a) in (list, tuple):
        if len(a) != len(b):
            return f"{path}: lengths {len(a)} vs {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            d = graph_diff(x, y, f"{path}[{i}]", pairs)
            if d:
                return d
        return None
    if type(a) is dict:
        if list(a) != list(b):
            return f"{path}: keys differ"
        for k in a:
            d = graph_diff(a[k], b[k], f"{path}[{k!r}]", pairs)
            if d:
                return d
        return None
    if type(a).__qualname__ == "CMADataLogger":
        return None
    ra, rb = a.__reduce_ex__(4), b.__reduce_ex__(4)
    assert ra[0] is copyreg.__newobj__, path
    for j, part in ((2, "state"), (3, "list"), (4, "items")):
        x = ra[j] if len(ra) > j else None
        y = rb[j] if len(rb) > j else None
        if j > 2:
            x = None if x is None else (list(x) if j == 3 else dict(x))
            y = None if y is None else (list(y) if j == 3 else dict(y))
        d = graph_diff(x, y, f"{path}.<{part}>", pairs)
        if d:
            return d
    return None
