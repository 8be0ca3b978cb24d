"""Faults of the machine, on real small file systems (tmpfs mounts): a disk that fills while
a run writes, and a read-only folder, are one-line errors with exit code 74 that leave no
temporary file, keep the last checkpoint and say how to continue (docs/reliability.md)."""

from __future__ import annotations

import errno
import os
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from shared import ROOT

from gaitopt.errors import FAULT_EXIT
from gaitopt.runfolder import RunFolder
from gaitopt.runfolder.files import write_text

QUICK = ROOT / "scenarios" / "quickstart.yaml"
# the quickstart made small: 2 seeds x 3 generations of 2 s walks, a checkpoint each
SMALL = ["--seeds", "2", "--generations", "3", "--set", "simulation.duration=2",
         "--set", "optimizer.checkpoint_every=1"]


def _mount(where: Path, *options: str) -> None:
    where.mkdir(parents=True, exist_ok=True)
    r = subprocess.run(["mount", "-t", "tmpfs", "-o", ",".join(options), "tmpfs", str(where)],
                       capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here ({r.stderr.strip() or 'not root'})")


@pytest.fixture
def small_fs(tmp_path: Path) -> Iterator[Path]:
    """A 16 MiB tmpfs: room for a small run, then filled by `_fill`."""
    mnt = tmp_path / "mnt"
    _mount(mnt, "size=16m")
    yield mnt
    subprocess.run(["umount", "-l", str(mnt)], check=False)


@pytest.fixture
def read_only_fs(tmp_path: Path) -> Iterator[Path]:
    mnt = tmp_path / "ro"
    _mount(mnt, "size=1m", "ro")
    yield mnt
    subprocess.run(["umount", "-l", str(mnt)], check=False)


def _fill(fs: Path) -> Path:
    """Write zeros into fs until the kernel says it is full; returns the filler."""
    filler = fs / "filler"
    with open(filler, "wb", buffering=0) as f:
        try:
            while True:
                f.write(b"\0" * (1 << 16))
        except OSError as e:
            assert e.errno == errno.ENOSPC
    return filler


def _gaitopt(*args: str, cwd: Path = ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "gaitopt.cli", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=600)


def test_atomic_write_on_a_full_disk_leaves_the_old_file_and_no_temporary(small_fs: Path):
    path = small_fs / "checkpoint.json"
    write_text(path, "old")
    _fill(small_fs)
    with pytest.raises(OSError) as e:
        write_text(path, "x" * (1 << 20))
    assert e.value.errno == errno.ENOSPC and e.value.filename == str(path)  # the file, not tmp
    assert path.read_text() == "old"
    assert sorted(p.name for p in small_fs.iterdir()) == ["checkpoint.json", "filler"]


def test_a_disk_that_fills_during_a_run_stops_it_cleanly_and_resume_ends_as_uninterrupted(
        small_fs: Path, tmp_path: Path):
    run = small_fs / "run"
    proc = subprocess.Popen([sys.executable, "-m", "gaitopt.cli", "run", str(QUICK),
                             "--out", str(run), *SMALL], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 300
    while not (run / RunFolder.CHECKPOINT).is_file() and proc.poll() is None:
        assert time.monotonic() < deadline, "no first checkpoint within 300 s"
        time.sleep(0.01)
    filler = _fill(small_fs)  # after the first checkpoint, before the run ends
    out, errtext = proc.communicate(timeout=600)
    assert proc.returncode == FAULT_EXIT, errtext
    assert "Traceback" not in errtext
    last = errtext.strip().splitlines()[-1]
    assert last.startswith(f"gaitopt: cannot write {run}/")
    assert "No space left on device (ENOSPC)" in last
    assert f"free space, then gaitopt run --resume {run}" in last
    assert list(run.rglob("*.tmp")) == []
    RunFolder(run).read_checkpoint()  # whole: its SHA-256 and format are checked
    assert not RunFolder(run).is_finished()

    filler.unlink()
    resumed = _gaitopt("run", "--resume", str(run))
    assert resumed.returncode == 0, resumed.stderr
    whole = _gaitopt("run", str(QUICK), "--out", str(tmp_path / "whole"), *SMALL)
    assert whole.returncode == 0, whole.stderr
    assert (run / "best.par").read_text() == (tmp_path / "whole" / "best.par").read_text()
    a, b = RunFolder(run).read_summary(), RunFolder(tmp_path / "whole").read_summary()
    assert (a["fitness"], a["generations"]) == (b["fitness"], b["generations"])
    assert f"next: gaitopt report {run}" in resumed.stdout


def test_a_sweep_on_a_full_disk_is_one_line_and_leaves_no_temporary(small_fs: Path):
    _fill(small_fs)
    r = _gaitopt("sweep", "weights", "--config", "experiments/sweep_subset/sweep_subset.yaml",
                 "--out", str(small_fs / "sweep"))
    assert r.returncode == FAULT_EXIT, r.stderr
    assert "Traceback" not in r.stderr
    assert r.stderr.strip().splitlines()[-1].startswith("gaitopt: cannot write ")
    assert "(ENOSPC); finished runs are kept" in r.stderr
    assert list(small_fs.rglob("*.tmp")) == []


@pytest.mark.parametrize("command", [
    ["run", str(QUICK), "--generations", "1", "--out", "{fs}/run"],
    ["simulate", "scenarios/h1922.yaml", "--duration", "0.1", "--out", "{fs}/sim"],
    ["report", "results/h1922_predictive/walk10s", "--no-video", "--out", "{fs}/report"],
], ids=["run", "simulate", "report"])
def test_a_read_only_out_folder_is_one_line_with_exit_74(read_only_fs: Path, command: list):
    r = _gaitopt(*(c.replace("{fs}", str(read_only_fs)) for c in command))
    assert r.returncode == FAULT_EXIT, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in r.stderr
    assert lines[0].startswith(f"gaitopt: cannot write {read_only_fs}/")
    assert "Read-only file system (EROFS); " in lines[0]
    assert "make the folder writable" in lines[0]


def test_an_out_folder_that_cannot_be_made_is_one_line_with_exit_74(tmp_path: Path):
    (tmp_path / "file").write_text("not a folder")
    r = _gaitopt("simulate", "scenarios/h1922.yaml", "--duration", "0.1",
                 "--out", str(tmp_path / "file" / "sim"))
    assert r.returncode == FAULT_EXIT, r.stderr
    assert r.stderr.strip() == (f"gaitopt: cannot write {tmp_path / 'file' / 'sim'}: Not a "
                                "directory (ENOTDIR); create the folder or choose another")
    assert os.listdir(tmp_path) == ["file"]
