"""The run folder: its layout, its status, relative stored paths, and a moved folder."""

import json
import os
import shutil
import subprocess
import sys

import pytest
import yaml

from gaitopt.cli import main
from gaitopt.errors import ResumeError
from gaitopt.runfolder import RunFolder, Status
from tests.shared import ROOT, SCENARIO, SCONE_PAR, SHIPPED

TINY = ["--seeds", "1", "--set", "simulation.duration=0.1", "--set", "optimizer.popsize=4",
        "--quiet", "--json"]
STAGED = f"""include: {SCENARIO}
simulation: {{duration: 0.1}}
optimizer: {{seeds: 1, popsize: 4, init_file: init.par, checkpoint_every: 1}}
stages:
  - {{name: first, generations: 2}}
  - {{name: second, generations: 2, set: {{optimizer.sigma: 0.01}}}}
"""


def _json(capsys) -> dict:
    return json.loads(capsys.readouterr().out.strip().splitlines()[-1])


def _stored_text(folder):
    names = (RunFolder.SCENARIO, RunFolder.SOURCE, RunFolder.OVERRIDES, "stages.json")
    return "".join(p.read_text() for p in folder.rglob("*") if p.name in names)


def test_status_follows_the_files(tmp_path):
    f = RunFolder(tmp_path / "r")
    assert f.status() is Status.PENDING
    f.path.mkdir()
    assert f.status() is Status.STARTED
    (f / "01_first").mkdir()
    (f / "01_first" / RunFolder.CHECKPOINT).write_text("{}")  # a stage's
    assert f.status() is Status.INTERRUPTED
    f.checkpoint_file.write_text("{}")
    assert f.status() is Status.INTERRUPTED
    f.write_summary({"fitness": 1.0})
    assert f.status() is Status.DONE and f.read_summary() == {"method": "reflex", "fitness": 1.0}
    with pytest.raises(ResumeError, match="holds a finished run"):
        RunFolder.open_new(f.path)


def test_method_of_old_summaries_is_read_from_their_content(tmp_path):
    assert RunFolder(SHIPPED).method() == "reflex"  # written before summaries named it
    assert RunFolder(ROOT / "results" / "ssp2d_usdeid").method() == "usdeid"
    (tmp_path / "summary.json").write_text('{"speeds": [], "files": []}')
    assert RunFolder(tmp_path).method() == "usdeid"


def test_moved_run_folders_resume_and_report(tmp_path, capsys):
    src = tmp_path / "here"
    src.mkdir()
    shutil.copy(SCONE_PAR, src / "init.par")
    (src / "staged.yaml").write_text(STAGED)
    (src / "plain.yaml").write_text(f"include: {SCENARIO}\noptimizer: {{init_file: init.par}}\n")
    assert main(["run", str(src / "plain.yaml"), "--generations", "2", *TINY,
                 "--out", str(src / "runs" / "plain")]) == 0
    capsys.readouterr()
    assert main(["run", str(src / "staged.yaml"), "--out", str(src / "runs" / "staged"),
                 "--quiet", "--json"]) == 0
    staged = _json(capsys)
    plain = src / "runs" / "plain"
    stage2 = yaml.safe_load((src / "runs" / "staged" / "02_second" / "scenario.yaml").read_text())
    assert stage2["optimizer"]["init_file"] == "../01_first/best.par"
    assert yaml.safe_load((plain / "scenario.yaml").read_text())["optimizer"]["init_file"] == (
        "../../init.par")
    assert (plain / "source.txt").read_text() == "../../plain.yaml\n"
    reference = tmp_path / "reference"
    shutil.copytree(plain, reference)

    away = tmp_path / "else" / "where"  # another depth: no stored path may be absolute
    away.mkdir(parents=True)
    for name in ("plain", "staged"):
        shutil.move(src / "runs" / name, away / name)
    shutil.rmtree(src)
    for name in ("plain", "staged"):
        assert str(tmp_path) not in _stored_text(away / name)

    # the plain run continues from its checkpoint exactly as an unmoved copy does
    assert main(["run", "--resume", str(away / "plain"), "--generations", "3", "--quiet",
                 "--json"]) == 0
    moved = _json(capsys)
    assert main(["run", "--resume", str(reference), "--generations", "3", "--quiet",
                 "--json"]) == 0
    assert moved["generations"] == 3 and moved["fitness"] == _json(capsys)["fitness"]
    assert main(["report", str(away / "plain"), "--no-video", "--quiet", "--json"]) == 0
    assert (away / "plain" / "report" / "metrics.csv").is_file()

    # the staged run redoes its last stage from the moved first stage's best.par
    shutil.rmtree(away / "staged" / "02_second")
    assert main(["run", "--resume", str(away / "staged"), "--quiet", "--json"]) == 0
    again = _json(capsys)
    assert again["fitness"] == staged["fitness"] and again["stages"] == staged["stages"]
    # its saved scenario still finds the first stage's best.par (its init file)
    r = subprocess.run([sys.executable, "-m", "gaitopt.cli", "simulate",
                        str(away / "staged" / "02_second" / "scenario.yaml"), "--json"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr


def test_a_relative_reference_csv_is_found_from_the_run_folder(tmp_path, capsys):
    """`evaluation.sources` may name a CSV next to the scenario: the run folder stores it
    relative to itself and reads it back as the same file (resume and report)."""
    (tmp_path / "lab.csv").write_text("variable,unit,percent,mean,sd\n" + "".join(
        f"knee_flexion,deg,{p},{p / 2},2\n" for p in range(0, 101, 10)))
    (tmp_path / "s.yaml").write_text(
        f"include: {SCENARIO}\nevaluation: {{sources: {{knee_flexion: lab.csv}}}}\n")
    run = tmp_path / "runs" / "r"
    assert main(["run", str(tmp_path / "s.yaml"), "--generations", "1", *TINY,
                 "--out", str(run)]) == 0
    saved = yaml.safe_load((run / "scenario.yaml").read_text())
    assert saved["evaluation"]["sources"]["knee_flexion"] == "../../lab.csv"
    assert RunFolder(run).read_scenario()["evaluation"]["sources"]["knee_flexion"] == str(
        tmp_path / "lab.csv")
    assert main(["run", "--resume", str(run), "--generations", "2", "--quiet"]) == 0
    capsys.readouterr()
    assert main(["report", str(run), "--no-video", "--quiet", "--json"]) == 0


def test_status_of_a_staged_run_needs_every_stage(tmp_path):
    """An extended staged run keeps its old summary.json beside stages not yet run: not DONE
    (it was reported DONE before the stage check)."""
    rf = RunFolder(tmp_path / "run")
    (rf.path / "01_a").mkdir(parents=True)
    (rf.path / "02_b").mkdir()
    (rf / "stages.json").write_text(json.dumps({"version": 1, "fingerprint": "x",
                                                "stages": ["01_a", "02_b"]}))
    rf.write_summary({"fitness": 1.0})
    RunFolder(rf / "01_a").write_summary({"fitness": 1.0})
    (rf / "02_b" / "checkpoint.json").write_text("{}")
    assert rf.status() is Status.INTERRUPTED
    RunFolder(rf / "02_b").write_summary({"fitness": 0.5})
    assert rf.status() is Status.DONE


_HOLD = """
import sys
from pathlib import Path
from gaitopt.runfolder import RunFolder
with RunFolder(Path(sys.argv[1])).lock():
    print("held", flush=True)
    sys.stdin.read()
"""


def test_a_second_writer_exits_2_naming_the_holder_and_a_killed_holders_lock_is_taken(
        tmp_path, capsys):
    folder = tmp_path / "run"
    holder = subprocess.Popen([sys.executable, "-c", _HOLD, str(folder)], cwd=ROOT,
                              stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline() == "held\n"  # waits for the holder, no sleep
        argv = ["run", str(SCENARIO), "--out", str(folder), "--seeds", "1",
                "--generations", "1", "--set", "simulation.duration=0.05"]
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and f"pid {holder.pid} on " in err, err
        assert "another writer holds it" in err and "since 20" in err
        assert not (folder / "scenario.yaml").exists()  # the refused writer wrote nothing
    finally:
        holder.kill()  # SIGKILL: no cleanup runs; the kernel drops the flock
        holder.wait()
    assert (folder / RunFolder.LOCK).is_file()  # left behind by the killed holder
    with RunFolder(folder).lock():
        assert json.loads((folder / RunFolder.LOCK).read_text())["pid"] == os.getpid()
        with RunFolder(folder).lock():  # nested in one process: the same hold
            pass
    assert not (folder / RunFolder.LOCK).exists()
