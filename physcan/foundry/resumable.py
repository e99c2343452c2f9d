"""Resumable uploads (the idea of the tus protocol, reduced to three calls), for bundles of
hundreds of MB over connections that break:

- ``POST /api/uploads/resumable?kind=&filename=&size=N`` opens an upload of ``N`` bytes
  (checked against the upload limit and the quota up front); ``{id, size, received: 0}``;
- ``PATCH /api/uploads/resumable/{id}`` with ``Upload-Offset: K`` appends the body at byte
  ``K``, which must be what the server holds (else 409 with the server's ``received``, so a
  client that lost an answer re-reads and goes on); each chunk is fsynced before
  ``received`` is advanced, so what the server reports is on disk;
- ``GET /api/uploads/resumable/{id}``: ``{received, size}`` — where to resume.

The chunk that completes the upload answers with the finished upload as well (the same
checks as a one-shot upload). Part files are ``DIR/blobs/sessions/ID``; the database row
survives a server restart, so an upload resumes across one too.
"""
from __future__ import annotations

import os
import time

from fastapi import APIRouter, Depends, HTTPException, Query, Request
from fastapi.concurrency import run_in_threadpool
from sqlalchemy import select

from .api import current_user, not_found
from .db import UPLOAD_KINDS, UploadSession, User, read_session, write_session
from .routes import record_upload
from .users import audit, used_bytes

router = APIRouter()


def _part(state, session_id: str):
    folder = state.store.root / "sessions"
    folder.mkdir(exist_ok=True)
    return folder / session_id


def _owned(s, session_id: str, user: User, lock: bool = False) -> UploadSession:
    query = select(UploadSession).where(UploadSession.id == session_id, UploadSession.owner_id == user.id)
    row = s.scalar(query.with_for_update() if lock else query)
    if row is None:
        raise not_found("upload session", session_id)
    return row


@router.post("/uploads/resumable", status_code=201)
def open_upload(request: Request, kind: str = Query(...), filename: str = Query(..., max_length=255),
                size: int = Query(..., ge=1), user: User = Depends(current_user)) -> dict:
    """Open a resumable upload of ``size`` bytes."""
    state = request.app.state
    if kind not in UPLOAD_KINDS:
        raise HTTPException(400, f"kind={kind!r}; allowed: {', '.join(UPLOAD_KINDS)}")
    if size > state.cfg.max_upload_bytes:
        raise HTTPException(413, f"upload of {size} bytes; allowed: ≤ {state.cfg.max_upload_bytes} bytes")
    with write_session(state.engine) as s:
        used = used_bytes(s, user.id)
        if used + size > user.quota_bytes:
            raise HTTPException(413, f"upload of {size} bytes exceeds your quota: {used} of {user.quota_bytes} "
                                     "bytes used; delete models or uploads, or ask an admin")
        row = UploadSession(owner_id=user.id, kind=kind, filename=filename, size=size, received=0,
                            created_at=time.time())
        s.add(row)
        s.flush()
        audit(s, user.id, "upload.open", row.id, f"kind={kind} size={size}")
    _part(state, row.id).write_bytes(b"")
    return {"id": row.id, "size": size, "received": 0}


@router.get("/uploads/resumable/{session_id}")
def upload_offset(session_id: str, request: Request, user: User = Depends(current_user)) -> dict:
    """How many bytes of the upload the server holds."""
    with read_session(request.app.state.engine) as s:
        row = _owned(s, session_id, user)
    return {"id": row.id, "size": row.size, "received": row.received}


def _append(path, offset: int, data: bytes) -> None:
    with open(path, "r+b") as f:
        f.truncate(offset)                # drop any tail of a chunk whose answer was lost
        f.seek(offset)
        f.write(data)
        f.flush()
        os.fsync(f.fileno())


@router.patch("/uploads/resumable/{session_id}")
async def append_chunk(session_id: str, request: Request, user: User = Depends(current_user)) -> dict:
    """Append the body at ``Upload-Offset``; the last chunk finishes the upload."""
    state = request.app.state
    with read_session(state.engine) as s:
        row = _owned(s, session_id, user)      # first: another user's id is a 404, whatever else
    try:
        offset = int(request.headers.get("upload-offset", ""))
    except ValueError:
        raise HTTPException(400, "header Upload-Offset: an integer byte offset is required") from None
    if offset != row.received:
        raise HTTPException(409, f"Upload-Offset {offset}; the server holds {row.received} bytes: resume there")
    data = await request.body()
    if offset + len(data) > row.size:
        raise HTTPException(413, f"chunk ends at byte {offset + len(data)}, past the declared size {row.size}")
    part = _part(state, session_id)
    await run_in_threadpool(_append, part, offset, data)
    with write_session(state.engine) as s:
        current = _owned(s, session_id, user, lock=True)
        if current.received != offset:     # another request appended meanwhile
            raise HTTPException(409, f"the server now holds {current.received} bytes: resume there")
        current.received = offset + len(data)
        received, done = current.received, current.received == current.size
        if done:
            s.delete(current)
    answer = {"id": session_id, "size": row.size, "received": received}
    if done:
        sha256, size = await run_in_threadpool(state.store.adopt, part)
        answer["upload"] = (await run_in_threadpool(record_upload, state, user, row.kind, row.filename,
                                                    sha256, size)).model_dump()
    return answer
