"""``physcan foundry serve``: migrate the database, start the workers, serve HTTP.

``serve`` runs the Alembic migrations (``migrate``), removes blob-store temporary files left
by a killed server, starts ``workers`` worker processes (``python -m physcan.foundry.worker``,
each a process of its own, so a crashed or killed worker never takes the server down) and a
supervisor thread that restarts a worker that exited, then serves the API and the pages with
uvicorn until interrupted. Every worker holds the read end of one *lifeline* pipe whose only
write end is in ``serve``: when ``serve`` ends — stopped, or killed with SIGKILL, when no code of
it runs — the kernel closes that end, each worker sees end of file, stops its job process,
queues its job again and exits (``worker.Worker.watch_lifeline``), so no orphaned worker
keeps claiming jobs beside a restarted ``serve``'s (a ``PR_SET_PDEATHSIG`` would do this on
Linux only, and fires when the spawning *thread* ends, which the supervisor's respawns do).
"""
from __future__ import annotations

import os
import subprocess
import sys
import threading
from pathlib import Path

from .blobs import BlobStore
from .config import FoundryConfig
from .db import make_engine
from .migrate import upgrade_database


def open_foundry(data_dir, database_url: str | None = None, **limits):
    """``(cfg, engine)`` of the foundry in ``data_dir``, its database migrated to the newest
    schema (what ``serve`` and ``user add`` start with)."""
    cfg = FoundryConfig.from_dir(data_dir, database_url, **limits)
    engine = make_engine(cfg.database_url)
    upgrade_database(engine)
    return cfg, engine


class WorkerPool:
    """``n`` worker processes for ``cfg``, restarted when one exits, until ``stop()``."""

    def __init__(self, cfg: FoundryConfig, n: int, log=None, cluster: str | None = None):
        self.cfg, self.n, self.log, self.cluster = cfg, n, log, cluster
        self.procs: list[subprocess.Popen] = []
        self._lifeline_r, self._lifeline_w = os.pipe()     # both not inherited, but by pass_fds
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._supervise, name="foundry-workers", daemon=True)

    def _spawn(self, i: int) -> subprocess.Popen:
        cmd = [sys.executable, "-m", "physcan.foundry.worker", "--data", str(self.cfg.data_dir),
               "--lease", str(self.cfg.lease_s), "--lifeline-fd", str(self._lifeline_r)]
        if self.cluster:
            cmd += ["--cluster", self.cluster]
        # The URL (it may hold a password) goes in the environment, not on the command line.
        env = {**os.environ, "PHYSCAN_FOUNDRY_DATABASE": self.cfg.database_url,
               "OPENBLAS_NUM_THREADS": os.environ.get("OPENBLAS_NUM_THREADS", "1")}
        return subprocess.Popen(cmd, env=env, stdout=self.log, stderr=self.log, pass_fds=(self._lifeline_r,))

    def start(self) -> "WorkerPool":
        self.procs = [self._spawn(i) for i in range(self.n)]
        self._thread.start()
        return self

    def _supervise(self) -> None:
        while not self._stop.wait(1.0):
            for i, p in enumerate(self.procs):
                if p.poll() is not None and not self._stop.is_set():
                    self.procs[i] = self._spawn(i)

    def stop(self, grace_s: float = 10.0) -> None:
        """Stop the workers: the lifeline closed, each queues its job again and exits (SIGKILL
        after ``grace_s``)."""
        self._stop.set()
        self._thread.join(5)
        os.close(self._lifeline_w)
        for p in self.procs:
            try:
                p.wait(grace_s)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def serve(data_dir, *, port: int = 8600, host: str = "127.0.0.1", database_url: str | None = None,
          workers: int = 2, cluster: str | None = None, **limits) -> None:
    """Run the foundry in ``data_dir`` until interrupted (``physcan foundry serve``); with
    ``cluster`` (a Dask scheduler's address) the workers spread each fit over it.

    Raises
    ------
    PhyscanError
        For a bad database URL or limit (``FoundryConfig.from_dir``).
    OSError
        If ``data_dir`` cannot be written or the port is taken.
    """
    import uvicorn

    from .api import create_app
    cfg, engine = open_foundry(data_dir, database_url, **limits)
    BlobStore(cfg.blob_dir).clean_temporary(older_than_s=cfg.gc_grace_s)   # others' live uploads stay
    pool = WorkerPool(cfg, workers, cluster=cluster).start() if workers > 0 else None
    print(f"physcan foundry: http://{host}:{port}/  data {Path(cfg.data_dir)}  database "
          f"{cfg.database_url.split('@')[-1]}  workers {workers}", flush=True)
    try:
        uvicorn.run(create_app(cfg, engine), host=host, port=port, log_level="warning", timeout_keep_alive=30)
    finally:
        if pool:
            pool.stop()
