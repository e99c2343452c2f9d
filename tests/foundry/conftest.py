"""Fixtures of the foundry tests: a foundry on SQLite and on a real PostgreSQL server
(``pg_server``; skipped, saying why, only when PostgreSQL's binaries are absent and
PHYSCAN_REQUIRE_POSTGRES is unset — ``make test`` sets it), template bundles, a live HTTP
server on 127.0.0.1, and worker processes forked from this (warm) test process."""
from __future__ import annotations

import multiprocessing
import os
import socket
import sys
import threading
import time
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from pg_server import PostgresServer, postgres_bin  # noqa: E402


@pytest.fixture(scope="session")
def postgres():
    bindir = postgres_bin()
    if bindir is None:
        why = "PostgreSQL server binaries not found under /usr/lib/postgresql/*/bin (make postgresql installs them)"
        if os.environ.get("PHYSCAN_REQUIRE_POSTGRES"):
            pytest.fail(why + "; PHYSCAN_REQUIRE_POSTGRES is set")
        pytest.skip(why)
    server = PostgresServer(bindir).start()
    yield server
    server.stop()


def _open(tmp_path, url, **limits):
    from physcan.foundry.server import open_foundry
    return open_foundry(tmp_path / "data", url, **limits)


@pytest.fixture(params=["sqlite", "postgresql"])
def database_url(request):
    """None (SQLite in the data directory) or a fresh PostgreSQL database."""
    if request.param == "sqlite":
        return None
    return request.getfixturevalue("postgres").new_database()


@pytest.fixture
def foundry(tmp_path, database_url):
    """``(cfg, engine)`` of a new, migrated foundry (2 s leases, small limits)."""
    cfg, engine = _open(tmp_path, database_url, lease_s=2.0, max_upload_bytes=2_000_000,
                        default_quota_bytes=3_000_000)
    yield cfg, engine
    engine.dispose()


class TemplateBundles(dict):
    """``bundles["geometry"]``: a template bundle zip (physcan.bundle.template), written on
    first use: the fastest real fits (geometry ~10 ms, sound ~2 s warm)."""

    def __init__(self, root):
        super().__init__()
        self.root = root

    def __missing__(self, modality):
        from physcan.bundle.template import write_template
        self[modality] = write_template(modality, self.root / f"{modality}.zip")
        return self[modality]


@pytest.fixture(scope="session")
def bundles(tmp_path_factory):
    return TemplateBundles(tmp_path_factory.mktemp("bundles"))


@pytest.fixture(scope="session")
def warm():
    """The fitting code imported here once, so forked worker processes start warm."""
    from physcan.foundry.worker import preload
    preload()


def _worker_main(cfg, name):
    from physcan.foundry.worker import Worker
    Worker(cfg, name=name, poll_s=0.05).run_forever()


class WorkerProcesses:
    """Real worker processes (forked, so they start with the fitting code imported)."""

    def __init__(self):
        self.procs = []

    def start(self, cfg, name: str):
        p = multiprocessing.get_context("fork").Process(target=_worker_main, args=(cfg, name))
        p.start()
        self.procs.append(p)
        return p

    def stop_all(self):
        for p in self.procs:
            if p.is_alive():
                p.kill()
            p.join()


@pytest.fixture
def workers(warm):
    w = WorkerProcesses()
    yield w
    w.stop_all()


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def live_server(foundry):
    """The foundry's app served by uvicorn on 127.0.0.1 in a thread; its base URL."""
    import uvicorn

    from physcan.foundry.api import create_app
    cfg, engine = foundry
    port = free_port()
    server = uvicorn.Server(uvicorn.Config(create_app(cfg, engine), host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=server.run, daemon=True)
    thread.start()
    deadline = time.monotonic() + 20
    while not server.started:
        assert time.monotonic() < deadline, "uvicorn did not start"
        time.sleep(0.02)
    yield f"http://127.0.0.1:{port}"
    server.should_exit = True
    thread.join(10)

