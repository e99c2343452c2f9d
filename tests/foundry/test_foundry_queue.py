"""The job queue on SQLite and PostgreSQL: claims are exclusive under concurrency, a lapsed
lease re-queues the job, a stale worker is fenced off, one model per job, retries end."""
from __future__ import annotations

import threading
import time

from sqlalchemy import func, select

from foundry_helpers import add_user
from physcan.foundry.db import Job, Model, read_session, write_session
from physcan.foundry.queue import (claim_job, finish_succeeded, finish_unsuccessful, recover_expired,
                                   renew_lease, request_cancel, submit_job)


def _submit(engine, owner, n=1, max_attempts=3):
    with write_session(engine) as s:
        return [submit_job(s, owner, "virtual", {"object": "pot"}, upload_id=None, max_attempts=max_attempts).id
                for _ in range(n)]


def _job(engine, job_id) -> Job:
    with read_session(engine) as s:
        return s.get(Job, job_id)


def test_concurrent_claims_are_exclusive(foundry):
    cfg, engine = foundry
    user, _ = add_user(engine, "alice")
    ids = _submit(engine, user.id, 40)
    claimed: list[list[str]] = [[] for _ in range(4)]

    def claimer(k):
        while (c := claim_job(engine, f"w{k}", cfg.lease_s)) is not None:
            claimed[k].append(c[0])
    threads = [threading.Thread(target=claimer, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    every = [j for part in claimed for j in part]
    assert sorted(every) == sorted(ids)                  # each job claimed exactly once
    assert sum(1 for part in claimed if part) >= 2       # by more than one claimer
    with read_session(engine) as s:
        assert set(s.scalars(select(Job.attempts))) == {1}


def test_lapsed_lease_requeues_and_fences_the_old_worker(foundry):
    cfg, engine = foundry
    user, _ = add_user(engine, "alice")
    [job_id] = _submit(engine, user.id)
    _, old = claim_job(engine, "dead", cfg.lease_s)
    assert renew_lease(engine, job_id, old, cfg.lease_s, 0.4, "sound: fit")[0]
    assert recover_expired(engine) == 0                  # lease still held
    assert recover_expired(engine, at=time.time() + cfg.lease_s + 1) == 1
    assert _job(engine, job_id).state == "queued" and "lease expired" in _job(engine, job_id).stage
    _, new = claim_job(engine, "alive", cfg.lease_s)
    assert _job(engine, job_id).attempts == 2 and _job(engine, job_id).worker == "alive"
    model = {"name": "pot", "sha256": "0" * 64, "size": 1, "summary": {}}
    assert renew_lease(engine, job_id, old, cfg.lease_s) == (False, False)    # fenced off
    assert finish_succeeded(engine, job_id, old, **model) is None
    assert finish_succeeded(engine, job_id, new, **model) is not None
    assert finish_succeeded(engine, job_id, new, **model) is None             # idempotent
    with read_session(engine) as s:
        assert s.scalar(select(func.count()).select_from(Model).where(Model.job_id == job_id)) == 1
    assert _job(engine, job_id).state == "succeeded"


def test_retries_end_and_cancel_reaches_the_worker(foundry):
    cfg, engine = foundry
    user, _ = add_user(engine, "alice")
    [crashing, lost, cancelled] = _submit(engine, user.id, 3, max_attempts=2)
    for attempt in (1, 2):                               # the job process crashed twice
        job_id, tok = claim_job(engine, "w", cfg.lease_s)
        assert job_id == crashing
        state = finish_unsuccessful(engine, job_id, tok, "the job process exited with code -9", retry=True)
        assert state == ("queued" if attempt == 1 else "failed")
    assert "exited" in _job(engine, crashing).error
    for _ in (1, 2):                                     # its worker lost twice
        assert claim_job(engine, "w", cfg.lease_s)[0] == lost
        recover_expired(engine, at=time.time() + cfg.lease_s + 1)
    assert _job(engine, lost).state == "failed" and "lease" in _job(engine, lost).error
    job_id, tok = claim_job(engine, "w", cfg.lease_s)
    with write_session(engine) as s:
        request_cancel(s, s.get(Job, job_id))
    assert renew_lease(engine, job_id, tok, cfg.lease_s) == (True, True)
    assert finish_unsuccessful(engine, job_id, tok, "cancelled", retry=False, cancelled=True) == "cancelled"
    assert claim_job(engine, "w", cfg.lease_s) is None
