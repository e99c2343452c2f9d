"""The tus 1.0.0 endpoint, driven by a client the foundry did not write: tuspy, the tus
project's Python client (its own HTTP stack: requests). A bundle made by the template
writer and a mesh written by trimesh go up through it; the stored blobs are the files byte
for byte; an interrupted tus upload resumes from the server's ``Upload-Offset``; the tus
answers follow the protocol (version header, 409 on a wrong offset, 412 on another
version, 415 on another content type, termination frees the quota)."""
from __future__ import annotations

import hashlib

import httpx
import pytest

from foundry_helpers import add_user, bearer

tus = pytest.importorskip("tusclient.client", reason="tuspy (the tus client) is a test dependency: make install")
pytestmark = pytest.mark.parametrize("database_url", [None])
TUS = {"Tus-Resumable": "1.0.0"}


def _blob(cfg, sha256: str) -> bytes:
    return (cfg.blob_dir / sha256[:2] / sha256[2:]).read_bytes()


def test_tuspy_uploads_a_bundle_and_a_trimesh_mesh(live_server, foundry, bundles, tmp_path):
    import trimesh
    cfg, engine = foundry
    _, token = add_user(engine, "tia")
    mesh = tmp_path / "torus.ply"
    trimesh.creation.torus(0.05, 0.015).export(mesh)          # a file written by another tool
    client = tus.TusClient(live_server + "/api/tus/", headers=bearer(token))
    for path, kind in ((bundles["sound"], "bundle"), (mesh, "mesh")):
        uploader = client.uploader(str(path), chunk_size=8192, metadata={"filename": path.name})
        uploader.upload()
        assert uploader.offset == path.stat().st_size
    with httpx.Client(base_url=live_server, headers=bearer(token), verify=False) as http:
        ups = {u["filename"]: u for u in http.get("/api/uploads").json()}
        for path, kind in ((bundles["sound"], "bundle"), (mesh, "mesh")):
            up = ups[path.name]
            assert up["kind"] == kind and up["size"] == path.stat().st_size
            assert up["sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
            assert _blob(cfg, up["sha256"]) == path.read_bytes()
        job = http.post("/api/jobs", json={"kind": "scan", "upload_id": ups[mesh.name]["id"]})
        assert job.status_code == 201                          # a tus upload is an upload like any


def test_tus_resume_and_protocol_answers(live_server, foundry, bundles):
    cfg, engine = foundry
    _, token = add_user(engine, "uma", quota_bytes=200_000)
    data = bundles["sound"].read_bytes()
    client = tus.TusClient(live_server + "/api/tus/", headers=bearer(token))
    first = client.uploader(str(bundles["sound"]), chunk_size=4096, metadata={"filename": "s.zip"})
    first.upload(stop_at=3 * 4096)                             # the client stops (a crash) …
    with httpx.Client(headers={**bearer(token), **TUS}, verify=False) as http:
        head = http.head(first.url)
        assert head.status_code == 200 and head.headers["upload-offset"] == str(3 * 4096)
        assert head.headers["tus-resumable"] == "1.0.0" and head.headers["upload-length"] == str(len(data))
        patch = {"Content-Type": "application/offset+octet-stream"}
        r = http.patch(first.url, content=b"x", headers={**patch, "Upload-Offset": "0"})
        assert r.status_code == 409                            # not where the server is
        r = http.patch(first.url, content=b"x", headers={**patch, "Upload-Offset": str(3 * 4096),
                                                         "Tus-Resumable": "0.2.2"})
        assert r.status_code == 412 and r.headers["tus-version"] == "1.0.0"
        r = http.patch(first.url, content=b"x", headers={"Upload-Offset": str(3 * 4096)})
        assert r.status_code == 415
        assert http.head(first.url, headers=bearer(add_user(engine, "vic")[1])).status_code == 404
        options = http.options(live_server + "/api/tus/")
        assert "creation" in options.headers["tus-extension"]
        # … and a new uploader resumes from the server's offset (HEAD), to the end.
        again = client.uploader(str(bundles["sound"]), chunk_size=4096, url=first.url)
        assert again.offset == 3 * 4096
        again.upload()
        r = http.head(first.url)
        assert r.status_code == 404                            # finished: the session is gone
        up = [u for u in http.get(live_server + "/api/uploads").json() if u["filename"] == "s.zip"][0]
        assert _blob(cfg, up["sha256"]) == data
        # Termination: an open upload holds its declared size of the quota until deleted.
        me = http.get(live_server + "/api/me").json()
        opened = http.post(live_server + "/api/tus/", headers={"Upload-Length": "100000"})
        assert opened.status_code == 201
        assert http.get(live_server + "/api/me").json()["used_bytes"] == me["used_bytes"] + 100_000
        too_big = http.post(live_server + "/api/tus/", headers={"Upload-Length": "150000"})
        assert too_big.status_code == 413 and "open uploads" in too_big.json()["detail"]
        url = live_server + opened.headers["location"]
        assert http.delete(url).status_code == 204
        assert http.get(live_server + "/api/me").json()["used_bytes"] == me["used_bytes"]
        assert not list((cfg.blob_dir / "sessions").iterdir())
