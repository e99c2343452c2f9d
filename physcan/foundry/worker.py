"""A worker process: claims jobs from the queue and runs each in a job process of its own.

``physcan foundry worker --data DIR [--database URL] [--cluster tcp://HOST:8786]`` (or
``python -m physcan.foundry.worker``; ``serve`` starts N of them). With ``--cluster`` each
fit's independent pieces run on that Dask cluster (``cluster``; the model is bit-identical). The worker imports the fitting code once, then for each claimed job forks a job
process (so it starts warm) that runs ``runner.run_job`` and sends its progress and its
result back through a pipe. The worker itself never blocks on the job: every ``lease_s / 4``
it renews the job's lease with the latest progress, and stops the job process at once when
the job was cancelled or its lease was lost.

Crash semantics (tested in tests/foundry/test_foundry_kill.py):

- worker SIGKILLed: its job process dies with it (``PR_SET_PDEATHSIG``); the lease lapses and
  another worker re-runs the job (``queue.recover_expired``), from its verified input, in a
  fresh work directory; the model row is inserted once (``queue.finish_succeeded``);
- job process crashed (segfault, out of memory): the run counts as an attempt and the job is
  queued again until ``max_attempts``;
- bad input (PhyscanError, ValueError, OSError from the fit): failed at once, with the message;
- its ``serve`` killed (``--lifeline-fd``: the read end of a pipe whose write end only
  ``serve`` holds; end of file = ``serve`` is gone, however it died): the worker stops its job
  process at once, queues the job again (fenced: only if the run still owns it) and exits, so a
  restarted ``serve`` runs it with its own workers and no orphan keeps claiming;
- the database connection lost (the server restarted, the backend terminated, a network cut):
  every database call of the worker is retried on a fresh connection (``_retrying``) until
  the lease it holds would lapse; the job process, which never touches the database, runs on.
"""
from __future__ import annotations

import argparse
import ctypes
import io
import multiprocessing
import os
import re
import shutil
import signal
import socket
import threading
import time
import traceback
from contextlib import ExitStack, contextmanager
from pathlib import Path

from sqlalchemy.exc import DBAPIError

from .blobs import BlobError, BlobStore
from .config import FoundryConfig
from .db import Job, Upload, loads, make_engine, read_session
from .queue import claim_job, finish_succeeded, finish_unsuccessful, recover_expired, renew_lease
from .thumbnails import draw_thumbnail, set_thumbnail

PR_SET_PDEATHSIG = 1


def preload() -> None:
    """Import the fitting and scanning code, so each forked job process starts warm."""
    from .. import scan  # noqa: F401
    from ..bundle import read_bundle  # noqa: F401
    from ..contact_texture.fit import fit_contact_texture  # noqa: F401
    from ..deformation.fit import fit_deformation  # noqa: F401
    from ..facility.objects.registry import get_object  # noqa: F401
    from ..fit_status import fit_status  # noqa: F401
    from ..geometry.fit import fit_geometry  # noqa: F401
    from ..modelfile import write_model  # noqa: F401
    from ..sound.fit import fit_sound  # noqa: F401


def safe_filename(name: str) -> str:
    """``name``'s last path part with anything but letters, digits, ``.``, ``_``, ``-`` replaced."""
    base = re.sub(r"[^A-Za-z0-9._-]", "_", Path(name.replace("\\", "/")).name).lstrip(".")
    return base[:120] or "input"


def _job_process(conn, parent_pid: int, kind, options, input_path, input_name, work_dir, cluster=None) -> None:
    try:
        ctypes.CDLL(None).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)
    except (OSError, AttributeError):
        pass
    if os.getppid() != parent_pid:       # the worker died before prctl took effect
        os._exit(1)
    from ..errors import PhyscanError
    from .runner import run_job
    last = [0.0]

    def stage(name: str):
        def report(fraction: float, message: str = "") -> None:
            t = time.monotonic()
            if t - last[0] >= 0.2 or fraction >= 1.0:
                last[0] = t
                conn.send(("progress", float(fraction), f"{name}: {message}" if message else name))
        return report
    try:
        with _spread_over(cluster, stage("cluster")):
            path, name, summary = run_job(kind, options, input_path, input_name, Path(work_dir), stage)
        conn.send(("done", str(path), name, summary))
    except (PhyscanError, ValueError, OSError) as err:
        conn.send(("error", f"{type(err).__name__}: {err}", False))
    except BaseException as err:  # a bug: worth another attempt, with the traceback kept
        conn.send(("error", f"{type(err).__name__}: {err}\n{traceback.format_exc(limit=8)}", True))
    conn.close()


@contextmanager
def _spread_over(address: str | None, report, timeout_s: float = 10.0):
    """The fit's independent pieces on the Dask cluster at ``address`` (``cluster.connect``);
    when it cannot be reached or its workers differ from this process, here (the model is the
    same either way, only slower), with the reason in the job's stage."""
    from ..errors import PhyscanError
    from .cluster import connect
    with ExitStack() as stack:
        try:
            stack.enter_context(connect(address, timeout_s=timeout_s))
        except (PhyscanError, OSError, TimeoutError) as err:
            report(0.0, f"not spread, fitting here: {err}"[:400])
        yield


class Worker:
    """Claims and runs jobs of the foundry ``cfg`` until ``stop()`` (or a signal)."""

    def __init__(self, cfg: FoundryConfig, name: str | None = None, poll_s: float = 0.25,
                 cluster: str | None = None):
        self.cfg, self.poll_s, self.cluster = cfg, poll_s, cluster
        self.name = name or f"{socket.gethostname()}:{os.getpid()}"
        self.engine = make_engine(cfg.database_url)
        self.store = BlobStore(cfg.blob_dir)
        self._stopping = False
        self._orphaned = False
        self._proc = None
        self._picture = None          # (model id, .glb bytes) to draw after the job's clean-up
        self._next_recovery = 0.0

    def stop(self, *_):
        """Stop after the job in hand (SIGTERM, SIGINT)."""
        self._stopping = True

    def watch_lifeline(self, fd: int) -> None:
        """Stop at once, the job in hand queued again, when ``fd`` (a pipe's read end whose
        write end the parent holds) reaches end of file: the parent exited, even by SIGKILL."""
        def watch():
            while os.read(fd, 1):
                pass
            self._orphaned = self._stopping = True
            proc = self._proc
            if proc is not None and proc.is_alive():
                proc.kill()
        threading.Thread(target=watch, name="foundry-lifeline", daemon=True).start()

    def _retrying(self, call, *args, **kwargs):
        """``call(self.engine, …)``, retried on a fresh connection while the database is
        unreachable (a terminated backend, a restarted server), for up to one lease."""
        deadline = time.monotonic() + self.cfg.lease_s
        while True:
            try:
                return call(self.engine, *args, **kwargs)
            except DBAPIError as err:
                if time.monotonic() > deadline or not (err.connection_invalidated or _is_connection_error(err)):
                    raise
                time.sleep(min(0.5, self.cfg.lease_s / 20))

    def run_forever(self) -> None:
        preload()
        while not self._stopping:
            if not self.run_one():
                time.sleep(self.poll_s)

    def run_one(self) -> bool:
        """Recover lapsed leases (every quarter lease), claim one job and run it; False if
        none was queued."""
        if time.monotonic() >= self._next_recovery:
            self._retrying(recover_expired)
            self._next_recovery = time.monotonic() + self.cfg.lease_s / 4
        claim = self._retrying(claim_job, self.name, self.cfg.lease_s)
        if claim is None:
            return False
        self._run_claimed(*claim)
        if self._picture:                     # the catalog's picture (thumbnails): never fails the job
            model_id, glb = self._picture
            self._picture = None
            picture = draw_thumbnail(self.store, io.BytesIO(glb))
            if picture:
                self._retrying(set_thumbnail, model_id, picture)
        return True

    def _input(self, job: Job, work: Path):
        if job.upload_id is None:
            return None, ""
        upload = self._retrying(_get, Upload, job.upload_id)
        inputs = work / "in"
        inputs.mkdir()
        return self.store.copy_verified(upload.sha256, inputs / safe_filename(upload.filename)), upload.filename

    def _run_claimed(self, job_id: str, token: str) -> None:
        job = self._retrying(_get, Job, job_id)
        work = self.cfg.work_dir / job_id
        shutil.rmtree(work, ignore_errors=True)       # a killed run's leftovers
        work.mkdir(parents=True)
        try:
            try:
                input_path, input_name = self._input(job, work)
            except BlobError as err:
                self._retrying(finish_unsuccessful, job_id, token, str(err), retry=False)
                return
            self._supervise(job, token, input_path, input_name, work)
        finally:
            shutil.rmtree(work, ignore_errors=True)

    def _supervise(self, job: Job, token: str, input_path, input_name: str, work: Path) -> None:
        if self._orphaned:                    # the server died while the input was copied
            self._record(job, token, ("error", "its worker's server stopped", True))
            return
        ctx = multiprocessing.get_context("fork")
        receiver, sender = ctx.Pipe(duplex=False)
        proc = ctx.Process(target=_job_process, daemon=True,
                           args=(sender, os.getpid(), job.kind, loads(job.options), input_path, input_name, work,
                                 self.cluster))
        proc.start()
        self._proc = proc
        sender.close()
        beat = self.cfg.lease_s / 4
        # The claim set the lease: the first renewal is due a quarter lease from now (a short
        # job then never writes its progress, and the parent, whose pages were just shared
        # copy-on-write with the job process, stays off the database while the job runs).
        progress, stage, next_beat, outcome = 0.0, "running", time.monotonic() + beat, None
        try:
            while outcome is None:
                if receiver.poll(max(0.0, next_beat - time.monotonic())):
                    try:
                        msg = receiver.recv()
                    except EOFError:
                        proc.join(5)
                        outcome = ("error", "its worker's server stopped" if self._orphaned else
                                   f"the job process exited with code {proc.exitcode}", True)
                        continue
                    if msg[0] == "progress":
                        progress, stage = msg[1], msg[2]
                        continue
                    outcome = msg
                if time.monotonic() >= next_beat:
                    next_beat = time.monotonic() + beat
                    ours, cancel = self._retrying(renew_lease, job.id, token, self.cfg.lease_s, progress, stage)
                    if not ours:
                        return                       # another run owns the job now
                    if cancel:
                        outcome = ("cancel",)
        finally:
            if proc.is_alive():
                proc.kill()
            proc.join()
            self._proc = None
            receiver.close()
        self._record(job, token, outcome)

    def _record(self, job: Job, token: str, outcome: tuple) -> None:
        # Each finish is fenced by the token, so a retry after a commit whose answer was lost
        # finds the job no longer ours and writes nothing (no second model).
        if outcome[0] == "done":
            _, path, name, summary = outcome
            sha256, size = self.store.put_file(path)
            model_id = self._retrying(finish_succeeded, job.id, token, name=name, sha256=sha256, size=size,
                                      summary=summary)
            if model_id:                      # its picture is drawn once the lease and work directory are gone
                self._picture = (model_id, Path(path).read_bytes())
        elif outcome[0] == "cancel":
            self._retrying(finish_unsuccessful, job.id, token, "cancelled", retry=False, cancelled=True)
        else:
            self._retrying(finish_unsuccessful, job.id, token, outcome[1], retry=outcome[2])


def _get(engine, table, key):
    with read_session(engine) as s:
        return s.get(table, key)


def _is_connection_error(err: DBAPIError) -> bool:
    """Whether ``err`` says the connection is gone (PostgreSQL SQLSTATE class 08, 57P01-57P03:
    admin shutdown / terminated backend, crash shutdown, cannot connect now)."""
    code = getattr(err.orig, "sqlstate", None) or ""
    return code.startswith("08") or code in ("57P01", "57P02", "57P03")


def main(argv=None) -> None:
    p = argparse.ArgumentParser(prog="python -m physcan.foundry.worker", description=__doc__.split("\n")[0])
    p.add_argument("--data", required=True, help="the foundry's data directory")
    p.add_argument("--database", default=os.environ.get("PHYSCAN_FOUNDRY_DATABASE"),
                   help="database URL (default: $PHYSCAN_FOUNDRY_DATABASE, else SQLite in --data)")
    p.add_argument("--lease", type=float, default=30.0, help="job lease in seconds")
    p.add_argument("--name", default=None, help="this worker's name in the jobs table")
    p.add_argument("--cluster", default=os.environ.get("PHYSCAN_CLUSTER"),
                   help="a Dask scheduler (tcp://HOST:8786) to spread each fit's pieces over")
    p.add_argument("--lifeline-fd", type=int, default=None,
                   help="stop (its job queued again) when this pipe reaches end of file: its parent exited")
    p.add_argument("--nice", type=int, default=10,
                   help="niceness added to this worker and its job processes (0: none), so the fits "
                        "yield the cores to serve's API: status p95 452 -> 286 ms with 2 busy workers "
                        "at load 17 (benchmarks/foundry/latency.py)")
    args = p.parse_args(argv)
    if args.nice > 0:
        os.nice(args.nice)
    run_worker(args.data, args.database, lease_s=args.lease, name=args.name, cluster=args.cluster,
               lifeline_fd=args.lifeline_fd)


def run_worker(data_dir, database_url: str | None = None, *, lease_s: float = 30.0, name: str | None = None,
               cluster: str | None = None, lifeline_fd: int | None = None) -> None:
    """Run one worker of the foundry in ``data_dir`` until SIGTERM/SIGINT (after the job in
    hand) or, with ``lifeline_fd``, until that pipe closes (at once; the job queued again)."""
    worker = Worker(FoundryConfig.from_dir(data_dir, database_url, lease_s=lease_s), name=name, cluster=cluster)
    signal.signal(signal.SIGTERM, worker.stop)
    signal.signal(signal.SIGINT, worker.stop)
    if lifeline_fd is not None:
        worker.watch_lifeline(lifeline_fd)
    worker.run_forever()


if __name__ == "__main__":
    main()
