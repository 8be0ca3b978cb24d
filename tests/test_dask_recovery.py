"""Scale-out keeps its work (issue 15, finding 6): a seed group whose worker is killed
resumes from its own checkpoint and the run ends exactly as without the kill; the
LocalCluster serves no HTTP."""

import json
import os
import signal
import socket
import threading
import time
from pathlib import Path

import psutil
import pytest

from gaitopt.sweep.distributed import local_cluster
from tests.shared import SCENARIO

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


def _kill_when(log: Path, generation: int, pid: int, killed: list, timeout: float = 120) -> None:
    """Follow `log` as it grows (tail -f: only new bytes, whole lines) and kill `pid` at the first
    line of `generation`. With nothing new it naps 5 ms: that sets only how soon after the line
    the kill lands, and any generation from there to the last passes (the checkpoint is >= 2)."""
    want, buf, f = f"gen {generation:5d}/".encode(), b"", None
    deadline = time.monotonic() + timeout
    try:
        while time.monotonic() < deadline:
            if f is None and log.is_file():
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
