"""Garbage collection of the foundry's storage: ``collect_garbage(cfg, engine)``.

Removed, in this order:

1. resumable uploads with no chunk for ``cfg.upload_expiry_s`` (their row, audited as
   ``upload.expire``, and their part file), which frees the quota they held;
2. part files of ``blobs/sessions`` that no upload row names, and temporary files of
   ``blobs/tmp`` (a killed writer's), older than ``cfg.gc_grace_s``;
3. blobs that no upload, model or model picture refers to (a deleted model's, a refused
   upload's), older than ``cfg.gc_grace_s``.

Safe beside running servers and workers: a blob is written *before* the row that refers
to it, so a young blob may be about to be referred to — hence the grace period; and a
writer that finds its blob already stored renews the blob's time (``BlobStore._place``)
instead of trusting it. The collector therefore moves a candidate aside (a rename) and
looks at its time again: renewed meanwhile → put back; a writer that came after the move
finds no blob and stores its own copy. ``serve`` runs this every ``cfg.gc_interval_s``;
``physcan foundry gc`` runs it once.
"""
from __future__ import annotations

import os
import time
import uuid

from sqlalchemy import delete, func, or_, select

from .blobs import BlobStore
from .db import Audit, Model, Upload, UploadSession, read_session, write_session


def _referenced(engine) -> set[str]:
    with read_session(engine) as s:
        refs = set(s.scalars(select(Upload.sha256)))
        refs.update(s.scalars(select(Model.sha256)))
        refs.update(x for x in s.scalars(select(Model.thumbnail_sha256)) if x)
    return refs


def _old(path, before: float) -> bool:
    try:
        return path.stat().st_mtime < before
    except FileNotFoundError:
        return False


def _collect_blob(store: BlobStore, path, before: float) -> int:
    """Remove the unreferenced blob at ``path`` unless it was renewed; its size, or 0."""
    aside = store.tmp / f"gc-{uuid.uuid4().hex}.part"
    try:
        os.rename(path, aside)
    except FileNotFoundError:
        return 0
    st = aside.stat()
    if st.st_mtime >= before:                 # a writer renewed it just before the move
        if path.exists():
            aside.unlink()
        else:
            os.rename(aside, path)
        return 0
    aside.unlink()
    return st.st_size


def collect_garbage(cfg, engine, now: float | None = None) -> dict:
    """Collect what is described above; counts and bytes freed: ``{expired_uploads,
    stray_files, blobs, bytes}``."""
    now = time.time() if now is None else now
    store, before = BlobStore(cfg.blob_dir), now - cfg.gc_grace_s
    sessions_dir = store.root / "sessions"
    stale = func.coalesce(UploadSession.updated_at, UploadSession.created_at) < now - cfg.upload_expiry_s
    with write_session(engine) as s:
        expired = s.execute(select(UploadSession.id, UploadSession.owner_id, UploadSession.received)
                            .where(stale).with_for_update()).all()
        if expired:
            s.execute(delete(UploadSession).where(or_(*(UploadSession.id == e.id for e in expired))))
            for e in expired:
                s.add(Audit(user_id=e.owner_id, action="upload.expire", target=e.id,
                            detail=f"received={e.received} (no chunk for {cfg.upload_expiry_s:g} s)"))
    freed = 0
    for e in expired:
        part = sessions_dir / e.id
        if part.exists():
            freed += part.stat().st_size
            part.unlink(missing_ok=True)
    with read_session(engine) as s:
        open_ids = set(s.scalars(select(UploadSession.id)))
    stray = 0
    for folder, keep in ((sessions_dir, open_ids), (store.tmp, set())):
        for p in folder.glob("*") if folder.is_dir() else []:
            if p.is_file() and p.name not in keep and _old(p, before):
                freed += p.stat().st_size
                p.unlink(missing_ok=True)
                stray += 1
    refs, blobs = _referenced(engine), 0
    for p in store.root.glob("[0-9a-f][0-9a-f]/*"):
        if p.parent.name + p.name not in refs and _old(p, before):
            size = _collect_blob(store, p, before)
            freed += size
            blobs += size > 0
    return {"expired_uploads": len(expired), "stray_files": stray, "blobs": blobs, "bytes": freed}
