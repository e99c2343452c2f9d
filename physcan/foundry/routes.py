"""The JSON API under ``/api`` (every route needs a token: ``api.current_user``).

Uploads are the request body itself (``application/octet-stream``, any size up to the
limit, streamed to the blob store while hashed), so a client needs no multipart encoder.
A bundle must be a zip (a directory is zipped by the client); its member names and sizes
are checked before it is accepted (``physcan.bundle.source.BundleSource``: no ``..`` or
absolute names, no symbolic links, zip-bomb limits). A mesh must carry a mesh suffix.
"""
from __future__ import annotations

import time
from pathlib import Path
from typing import Any, Optional

from fastapi import APIRouter, Depends, HTTPException, Query, Request
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import FileResponse, Response, StreamingResponse
from pydantic import BaseModel, Field
from sqlalchemy import bindparam, select

# Imported with the app, not at the first upload (the mesh module brings trimesh and scipy:
# ~10 s on a loaded machine, which stalled the first upload's last request).
from ..bundle.source import BundleSource
from ..facility.objects.user_mesh import SUFFIXES
from .api import current_user, not_found
from .blobs import BlobError, SizeLimitExceeded
from .db import FINAL_STATES, UPLOAD_KINDS, Audit, Job, Model, Upload, User, loads, read_session, write_session
from .options import check_options
from .queue import request_cancel, submit_job
from .users import audit, revoke_token, used_bytes

router = APIRouter()


class UploadOut(BaseModel):
    id: str
    kind: str
    filename: str
    sha256: str
    size: int
    created_at: float


class JobIn(BaseModel):
    kind: str = Field(description="fit (an uploaded bundle), scan (an uploaded mesh) or virtual (a virtual scan order)")
    upload_id: Optional[str] = Field(None, description="the bundle or mesh upload, for fit and scan")
    options: dict[str, Any] = Field(default_factory=dict, description="the kind's options (docs/foundry.md)")


class JobOut(BaseModel):
    id: str
    kind: str
    state: str
    upload_id: Optional[str]
    options: dict[str, Any]
    attempts: int
    max_attempts: int
    progress: float
    stage: str
    error: Optional[str]
    model_id: Optional[str]
    created_at: float
    started_at: Optional[float]
    finished_at: Optional[float]


class ModelOut(BaseModel):
    id: str
    job_id: str
    name: str
    sha256: str
    size: int
    summary: dict[str, Any]
    created_at: float
    thumbnail_sha256: Optional[str] = None


def upload_out(u: Upload) -> UploadOut:
    return UploadOut(id=u.id, kind=u.kind, filename=u.filename, sha256=u.sha256, size=u.size, created_at=u.created_at)


def job_out(j: Job) -> JobOut:
    result = loads(j.result) or {}
    return JobOut(id=j.id, kind=j.kind, state=j.state, upload_id=j.upload_id, options=loads(j.options) or {},
                  attempts=j.attempts, max_attempts=j.max_attempts, progress=j.progress, stage=j.stage,
                  error=j.error, model_id=result.get("model_id"), created_at=j.created_at,
                  started_at=j.started_at, finished_at=j.finished_at)


def model_out(m: Model) -> ModelOut:
    return ModelOut(id=m.id, job_id=m.job_id, name=m.name, sha256=m.sha256, size=m.size,
                    summary=loads(m.summary) or {}, created_at=m.created_at, thumbnail_sha256=m.thumbnail_sha256)


def owned(session, table, ident: str, user: User, what: str, lock: bool = False):
    """The row ``ident`` of ``table`` if ``user`` owns it, else 404 (the same as no such row)."""
    query = select(table).where(table.id == ident, table.owner_id == user.id)
    row = session.scalar(query.with_for_update() if lock else query)
    if row is None:
        raise not_found(what, ident)
    return row


def newest_first(request: Request, table, user: User, out) -> list:
    """``out(row)`` of each of ``user``'s rows of ``table``, newest first."""
    with read_session(request.app.state.engine) as s:
        rows = s.scalars(select(table).where(table.owner_id == user.id).order_by(table.created_at.desc()))
        return [out(r) for r in rows]


@router.get("/me")
def me(request: Request, user: User = Depends(current_user)) -> dict:
    """Who the token belongs to, and their quota (bytes)."""
    with read_session(request.app.state.engine) as s:
        used = used_bytes(s, user.id)
    return {"id": user.id, "name": user.name, "admin": user.is_admin, "quota_bytes": user.quota_bytes,
            "used_bytes": used}


@router.post("/me/revoke", status_code=204)
def revoke_my_token(request: Request, user: User = Depends(current_user)):
    """Revoke the token of this request (a leaked token: ask an admin for a new one,
    ``physcan foundry user revoke NAME --new-token``). It stops working at once on this
    server, within 5 s on the others."""
    revoke_token(request.app.state.engine, user.name)
    request.app.state.users.forget(user.id)


def _check_upload(path: Path, kind: str, filename: str) -> None:
    if kind == "bundle":
        with BundleSource(path) as src:           # refuses '..', absolute names, links, zip bombs
            if not src.exists("bundle.json"):
                raise ValueError(f"{filename}: no bundle.json at the zip's root or in its one top "
                                 "folder; allowed: a scan bundle zipped (docs/bundle.md)")
    elif Path(filename).suffix.lower() not in SUFFIXES:
        raise ValueError(f"{filename}: a mesh file name must end in {', '.join(SUFFIXES)}")


@router.post("/uploads", status_code=201, response_model=UploadOut)
async def create_upload(request: Request, kind: str = Query(..., description="bundle (a zip) or mesh"),
                        filename: str = Query(..., max_length=255), user: User = Depends(current_user)):
    """Upload a bundle (zip) or a mesh as the request body; deduplicated by sha256."""
    state = request.app.state
    cfg = state.cfg
    if kind not in UPLOAD_KINDS:
        raise HTTPException(400, f"kind={kind!r}; allowed: {', '.join(UPLOAD_KINDS)}")
    declared = int(request.headers.get("content-length") or 0)
    limit = cfg.max_upload_bytes
    with read_session(state.engine) as s:
        room = user.quota_bytes - used_bytes(s, user.id)
    if declared > limit:
        raise HTTPException(413, f"upload of {declared} bytes; allowed: ≤ {limit} bytes (the server's upload limit)")
    if declared > room:
        raise HTTPException(413, f"upload of {declared} bytes exceeds your quota: {user.quota_bytes - room} of "
                                 f"{user.quota_bytes} bytes used; delete models or uploads, or ask an admin")
    writer = state.store.writer(min(limit, room))
    try:
        async for batch in batches(request.stream()):
            await run_in_threadpool(writer.write_all, batch)    # write + hash off the event loop
        sha256, size = await run_in_threadpool(writer.commit)
    except SizeLimitExceeded:
        raise HTTPException(413, f"upload over {min(limit, room)} bytes: the upload limit is {limit} bytes and "
                                 f"your quota leaves {room} bytes") from None
    finally:
        writer.abort()
    return await run_in_threadpool(record_upload, state, user, kind, filename, sha256, size)


BATCH_BYTES = 1 << 20


async def batches(stream, size: int = BATCH_BYTES):
    """The body pieces of ``stream`` (uvicorn hands ~64 KiB at a time) in lists of about
    ``size`` bytes: one thread-pool call per batch, not per piece."""
    batch, n = [], 0
    async for piece in stream:
        batch.append(piece)
        n += len(piece)
        if n >= size:
            yield batch
            batch, n = [], 0
    if batch:
        yield batch


def record_upload(state, user: User, kind: str, filename: str, sha256: str, size: int) -> UploadOut:
    """Check the stored blob ``sha256`` as a ``kind`` upload (400 if refused) and record it."""
    try:
        _check_upload(state.store.path(sha256), kind, filename)
    except ValueError as err:
        raise HTTPException(400, str(err)) from None
    with write_session(state.engine) as s:
        up = Upload(owner_id=user.id, kind=kind, filename=Path(filename).name, sha256=sha256, size=size,
                    created_at=time.time())
        s.add(up)
        s.flush()
        audit(s, user.id, "upload.create", up.id, f"kind={kind} size={size} sha256={sha256}")
    return upload_out(up)


@router.get("/uploads", response_model=list[UploadOut])
def list_uploads(request: Request, user: User = Depends(current_user)):
    """The user's uploads, newest first."""
    return newest_first(request, Upload, user, upload_out)


@router.get("/uploads/{upload_id}", response_model=UploadOut)
def get_upload(upload_id: str, request: Request, user: User = Depends(current_user)):
    with read_session(request.app.state.engine) as s:
        return upload_out(owned(s, Upload, upload_id, user, "upload"))


@router.post("/jobs", status_code=201, response_model=JobOut)
def create_job(body: JobIn, request: Request, user: User = Depends(current_user)):
    """Queue a job: fit an uploaded bundle, scan an uploaded mesh, or a virtual scan order."""
    cfg = request.app.state.cfg
    options = check_options(body.kind, body.options)       # ValueError → 400, naming the option
    with write_session(request.app.state.engine) as s:
        if body.kind in ("fit", "scan"):
            if not body.upload_id:
                raise HTTPException(400, f"a {body.kind} job needs upload_id (POST /api/uploads first)")
            up = owned(s, Upload, body.upload_id, user, "upload")
            want = "bundle" if body.kind == "fit" else "mesh"
            if up.kind != want:
                raise HTTPException(400, f"upload {up.id} is a {up.kind}; a {body.kind} job needs a {want}")
        elif body.upload_id:
            raise HTTPException(400, "a virtual job takes no upload_id")
        if used_bytes(s, user.id) > user.quota_bytes:
            raise HTTPException(413, f"your quota of {user.quota_bytes} bytes is used up; delete models or uploads")
        job = submit_job(s, user.id, body.kind, options, upload_id=body.upload_id, max_attempts=cfg.max_attempts)
    return job_out(job)


@router.get("/jobs", response_model=list[JobOut])
def list_jobs(request: Request, user: User = Depends(current_user),
              state: Optional[str] = Query(None, description="only jobs in this state")):
    """The user's jobs, newest first."""
    with read_session(request.app.state.engine) as s:
        query = select(Job).where(Job.owner_id == user.id)
        if state:
            query = query.where(Job.state == state)
        return [job_out(j) for j in s.scalars(query.order_by(Job.created_at.desc()))]


_JOBS = Job.__table__
_JOB_STATUS = select(_JOBS).where(_JOBS.c.id == bindparam("job_id"), _JOBS.c.owner_id == bindparam("owner_id"))


def job_status_row(engine, job_id: str, owner_id: str):
    """The job's row (attribute access as on a ``Job``) if ``owner_id`` owns it, else None:
    one Core ``SELECT`` on a pooled connection (the ORM session costs ~4x more CPU here,
    which was most of a status call: ``benchmarks/foundry/latency.py``)."""
    with engine.connect() as conn:
        return conn.execute(_JOB_STATUS, {"job_id": job_id, "owner_id": owner_id}).first()


@router.get("/jobs/{job_id}", response_model=JobOut)
async def get_job(job_id: str, request: Request, user: User = Depends(current_user)):
    """The job's state and progress (the call a client polls: one read, no ORM, answered
    without pydantic's response validation)."""
    row = await run_in_threadpool(job_status_row, request.app.state.engine, job_id, user.id)
    if row is None:
        raise not_found("job", job_id)
    return Response(job_out(row).model_dump_json(), media_type="application/json")


@router.post("/jobs/{job_id}/cancel", response_model=JobOut)
def cancel_job(job_id: str, request: Request, user: User = Depends(current_user)):
    """Cancel a job: at once if queued; a running job stops within a quarter lease."""
    with write_session(request.app.state.engine) as s:
        job = owned(s, Job, job_id, user, "job", lock=True)
        request_cancel(s, job)
    return job_out(job)


@router.get("/jobs/{job_id}/events")
def job_events(job_id: str, request: Request, user: User = Depends(current_user)):
    """Server-sent events: one ``data: {job}`` line whenever state, progress or stage change,
    until the job ends."""
    engine = request.app.state.engine
    with read_session(engine) as s:
        owned(s, Job, job_id, user, "job")

    def events():
        last = None
        while True:
            with read_session(engine) as s:
                job = job_out(s.get(Job, job_id))
            now = (job.state, round(job.progress, 3), job.stage)
            if now != last:
                last = now
                yield f"data: {job.model_dump_json()}\n\n"
            if job.state in FINAL_STATES:
                return
            time.sleep(0.5)
    return StreamingResponse(events(), media_type="text/event-stream",
                             headers={"X-Accel-Buffering": "no"})


@router.get("/models", response_model=list[ModelOut])
def list_models(request: Request, user: User = Depends(current_user)):
    """The user's models, newest first."""
    return newest_first(request, Model, user, model_out)


@router.get("/models/{model_id}", response_model=ModelOut)
def get_model(model_id: str, request: Request, user: User = Depends(current_user)):
    with read_session(request.app.state.engine) as s:
        return model_out(owned(s, Model, model_id, user, "model"))


@router.get("/models/{model_id}/file")
def download_model(model_id: str, request: Request, user: User = Depends(current_user)):
    """The model's .glb, verified against its sha256 before it is sent."""
    state = request.app.state
    with write_session(state.engine) as s:
        model = owned(s, Model, model_id, user, "model")
        audit(s, user.id, "model.download", model.id)
    try:
        state.store.open_verified(model.sha256).close()
    except BlobError as err:
        raise HTTPException(500, f"model {model_id}: {err}") from None
    return FileResponse(state.store.path(model.sha256), media_type="model/gltf-binary",
                        filename=f"{model.name}.glb", headers={"ETag": f'"{model.sha256}"'})


@router.get("/models/{model_id}/thumbnail", responses={200: {"content": {"image/png": {}}}})
def model_thumbnail(model_id: str, request: Request, user: User = Depends(current_user)):
    """The model's picture (PNG, ``thumbnails``): made by the worker with the model; a model
    without one (older, or its worker killed in between) is drawn now. 404 if it cannot be
    drawn."""
    from .thumbnails import attach_thumbnail
    state = request.app.state
    with read_session(state.engine) as s:
        model = owned(s, Model, model_id, user, "model")
    try:
        sha256 = model.thumbnail_sha256 or attach_thumbnail(state.engine, state.store, model.id)
    except BlobError:
        sha256 = None
    if sha256 is None or not state.store.exists(sha256):
        raise HTTPException(404, f"model {model_id}: no picture could be drawn of it")
    return FileResponse(state.store.path(sha256), media_type="image/png",
                        headers={"ETag": f'"{sha256}"', "Cache-Control": "private, max-age=86400"})


@router.delete("/models/{model_id}", status_code=204)
def delete_model(model_id: str, request: Request, user: User = Depends(current_user)):
    """Forget a model (its blob and picture are collected by ``gc`` once nothing refers to them)."""
    with write_session(request.app.state.engine) as s:
        model = owned(s, Model, model_id, user, "model")
        s.delete(model)
        audit(s, user.id, "model.delete", model_id)


@router.get("/audit")
def audit_log(request: Request, user: User = Depends(current_user), limit: int = Query(100, ge=1, le=1000)):
    """The audit log: the user's own entries (an admin's: everyone's), newest first."""
    with read_session(request.app.state.engine) as s:
        query = select(Audit).order_by(Audit.id.desc()).limit(limit)
        if not user.is_admin:
            query = query.where(Audit.user_id == user.id)
        return [{"at": a.at, "user_id": a.user_id, "action": a.action, "target": a.target, "detail": a.detail}
                for a in s.scalars(query)]
