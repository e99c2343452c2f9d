"""Resumable uploads: a connection cut in the middle of a chunk loses nothing that was
acknowledged, and a new client (another process, later) finishes the upload from where the
server says it is; the result is the file, byte for byte."""
from __future__ import annotations

import hashlib
import socket
from urllib.parse import urlsplit

import httpx
import pytest

from foundry_helpers import add_user, bearer
from physcan.foundry.client import FoundryClient, FoundryError

pytestmark = pytest.mark.parametrize("database_url", [None])
CHUNK = 4096


def _cut_request(url: str, token: str, session_id: str, offset: int, sent: bytes, declared: int) -> None:
    """A PATCH whose connection breaks after ``len(sent)`` of ``declared`` body bytes."""
    parts = urlsplit(url)
    with socket.create_connection((parts.hostname, parts.port)) as sock:
        sock.sendall((f"PATCH /api/uploads/resumable/{session_id} HTTP/1.1\r\nHost: {parts.netloc}\r\n"
                      f"Authorization: Bearer {token}\r\nUpload-Offset: {offset}\r\n"
                      f"Content-Length: {declared}\r\n\r\n").encode() + sent)


def test_upload_resumes_after_a_cut_connection(live_server, foundry, bundles):
    cfg, engine = foundry
    _, token = add_user(engine, "fay")
    data = bundles["sound"].read_bytes()
    assert len(data) > 4 * CHUNK
    with httpx.Client(base_url=live_server, headers=bearer(token), verify=False) as http:
        opened = http.post("/api/uploads/resumable", params={"kind": "bundle", "filename": "sound.zip",
                                                            "size": len(data)}).json()
        sid = opened["id"]
        r = http.patch(f"/api/uploads/resumable/{sid}", content=data[:CHUNK], headers={"Upload-Offset": "0"})
        assert r.json()["received"] == CHUNK
        r = http.patch(f"/api/uploads/resumable/{sid}", content=data[:CHUNK], headers={"Upload-Offset": "0"})
        assert r.status_code == 409 and str(CHUNK) in r.json()["detail"]     # a replayed chunk is refused
        _cut_request(live_server, token, sid, CHUNK, data[CHUNK:CHUNK + 1000], CHUNK)
        assert http.get(f"/api/uploads/resumable/{sid}").json()["received"] == CHUNK
        other = add_user(engine, "gus")[1]
        assert http.get(f"/api/uploads/resumable/{sid}", headers=bearer(other)).status_code == 404
    with FoundryClient(live_server, token) as c, open(bundles["sound"], "rb") as body:   # later, a new client
        upload = c.upload_resumable(body, len(data), "bundle", "sound.zip", CHUNK, session_id=sid)
    assert upload["sha256"] == hashlib.sha256(data).hexdigest() and upload["size"] == len(data)
    with open(cfg.blob_dir / upload["sha256"][:2] / upload["sha256"][2:], "rb") as f:
        assert f.read() == data
    assert not list((cfg.blob_dir / "sessions").iterdir())


def test_resumable_upload_limits(live_server, foundry, bundles, tmp_path):
    cfg, engine = foundry
    _, token = add_user(engine, "hal", quota_bytes=50_000)
    with FoundryClient(live_server, token) as c:
        up = c.upload(bundles["sound"], "bundle", chunk_bytes=CHUNK)           # chunked by upload()
        assert up["size"] == bundles["sound"].stat().st_size
        with pytest.raises(FoundryError, match="quota"):
            c.upload_resumable(open(bundles["sound"], "rb"), 40_000, "bundle", "x.zip", CHUNK)
        with pytest.raises(FoundryError, match="≤ 2000000"):
            c.upload_resumable(open(bundles["sound"], "rb"), 3_000_000, "bundle", "x.zip", CHUNK)
        bad = tmp_path / "bad.zip"
        bad.write_bytes(b"PK" + b"\0" * 9000)
        with pytest.raises(FoundryError, match="400"):
            c.upload(bad, "bundle", chunk_bytes=CHUNK)                          # checked when complete
