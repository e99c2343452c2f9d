"""SIGKILL a worker mid-fit: after its lease lapses another worker runs the job again, and
there is exactly one model, bit-identical to a local fit, and no half-written file."""
from __future__ import annotations

import hashlib
import os
import signal
import time

from sqlalchemy import func, select

from foundry_helpers import add_user
from physcan.foundry.blobs import BlobStore
from physcan.foundry.db import Job, Model, Upload, read_session, write_session
from physcan.foundry.queue import submit_job


def _wait_for(engine, job_id, done, timeout_s=90.0) -> Job:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        with read_session(engine) as s:
            job = s.get(Job, job_id)
        if done(job):
            return job
        time.sleep(0.05)
    raise AssertionError(f"job {job_id} still {job.state} ({job.stage}) after {timeout_s} s")


def test_sigkill_worker_mid_job(tmp_path, bundles, workers):
    from physcan.bundle import bundle_hash, read_bundle
    from physcan.modelfile import write_model
    from physcan.modelfile.greens import PRODUCT_ENCODING
    from physcan.scan import fit_bundle
    from physcan.foundry.server import open_foundry
    cfg, engine = open_foundry(tmp_path / "data", lease_s=2.0)
    user, _ = add_user(engine, "alice")
    store = BlobStore(cfg.blob_dir)
    sha, size = store.put_file(bundles["sound"])
    with write_session(engine) as s:
        up = Upload(owner_id=user.id, kind="bundle", filename="sound.zip", sha256=sha, size=size, created_at=0.0)
        s.add(up)
        s.flush()
        job_id = submit_job(s, user.id, "fit", {"texture": True, "max_modes": 100}, upload_id=up.id,
                            max_attempts=3).id
    a = workers.start(cfg, "worker-a")
    mid = _wait_for(engine, job_id, lambda j: j.state == "running" and "band" in j.stage)
    os.kill(a.pid, signal.SIGKILL)                       # mid-fit: the sound bands are being fitted
    a.join()
    assert mid.attempts == 1 and mid.worker == "worker-a" and mid.progress < 1.0
    workers.start(cfg, "worker-b")
    done = _wait_for(engine, job_id, lambda j: j.state in ("succeeded", "failed", "cancelled"))
    assert done.state == "succeeded", done.error
    assert done.attempts == 2 and done.worker == "worker-b"
    with read_session(engine) as s:
        models = s.scalars(select(Model).where(Model.job_id == job_id)).all()
        assert s.scalar(select(func.count()).select_from(Model)) == 1
    [model] = models
    with store.open_verified(model.sha256) as f:
        data = f.read()
    # The same bytes as fitting the bundle here (the fit is deterministic; no timings in a model).
    local = fit_bundle(read_bundle(bundles["sound"]), bundle_id={"name": "sound.zip", "sha256": bundle_hash(bundles["sound"])})
    expected = write_model(local, tmp_path / "local.glb", u_encoding=PRODUCT_ENCODING).read_bytes()
    assert hashlib.sha256(expected).hexdigest() == model.sha256 == hashlib.sha256(data).hexdigest()
    assert not list((cfg.blob_dir / "tmp").iterdir())    # no half-written blob
    assert not (cfg.work_dir / job_id).exists()          # the killed run's work directory is gone
