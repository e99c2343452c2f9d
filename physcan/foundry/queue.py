"""The durable job queue, on the foundry's own database (SQLite or PostgreSQL).

Why not a queue library: the issue suggests Procrastinate, which is PostgreSQL-only (its
queue is PL/pgSQL functions plus LISTEN/NOTIFY); the embedded default must be SQLite with
nothing to install, and two queue implementations would mean two sets of failure semantics
to get right and test. What is needed fits in a few statements on the ``jobs`` table the
API already reads (state, progress), so one implementation serves both databases:

- **claim**: one ``UPDATE jobs SET state='running', … WHERE id = (SELECT id … WHERE
  state='queued' ORDER BY created_at LIMIT 1 FOR UPDATE SKIP LOCKED) AND state='queued'
  RETURNING id``. On PostgreSQL the sub-select skips rows another worker is claiming (the
  same mechanism Procrastinate uses); on SQLite (where ``FOR UPDATE`` renders as nothing) the
  statement runs under ``BEGIN IMMEDIATE``, so claims are serialised and atomic;
- **lease + fencing**: a claim sets ``lease_until`` and a fresh ``lease_token``; the worker
  renews the lease (``renew_lease``, with the progress) every ``lease_s / 4``, and every later
  write of that run is conditional on the token, so a worker that lost its lease (paused,
  partitioned) can no longer finish the job;
- **recovery**: ``recover_expired`` (run by every worker before it claims) re-queues a
  running job whose lease lapsed — its worker was killed — or fails it after
  ``max_attempts`` runs, or cancels it if a cancel was asked for;
- **exactly one model**: ``finish_succeeded`` inserts the model row and marks the job
  succeeded in one transaction, fenced by the token; ``models.job_id`` is unique, so a
  second run can never add a second model; the model file is a content-addressed blob
  written by rename (``blobs``), so it is whole or absent.

All times are Unix seconds from the caller's clock (``time.time()``); machines sharing a
database need synchronised clocks (NTP) to within a small part of ``lease_s``.
"""
from __future__ import annotations

import json
import time
import uuid

from sqlalchemy import select, update

from ..errors import PhyscanError
from .db import FINAL_STATES, JOB_KINDS, Job, Model, write_session
from .users import audit


def submit_job(session, owner_id: str, kind: str, options: dict, *, upload_id: str | None,
               max_attempts: int) -> Job:
    """Queue a job of ``kind`` (in ``session``'s transaction); the new Job."""
    if kind not in JOB_KINDS:
        raise PhyscanError(f"job kind {kind!r}; allowed: {', '.join(JOB_KINDS)}")
    job = Job(owner_id=owner_id, kind=kind, upload_id=upload_id, options=json.dumps(options, sort_keys=True),
              state="queued", attempts=0, max_attempts=max_attempts, cancel_requested=False,
              progress=0.0, stage="queued", created_at=time.time())
    session.add(job)
    session.flush()
    audit(session, owner_id, "job.submit", job.id, f"kind={kind}")
    return job


def recover_expired(engine, at: float | None = None) -> int:
    """Re-queue (or fail, or cancel) running jobs whose lease lapsed before ``at``; how many."""
    at = time.time() if at is None else at
    lapsed = (Job.state == "running") & (Job.lease_until < at)
    gone = {"worker": None, "lease_token": None, "lease_until": None}
    with write_session(engine) as s:
        n = s.execute(update(Job).where(lapsed, Job.cancel_requested.is_(True)).values(
            state="cancelled", finished_at=at, stage="cancelled (its worker was lost)", **gone)).rowcount
        n += s.execute(update(Job).where(lapsed, Job.attempts >= Job.max_attempts).values(
            state="failed", finished_at=at, error="its worker was lost on every attempt (lease expired)",
            stage="failed", **gone)).rowcount
        n += s.execute(update(Job).where(lapsed).values(
            state="queued", stage="queued again: its worker was lost (lease expired)", progress=0.0,
            **gone)).rowcount
    return n


def claim_job(engine, worker: str, lease_s: float) -> tuple[str, str] | None:
    """Claim the oldest queued job for ``worker``; ``(job_id, lease_token)`` or None."""
    token, at = uuid.uuid4().hex, time.time()
    oldest = (select(Job.id).where(Job.state == "queued").order_by(Job.created_at, Job.id).limit(1)
              .with_for_update(skip_locked=True).scalar_subquery())
    with write_session(engine) as s:
        job_id = s.scalar(update(Job).where(Job.id == oldest, Job.state == "queued").values(
            state="running", worker=worker, lease_token=token, lease_until=at + lease_s,
            attempts=Job.attempts + 1, started_at=at, stage="starting", progress=0.0)
            .returning(Job.id))
    return (job_id, token) if job_id else None


def _ours(job_id: str, token: str):
    return (Job.id == job_id) & (Job.lease_token == token) & (Job.state == "running")


def renew_lease(engine, job_id: str, token: str, lease_s: float, progress: float | None = None,
                stage: str | None = None) -> tuple[bool, bool]:
    """Extend the lease (and store the progress); ``(still_ours, cancel_requested)``."""
    values = {"lease_until": time.time() + lease_s}
    if progress is not None:
        values["progress"] = min(max(float(progress), 0.0), 1.0)
    if stage is not None:
        values["stage"] = stage[:500]
    with write_session(engine) as s:
        ours = s.execute(update(Job).where(_ours(job_id, token)).values(**values)).rowcount == 1
        cancel = bool(s.scalar(select(Job.cancel_requested).where(Job.id == job_id)))
    return ours, cancel


def finish_succeeded(engine, job_id: str, token: str, *, name: str, sha256: str, size: int,
                     summary: dict) -> str | None:
    """Record the model and mark the job succeeded, atomically; the model id, or None if the
    lease was lost (another run owns the job now; nothing is written)."""
    at = time.time()
    with write_session(engine) as s:
        job = s.scalar(select(Job).where(_ours(job_id, token)).with_for_update())
        if job is None:
            return None
        model = Model(owner_id=job.owner_id, job_id=job_id, name=name, sha256=sha256, size=size,
                      summary=json.dumps(summary, sort_keys=True, default=float), created_at=at)
        s.add(model)
        s.flush()
        job.state, job.finished_at, job.progress, job.stage = "succeeded", at, 1.0, "done"
        job.result = json.dumps({"model_id": model.id, "sha256": sha256, "size": size})
        job.lease_token = job.lease_until = None
        audit(s, job.owner_id, "model.create", model.id, f"job={job_id} sha256={sha256}")
        return model.id


def finish_unsuccessful(engine, job_id: str, token: str, error: str, *, retry: bool,
                        cancelled: bool = False) -> str | None:
    """End this run of the job: ``cancelled``, or queued again when ``retry`` and attempts
    remain, else failed with ``error``; the new state, or None if the lease was lost."""
    at = time.time()
    with write_session(engine) as s:
        job = s.scalar(select(Job).where(_ours(job_id, token)).with_for_update())
        if job is None:
            return None
        if cancelled or job.cancel_requested:
            job.state, job.stage, job.finished_at = "cancelled", "cancelled", at
        elif retry and job.attempts < job.max_attempts:
            job.state, job.stage, job.progress = "queued", f"queued again after: {error}"[:500], 0.0
        else:
            job.state, job.stage, job.error, job.finished_at = "failed", "failed", error, at
        job.worker = job.lease_token = job.lease_until = None
        return job.state


def request_cancel(session, job: Job) -> None:
    """Cancel ``job`` (in ``session``'s transaction): at once if queued; a running job is
    stopped by its worker at the next heartbeat; a finished job is left as it is."""
    if job.state in FINAL_STATES:
        return
    if job.state == "queued":
        job.state, job.stage, job.finished_at = "cancelled", "cancelled", time.time()
    job.cancel_requested = True
    audit(session, job.owner_id, "job.cancel", job.id)
