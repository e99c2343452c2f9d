"""Spreading the work inside one fit over a Dask distributed cluster.

Why Dask distributed, not Ray (measured: ``benchmarks/foundry/engines.py``, docs/foundry.md):
it is pure Python wheels of ~40 MB against Ray's ~240 MB, a local scheduler and two workers
start in about half Ray's time, its licence is BSD-3-Clause (Ray: Apache-2.0, both fine),
it writes nothing outside its temporary directory (Ray writes ``~/.ray``), and a cluster is
two commands (``dask scheduler``, ``dask worker ADDRESS``) on any machine with physcan
installed. Ray's per-task overhead is lower (shared-memory object store), which matters for
millions of tiny tasks, not for the foundry's tens of pieces of 0.1-10 s each. The job queue
stays the foundry's database (``queue``): the cluster only runs the pieces of a fit.

``connect(address)`` opens a client to a running scheduler, checks that every worker runs
the same physcan code, numpy and BLAS thread count as this process (otherwise a result could
differ in its last bits from a local fit: a PhyscanError names the worker and what differs),
and within it ``physcan.parallel.ordered_map`` runs on the cluster (``DaskExecutor``).
``LocalProcessCluster`` starts a scheduler and N workers as processes on this machine (the
tests and the benchmark use it).
"""
from __future__ import annotations

import hashlib
import os
import subprocess
import sys
import tempfile
import time
import uuid
from contextlib import contextmanager
from pathlib import Path
from typing import Callable, Iterator

from ..errors import PhyscanError
from ..parallel import using

def environment() -> dict:
    """What must match between a fit's processes for bit-identical results: physcan's code
    (sha256 of its Python and C sources), numpy's and scipy's versions and the BLAS thread
    count (``threadpoolctl``: the most of any loaded BLAS)."""
    import numpy
    import scipy
    import scipy.linalg  # noqa: F401  (loads scipy's BLAS, so its threads are counted)
    from threadpoolctl import threadpool_info
    root = Path(__file__).resolve().parents[1]
    h = hashlib.sha256()
    for p in sorted(list(root.rglob("*.py")) + list(root.rglob("*.c"))):
        h.update(p.relative_to(root).as_posix().encode() + b"\0" + p.read_bytes())
    # Thread counts, not the list of BLAS libraries: which are loaded depends on what ran before.
    threads = max((i["num_threads"] for i in threadpool_info() if i.get("user_api") == "blas"), default=1)
    return {"physcan_code": h.hexdigest()[:16], "numpy": numpy.__version__, "scipy": scipy.__version__,
            "blas_threads": threads}


class DaskExecutor:
    """``physcan.parallel`` executor on a ``distributed.Client``: one task per item, results
    in input order; the shared arguments sent to each worker once; a single item runs here."""

    def __init__(self, client):
        self.client = client

    def map(self, fn: Callable, items: list, shared: dict) -> Iterator:
        if len(items) <= 1:                  # nothing to spread: no round trip
            return iter([fn(item, **shared) for item in items])
        return self._gather(fn, items, shared)

    def _gather(self, fn, items, shared):
        # The shared arguments travel as ONE scattered object, on every worker (broadcast: no
        # worker is preferred for holding it), under a random key: a dict or string passed
        # into a task graph as it is may be read by Dask as a reference to another key.
        [sent] = self.client.scatter([shared], hash=False, broadcast=True)
        run = uuid.uuid4().hex[:12]
        futures = self.client.map(_call, items, fn=fn, shared=sent, pure=False,
                                  key=[f"{fn.__name__}-{run}-{i}" for i in range(len(items))])
        try:
            for f in futures:
                yield f.result()
        finally:
            self.client.cancel(futures + [sent])


def _call(item, *, fn, shared):
    return fn(item, **shared)


def check_workers(client) -> int:
    """The number of workers, after checking each runs this process's ``environment()``.

    Raises
    ------
    PhyscanError
        If the cluster has no worker, or a worker's physcan code, numpy version or BLAS thread
        count differs from this process's (naming the worker and the field).
    """
    for attempt in range(3):   # the sources are hashed as they are now: a file saved in between differs once
        mine = environment()
        theirs = client.run(environment)
        if all(env == mine for env in theirs.values()):
            break
        time.sleep(0.5)
    if not theirs:
        raise PhyscanError(f"the Dask cluster at {client.scheduler.address} has no worker")
    for worker, env in sorted(theirs.items()):
        for key, value in mine.items():
            if env.get(key) != value:
                raise PhyscanError(f"Dask worker {worker}: {key} {env.get(key)!r}, this process {value!r}; "
                                   "every worker must run the same physcan, numpy and BLAS threads for "
                                   "results identical to a local fit")
    return len(theirs)


@contextmanager
def connect(address: str | None, timeout_s: float = 30.0):
    """Within the block, ``ordered_map`` runs on the Dask cluster at ``address``
    (``tcp://HOST:8786``); None or "" runs everything here. Yields the client (or None)."""
    if not address:
        yield None
        return
    from distributed import Client
    try:
        client = Client(address, timeout=timeout_s, set_as_default=False)
    except OSError as err:
        raise PhyscanError(f"--cluster {address!r}: no Dask scheduler answered ({err})") from err
    try:
        check_workers(client)
        with using(DaskExecutor(client)):
            yield client
    finally:
        client.close()


class LocalProcessCluster:
    """A Dask scheduler and ``n_workers`` workers (one thread each) as processes of this
    machine, started by ``dask scheduler`` / ``dask worker`` as a user would; ``address``
    once started. Use as a context manager; ``close()`` stops them all."""

    def __init__(self, n_workers: int = 2, env: dict | None = None):
        self.n_workers = n_workers
        self.env = {**os.environ, "OPENBLAS_NUM_THREADS": os.environ.get("OPENBLAS_NUM_THREADS", "1"),
                    "OMP_NUM_THREADS": os.environ.get("OMP_NUM_THREADS", "1"), **(env or {})}
        self.dir = tempfile.mkdtemp(prefix="physcan-dask-")
        self.procs: list[subprocess.Popen] = []
        self.address = None

    def _dask(self, *args) -> subprocess.Popen:
        log = open(Path(self.dir) / f"process{len(self.procs)}.log", "wb")
        cmd = [sys.executable, "-m", "distributed.cli.dask_" + args[0], *args[1:]]
        p = subprocess.Popen(cmd, env=self.env, stdout=log, stderr=subprocess.STDOUT, cwd=self.dir)
        self.procs.append(p)
        return p

    def start(self, timeout_s: float = 120.0) -> "LocalProcessCluster":
        from distributed import Client
        sched_file = Path(self.dir) / "scheduler.json"
        self._dask("scheduler", "--host", "127.0.0.1", "--port", "0", "--dashboard-address", ":0",
                   "--no-show", "--scheduler-file", str(sched_file))
        for _ in range(self.n_workers):
            # --no-nanny: the worker is this process itself (no supervising process per worker)
            self._dask("worker", "--scheduler-file", str(sched_file), "--nthreads", "1", "--no-nanny",
                       "--no-dashboard", "--host", "127.0.0.1", "--local-directory", self.dir)
        deadline = time.monotonic() + timeout_s
        while not sched_file.exists():
            self._check_alive(deadline)
            time.sleep(0.05)
        with Client(scheduler_file=str(sched_file), timeout=timeout_s, set_as_default=False) as client:
            self.address = client.scheduler.address
            client.wait_for_workers(self.n_workers, timeout=max(1.0, deadline - time.monotonic()))
        return self

    def _check_alive(self, deadline: float) -> None:
        dead = [p for p in self.procs if p.poll() is not None]
        if dead or time.monotonic() > deadline:
            logs = "\n".join(p.read_text()[-2000:] for p in sorted(Path(self.dir).glob("*.log")))
            self.close()
            raise PhyscanError(f"the local Dask cluster did not start:\n{logs}")

    def close(self) -> None:
        for p in reversed(self.procs):      # workers first, then the scheduler
            if p.poll() is None:
                p.terminate()
        for p in self.procs:
            try:
                p.wait(15)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        self.procs = []
        import shutil
        shutil.rmtree(self.dir, ignore_errors=True)

    def __enter__(self) -> "LocalProcessCluster":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.close()
