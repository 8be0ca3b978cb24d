"""The platform a result was made on, and whether its numbers can be compared bit for bit.

A world's numbers come from MuJoCo's C, numba's compiled loops and libm: the dynamics
use no BLAS and no numpy SIMD loop (gaitopt/controller/kernels.py). What decides their
last bits is therefore the processor architecture and model, the CPU flags that choose
libm's code paths (glibc picks its FMA variants of exp, pow, sin, atan2 ... on CPUs with
FMA and AVX2; GLIBC_TUNABLES can turn them off), the C library and the versions of the
compiled packages: the `KEY`. numpy's own SIMD features, the BLAS kernel and the thread
count are not part of it, since nothing that feeds a world reads them.
"""

from __future__ import annotations

import json
import os
import platform
from importlib import metadata
from pathlib import Path

__all__ = ["fingerprint", "KEY", "describe_difference", "recorded_platform", "platform_note",
           "REPRODUCTION"]

# CPU flags that change a result's last bits (libm's ifuncs) or say which machine it was
FLAGS = ("sse4_2", "avx", "avx2", "fma", "avx512f")
PACKAGES = ("gaitopt", "mujoco", "numba", "llvmlite", "numpy", "cma")
# what must match for bit-for-bit comparison (gaitopt and cma do not change a simulation)
KEY = ("machine", "cpu", "cpu_flags", "libc", "glibc_tunables", "python", "mujoco", "numba",
       "llvmlite", "numpy")
# a KEY field that older records lack, at the value it had then
UNRECORDED = {"glibc_tunables": ""}


def _cpu() -> tuple[str, list[str]]:
    """The CPU's model name and its flags of FLAGS (Linux's /proc/cpuinfo, else platform)."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return platform.processor() or "unknown", []
    info = dict(line.split(":", 1) for line in text.splitlines()[:40] if ":" in line)
    info = {k.strip(): v.strip() for k, v in info.items()}
    model = info.get("model name") or info.get("Hardware") or info.get("CPU part", "unknown")
    flags = set(info.get("flags", info.get("Features", "")).split())
    return model, [f for f in FLAGS if f in flags]


def _blas() -> str:
    try:
        import numpy as np
        cfg = np.show_config(mode="dicts")["Build Dependencies"]["blas"]
        return f"{cfg.get('name', '?')} {cfg.get('version', '?')}"
    except Exception:  # noqa: BLE001 (informational only: any numpy build)
        return "unknown"


def fingerprint() -> dict[str, object]:
    """This process's platform: the KEY fields, then informational ones (BLAS)."""
    cpu, flags = _cpu()
    libc = " ".join(platform.libc_ver()) or "unknown"
    out: dict[str, object] = {"machine": platform.machine(), "cpu": cpu, "cpu_flags": flags,
                              "libc": libc, "python": platform.python_version(),
                              # glibc.cpu.hwcaps=-FMA,... makes libm take other code paths
                              "glibc_tunables": os.environ.get("GLIBC_TUNABLES", "")}
    for pkg in PACKAGES:
        try:
            out[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            out[pkg] = "unknown"
    out["blas"] = _blas()
    return out


def describe_difference(recorded: dict, here: dict | None = None) -> list[str]:
    """The KEY fields in which `recorded` differs from `here` (this process's platform):
    none where numbers can be compared bit for bit.

    >>> fp = fingerprint()
    >>> describe_difference(fp), len(describe_difference({**fp, "cpu": "another"}))
    ([], 1)
    """
    here = fingerprint() if here is None else here
    def at(d: dict, k: str) -> object:
        return d.get(k, UNRECORDED.get(k, "unrecorded"))
    return [f"{k} {at(recorded, k)!r} here {at(here, k)!r}" for k in KEY
            if at(recorded, k) != at(here, k)]


REPRODUCTION = "reproduction.json"  # a shipped result's numbers as reproduced, with platform


def recorded_platform(folder: Path) -> dict | None:
    """The platform a result folder's numbers were made on: its reproduction.json's, else
    its versions.json's (None where neither records one: results of gaitopt < 0.2)."""
    for name, key in ((REPRODUCTION, "platform"), ("versions.json", None)):
        try:
            d = json.loads((folder / name).read_text())
        except (OSError, ValueError):
            continue
        d = d.get(key) if key else d
        if isinstance(d, dict) and "cpu" in d:
            return d
    return None


def platform_note(folder: Path) -> str | None:
    """One line for `gaitopt simulate` of a result made elsewhere (None: same platform)."""
    rec = recorded_platform(folder)
    if rec is None:
        if not (folder / "versions.json").is_file():
            return None
        return (f"note: {folder} records no platform fingerprint; on another platform expect "
                "the same walk and a fitness within 1 %, not the same last digits")
    diff = describe_difference(rec)
    if not diff:
        return None
    return (f"note: {folder} was made on another platform ({'; '.join(diff[:3])}): expect the "
            "same walk and a fitness within 1 %, not the same last digits")
