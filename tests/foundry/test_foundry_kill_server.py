"""SIGKILL the whole ``physcan foundry serve`` mid-fit, and (PostgreSQL) terminate the worker's
database connections mid-fit: every job completes after recovery with exactly one model,
bit-identical to a local fit, and no half-written file.

- server killed (SQLite): its worker sees its lifeline pipe close, stops the job process,
  queues the job again and exits (no orphan keeps claiming); a restarted ``serve`` runs it;
- database connection killed (``pg_terminate_backend`` of every backend of the worker, over
  and over while it fits): the worker reconnects (``Worker._retrying``) and finishes.
"""
from __future__ import annotations

import hashlib
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from sqlalchemy import func, select

from conftest import free_port
from foundry_helpers import add_user
from physcan.foundry.blobs import BlobStore
from physcan.foundry.db import Job, Model, Upload, read_session, write_session
from physcan.foundry.queue import submit_job
from test_foundry_kill import _wait_for

ENDED = ("succeeded", "failed", "cancelled")


@pytest.fixture(scope="module")
def local_sound_sha(bundles, tmp_path_factory):
    """The sha256 of the sound template's model fitted here, as `physcan fit` writes it."""
    from physcan.bundle import bundle_hash, read_bundle
    from physcan.modelfile import write_model
    from physcan.modelfile.greens import PRODUCT_ENCODING
    from physcan.scan import fit_bundle
    model = fit_bundle(read_bundle(bundles["sound"]),
                       bundle_id={"name": "sound.zip", "sha256": bundle_hash(bundles["sound"])})
    path = write_model(model, tmp_path_factory.mktemp("local") / "local.glb", u_encoding=PRODUCT_ENCODING)
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _submit_sound_fit(cfg, engine, bundles) -> str:
    user, _ = add_user(engine, "alice")
    sha, size = BlobStore(cfg.blob_dir).put_file(bundles["sound"])
    with write_session(engine) as s:
        up = Upload(owner_id=user.id, kind="bundle", filename="sound.zip", sha256=sha, size=size, created_at=0.0)
        s.add(up)
        s.flush()
        return submit_job(s, user.id, "fit", {"texture": True, "max_modes": 100}, upload_id=up.id,
                          max_attempts=3).id


def _check_one_model(cfg, engine, job_id, expected_sha) -> None:
    with read_session(engine) as s:
        models = s.scalars(select(Model).where(Model.job_id == job_id)).all()
        assert s.scalar(select(func.count()).select_from(Model)) == 1
    [model] = models
    with BlobStore(cfg.blob_dir).open_verified(model.sha256) as f:
        assert hashlib.sha256(f.read()).hexdigest() == expected_sha
    assert not list((cfg.blob_dir / "tmp").iterdir())    # no half-written blob
    assert not (cfg.work_dir / job_id).exists()


def _serve(cfg, log: Path) -> subprocess.Popen:
    env = {**os.environ, "PHYSCAN_FOUNDRY_DATABASE": cfg.database_url, "OPENBLAS_NUM_THREADS": "1"}
    with open(log, "ab") as out:
        return subprocess.Popen([sys.executable, "-m", "physcan.cli", "foundry", "serve", "--data", str(cfg.data_dir),
                                 "--port", str(free_port()), "--workers", "1", "--lease", "2"],
                                env=env, stdout=out, stderr=subprocess.STDOUT)


def _gone(pid: int) -> bool:
    """Whether process ``pid`` has exited (a zombie not yet reaped counts as exited)."""
    try:
        return Path(f"/proc/{pid}/status").read_text().split("State:")[1].split()[0] in ("Z", "X")
    except (FileNotFoundError, IndexError):
        return True


def test_sigkill_server_mid_fit(tmp_path, bundles, local_sound_sha):
    """On SQLite, the embedded default, where ``serve`` owns the workers (two ``serve`` starts
    cost ~15 CPU s: PostgreSQL's path through the same queue calls is the test below and
    tests/foundry/test_foundry_queue.py)."""
    from physcan.foundry.server import open_foundry
    cfg, engine = open_foundry(tmp_path / "data", lease_s=2.0)
    job_id = _submit_sound_fit(cfg, engine, bundles)
    log = tmp_path / "serve.log"
    first = _serve(cfg, log)
    second = None
    try:
        mid = _wait_for(engine, job_id, lambda j: j.state == "running" and "band" in j.stage, 300)
        worker_pid = int(mid.worker.rsplit(":", 1)[1])
        first.send_signal(signal.SIGKILL)                 # the whole server, mid-fit
        first.wait()
        deadline = time.monotonic() + 15
        while not _gone(worker_pid):                      # its worker does not outlive it
            assert time.monotonic() < deadline, f"worker {worker_pid} outlived its killed server\n{log.read_text()}"
            time.sleep(0.05)
        with read_session(engine) as s:
            left = s.get(Job, job_id)
        assert left.state == "queued" and left.attempts == 1, (left.state, left.stage)   # queued again at once
        second = _serve(cfg, log)
        done = _wait_for(engine, job_id, lambda j: j.state in ENDED, 300)
        assert done.state == "succeeded", (done.error, log.read_text())
        assert done.attempts == 2 and done.worker != mid.worker
        _check_one_model(cfg, engine, job_id, local_sound_sha)
    finally:
        for p in (first, second):
            if p is not None and p.poll() is None:
                p.terminate()
                try:
                    p.wait(30)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        engine.dispose()


def test_terminate_worker_db_connection_mid_fit(tmp_path, postgres, bundles, workers, local_sound_sha):
    import psycopg

    from physcan.foundry.server import open_foundry
    url = postgres.new_database()
    db = url.split("/")[3].split("?")[0]
    # The test's own connections are named, so only the worker's are terminated.
    cfg, engine = open_foundry(tmp_path / "data", url + "&application_name=physcan-test", lease_s=2.0)
    job_id = _submit_sound_fit(cfg, engine, bundles)
    workers.start(cfg.__class__.from_dir(cfg.data_dir, url, lease_s=2.0), "worker-a")
    killed, deadline = 0, time.monotonic() + 120
    with psycopg.connect(host=postgres.root, port=postgres.PORT, user="postgres", dbname="postgres",
                         autocommit=True) as admin:
        _wait_for(engine, job_id, lambda j: j.state == "running", 60)
        while True:
            with read_session(engine) as s:
                job = s.get(Job, job_id)
            if job.state in ENDED:
                break
            assert time.monotonic() < deadline, f"job still {job.state} ({job.stage})"
            killed += admin.execute(
                "SELECT count(*) FILTER (WHERE pg_terminate_backend(pid)) FROM pg_stat_activity "
                "WHERE datname = %s AND application_name <> 'physcan-test' AND pid <> pg_backend_pid()",
                (db,)).fetchone()[0]
            time.sleep(0.1)
    assert killed >= 2, f"only {killed} of the worker's connections were terminated mid-fit"
    assert job.state == "succeeded", job.error
    assert job.attempts <= 2                      # 2 only if a claim's answer itself was cut off
    _check_one_model(cfg, engine, job_id, local_sound_sha)
    engine.dispose()
