"""The tus resumable-upload protocol, version 1.0.0 (https://tus.io/protocols/resumable-upload):
the core protocol with the *creation* and *termination* extensions, over the same upload
sessions as ``resumable`` (one table, one part file, one quota), so any tus client can send
a bundle or a mesh — tested with tuspy, the Python client of the tus project.

- ``OPTIONS /api/tus/``: ``Tus-Version``, ``Tus-Extension: creation,termination``,
  ``Tus-Max-Size`` (the upload limit);
- ``POST /api/tus/`` with ``Upload-Length: N`` and ``Upload-Metadata`` (``filename``, and
  ``kind``: ``bundle`` or ``mesh``; without it a ``.zip`` is a bundle, a mesh suffix a mesh):
  ``201`` with ``Location: /api/tus/ID``;
- ``HEAD /api/tus/ID``: ``Upload-Offset`` and ``Upload-Length``;
- ``PATCH /api/tus/ID`` (``Content-Type: application/offset+octet-stream``,
  ``Upload-Offset``): ``204`` with the new ``Upload-Offset``; the chunk that completes the
  upload records it (the same checks as any upload) and names it in ``Physcan-Upload-Id``;
- ``DELETE /api/tus/ID``: the upload abandoned, its bytes removed.

Every answer carries ``Tus-Resumable: 1.0.0``; a request naming another version is refused
with 412. Authentication, ownership (another user's upload is a 404) and the rate limit are
those of every ``/api`` route. Metadata values are base64, as the protocol says.
"""
from __future__ import annotations

import base64
import binascii
from pathlib import Path

from fastapi import APIRouter, Depends, HTTPException, Request, Response

from ..facility.objects.user_mesh import SUFFIXES
from .api import current_user
from .db import User, read_session, write_session
from .resumable import _hashers, _owned, _part, open_session, receive_chunk, upload_offset_header
from .users import audit

VERSION = "1.0.0"
router = APIRouter()


def _tus(headers: dict | None = None, status: int = 204) -> Response:
    return Response(status_code=status, headers={"Tus-Resumable": VERSION, **(headers or {})})


def _check_version(request: Request) -> None:
    asked = request.headers.get("tus-resumable")
    if asked != VERSION:
        raise HTTPException(412, f"Tus-Resumable: {asked!r}; allowed: {VERSION}",
                            headers={"Tus-Version": VERSION, "Tus-Resumable": VERSION})


def parse_metadata(header: str) -> dict[str, str]:
    """``Upload-Metadata: key base64,key2 base64`` → ``{key: value}`` (400 for bad base64)."""
    out = {}
    for pair in filter(None, (p.strip() for p in header.split(","))):
        key, _, value = pair.partition(" ")
        try:
            out[key] = base64.b64decode(value, validate=True).decode("utf-8") if value else ""
        except (binascii.Error, UnicodeDecodeError):
            raise HTTPException(400, f"Upload-Metadata {key!r}: not base64 of UTF-8 text") from None
    return out


@router.options("/tus/", include_in_schema=False)
def tus_options(request: Request) -> Response:
    return _tus({"Tus-Version": VERSION, "Tus-Extension": "creation,termination",
                 "Tus-Max-Size": str(request.app.state.cfg.max_upload_bytes)})


@router.post("/tus/", status_code=201)
def tus_create(request: Request, user: User = Depends(current_user)) -> Response:
    """tus creation: a new upload of ``Upload-Length`` bytes; ``Location`` names it."""
    _check_version(request)
    try:
        size = int(request.headers["upload-length"])
    except (KeyError, ValueError):
        raise HTTPException(400, "header Upload-Length: the upload's size in bytes is required "
                                 "(Upload-Defer-Length is not supported)") from None
    if size < 1:
        raise HTTPException(400, f"Upload-Length {size}; allowed: ≥ 1")
    meta = parse_metadata(request.headers.get("upload-metadata", ""))
    filename = Path(meta.get("filename") or meta.get("name") or "upload.zip").name[:255]
    kind = meta.get("kind") or ("mesh" if Path(filename).suffix.lower() in SUFFIXES else "bundle")
    row = open_session(request.app.state, user, kind, filename, size)
    return _tus({"Location": f"/api/tus/{row.id}", "Upload-Offset": "0"}, status=201)


@router.head("/tus/{session_id}")
def tus_offset(session_id: str, request: Request, user: User = Depends(current_user)) -> Response:
    """tus: how many bytes of the upload the server holds."""
    with read_session(request.app.state.engine) as s:
        row = _owned(s, session_id, user)
    _check_version(request)
    return _tus({"Upload-Offset": str(row.received), "Upload-Length": str(row.size),
                 "Cache-Control": "no-store"}, status=200)


@router.patch("/tus/{session_id}")
async def tus_append(session_id: str, request: Request, user: User = Depends(current_user)) -> Response:
    """tus: append the body at ``Upload-Offset``; the last chunk finishes the upload."""
    with read_session(request.app.state.engine) as s:
        _owned(s, session_id, user)            # another user's id: 404 before any header check
    _check_version(request)
    if request.headers.get("content-type", "").split(";")[0].strip() != "application/offset+octet-stream":
        raise HTTPException(415, "Content-Type: allowed: application/offset+octet-stream")
    answer = await receive_chunk(request.app.state, user, session_id, upload_offset_header(request),
                                 request.stream())
    extra = {"Physcan-Upload-Id": answer["upload"]["id"]} if "upload" in answer else {}
    return _tus({"Upload-Offset": str(answer["received"]), **extra})


@router.delete("/tus/{session_id}", status_code=204)
def tus_terminate(session_id: str, request: Request, user: User = Depends(current_user)) -> Response:
    """tus termination: abandon the upload (its bytes removed, its quota freed)."""
    state = request.app.state
    with write_session(state.engine) as s:
        row = _owned(s, session_id, user, lock=True)
        s.delete(row)
        audit(s, user.id, "upload.abandon", session_id)
    _hashers(state).drop(session_id)
    _part(state, session_id).unlink(missing_ok=True)
    return _tus()

