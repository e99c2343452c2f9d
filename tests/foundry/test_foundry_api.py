"""The foundry's HTTP API on SQLite and on a real PostgreSQL server (``foundry`` fixture):
tokens, ownership (every route walked as a second user), uploads, limits, audit."""
from __future__ import annotations

import re

import httpx
import pytest
from sqlalchemy import select, text

from foundry_helpers import add_user, bearer, zip_bytes
from physcan.foundry.db import Audit, Job, Upload, User


@pytest.fixture
def api(live_server, foundry):
    cfg, engine = foundry
    alice, a_tok = add_user(engine, "alice")
    _, b_tok = add_user(engine, "bob")
    # Plain HTTP on 127.0.0.1: verify=False spares loading the CA store (0.3-0.5 s a client).
    with httpx.Client(base_url=live_server, verify=False) as anon, \
            httpx.Client(base_url=live_server, headers=bearer(a_tok), verify=False) as a, \
            httpx.Client(base_url=live_server, headers=bearer(b_tok), verify=False) as b:
        yield {"a": a, "b": b, "anon": anon, "a_token": a_tok, "b_token": b_tok, "cfg": cfg, "engine": engine}


def _upload(client, data: bytes, kind="bundle", name="b.zip"):
    return client.post("/api/uploads", params={"kind": kind, "filename": name}, content=data,
                       headers={"Content-Type": "application/octet-stream"})


def test_tokens_are_stored_only_hashed(api, bundles):
    engine, token = api["engine"], api["a_token"]
    assert api["a"].get("/api/me").json()["name"] == "alice"
    assert _upload(api["a"], bundles["geometry"].read_bytes()).status_code == 201
    with engine.connect() as conn:      # every text cell of every table: no token in clear
        for table in ("users", "uploads", "jobs", "models", "audit"):
            for row in conn.execute(text(f"SELECT * FROM {table}")):
                assert not any(isinstance(v, str) and token[4:] in v for v in row), table
    if api["cfg"].database_url.startswith("sqlite"):
        for f in api["cfg"].data_dir.glob("foundry.db*"):
            assert token[4:].encode() not in f.read_bytes()
    bad = api["anon"].get("/api/me", headers=bearer(token[:-1] + ("A" if token[-1] != "A" else "B")))
    assert bad.status_code == 401 and "token" in bad.json()["detail"]
    assert api["anon"].get("/api/me").status_code == 401


def test_upload_deduplicated_verified_and_checked(api, bundles):
    a, store_root = api["a"], api["cfg"].blob_dir
    data = bundles["geometry"].read_bytes()
    first, second = _upload(a, data).json(), _upload(a, data).json()
    assert first["sha256"] == second["sha256"] and first["id"] != second["id"]
    assert len([p for p in store_root.glob("??/*")]) == 1            # stored once
    for name in ("../evil.txt", "/etc/evil.txt", "a/../../evil.txt"):
        r = _upload(a, zip_bytes({"bundle.json": b"{}", name: b"x"}))
        assert r.status_code == 400 and "'..'" in r.json()["detail"] or "relative" in r.json()["detail"], r.text
    r = _upload(a, b"not a zip at all")
    assert r.status_code == 400
    r = _upload(a, zip_bytes({"readme.txt": b"x"}))
    assert r.status_code == 400 and "bundle.json" in r.json()["detail"]
    assert _upload(a, b"solid x\nendsolid x\n", kind="mesh", name="m.exe").status_code == 400
    with api["engine"].connect() as conn:                              # refused uploads left no row
        assert conn.execute(select(Upload.id)).all().__len__() == 2
    assert not list((store_root / "tmp").iterdir())                    # and no temporary file


def test_upload_limit_and_quota(api, bundles):
    a, cfg = api["a"], api["cfg"]
    big = b"\0" * (cfg.max_upload_bytes + 1)
    r = _upload(a, big)
    assert r.status_code == 413 and str(cfg.max_upload_bytes) in r.json()["detail"]
    chunk = b"\1" * 1_500_000
    with api["engine"].begin() as conn:         # fill most of alice's 3 MB quota with one upload
        uid = conn.execute(select(User.id).where(User.name == "alice")).scalar()
        conn.execute(Upload.__table__.insert().values(id="f" * 32, owner_id=uid, kind="bundle", filename="x.zip",
                                                      sha256="0" * 64, size=2_500_000, created_at=0.0))
    r = _upload(a, chunk)
    assert r.status_code == 413 and "quota" in r.json()["detail"], r.text
    def stream():                               # no Content-Length: the limit bites while streaming
        yield chunk
    r = a.post("/api/uploads", params={"kind": "bundle", "filename": "s.zip"}, content=stream())
    assert r.status_code == 413 and "quota" in r.json()["detail"]
    assert not list((cfg.blob_dir / "tmp").iterdir())


def test_job_options_checked_and_cancel(api, bundles):
    a = api["a"]
    up = _upload(a, bundles["geometry"].read_bytes()).json()
    r = a.post("/api/jobs", json={"kind": "fit", "upload_id": up["id"], "options": {"max_modes": "many"}})
    assert r.status_code == 400 and "max_modes" in r.json()["detail"]
    r = a.post("/api/jobs", json={"kind": "virtual", "options": {"object": "teapot"}})
    assert r.status_code == 400 and "tiger" in r.json()["detail"]
    r = a.post("/api/jobs", json={"kind": "scan", "upload_id": up["id"]})
    assert r.status_code == 400 and "mesh" in r.json()["detail"]
    job = a.post("/api/jobs", json={"kind": "fit", "upload_id": up["id"]}).json()
    assert job["state"] == "queued" and job["options"] == {"max_modes": 100, "texture": True}
    assert a.post(f"/api/jobs/{job['id']}/cancel").json()["state"] == "cancelled"
    actions = [e["action"] for e in a.get("/api/audit").json()]
    assert {"user.add", "upload.create", "job.submit", "job.cancel"} <= set(actions)


def test_every_route_denies_another_users_ids(api, bundles):
    """Walk the OpenAPI document: each route with an id, called by bob with alice's ids,
    answers 404 exactly like an id that does not exist; bob's lists are empty."""
    a, b, engine = api["a"], api["b"], api["engine"]
    up = _upload(a, bundles["geometry"].read_bytes()).json()
    job = a.post("/api/jobs", json={"kind": "fit", "upload_id": up["id"]}).json()
    with engine.begin() as conn:                # alice's model, as a worker would record it
        conn.execute(text("INSERT INTO models (id, owner_id, job_id, name, sha256, size, summary, created_at) "
                          "SELECT :m, owner_id, id, 'x', :s, 1, '{}', 0 FROM jobs WHERE id = :j"),
                     {"m": "a" * 32, "s": up["sha256"], "j": job["id"]})
    session = a.post("/api/uploads/resumable", params={"kind": "bundle", "filename": "r.zip", "size": 10}).json()
    ids = {"upload_id": up["id"], "job_id": job["id"], "model_id": "a" * 32, "session_id": session["id"]}
    spec = b.get("/openapi.json").json()
    walked = 0
    for path, methods in spec["paths"].items():
        params = re.findall(r"{(\w+)}", path)
        for method in methods:
            if not params:
                if method == "get" and path not in ("/api/me", "/api/audit"):
                    assert b.get(path).json() == [], path            # bob's lists hold none of alice's
                continue
            for ident in (ids[params[0]], "0" * 32):                # alice's id, and no such id
                r = b.request(method.upper(), path.replace(f"{{{params[0]}}}", ident))
                assert r.status_code == 404, (method, path, r.status_code)
                assert alice_hint(r) and (method == "head" or "per user" in r.json()["detail"])
            walked += 1
            r = api["anon"].request(method.upper(), path.replace(f"{{{params[0]}}}", ids[params[0]]))
            assert r.status_code == 401                             # and no token at all
    assert walked >= 12                          # tus HEAD, PATCH, DELETE included
    for page in (f"/jobs/{job['id']}", "/models/" + "a" * 32):      # the web pages too
        r = api["anon"].get(page, cookies={"physcan_token": api["b_token"]})
        assert r.status_code == 404
    assert "alice" not in str(b.get("/api/audit").json())
    with engine.connect() as conn:
        assert conn.execute(select(Job.state).where(Job.id == job["id"])).scalar() == "queued"
        assert conn.execute(select(Audit.action).where(Audit.action == "job.cancel")).first() is None


def alice_hint(r) -> bool:
    """A 404 that names nothing of the owner (only the id asked for)."""
    return "alice" not in r.text


def test_security_headers_and_pages(api):
    r = api["anon"].get("/")
    assert r.status_code == 200 and "token" in r.text
    assert r.headers["x-content-type-options"] == "nosniff"
    assert "default-src 'none'" in r.headers["content-security-policy"]
    assert "script-src 'self'" in r.headers["content-security-policy"]
    api_r = api["a"].get("/api/me")
    assert api_r.headers["content-security-policy"].startswith("default-src 'none'")
    assert api_r.headers["cache-control"] == "no-store"
    bad = api["anon"].post("/login", data={"token": "pcf_nope"})
    assert bad.status_code == 401
    ok = api["anon"].post("/login", data={"token": api["a_token"]})
    assert ok.status_code == 303
    cookie = ok.headers["set-cookie"].lower()
    assert "httponly" in cookie and "samesite=strict" in cookie
    catalog = api["anon"].get("/", cookies={"physcan_token": api["a_token"]})
    assert "Your models" in catalog.text and "alice" in catalog.text
    # The cookie alone never changes anything (a forged cross-site form carries only it).
    r = api["anon"].post("/api/jobs", json={"kind": "virtual", "options": {"object": "pot"}},
                   cookies={"physcan_token": api["a_token"]})
    assert r.status_code == 401
    r = api["anon"].post("/api/jobs", json={"kind": "virtual", "options": {"object": "pot"}},
                         cookies={"physcan_token": api["a_token"]}, headers={"X-Physcan-Page": "1"})
    assert r.status_code == 201                  # the pages' own script sends the header
    viewer = api["anon"].get("/viewer/index.html")
    assert viewer.status_code == 200 and "frame-ancestors 'self'" in viewer.headers["content-security-policy"]
    assert api["anon"].get("/viewer/..%2Fserver.py").status_code == 404


def test_rate_limit_token_bucket():
    """A burst of 3, then 2 requests/s: the 4th request at once waits ~0.5 s (429 in the API)."""
    import time as _time
    from physcan.foundry.api import RateLimiter
    limiter = RateLimiter(rate=2.0, burst=3.0)
    assert [limiter.wait_s("u") for _ in range(3)] == [0.0, 0.0, 0.0]
    wait = limiter.wait_s("u")
    assert 0.4 < wait <= 0.5
    assert limiter.wait_s("other") == 0.0                     # per user
    _time.sleep(wait + 0.05)
    assert limiter.wait_s("u") == 0.0
