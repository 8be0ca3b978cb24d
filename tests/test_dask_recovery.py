"""Scale-out keeps its work (issue 15, finding 6): a seed group whose worker is killed
resumes from its own checkpoint and the run ends exactly as without the kill, and so do the
runs of a weight sweep's task (from the newest state the lost worker stored); the
LocalCluster serves no HTTP."""

import json
import os
import signal
import socket
import threading
import time
from pathlib import Path

import numpy as np
import psutil
import pytest

from gaitopt.sweep.distributed import local_cluster
from tests.shared import ROOT, SCENARIO

OV = ["simulation.duration=0.3", "optimizer.seeds=2", "optimizer.popsize=4",
      "optimizer.generations=12", "optimizer.checkpoint_every=1", "objective.weights={CoT: 1}"]


@pytest.fixture(scope="module")
def cluster():
    with local_cluster() as address:
        yield address


def _worker_pids(address):
    from dask.distributed import Client
    with Client(address, timeout="20s") as c:
        return list(c.run(os.getpid).values())


def _speaks_http(port: int) -> bool:
    with socket.create_connection(("127.0.0.1", port), timeout=2) as s:
        s.settimeout(2)
        s.sendall(b"GET /health HTTP/1.0\r\nHost: localhost\r\n\r\n")
        try:
            return s.recv(5) == b"HTTP/"
        except (TimeoutError, ConnectionError):
            return False


def test_the_local_cluster_serves_no_http(cluster):
    ports = [c.laddr.port for pid in [os.getpid(), *_worker_pids(cluster)]
             for c in psutil.Process(pid).net_connections("tcp") if c.status == "LISTEN"]
    assert 8787 not in ports and int(cluster.rsplit(":", 1)[1]) in ports
    assert not [p for p in ports if _speaks_http(p)]


def _kill_when(log: Path | str, generation: int, pid: int, killed: list, timeout: float = 120,
               root: Path | None = None) -> None:
    """Follow `log` as it grows (tail -f: only new bytes, whole lines) and kill `pid` at the first
    line of `generation`. With nothing new it naps 5 ms: that sets only how soon after the line
    the kill lands, and any generation from there to the last passes (the checkpoint is >= 2).
    With `root`, `log` is a glob pattern under it (the first match is followed)."""
    want, buf, f = f"gen {generation:5d}/".encode(), b"", None
    deadline = time.monotonic() + timeout
    try:
        while time.monotonic() < deadline:
            if f is None and root is not None:
                found = sorted(root.glob(str(log)))
                log = found[0] if found else log
            if f is None and isinstance(log, Path) and log.is_file():
                f = open(log, "rb")  # noqa: SIM115 (closed below)
            chunk = f.read() if f is not None else b""
            if not chunk:
                time.sleep(0.005)
                continue
            *lines, buf = (buf + chunk).split(b"\n")  # a partial last line waits for its end
            if any(ln.startswith(want) for ln in lines):
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)
                return
    finally:
        if f is not None:
            f.close()


def test_a_killed_workers_seed_group_resumes_from_its_checkpoint(cluster, tmp_path):
    from gaitopt.runfolder.run import run_scenario
    from gaitopt.sweep.seeds import run_seed_groups
    out = tmp_path / "split"
    group = out / "groups" / "seeds_001-001"
    killed: list[int] = []
    pid = _worker_pids(cluster)[0]
    t = threading.Thread(target=_kill_when, args=(group / "run.log", 3, pid, killed))
    t.start()
    split = run_seed_groups(SCENARIO, overrides=OV, out_dir=out, group_size=1, address=cluster)
    t.join()
    assert killed, "the worker was not killed"
    log = (group / "run.log").read_text()
    resumed = [ln for ln in log.splitlines() if ln.startswith("resuming")]
    # killed once generation 3 was logged: its checkpoint holds generation 2 or 3, not 0
    assert len(resumed) == 1 and int(resumed[0].rsplit(" ", 1)[1]) >= 2, log
    assert killed[0] not in _worker_pids(cluster)  # the nanny started a new worker process
    alone = run_scenario(SCENARIO, overrides=OV, out_dir=tmp_path / "alone", log=lambda m: None)
    for k in ("fitness", "best_seed", "seeds", "generations", "evaluations"):
        assert split[k] == alone[k], k
    for seed in ("001", "002"):
        h = Path("seeds", seed, "history.csv")
        assert (out / h).read_text() == (tmp_path / "alone" / h).read_text()
    assert json.loads((out / "summary.json").read_text())["fitness"] == alone["fitness"]


SWEEP = {"scenario": str(SCENARIO), "criteria": ["MusAct"], "weights": [0.5],
         "single_criteria": True, "exptrack": False, "max_parallel_runs": 3,  # one task
         "set": {"simulation.duration": 0.3, "optimizer.seeds": 1, "optimizer.popsize": 4,
                 "optimizer.generations": 12, "optimizer.checkpoint_every": 1}}
SWEEP_IDS = ["CoT1", "MusAct1", "CoT1+MusAct0.5"]


def _sweep_plan():
    from gaitopt.sweep import plan_sweep, sweep_config_from_mapping
    plan = plan_sweep(sweep_config_from_mapping(SWEEP, where="tiny.yaml",
                                                base_dir=ROOT / "scenarios"))
    assert [s.run_id for s in plan.runs] == SWEEP_IDS
    return plan


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    """The tiny sweep without interruption, with the local executor."""
    from gaitopt.sweep import run_sweep
    out = tmp_path_factory.mktemp("sweep") / "alone"
    run_sweep(_sweep_plan(), out_dir=out)
    return out


def _assert_same_sweep(out: Path, alone: Path) -> None:
    """Table, selection and every run's results bit for bit (checkpoint.json holds pycma's
    wall-clock timer, so it is not compared)."""
    for name in ("sweep.csv", "sweep.md", "selection.json"):
        assert (out / name).read_text() == (alone / name).read_text(), name
    for run_id in SWEEP_IDS:
        a, b = out / "runs" / run_id, alone / "runs" / run_id
        sa, sb = (json.loads((f / "summary.json").read_text()) for f in (a, b))
        assert sa.pop("out_dir") == str(a) and sb.pop("out_dir") == str(b)
        assert sa == sb, run_id
        for f in ("seeds/001/history.csv", "best.par", "evaluation.json"):
            assert (a / f).read_bytes() == (b / f).read_bytes(), (run_id, f)
        with np.load(a / "trajectory.npz") as ta, np.load(b / "trajectory.npz") as tb:
            assert sorted(ta.files) == sorted(tb.files)
            for k in ta.files:
                np.testing.assert_array_equal(ta[k], tb[k], err_msg=f"{run_id} {k}")


def _resumed_at(lines: list[str], run_id: str) -> list[int]:
    """The generations a task logged resuming ``run_id`` at."""
    return [int(ln.rsplit(" ", 1)[1]) for ln in lines
            if ln.startswith("dask: ") and f": {run_id}: resuming at generation " in ln]


def _slow_generations(address: str, delay: float) -> None:
    """Give each sweep generation on the cluster's workers ``delay`` s more (0: undo), so
    that a test's kill or stop lands mid-run whatever the machine's speed. A worker
    process started after this (the nanny's restart) runs at full speed."""
    from dask.distributed import Client

    def patch(delay: float = delay) -> None:
        import time as _time

        from gaitopt.sweep import engine
        fast = engine.__dict__.setdefault("_fast_generation", engine._generation)

        def slow(*args, **kwargs):  # noqa: ANN002, ANN003, ANN202 (a test's wrapper)
            _time.sleep(delay)
            return fast(*args, **kwargs)
        engine._generation = slow if delay else fast

    with Client(address, timeout="20s") as c:
        c.run(patch)


@pytest.fixture
def watched_cluster(tmp_path, monkeypatch):
    """A one-worker LocalCluster whose temporary folders (a sweep task's run folders) are
    in tmp_path/worker, where the test can follow a run's run.log."""
    work = tmp_path / "worker"
    work.mkdir()
    monkeypatch.setenv("TMPDIR", str(work))  # the worker processes (and their restarts)
    with local_cluster() as address:
        yield address, work


def test_a_killed_workers_sweep_task_resumes_from_its_newest_checkpoint(watched_cluster,
                                                                         uninterrupted,
                                                                         tmp_path):
    """The worker running a sweep task (3 runs in lockstep) is killed mid-run; Dask reruns the
    task, which takes each run's state stored at its last checkpoint (not the empty folder it
    was sent with), and the sweep ends exactly as an uninterrupted one."""
    from gaitopt.sweep import run_sweep
    address, work = watched_cluster
    killed: list[int] = []
    pid = _worker_pids(address)[0]
    _slow_generations(address, 0.1)  # 9 generations after the kill's: about 1 s to land
    t = threading.Thread(target=_kill_when, args=("gaitopt-sweep-*/CoT1/run.log", 3, pid,
                                                  killed), kwargs={"root": work})
    t.start()
    lines: list[str] = []
    out = tmp_path / "dask"
    res = run_sweep(_sweep_plan(), out_dir=out, executor="dask", scheduler=address,
                    log=lines.append)
    t.join()
    assert killed, "the worker was not killed"
    assert killed[0] not in _worker_pids(address)  # the nanny started a new worker process
    assert res["done"] == 3
    text = "\n".join(lines)
    # killed once generation 3 was logged: the stored states hold generation 2 or more, not 0
    taken = [ln for ln in lines if ": taking the state a worker stored at generation " in ln]
    assert len(taken) == 3 and all(int(ln.rsplit(" ", 1)[1]) >= 2 for ln in taken), text
    for run_id in SWEEP_IDS:
        resumed = _resumed_at(lines, run_id)
        assert len(resumed) == 1 and resumed[0] >= 2, text
    _assert_same_sweep(out, uninterrupted)


class _StopAtSaved:
    """A log that interrupts the sweep once the client saved CoT1 at generation >= 3."""

    def __init__(self) -> None:
        self.lines: list[str] = []

    def __call__(self, line: str) -> None:
        self.lines.append(line)
        if (line.startswith("CoT1: generation ") and line.endswith(" saved from the cluster")
                and int(line.split()[2]) >= 3 and not hasattr(self, "stopped")):
            self.stopped = line
            raise KeyboardInterrupt


def test_a_stopped_dask_sweep_resumes_from_the_states_the_client_saved(cluster, uninterrupted,
                                                                      tmp_path, monkeypatch):
    """The client writes the workers' newest states into runs/<run_id>/ while the task runs:
    a sweep stopped mid-task resumes from them (not from generation 0) and ends the same."""
    from gaitopt.sweep import distributed, run_sweep
    from gaitopt.sweep.table import read_table
    monkeypatch.setattr(distributed, "POLL_S", 0.05)
    out = tmp_path / "dask"
    stop = _StopAtSaved()
    _slow_generations(cluster, 0.2)  # polls every 0.05 s see generations 3-11 (1.8 s)
    try:
        with pytest.raises(KeyboardInterrupt):
            run_sweep(_sweep_plan(), out_dir=out, executor="dask", scheduler=cluster, log=stop)
    finally:
        _slow_generations(cluster, 0.0)
    rows = read_table(out)
    assert [r["status"] for r in rows] == ["interrupted"] * 3, stop.lines
    assert all(int(r["generations"]) >= 2 for r in rows) and int(rows[0]["generations"]) >= 3
    lines: list[str] = []
    res = run_sweep(_sweep_plan(), out_dir=out, executor="dask", scheduler=cluster,
                    log=lines.append)
    assert res["done"] == 3
    for r in rows:  # each run went on from the generation the client had saved
        assert _resumed_at(lines, r["run_id"]) == [int(r["generations"])], lines
    _assert_same_sweep(out, uninterrupted)


def test_sweep_workers_option(tmp_path, capsys):
    """--workers sizes the LocalCluster (tasks spread over its workers); not with --scheduler."""
    from gaitopt.cli import main
    from gaitopt.sweep.distributed import MSG_WORKERS, connect
    def where() -> str:
        from distributed import get_worker
        time.sleep(1)
        return get_worker().address

    with connect(None, None, lambda m: None, workers=2) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        assert set(client.run(lambda dask_worker: dask_worker.state.nthreads).values()) == {1}
        assert len(set(client.gather([client.submit(where, pure=False) for _ in range(2)]))) == 2
    argv = ["sweep", "weights", "--dry-run", "--executor", "dask", "--workers", "2"]
    assert main([*argv, "--scheduler", "tcp://127.0.0.1:1"]) == 2
    err = capsys.readouterr().err
    assert err == f"gaitopt: {MSG_WORKERS}\n"
    assert main(["sweep", "weights", "--dry-run", "--workers", "2"]) == 2
    assert "--workers: only with --executor dask" in capsys.readouterr().err
    assert main([*argv, "--quiet"]) == 0  # a dry run starts no cluster


def test_security_files_are_checked(tmp_path, capsys):
    from gaitopt.cli import main
    from gaitopt.sweep.distributed import load_security
    pem = tmp_path / "c.pem"
    pem.write_text("not checked here: Dask reads it when it connects\n")
    sec = tmp_path / "tls.yaml"
    sec.write_text(f"tls_ca_file: {pem}\ntls_client_cert: {pem}\ntls_client_key: {pem}\n"
                   "require_encryption: true\n")
    s = load_security(sec)
    assert s.require_encryption and s.tls_ca_file == str(pem)
    for text, needle in ((f"tls_ca_file: {tmp_path / 'missing.pem'}\n", "file not found"),
                         ("tls_cert: x\n", "tls_cert: unknown key"),
                         ("require_encryption: 'yes'\n", "expected true or false")):
        sec.write_text(text)
        argv = ["run", str(SCENARIO), "--executor", "dask", "--scheduler",
                "tls://127.0.0.1:9", "--security", str(sec), "--out", str(tmp_path / "r")]
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert needle in err and err.count("\n") == 1, err
    assert main(["run", str(SCENARIO), "--security", str(sec)]) == 2  # no --scheduler
    assert "only with --executor dask" in capsys.readouterr().err
