"""Dask executor: groups of runs go to the workers of a Dask distributed cluster.

Each task runs one group of runs (sharing simulation batches, as the local executor
does) in a temporary folder on the worker and returns the run folders as tar archives;
the client unpacks them under the sweep's ``runs/``, exactly as if they ran locally. An
interrupted run's folder (with its checkpoint) travels with the task and resumes there.

A lost worker costs at most one checkpoint interval: after each checkpoint the worker
stores the packed run folder in a Dask `Variable` (`state_name`), and a task that Dask
reruns starts each run from that state where it is further than the folder it was sent
with (no shared writable file system needed). The client writes those states into
``runs/<run_id>/`` (`_Saver`: every `POLL_S` s, after each task and when it stops), so a
restarted sweep resumes from them too.

Inputs named by absolute path in the scenario (init .par, model, reference CSV) must be
readable at the same path on the workers (a shared file system, or copies).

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
import sys
import tarfile
import tempfile
import uuid
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

from gaitopt.errors import GaitoptError
from gaitopt.runfolder import RunFolder
from gaitopt.sweep.engine import RunJob, run_group

__all__ = ["run_on_dask", "group_task", "local_cluster", "connect", "load_security", "pack",
           "unpack", "state_name", "POLL_S", "MSG_WORKERS"]

MSG_CONNECT = ("--scheduler {address}: cannot connect to a Dask scheduler ({err}); start one "
               "(`dask scheduler`, or dask-jobqueue on Slurm) and give its tcp://HOST:PORT")
MSG_WORKERS = ("--workers: only without --scheduler (it sizes the LocalCluster started here; "
               "the cluster at --scheduler has the workers it was started with)")
POLL_S = 10.0  # how often the client saves the workers' newest run states (seconds)
_FINISHED = sys.maxsize  # the progress of a finished run folder: beyond any checkpoint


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


def state_name(token: str, run_id: str) -> str:
    """The Dask Variable holding a run's newest state in the sweep ``token``; the one
    named ``+ "-progress"`` holds only its [generation, finished] (cheap to poll)."""
    return f"gaitopt-sweep-{token}-{run_id}"


def _progress(folder: Path) -> tuple[int, bool]:
    """How far a run folder is: (checkpoint generation or -1, finished)."""
    rf = RunFolder(folder)
    if rf.is_finished():
        return _FINISHED, True
    if not rf.has_checkpoint():
        return -1, False
    try:
        return rf.read_checkpoint().generation, False
    except GaitoptError:  # unusable: any saved state is better
        return -1, False


def _read_state(value: object) -> dict[str, Any] | None:
    """A state as `_publish` stores it ({generation, finished, data}), else None."""
    if (isinstance(value, dict) and type(value.get("generation")) is int
            and value["generation"] >= 0 and type(value.get("finished")) is bool
            and isinstance(value.get("data"), bytes)):
        return value
    return None


def _get(client: object, name: str) -> object:
    """The value of the Variable ``name``, None if there is none (no waiting; the client
    sets each one before the tasks start, as a missing one logs an error on the
    scheduler)."""
    from distributed import Variable
    try:
        return Variable(name, client=client).get(timeout=0)
    except TimeoutError:
        return None


def _publish(client: object, token: str, run_id: str, folder: Path, generation: int,
             finished: bool) -> None:
    """Store a run folder as the run's newest state: the state, then its progress."""
    from distributed import Variable
    name = state_name(token, run_id)
    Variable(name, client=client).set({"generation": generation, "finished": finished,
                                       "data": pack(folder)})
    Variable(name + "-progress", client=client).set([generation, finished])


def group_task(jobs: list[RunJob], resume: dict[str, bytes], max_parallel: int,
               token: str | None = None) -> dict[str, Any]:
    """Worker side: run a group of jobs in a temporary folder.

    With the sweep's ``token``, each run's folder is stored after every checkpoint and
    when it finishes (`_publish`), and a run starts from its stored state where that is
    further than ``resume`` (so a rerun of this task after its worker was lost continues
    from the lost worker's last checkpoint).

    Returns:
      {"worker": address, "log": the runs' start/resume/finish lines,
       "runs": {run_id: packed folder}}.
    """
    from distributed import get_client, get_worker

    from gaitopt.problem import build_problem
    client = get_client() if token is not None else None
    lines: list[str] = []
    last: dict[str, int] = {}
    tmp = Path(tempfile.mkdtemp(prefix="gaitopt-sweep-"))

    def checkpointed(job: RunJob, folder: Path, generation: int) -> None:
        last[job.run_id] = generation
        if client is not None:
            _publish(client, token, job.run_id, folder, generation, False)

    def finished(job: RunJob, folder: Path) -> None:
        if client is not None:
            g = last.get(job.run_id, RunFolder(folder).read_summary()["generations"])
            _publish(client, token, job.run_id, folder, g, True)

    try:
        for job in jobs:
            folder = tmp / job.run_id
            if job.run_id in resume:
                unpack(resume[job.run_id], folder)
            state = (_read_state(_get(client, state_name(token, job.run_id)))
                     if client is not None else None)
            if state is not None and (state["generation"], state["finished"]) > _progress(folder):
                shutil.rmtree(folder, ignore_errors=True)
                unpack(state["data"], folder)
                lines.append(f"{job.run_id}: taking the state a worker stored at generation "
                             f"{state['generation']}{' (finished)' if state['finished'] else ''}")
        run_group(build_problem(jobs[0].scenario), jobs, root=tmp, max_parallel=max_parallel,
                  log=lambda m: None if m.startswith("batch:") else lines.append(m),
                  on_finished=finished, on_checkpoint=checkpointed)
        return {"worker": str(get_worker().address) if token is not None else "?",
                "log": lines, "runs": {j.run_id: pack(tmp / j.run_id) for j in jobs}}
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
def local_cluster(n_workers: int = 1) -> Iterator[str]:
    """A LocalCluster of ``n_workers`` worker processes (one thread each) on 127.0.0.1
    with no HTTP server; yields its address.

    ``dashboard_address=None`` only drops the dashboard pages: the scheduler still
    serves health and metrics routes on port 8787 and each worker on a random port,
    so both servers are stopped (workers restarted by their nanny too).
    """
    from dask.distributed import Client, LocalCluster, WorkerPlugin
    plugin = type("NoHTTPServer", (_NoHTTPServer, WorkerPlugin), {})
    with LocalCluster(n_workers=n_workers, threads_per_worker=1, processes=True,
                      host="127.0.0.1",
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
            log: Callable[[str], None], *, workers: int | None = None) -> Iterator[object]:
    """A Dask client: of a LocalCluster started here (address None) or of ``address``.

    A remote scheduler is reached over TLS with ``security`` (a YAML file, see
    `load_security`); without it the connection is neither authenticated nor
    encrypted, which is only safe on a trusted network (logged). ``workers``: the
    LocalCluster's worker processes (default 1; not with ``address``).
    """
    from dask.distributed import Client
    if workers is not None and address is not None:
        raise GaitoptError(MSG_WORKERS)
    sec = load_security(security)
    with contextlib.ExitStack() as stack:
        if address is None:
            if sec is not None:
                raise GaitoptError("--security: only with --scheduler (the local cluster "
                                   "listens on 127.0.0.1 only)")
            n = workers or 1
            address = stack.enter_context(local_cluster(n))
            log(f"dask: started a LocalCluster of {n} worker{'s' if n > 1 else ''} (1 thread "
                f"each) at {address} (127.0.0.1 only)")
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
        shutil.rmtree(old, ignore_errors=True)  # left by a swap that was interrupted
        os.replace(final, old)
        os.replace(incoming, final)
        shutil.rmtree(old, ignore_errors=True)
    else:
        os.replace(incoming, final)
    return final


class _Saver:
    """Client side: the workers' newest run states (`_publish`) into ``runs/<run_id>/``.

    Every state of this sweep's token is further than the folder the client sent (it
    was stored after a checkpoint of the run resumed from that folder, or from a later
    state), so one is written when it is further than the last one written here.
    """

    def __init__(self, client: object, token: str, runs_dir: Path, run_ids: list[str],
                 log: Callable[[str], None]) -> None:
        self.client, self.token, self.runs_dir, self.log = client, token, runs_dir, log
        self.saved: dict[str, tuple[int, bool]] = {r: (-1, False) for r in run_ids}
        from distributed import Variable
        for r in run_ids:  # no state yet (set, so that reading them never waits)
            Variable(state_name(token, r), client=client).set(None)
            Variable(state_name(token, r) + "-progress", client=client).set([-1, False])

    def save_newest(self) -> None:
        for run_id, saved in list(self.saved.items()):
            name = state_name(self.token, run_id)
            p = _get(self.client, name + "-progress")
            if not (isinstance(p, (list, tuple)) and len(p) == 2 and type(p[0]) is int
                    and type(p[1]) is bool and (p[0], p[1]) > saved):
                continue
            state = _read_state(_get(self.client, name))
            if state is None or (state["generation"], state["finished"]) <= saved:
                continue
            _receive(run_id, state["data"], self.runs_dir)
            self.saved[run_id] = (state["generation"], state["finished"])
            self.log(f"{run_id}: generation {state['generation']}"
                     f"{' (finished)' if state['finished'] else ''} saved from the cluster")

    def forget(self, run_id: str) -> None:
        """The run was received finished: delete its Variables."""
        from distributed import Variable
        self.saved.pop(run_id, None)
        name = state_name(self.token, run_id)
        for n in (name, name + "-progress"):
            Variable(n, client=self.client).delete()

    def close(self) -> None:
        """Save the newest states once more, then delete every Variable of the sweep."""
        try:
            self.save_newest()
            for run_id in list(self.saved):
                self.forget(run_id)
        except Exception as e:  # the scheduler may be gone; the folders are as they are
            self.log(f"dask: could not save the workers' newest states: "
                     f"{type(e).__name__}: {e}")


def _runs_of(value: object, jobs: list[RunJob]) -> tuple[str, list[str], dict[str, bytes]]:
    """A `group_task` result, checked: (worker, log lines, {run_id: packed folder})."""
    runs = value.get("runs") if isinstance(value, dict) else None
    if not (isinstance(runs, dict) and all(isinstance(runs.get(j.run_id), bytes) for j in jobs)):
        raise GaitoptError(f"dask: the task of {', '.join(j.run_id for j in jobs)} returned "
                           "something other than its run folders")
    lines = value.get("log") if isinstance(value.get("log"), list) else []
    return str(value.get("worker")), [ln for ln in lines if isinstance(ln, str)], runs


def run_on_dask(groups: list[list[RunJob]], *, runs_dir: Path, address: str | None,
                max_parallel: int, security: str | Path | None = None,
                workers: int | None = None,
                log: Callable[[str], None] = lambda m: None,
                on_finished: Callable[[RunJob, Path], None] = lambda j, p: None) -> None:
    """Send each group of jobs to the cluster at ``address`` (None: a local one of
    ``workers`` worker processes, default 1)."""
    from concurrent.futures import CancelledError

    from dask.distributed import wait
    token = uuid.uuid4().hex  # this sweep's Variables
    with connect(address, security, log, workers=workers) as client:
        saver = _Saver(client, token, runs_dir, [j.run_id for g in groups for j in g], log)
        futures = {}
        for g in groups:
            resume = {j.run_id: pack(runs_dir / j.run_id) for j in g
                      if (runs_dir / j.run_id).is_dir()}
            key = f"gaitopt-sweep-{token[:8]}-" + "-".join(j.run_id for j in g)[:120]
            fut = client.submit(group_task, g, resume, max_parallel, token, key=key, pure=False)
            futures[fut] = g
        log(f"dask: {len(groups)} tasks ({sum(map(len, groups))} runs) sent to "
            f"{address or 'the local cluster'}")
        failed: list[BaseException] = []
        pending = set(futures)
        try:
            while pending:
                try:  # a cancelled task makes wait raise: it is failed below, like others
                    wait(pending, timeout=POLL_S, return_when="FIRST_COMPLETED")
                except (TimeoutError, CancelledError):
                    pass
                done = {f for f in pending if f.done()}
                pending -= done
                for fut in done:
                    g = futures[fut]
                    ids = ", ".join(j.run_id for j in g)
                    try:
                        worker, lines, folders = _runs_of(fut.result(), g)
                    except Exception as e:  # keep collecting the other tasks; raise at the end
                        log(f"dask: task of {ids} failed: {type(e).__name__}: {e}")
                        failed.append(e)
                        continue
                    for line in lines:
                        log(f"dask: {worker}: {line}")
                    for job in g:
                        path = _receive(job.run_id, folders[job.run_id], runs_dir)
                        saver.forget(job.run_id)
                        log(f"{job.run_id}: received from the cluster (worker {worker})")
                        on_finished(job, path)
                saver.save_newest()
        finally:
            saver.close()
        if failed:
            raise failed[0]
