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

import hashlib
import os
import time

from fastapi import APIRouter, Depends, HTTPException, Query, Request
from fastapi.concurrency import run_in_threadpool
from sqlalchemy import select

from .api import current_user, not_found
from .db import UPLOAD_KINDS, UploadSession, User, read_session, write_session
from .blobs import CHUNK
from .routes import batches, record_upload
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


def open_session(state, user: User, kind: str, filename: str, size: int) -> UploadSession:
    """A new resumable upload of ``size`` bytes (400 for a bad kind, 413 past the upload
    limit or the quota, which counts the declared size of the user's open uploads too)."""
    if kind not in UPLOAD_KINDS:
        raise HTTPException(400, f"kind={kind!r}; allowed: {', '.join(UPLOAD_KINDS)}")
    if size > state.cfg.max_upload_bytes:
        raise HTTPException(413, f"upload of {size} bytes; allowed: ≤ {state.cfg.max_upload_bytes} bytes")
    with write_session(state.engine) as s:
        used = used_bytes(s, user.id)
        if used + size > user.quota_bytes:
            raise HTTPException(413, f"upload of {size} bytes exceeds your quota: {used} of {user.quota_bytes} "
                                     "bytes used (open uploads included); delete models or uploads, or ask an admin")
        at = time.time()
        row = UploadSession(owner_id=user.id, kind=kind, filename=filename, size=size, received=0,
                            created_at=at, updated_at=at)
        s.add(row)
        s.flush()
        audit(s, user.id, "upload.open", row.id, f"kind={kind} size={size}")
    _part(state, row.id).write_bytes(b"")
    return row


@router.post("/uploads/resumable", status_code=201)
def open_upload(request: Request, kind: str = Query(...), filename: str = Query(..., max_length=255),
                size: int = Query(..., ge=1), user: User = Depends(current_user)) -> dict:
    """Open a resumable upload of ``size`` bytes (it counts against the quota until it is
    finished or expires)."""
    row = open_session(request.app.state, user, kind, filename, size)
    return {"id": row.id, "size": size, "received": 0}


@router.get("/uploads/resumable/{session_id}")
def upload_offset(session_id: str, request: Request, user: User = Depends(current_user)) -> dict:
    """How many bytes of the upload the server holds."""
    with read_session(request.app.state.engine) as s:
        row = _owned(s, session_id, user)
    return {"id": row.id, "size": row.size, "received": row.received}


class _Hashers:
    """The sha256 of each upload in progress up to what the server holds, kept in memory so
    the finished file is not read again (it was: 300 MiB hashed after the last chunk). After
    a restart, or on another server process, the part file's prefix is hashed once."""

    def __init__(self):
        self._items: dict[str, tuple[int, object]] = {}
        self.busy: set[str] = set()

    def at(self, session_id: str, part, offset: int):
        held = self._items.get(session_id)
        if held is not None and held[0] == offset:
            return held[1].copy()
        digest = hashlib.sha256()
        with open(part, "rb") as f:
            left = offset
            while left > 0:
                piece = f.read(min(left, CHUNK))
                if not piece:
                    raise OSError(f"{part}: shorter than the {offset} bytes recorded")
                digest.update(piece)
                left -= len(piece)
        return digest

    def put(self, session_id: str, offset: int, digest) -> None:
        self._items[session_id] = (offset, digest)

    def drop(self, session_id: str) -> None:
        self._items.pop(session_id, None)


def _hashers(state) -> _Hashers:
    if not hasattr(state, "upload_hashers"):
        state.upload_hashers = _Hashers()
    return state.upload_hashers


def _write_batch(fd: int, at: int, batch: list, digest) -> int:
    for piece in batch:
        os.pwrite(fd, piece, at)
        digest.update(piece)
        at += len(piece)
    return at


async def receive_chunk(state, user: User, session_id: str, offset: int, stream) -> dict:
    """Append the bytes of ``stream`` to upload ``session_id`` at ``offset`` (which must be
    what the server holds: else 409); written to the part file as they arrive (in ~1 MiB
    batches, in the thread pool) and hashed on the way, fsynced before ``received`` is
    advanced. ``{id, size, received}``, and ``upload`` (the finished upload) after the last
    chunk. A connection cut mid-chunk leaves ``received`` where it was."""
    with read_session(state.engine) as s:
        row = _owned(s, session_id, user)      # first: another user's id is a 404, whatever else
    if offset != row.received:
        raise HTTPException(409, f"Upload-Offset {offset}; the server holds {row.received} bytes: resume there")
    hashers = _hashers(state)
    if session_id in hashers.busy:
        raise HTTPException(409, f"a chunk of upload {session_id} is being received; resume after it")
    hashers.busy.add(session_id)
    part = _part(state, session_id)
    try:
        digest = await run_in_threadpool(hashers.at, session_id, part, offset)
        fd = os.open(part, os.O_WRONLY)
        try:
            os.ftruncate(fd, offset)           # drop any tail of a chunk whose answer was lost
            end = offset
            async for batch in batches(stream):
                if end + sum(map(len, batch)) > row.size:
                    raise HTTPException(413, f"chunk ends past the declared size {row.size} bytes")
                end = await run_in_threadpool(_write_batch, fd, end, batch, digest)
            await run_in_threadpool(os.fdatasync, fd)
        finally:
            os.close(fd)
    finally:
        hashers.busy.discard(session_id)
    with write_session(state.engine) as s:
        current = _owned(s, session_id, user, lock=True)
        if current.received != offset:     # another request appended meanwhile
            raise HTTPException(409, f"the server now holds {current.received} bytes: resume there")
        current.received, current.updated_at = end, time.time()
        done = end == current.size
        if done:
            s.delete(current)
    answer = {"id": session_id, "size": row.size, "received": end}
    if not done:
        hashers.put(session_id, end, digest)
        return answer
    hashers.drop(session_id)
    sha256, size = await run_in_threadpool(state.store.adopt, part, digest.hexdigest(), end)
    answer["upload"] = (await run_in_threadpool(record_upload, state, user, row.kind, row.filename,
                                                sha256, size)).model_dump()
    return answer


def upload_offset_header(request: Request) -> int:
    try:
        offset = int(request.headers.get("upload-offset", ""))
    except ValueError:
        raise HTTPException(400, "header Upload-Offset: an integer byte offset is required") from None
    if offset < 0:
        raise HTTPException(400, f"header Upload-Offset: {offset}; allowed: ≥ 0")
    return offset


@router.patch("/uploads/resumable/{session_id}")
async def append_chunk(session_id: str, request: Request, user: User = Depends(current_user)) -> dict:
    """Append the body at ``Upload-Offset``; the last chunk finishes the upload."""
    with read_session(request.app.state.engine) as s:
        _owned(s, session_id, user)            # another user's id: 404 before any header check
    return await receive_chunk(request.app.state, user, session_id, upload_offset_header(request),
                               request.stream())
