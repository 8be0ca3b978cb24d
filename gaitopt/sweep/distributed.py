"""Dask executor: groups of runs go to the workers of a Dask distributed cluster.

Each task runs one group of runs (sharing simulation batches on the worker, as the
local executor does) in a temporary folder on the worker and returns the group's run
folders as one tar archive (bytes); the client unpacks each run folder under the
sweep's ``runs/``, so results look exactly as if they ran locally. An interrupted
run's folder (with its checkpoint) travels to the worker with the task and resumes
there. Runs still on a worker when the client stops are lost and start again (from
their last checkpoint on the client, if any) when the sweep is restarted.

Inputs named by absolute path in the scenario (init .par, model, reference CSV)
must be readable at the same path on the workers (a shared file system), or be
copies at the same path.

Without a scheduler address a `LocalCluster` is started on 127.0.0.1 only, with no
HTTP server, so nothing listens on a public interface unless you point the sweep at
a cluster yourself; a remote scheduler is reached over TLS with ``--security``
(docs/reliability.md), or else must be on a trusted network.
"""

from __future__ import annotations

import contextlib
import io
import os
import shutil
import tarfile
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path

from gaitopt.errors import GaitoptError
from gaitopt.runfolder import RunFolder
from gaitopt.sweep.engine import RunJob, run_group

__all__ = ["run_on_dask", "group_task", "local_cluster", "connect", "load_security", "pack",
           "unpack"]

MSG_CONNECT = ("--scheduler {address}: cannot connect to a Dask scheduler ({err}); start one "
               "(`dask scheduler`, or dask-jobqueue on Slurm) and give its tcp://HOST:PORT")


def pack(folder: Path) -> bytes:
    """A folder's files as an uncompressed tar archive (names relative to the folder)."""
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w") as tar:
        for p in sorted(folder.rglob("*")):
            if p.is_file() and not p.name.endswith(".tmp"):
                tar.add(p, arcname=str(p.relative_to(folder)), recursive=False)
    return buf.getvalue()


def unpack(data: bytes, folder: Path) -> None:
    """Extract an archive written by `pack` into ``folder`` (created)."""
    folder.mkdir(parents=True, exist_ok=True)
    with tarfile.open(fileobj=io.BytesIO(data), mode="r") as tar:
        tar.extractall(folder, filter="data")


def group_task(jobs: list[RunJob], resume: dict[str, bytes], max_parallel: int
               ) -> dict[str, bytes]:
    """Worker side: run a group of jobs in a temporary folder; {run_id: packed folder}."""
    from gaitopt.problem import build_problem
    tmp = Path(tempfile.mkdtemp(prefix="gaitopt-sweep-"))
    try:
        for run_id, data in resume.items():
            unpack(data, tmp / run_id)
        run_group(build_problem(jobs[0].scenario), jobs, root=tmp, max_parallel=max_parallel)
        return {j.run_id: pack(tmp / j.run_id) for j in jobs}
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


class _NoHTTPServer:
    """Worker plugin: close the worker's HTTP server (health and metrics routes)."""

    name = "gaitopt-no-http-server"

    def setup(self, worker: object) -> None:
        server = getattr(worker, "http_server", None)
        if server is not None:
            server.stop()


@contextlib.contextmanager
def local_cluster() -> Iterator[str]:
    """A one-worker LocalCluster on 127.0.0.1 with no HTTP server; yields its address.

    ``dashboard_address=None`` only drops the dashboard pages: the scheduler still
    serves health and metrics routes on port 8787 and each worker on a random port,
    so both servers are stopped (workers restarted by their nanny too).
    """
    from dask.distributed import Client, LocalCluster, WorkerPlugin
    plugin = type("NoHTTPServer", (_NoHTTPServer, WorkerPlugin), {})
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None, worker_dashboard_address=None) as cluster:
        cluster.scheduler.http_server.stop()
        with Client(cluster.scheduler_address, timeout="20s") as c:
            c.register_plugin(plugin())
        yield cluster.scheduler_address


ALLOWED_SECURITY = ("tls_ca_file", "tls_client_cert", "tls_client_key", "require_encryption")


def load_security(path: str | Path | None) -> object | None:
    """A `distributed.Security` from a YAML of its TLS arguments (None: no file, no TLS)."""
    if path is None:
        return None
    import yaml
    from distributed import Security
    p = Path(path)
    try:
        d = yaml.safe_load(p.read_text())
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as e:
        raise GaitoptError(f"--security {p}: cannot read ({type(e).__name__})") from None
    if not isinstance(d, dict):
        raise GaitoptError(f"--security {p}: expected a mapping of {', '.join(ALLOWED_SECURITY)}")
    for k, v in d.items():
        if k not in ALLOWED_SECURITY:
            raise GaitoptError(f"--security {p}: {k}: unknown key (valid: "
                               f"{', '.join(ALLOWED_SECURITY)})")
        if k == "require_encryption" and not isinstance(v, bool):
            raise GaitoptError(f"--security {p}: {k}: expected true or false, got {v!r}")
        if k != "require_encryption" and not (isinstance(v, str) and Path(v).is_file()):
            raise GaitoptError(f"--security {p}: {k}: file not found: {v!r}")
    return Security(**d)


@contextlib.contextmanager
def connect(address: str | None, security: str | Path | None,
            log: Callable[[str], None]) -> Iterator[object]:
    """A Dask client: of a LocalCluster started here (address None) or of ``address``.

    A remote scheduler is reached over TLS with ``security`` (a YAML file, see
    `load_security`); without it the connection is neither authenticated nor
    encrypted, which is only safe on a trusted network (logged).
    """
    from dask.distributed import Client
    sec = load_security(security)
    with contextlib.ExitStack() as stack:
        if address is None:
            if sec is not None:
                raise GaitoptError("--security: only with --scheduler (the local cluster "
                                   "listens on 127.0.0.1 only)")
            address = stack.enter_context(local_cluster())
            log(f"dask: started a LocalCluster at {address} (127.0.0.1 only)")
        elif sec is None:
            log(f"dask: {address} without --security: not authenticated or encrypted; use "
                "only on a trusted network")
        try:
            kw = {"security": sec} if sec is not None else {}
            client = stack.enter_context(Client(address, timeout="20s", **kw))
        except (OSError, TimeoutError, ValueError) as e:
            raise GaitoptError(MSG_CONNECT.format(address=address, err=e)) from None
        yield client


def _receive(run_id: str, data: bytes, runs_dir: Path) -> Path:
    """Put a returned run folder in place (atomically per folder); fix its out_dir."""
    incoming = runs_dir / f".incoming-{run_id}"
    shutil.rmtree(incoming, ignore_errors=True)
    unpack(data, incoming)
    rf = RunFolder(incoming)
    if rf.is_finished():
        d = rf.read_summary()
        d["out_dir"] = str(runs_dir / run_id)
        rf.write_summary(d)
    final = runs_dir / run_id
    if final.exists():
        old = runs_dir / f".replaced-{run_id}"
        os.replace(final, old)
        os.replace(incoming, final)
        shutil.rmtree(old, ignore_errors=True)
    else:
        os.replace(incoming, final)
    return final


def run_on_dask(groups: list[list[RunJob]], *, runs_dir: Path, address: str | None,
                max_parallel: int, security: str | Path | None = None,
                log: Callable[[str], None] = lambda m: None,
                on_finished: Callable[[RunJob, Path], None] = lambda j, p: None) -> None:
    """Send each group of jobs to the cluster at ``address`` (None: a local one)."""
    from dask.distributed import as_completed
    with connect(address, security, log) as client:
        futures = {}
        for g in groups:
            resume = {j.run_id: pack(runs_dir / j.run_id) for j in g
                      if (runs_dir / j.run_id).is_dir()}
            key = "gaitopt-sweep-" + "-".join(j.run_id for j in g)[:120]
            fut = client.submit(group_task, g, resume, max_parallel, key=key, pure=False)
            futures[fut] = g
        log(f"dask: {len(groups)} tasks ({sum(map(len, groups))} runs) sent to "
            f"{address or 'the local cluster'}")
        failed: list[BaseException] = []
        for fut in as_completed(futures):
            ids = ", ".join(j.run_id for j in futures[fut])
            try:
                folders = fut.result()
            except Exception as e:  # keep collecting the other tasks; raise at the end
                log(f"dask: task of {ids} failed: {type(e).__name__}: {e}")
                failed.append(e)
                continue
            for job in futures[fut]:
                path = _receive(job.run_id, folders[job.run_id], runs_dir)
                log(f"{job.run_id}: received from the cluster")
                on_finished(job, path)
        if failed:
            raise failed[0]
