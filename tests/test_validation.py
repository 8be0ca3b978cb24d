"""Bad input ends in one line naming the file and key, exit 2, never a traceback
(issue 15, findings 3 and 4). Each case runs `gaitopt.cli.main` in this process."""

import shutil

import pytest

from gaitopt.cli import main
from gaitopt.optimiser import state
from tests.shared import ROOT, SCENARIO, SCONE_PAR

STAGE = ROOT / "results" / "h1922_gait" / "stage1_4s"


def _fails(capsys, argv, *needles):
    """main(argv) exits 2 with one stderr line holding every needle."""
    try:
        code = main([str(a) for a in argv])
    except SystemExit as e:  # argparse
        code = e.code
    err = capsys.readouterr().err
    lines = err.strip().splitlines()
    assert code == 2 and len(lines) == 1, err
    assert lines[0].startswith("gaitopt: "), err
    for n in needles:
        assert str(n) in lines[0], (n, lines[0])
    return lines[0]


@pytest.fixture()
def run_folder(tmp_path):
    """A copy of a shipped run folder (its checkpoint and resolved scenario)."""
    d = tmp_path / "run"
    d.mkdir()
    for f in ("scenario.yaml", "checkpoint.json", "overrides.txt"):
        shutil.copy(STAGE / f, d / f)
    return d


def test_binary_and_nan_par_files(capsys, tmp_path):
    binary = tmp_path / "binary.par"
    binary.write_bytes(bytes(range(256)) * 4)
    _fails(capsys, ["simulate", SCENARIO, "--params", binary], binary, "not a text .par file")
    nan = tmp_path / "nan.par"
    lines = SCONE_PAR.read_text().splitlines()
    name = lines[3].split()[0]
    lines[3] = f"{name}\tnan\tnan\t0.1"
    nan.write_text("\n".join(lines) + "\n")
    _fails(capsys, ["run", SCENARIO, "--init", nan, "--out", tmp_path / "r"], f"{nan}:4",
           name, "expected finite numbers")
    _fails(capsys, ["simulate", SCENARIO, "--params", nan], f"{nan}:4", name)


@pytest.mark.parametrize("override, needles", [
    ("optimizer.sigma=[1,", ["override 'optimizer.sigma': cannot read the value"]),
    ("=3", ["override '=3': expected key=value"]),
    ("optimizer.sigma=.nan", ["optimizer.sigma: expected a finite number, got nan"]),
    ("controller.reflexes[2].delay=.nan",
     ["controller.reflexes[2].delay: expected a finite number, got nan"]),
    ("objective.weights.CoT=.nan", ["objective.weights.CoT: expected a finite number"]),
    ("objective.weights.MusAct=-1", ["objective.weights.MusAct: expected a number >= 0"]),
    ("optimizer.min_progress=.nan", ["optimizer.min_progress: expected a finite number"]),
    ("simulation.nthread=-1", ["simulation.nthread: expected a number in [0, 4096], got -1"]),
    ("simulation.nthread=1.5", ["simulation.nthread: expected int, got 1.5"]),
    ("simulation.duration=0", ["simulation.duration: expected a number in"]),
    ("controller.symmetric=''", ["controller.symmetric: expected true or false, got ''"]),
    ("controller.reflexes[7].allow_neg_V=''",
     ["controller.reflexes[7].allow_neg_V: expected true or false"]),
    ("optimizer.init_use_best=''", ["optimizer.init_use_best: expected bool"]),
    ("optimizer.popsize=1", ["optimizer.popsize: expected 0 (automatic) or >= 2"]),
    ("initial_state.offset_dofs=5", ["initial_state.offset_dofs: expected a list of DOF names"]),
    ("initial_state.offset_dofs=[5]",
     ["initial_state.offset_dofs: expected a list of DOF names, got [5]"]),
])
def test_bad_values_name_the_file_and_key(capsys, override, needles):
    _fails(capsys, ["simulate", SCENARIO, "--set", override], SCENARIO, *needles)


@pytest.mark.parametrize("value", ["-1", "nan", "inf", "abc"])
def test_bad_duration(capsys, value):
    _fails(capsys, ["simulate", SCENARIO, "--duration", value], "--duration", repr(value))


def test_include_null_and_bad_yaml(capsys, tmp_path):
    s = tmp_path / "s.yaml"
    s.write_text("include: null\n")
    _fails(capsys, ["simulate", s], s, "include: expected a file name")
    s.write_text("include: [~]\n")
    _fails(capsys, ["simulate", s], s, "include")
    s.write_bytes(b"\xff\xfe\x00garbage")
    _fails(capsys, ["simulate", s], s, "not a text file")


def test_report_on_a_truncated_trajectory(capsys, tmp_path):
    d = tmp_path / "r"
    shutil.copytree(ROOT / "results" / "h1922_gait" / "stage9_10s", d,
                    ignore=shutil.ignore_patterns("report", "seeds", "checkpoint.json"))
    data = (d / "trajectory.npz").read_bytes()
    (d / "trajectory.npz").write_bytes(data[: len(data) // 2])
    _fails(capsys, ["report", d, "--no-video", "--out", tmp_path / "out"],
           d / "trajectory.npz", "truncated or damaged")
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("content, needle", [
    (b"garbage\n", "not a gaitopt checkpoint"),
    (b"", "not a gaitopt checkpoint"),
    (b'{"format": "something-else", "version": 1}', "not a gaitopt checkpoint"),
    (b"PK\x03\x04 a zip file", "not a gaitopt checkpoint"),
])
def test_garbage_and_foreign_checkpoints(capsys, run_folder, content, needle):
    (run_folder / "checkpoint.json").write_bytes(content)
    _fails(capsys, ["run", "--resume", run_folder], run_folder / "checkpoint.json", needle)


def test_truncated_and_changed_checkpoints(capsys, run_folder):
    ck = run_folder / "checkpoint.json"
    data = ck.read_bytes()
    ck.write_bytes(data[: len(data) // 3])
    _fails(capsys, ["run", "--resume", run_folder], ck, "not a gaitopt checkpoint")
    j = data.index(b"1", len(data) // 2)  # change one digit: the JSON stays valid
    ck.write_bytes(data[:j] + b"2" + data[j + 1:])
    _fails(capsys, ["run", "--resume", run_folder], ck, "checksum mismatch")


def test_broken_scenario_yaml_in_a_run_folder(capsys, run_folder):
    scn = run_folder / "scenario.yaml"
    scn.write_text("optimizer: [1,\n")
    _fails(capsys, ["run", "--resume", run_folder], scn, "malformed YAML")
    scn.write_text("optimizer:\n  sigma: .nan\n")
    _fails(capsys, ["run", "--resume", run_folder], scn, "optimizer.sigma: expected a finite")
    scn.write_text("optimizer:\n  seeds: 2\n")  # valid, but not the checkpoint's run
    _fails(capsys, ["run", "--resume", run_folder], scn, "optimizer.seeds: 2 differs from the "
           "checkpoint's 6")


@pytest.mark.parametrize("extra, flag", [
    (["--set", "optimizer.sigma=0.5"], "--set"),
    (["--seeds", "3"], "--seeds"),
    (["--init", str(SCONE_PAR)], "--init"),
    ([str(SCENARIO)], "SCENARIO"),
])
def test_resume_refuses_what_it_cannot_apply(capsys, run_folder, extra, flag):
    before = (run_folder / "checkpoint.json").read_bytes()
    _fails(capsys, ["run", "--resume", run_folder, *extra], f"--resume {run_folder}", flag,
           "only --generations may be given")
    assert (run_folder / "checkpoint.json").read_bytes() == before


def test_existing_checks_still_hold(capsys, tmp_path):
    """Messages that tests elsewhere match stay word for word."""
    _fails(capsys, ["simulate", SCENARIO, "--set", "optimizer.sigma=-1"],
           "popsize must be >= 0 and sigma > 0")
    _fails(capsys, ["run", "--resume", tmp_path / "none"], "no such results folder")


# ---------------------------------------------------------------- files and interrupts
@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("tiny") / "run"
    assert main(["run", str(SCENARIO), "--seeds", "1", "--generations", "2", "--set",
                 "simulation.duration=0.05", "--set", "optimizer.popsize=4", "--out", str(d),
                 "--quiet"]) == 0
    return d


def test_resume_removes_half_written_files(capsys, tiny_run, tmp_path):
    d = tmp_path / "run"
    shutil.copytree(tiny_run, d)
    (d / "checkpoint.json.tmp").write_bytes(b'{"format": "gaitopt-chec')  # a killed write
    (d / "seeds" / "001" / "history.csv.tmp").write_text("generation,be")
    assert main(["run", "--resume", str(d), "--generations", "3"]) == 0
    assert "removed 2 half-written files" in capsys.readouterr().err
    assert not list(d.rglob("*.tmp"))
    assert state.load(d / "checkpoint.json").generation == 3
    assert "generations: 3" in (d / "scenario.yaml").read_text()


def test_trajectory_npz_is_replaced_whole(tiny_run, tmp_path, monkeypatch):
    from gaitopt.runfolder.files import write_npz
    from gaitopt.simulation.trajectory import Trajectory
    path = tmp_path / "trajectory.npz"
    shutil.copy(tiny_run / "trajectory.npz", path)
    before = path.read_bytes()
    traj = Trajectory.load(path)

    def dies_half_way(self, f):
        f.write(before[: len(before) // 2])
        raise OSError("disk full")
    monkeypatch.setattr(Trajectory, "save", dies_half_way)
    with pytest.raises(OSError, match="disk full"):
        write_npz(path, traj)
    assert path.read_bytes() == before  # a reader never sees the half-written file


def test_an_interrupt_during_start_up_says_nothing_was_written(capsys, tmp_path, monkeypatch):
    import gaitopt.runfolder.run

    def interrupted(*a, **k):
        raise KeyboardInterrupt
    monkeypatch.setattr(gaitopt.runfolder.run, "build_problem", interrupted)
    assert main(["run", str(SCENARIO), "--out", str(tmp_path / "r")]) == 130
    err = capsys.readouterr().err.strip()
    assert err == ("gaitopt: interrupted; no checkpoint was written (nothing to resume; start "
                   "the run again)")
    assert not (tmp_path / "r" / "checkpoint.json").exists()


def test_an_interrupt_inside_a_compiled_function_is_an_interrupt(capsys, tmp_path,
                                                                 monkeypatch):
    import gaitopt.runfolder.run

    def interrupted(*a, **k):  # numba's form of a Ctrl-C during a callback into Python
        raise SystemError("returned a result with an exception set") from KeyboardInterrupt()
    monkeypatch.setattr(gaitopt.runfolder.run, "build_problem", interrupted)
    assert main(["run", str(SCENARIO), "--out", str(tmp_path / "r")]) == 130
    assert capsys.readouterr().err.strip().startswith("gaitopt: interrupted; ")


def test_an_interrupt_while_the_results_are_written_says_that_resuming_writes_them(
        tmp_path, monkeypatch):
    import gaitopt.runfolder.run
    from gaitopt.errors import Interrupted

    def interrupted(*a, **k):
        raise SystemError("returned a result with an exception set") from KeyboardInterrupt()
    monkeypatch.setattr(gaitopt.runfolder.run, "_write_results", interrupted)
    with pytest.raises(Interrupted) as e:
        gaitopt.runfolder.run.finish(None, None, tmp_path / "r")
    assert e.value.saved == ("while writing the results; the checkpoint was written (continue "
                             f"with --resume {tmp_path / 'r'} to write them)")


def test_a_method_that_is_not_a_name(capsys, tmp_path):
    bad = tmp_path / "m.yaml"
    bad.write_text(f"include: {SCENARIO}\nmethod: [reflex]\n")
    _fails(capsys, ["run", bad, "--out", tmp_path / "r"], bad, "method: unknown method ['reflex']")
    assert not (tmp_path / "r").exists()
