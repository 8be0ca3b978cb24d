"""Checkpoints cannot run code (issue 15, finding 1).

A crafted pickle that would create a file is refused with one line and exit 2, and
the file does not appear; a crafted checkpoint.json, even with a correct checksum,
can only hold data: naming a function or class is refused. The shipped checkpoints
read back exactly.
"""

import copy
import csv
import dataclasses
import hashlib
import json
import os
import pickle
import shutil
import subprocess
import sys

import numpy as np
import pytest

from gaitopt.cli import main
from gaitopt.errors import ResumeError
from gaitopt.optimiser import GenerationLog, LockstepCMA, OptimizerConfig, state
from gaitopt.optimiser import checkpoint as ckpt
from tests.graph_equal import graph_diff
from tests.shared import ROOT

STAGES = sorted((ROOT / "results" / "h1922_gait").glob("stage*"))
STAGE = ROOT / "results" / "h1922_gait" / "stage1_4s"


class _Payload:
    """Unpickling this runs `touch <marker>`."""

    def __init__(self, marker):
        self.marker = str(marker)

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


def _folder(tmp_path):
    d = tmp_path / "run"
    d.mkdir()
    shutil.copy(STAGE / "scenario.yaml", d)
    return d


def test_a_malicious_pickle_is_refused_without_side_effects(tmp_path, capsys):
    marker = tmp_path / "pwned"
    payload = pickle.dumps(_Payload(marker))
    pickle.loads(payload)  # the payload works: unpickled, it creates the file
    assert marker.is_file()
    marker.unlink()
    d = _folder(tmp_path)
    (d / "checkpoint.pkl").write_bytes(payload)  # the pre-0.2 file name
    r = subprocess.run([sys.executable, "-m", "gaitopt.cli", "run", "--resume", str(d)],
                       capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert r.returncode == 2, r.stderr
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
    assert "a pickle checkpoint of an earlier gaitopt, refused: a pickle can run code" in r.stderr
    assert not marker.exists()
    (d / "checkpoint.json").write_bytes(payload)  # the same bytes under the new name
    assert main(["run", "--resume", str(d)]) == 2
    assert "a pickle, not a gaitopt checkpoint" in capsys.readouterr().err
    assert not marker.exists()


def _signed(d: dict) -> bytes:
    """The checkpoint bytes of `d` with a correct checksum (what an attacker can do)."""
    body = {k: d[k] for k in ("version", "init", "state")}
    d["sha256"] = hashlib.sha256(ckpt._canonical(body)).hexdigest()
    return json.dumps(d).encode()


def _records(rec, kind):
    """All records of a kind in a state tree, depth first."""
    if isinstance(rec, dict):
        if rec.get("$") == kind:
            yield rec
        for v in rec.values():
            yield from _records(v, kind)
    elif isinstance(rec, list):
        for v in rec:
            yield from _records(v, kind)


def _strings(rec):
    """All strings of a checkpoint's JSON but array bytes (base64), depth first."""
    if isinstance(rec, str):
        yield rec
    elif isinstance(rec, dict):
        for k, v in rec.items():
            if k != "b":
                yield from _strings(v)
    elif isinstance(rec, list):
        for v in rec:
            yield from _strings(v)


def _crafted(change):
    d = json.loads((STAGE / "checkpoint.json").read_bytes())
    change(d)
    return _signed(d)


def _set_attr(d, name, value):
    a = d["state"]["a"]
    a["v"][a["k"].index(name)] = value


@pytest.mark.parametrize("change, message", [
    (lambda d: next(r for r in _records(d["state"], "ref") if r["n"].endswith("_pass")).update(
        n="posix.system"), "names code"),
    (lambda d: _set_attr(d, "failed_total", {"$": "ref", "n": "posix.system"}), "names code"),
    (lambda d: _set_attr(d, "failed_total", {"$": "obj", "i": 10**9, "c": "subprocess.Popen",
                                             "a": None}), "object 'subprocess.Popen'"),
    (lambda d: next(_records(d["state"], "obj")).update(c="os._wrap_close"),
     "object 'os._wrap_close'"),
    (lambda d: _set_attr(d, "generation", "60"), "a str where the optimiser has a int"),
    (lambda d: _set_attr(d, "generation", -1), "state.generation"),
    (lambda d: d["init"]["config"].update(sigma="__import__('os')"), "init.config.sigma"),
    (lambda d: d["init"].update(mean=[0.0] * 10**4), "init.mean: 10000 parameters"),
    (lambda d: next(_records(d["state"], "enum")).update(v="exec"), "no member 'exec'"),
    (lambda d: next(_records(d["state"], "nd")).update(d="|O"), "array of object"),
    (lambda d: d.update(version=3), "format version 3"),
])
def test_crafted_checkpoints_with_a_valid_checksum_hold_only_data(tmp_path, change, message):
    with pytest.raises(ResumeError, match="unusable checkpoint") as e:
        state.loads(_crafted(change), where="c.json")
    assert message in str(e.value) and "\n" not in str(e.value)


def test_convert_checkpoint_needs_trust_and_keeps_the_state(tmp_path, capsys):
    """A pre-0.2 pickle of a real optimiser: refused, then converted by an explicit
    command, after which it resumes exactly as the original object."""
    def rosenbrock(X):
        f = (100 * (X[:, 1:] - X[:, :-1] ** 2) ** 2 + (1 - X[:, :-1]) ** 2).sum(axis=1)
        return f, np.zeros(len(X), bool), {"x0": X[:, 0]}
    opt = LockstepCMA(np.zeros(4), np.full(4, 0.5), np.full(4, -5.0), np.full(4, 5.0),
                      config=OptimizerConfig(seeds=2, generations=8))
    for _ in range(3):
        opt.step(rosenbrock)
    d = _folder(tmp_path)
    legacy = copy.deepcopy(opt)  # as the earlier gaitopt pickled it: before ask/tell, with
    del legacy.asked  # no candidates between ask and tell, and an absolute init file
    legacy.config = dataclasses.replace(opt.config, init_file=str(tmp_path / "init.par"))
    (d / "checkpoint.pkl").write_bytes(pickle.dumps(legacy))
    with pytest.raises(ResumeError, match="convert-checkpoint --trusted"):
        state.load(d / "checkpoint.json")
    with pytest.raises(SystemExit) as e:
        main(["convert-checkpoint", str(d)])  # --trusted is required
    assert e.value.code == 2 and "--trusted" in capsys.readouterr().err
    assert main(["convert-checkpoint", "--trusted", str(d)]) == 0
    assert not (d / "checkpoint.pkl").exists()
    new = state.load(d / "checkpoint.json")
    assert graph_diff(opt, new) is None
    opt.run(rosenbrock)
    new.run(rosenbrock)
    for s in opt.seeds:
        assert new.history[s] == opt.history[s]
        np.testing.assert_array_equal(new.best_x[s], opt.best_x[s])


@pytest.mark.parametrize("stage", STAGES, ids=[s.name for s in STAGES])
def test_shipped_checkpoints_read_back_exactly(stage):
    old = json.loads((stage / "checkpoint.json").read_bytes())
    assert old["version"] == 1
    opt = state.load(stage / "checkpoint.json")
    new = json.loads(opt.dumps())
    # every value and every shared object, as stored, in the version 2 layout: without the
    # state of pycma's data logger (it held the absolute path of the working directory it
    # was made in) and the init file's path, with no candidates between ask and tell, and
    # so another checksum
    last = max(r["i"] for kind in ("obj", "dict", "list", "tuple", "nd", "rng", "set")
               for r in _records(old["state"], kind))
    # fields added since, at their defaults: the generations' convergence diagnostics
    # (not recorded then) and optimizer.racing (off)
    added = {"gaitopt.optimiser.GenerationLog": {
        f.name: f.default for f in dataclasses.fields(GenerationLog)
        if f.default is not dataclasses.MISSING}, "gaitopt.optimiser.OptimizerConfig": {
            "racing": None}}
    for rec in _records(old["state"], "obj"):
        if rec["c"] == "cma.logger.CMADataLogger":
            del rec["a"]
        if rec["c"] == "gaitopt.optimiser.OptimizerConfig":
            a = rec["a"]
            a["v"][a["k"].index("init_file")] = ""
        for k, v in added.get(rec["c"], {}).items():
            if k not in rec["a"]["k"]:
                rec["a"]["k"].append(k)
                rec["a"]["v"].append(v)
        rec["c"] = ckpt.RENAMED.get(rec["c"], rec["c"])  # a class moved since: its name now
    old["init"]["config"]["init_file"] = ""
    old["init"]["config"].setdefault("racing", None)
    old["state"]["a"]["k"].append("asked")
    old["state"]["a"]["v"].append({"$": "dict", "i": last + 1, "k": [], "v": []})
    old["version"], old["sha256"], new["sha256"] = 2, "", ""
    assert new == old
    assert not [v for v in _strings(new) if v.startswith("/")]  # no absolute paths
    assert not (stage / "checkpoint.pkl").exists()
    for s in opt.seeds:  # the histories are the folder's own, to the printed digits
        rows = list(csv.DictReader((stage / "seeds" / f"{s:03d}" / "history.csv").open()))
        assert [int(r["generation"]) for r in rows] == [h.generation for h in opt.history[s]]
        assert [float(r["best"]) for r in rows] == [float(f"{h.best:.10g}")
                                                   for h in opt.history[s]]


@pytest.mark.parametrize("seeds, popsize, P, bounded, gens", [
    (1, 0, 2, False, 0), (2, 4, 60, True, 3), (3, 0, 5, True, 40), (1, 6, 9, False, 80),
])
def test_roundtrip_is_exact(seeds, popsize, P, bounded, gens):
    """Fresh, running and stopped optimisers (pycma adds state lazily) read back equal."""
    lo = np.full(P, -3.0) if bounded else np.full(P, -np.inf)
    opt = LockstepCMA(np.full(P, 0.5), np.full(P, 0.3), lo, -lo,
                      config=OptimizerConfig(seeds=seeds, generations=gens or 1,
                                             popsize=popsize, stop_window=20))

    def sphere(X):
        return (X ** 2).sum(axis=1), np.zeros(len(X), bool), {"x0": X[:, 0]}
    for _ in range(gens):
        if opt.running:
            opt.step(sphere)
    new = state.loads(opt.dumps(), where="x")
    assert graph_diff(opt, new) is None
    assert new.dumps() == opt.dumps()
