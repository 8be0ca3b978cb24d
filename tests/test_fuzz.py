"""Property-based fuzzing of the inputs a user or a shared results folder supplies
(issue 15, finding 4).

Mutated shipped scenarios, their include, sweep configs, SCONE .par files and run
folders go through `gaitopt.cli.main`. Every command either succeeds (exit 0) or
fails with exit 2 and one line, never a traceback. A poison value (NaN, inf, an
empty string, a bool for a number, a number for a bool, text for a number) put in
place of a number or a bool must always fail: a run never silently reads it as
something else.

CI runs a fixed, derandomised budget (GAITOPT_FUZZ_EXAMPLES examples per target,
default 12); set a larger GAITOPT_FUZZ_EXAMPLES for a longer search.
"""

import hashlib
import json
import math
import os
import shutil

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gaitopt.cli import main
from gaitopt.optimiser import checkpoint as ckpt
from tests.shared import ROOT

EXAMPLES = int(os.environ.get("GAITOPT_FUZZ_EXAMPLES", "12"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, derandomize=EXAMPLES <= 12,
                database=None, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                                      HealthCheck.too_slow])
SCENARIOS = ("h1922.yaml", "quickstart.yaml", "h1922_gait_robust.yaml",
             "h1922_curriculum.yaml")
POISON = [math.nan, math.inf, -math.inf, "", "abc", [], {}, [1.0], {"mean": 1}]
ANY = POISON + [None, 0, -1, 1, 0.5, -1e300, 1e300, 10**30, True, False, "~1<0,2>",
                "0~0.1", "x" * 300, {"min": 1}, "ééé", "1e999"]
COUNT = {"n": 0, "fail": 0}


def _run(capsys, argv) -> int:
    """Exit code of `gaitopt argv`: 0, or 2 with one line and no traceback."""
    COUNT["n"] += 1
    try:
        code = main([str(a) for a in argv])
    except SystemExit as e:
        code = e.code
    err = capsys.readouterr().err
    assert code in (0, 2), (argv, code, err)
    assert "Traceback" not in err, err
    if code == 2:
        COUNT["fail"] += 1
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("gaitopt: "), err
    return code


def _leaves(d, path=()):
    """Paths of the number and bool leaves of a YAML tree."""
    if isinstance(d, dict):
        for k, v in d.items():
            yield from _leaves(v, path + (k,))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            yield from _leaves(v, path + (i,))
    elif isinstance(d, bool | int | float):
        yield path


def _nodes(d, path=()):
    yield path
    if isinstance(d, dict):
        for k, v in d.items():
            yield from _nodes(v, path + (k,))
    elif isinstance(d, list):
        for i, v in enumerate(d):
            yield from _nodes(v, path + (i,))


def _put(d, path, value):
    node = d
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value


def _is_poison(old, new) -> bool:
    if isinstance(new, float) and not math.isfinite(new):
        return True
    if isinstance(old, bool):
        return not isinstance(new, bool)
    return isinstance(new, bool) or new == "" or new == "abc" or isinstance(new, list)


@pytest.fixture(scope="module")
def tree(tmp_path_factory):
    """A copy of scenarios/ (with includes and init files) to mutate."""
    d = tmp_path_factory.mktemp("fuzz") / "scenarios"
    shutil.copytree(ROOT / "scenarios", d)
    return d


def _mutation(data, draw):
    """(mutated tree, must_fail): a poison leaf, or any value at any node.

    A stage's `set:` values are checked when `run` starts that stage's list
    (gaitopt.runfolder.stages), so other commands may accept them.
    """
    leaves = [p for p in _leaves(data) if not p or p[0] != "stages"]
    if leaves and draw(st.booleans()):
        path = draw(st.sampled_from(leaves))
        old = _get(data, path)
        new = draw(st.sampled_from(POISON + [True, 7, 0.5]))
        _put(data, path, new)
        return data, _is_poison(old, new)
    path = draw(st.sampled_from(list(_nodes(data))[1:] or [("x",)]))
    if draw(st.booleans()) and len(path) and isinstance(_get(data, path[:-1]), dict):
        del _get(data, path[:-1])[path[-1]]  # a key removed
    else:
        _put(data, path, draw(st.sampled_from(ANY)))
    return data, False


def _get(d, path):
    for p in path:
        d = d[p]
    return d


@FUZZ
@given(data=st.data())
def test_mutated_scenarios_and_includes(capsys, tree, data):
    name = data.draw(st.sampled_from(SCENARIOS + ("includes/h1922_rs2_reflexes.yaml",)))
    path = tree / name
    original = path.read_text()
    try:
        mapping, must_fail = _mutation(yaml.safe_load(original), data.draw)
        path.write_text(yaml.safe_dump(mapping))
        top = tree / (data.draw(st.sampled_from(SCENARIOS)) if "/" in name else name)
        code = _run(capsys, ["simulate", top, "--duration", "0.02", "--quiet"])
        if must_fail:
            assert code == 2, (name, mapping)
    finally:
        path.write_text(original)


@FUZZ
@given(data=st.data())
def test_raw_bytes_of_a_scenario(capsys, tree, data):
    """Truncated or overwritten YAML text."""
    path = tree / "h1922.yaml"
    original = path.read_bytes()
    try:
        cut = data.draw(st.integers(0, len(original)))
        junk = data.draw(st.binary(max_size=12))
        path.write_bytes(original[:cut] + junk + original[cut + len(junk):])
        _run(capsys, ["simulate", path, "--duration", "0.02", "--quiet"])
    finally:
        path.write_bytes(original)


@FUZZ
@given(data=st.data())
def test_mutated_sweep_configs(capsys, tree, data):
    path = tree / data.draw(st.sampled_from(["sweep_study.yaml", "sweep_weights.yaml"]))
    original = path.read_text()
    try:
        mapping, must_fail = _mutation(yaml.safe_load(original), data.draw)
        path.write_text(yaml.safe_dump(mapping))
        code = _run(capsys, ["sweep", "weights", "--config", path, "--dry-run", "--quiet"])
        if must_fail:
            assert code == 2, mapping
    finally:
        path.write_text(original)


@FUZZ
@given(data=st.data())
def test_mutated_par_files(capsys, tree, data, tmp_path):
    lines = (tree / "init" / "H1922GaitRS2Hfd5.par").read_text().splitlines()
    i = data.draw(st.integers(0, len(lines) - 1))
    fields = lines[i].split()
    j = data.draw(st.integers(1, max(1, len(fields) - 1)))
    token = data.draw(st.sampled_from(["nan", "inf", "-inf", "abc", "", "1e999", "0x10",
                                       "1.5", "-0", "1e-320", "é"]))
    must_fail = token in ("nan", "inf", "-inf", "abc", "1e999", "0x10", "é") and j < 3
    if j < len(fields):
        fields[j] = token
    lines[i] = "\t".join(fields)
    par = tmp_path / "p.par"
    text = "\n".join(lines) + "\n"
    if data.draw(st.booleans()):  # and maybe truncated, or with raw bytes
        text = text[: data.draw(st.integers(0, len(text)))]
        must_fail = False
    par.write_bytes(text.encode() + data.draw(st.sampled_from([b"", b"\xff\xfe", b"\x00"])))
    code = _run(capsys, ["simulate", tree / "h1922.yaml", "--params", par,
                         "--duration", "0.02", "--quiet"])
    if must_fail:
        assert code == 2, (lines[i], token)


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory):
    """A finished tiny run (1 seed, 2 generations of 0.05 s simulations)."""
    d = tmp_path_factory.mktemp("fuzzrun") / "run"
    assert main(["run", str(ROOT / "scenarios" / "h1922.yaml"), "--seeds", "1",
                 "--generations", "2", "--set", "simulation.duration=0.05",
                 "--set", "optimizer.popsize=4", "--out", str(d), "--quiet"]) == 0
    return d


def _resign(d: dict) -> bytes:
    body = {k: d[k] for k in ("version", "init", "state")}
    d["sha256"] = hashlib.sha256(ckpt._canonical(body)).hexdigest()
    return json.dumps(d).encode()


@FUZZ
@given(data=st.data())
def test_mutated_run_folders(capsys, run_folder, data, tmp_path):
    d = tmp_path / "run"
    shutil.rmtree(d, ignore_errors=True)
    shutil.copytree(run_folder, d)
    what = data.draw(st.sampled_from(["scenario", "bytes", "signed", "files"]))
    must_fail = False
    if what == "scenario":
        mapping, must_fail = _mutation(yaml.safe_load((d / "scenario.yaml").read_text()),
                                       data.draw)
        (d / "scenario.yaml").write_text(yaml.safe_dump(mapping))
    elif what == "bytes":  # damaged on disk: the checksum catches it
        raw = (d / "checkpoint.json").read_bytes()
        at = data.draw(st.integers(0, len(raw) - 2))
        junk = data.draw(st.binary(min_size=1, max_size=8))
        (d / "checkpoint.json").write_bytes(raw[:at] + junk + raw[at + len(junk):])
        must_fail = raw[at:at + len(junk)] != junk
    elif what == "signed":  # crafted, with a correct checksum: data only
        c = json.loads((d / "checkpoint.json").read_bytes())
        mapping, _ = _mutation({"init": c["init"], "state": c["state"]}, data.draw)
        c.update(mapping)
        (d / "checkpoint.json").write_bytes(_resign(c))
    else:  # a file removed or emptied
        f = d / data.draw(st.sampled_from(["scenario.yaml", "checkpoint.json", "source.txt",
                                           "overrides.txt"]))
        f.unlink() if data.draw(st.booleans()) else f.write_bytes(b"")
    code = _run(capsys, ["run", "--resume", d, "--quiet"])
    if must_fail:
        assert code == 2


def test_zz_fuzz_count():
    """Reports how many commands ran (the budget is EXAMPLES per target)."""
    print(f"\nfuzz: {COUNT['n']} commands, {COUNT['fail']} refused with exit 2")
    assert COUNT["n"] >= 5 * EXAMPLES
