"""Storage upkeep and access: thumbnails drawn from the model (against silhouettes computed
from the geometry, on files trimesh wrote), garbage collection of blobs and abandoned
uploads (what must go goes, what is referred to or young stays, a blob renewed by a writer
survives), and token revocation (at once on the API, for the CLI's new token, for the pages)."""
from __future__ import annotations

import io
import os
import time

import httpx
import numpy as np
import pytest
from sqlalchemy import select

from foundry_helpers import add_user, bearer
from physcan.foundry.blobs import BlobStore
from physcan.foundry.db import Audit, Model, Upload, UploadSession, write_session
from physcan.foundry.gc import collect_garbage
from physcan.foundry.queue import submit_job
from physcan.foundry.thumbnails import _view_rotation, render_thumbnail
from physcan.foundry.users import revoke_token

SIZE = 128


def _image(png: bytes) -> np.ndarray:
    from PIL import Image
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGBA")).astype(int)


def _silhouettes(meshes, size=SIZE):
    """Each convex mesh's projected outline as a pixel mask, framed as the renderer frames
    the whole scene (its bounding box in view coordinates, 90 % of the image)."""
    from matplotlib.path import Path as Polygon
    from scipy.spatial import ConvexHull
    rot = _view_rotation()
    views = [m.vertices @ rot.T for m in meshes]
    allv = np.vstack(views)[:, :2]
    lo, hi = allv.min(0), allv.max(0)
    scale, centre = 0.9 * size / np.max(hi - lo), (lo + hi) / 2
    yy, xx = np.mgrid[0:size, 0:size] + 0.5
    masks = []
    for v in views:
        px = np.c_[(v[:, 0] - centre[0]) * scale + size / 2, size / 2 - (v[:, 1] - centre[1]) * scale]
        hull = px[ConvexHull(px).vertices]
        masks.append(Polygon(hull).contains_points(np.c_[xx.ravel(), yy.ravel()]).reshape(size, size))
    return masks


def test_thumbnail_silhouettes_and_occlusion(tmp_path):
    import trimesh
    from scipy.ndimage import binary_erosion
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.07)
    sphere.export(tmp_path / "sphere.stl")
    a = _image(render_thumbnail(tmp_path / "sphere.stl", size=SIZE))
    covered = a[..., 3] > 127
    assert covered.mean() == pytest.approx(np.pi * 0.45 ** 2, rel=0.04)       # a disc, 90 % wide
    ys, xs = np.nonzero(covered)
    assert abs(xs.mean() - SIZE / 2) < 1.5 and abs(ys.mean() - SIZE / 2) < 1.5
    # Two cubes, red in front, blue behind and to the right (a .glb trimesh wrote).
    rot = _view_rotation()
    red, blue = trimesh.creation.box((1, 1, 1)), trimesh.creation.box((1, 1, 1))
    blue.apply_translation(-3 * rot[2] + 0.5 * rot[0])
    red.visual.face_colors, blue.visual.face_colors = [230, 20, 20, 255], [20, 20, 230, 255]
    trimesh.Scene([red, blue]).export(tmp_path / "cubes.glb")
    a = _image(render_thumbnail(tmp_path / "cubes.glb", size=SIZE))
    is_red = (a[..., 0] > a[..., 2] + 40) & (a[..., 3] > 127)
    is_blue = (a[..., 2] > a[..., 0] + 40) & (a[..., 3] > 127)
    red_mask, blue_mask = _silhouettes([red, blue])
    inner_red = binary_erosion(red_mask, iterations=2)
    assert is_red[inner_red].mean() > 0.99 and not is_blue[inner_red].any()   # the front cube hides the back one
    only_blue = binary_erosion(blue_mask & ~red_mask, iterations=2)
    assert only_blue.sum() > 300 and is_blue[only_blue].mean() > 0.99
    outside = binary_erosion(~(red_mask | blue_mask), iterations=2)
    assert (a[..., 3][outside] < 10).all()                                      # transparent background


def _age(path, seconds: float) -> None:
    t = time.time() - seconds
    os.utime(path, (t, t))


def test_gc_collects_what_nothing_refers_to(foundry):
    cfg, engine = foundry
    user, _ = add_user(engine, "gail")
    store = BlobStore(cfg.blob_dir)
    kept = {k: store.put_chunks([k.encode() * 1000]) for k in ("upload", "model", "picture")}
    orphan, young = store.put_chunks([b"o" * 5000]), store.put_chunks([b"y" * 7000])
    renewed = store.put_chunks([b"r" * 3000])
    with write_session(engine) as s:
        up = Upload(owner_id=user.id, kind="bundle", filename="a.zip", sha256=kept["upload"][0],
                    size=kept["upload"][1], created_at=time.time())
        s.add(up)
        s.flush()
        job = submit_job(s, user.id, "fit", {}, upload_id=up.id, max_attempts=1)
        s.add(Model(owner_id=user.id, job_id=job.id, name="m", sha256=kept["model"][0], size=kept["model"][1],
                    summary="{}", created_at=time.time(), thumbnail_sha256=kept["picture"][0]))
        old = time.time() - cfg.upload_expiry_s - 10
        s.add(UploadSession(id="e" * 32, owner_id=user.id, kind="bundle", filename="x.zip", size=100,
                            received=40, created_at=old, updated_at=old))
        s.add(UploadSession(id="f" * 32, owner_id=user.id, kind="bundle", filename="y.zip", size=100,
                            received=40, created_at=old, updated_at=time.time()))   # a chunk just came
    (store.root / "sessions").mkdir(exist_ok=True)
    for sid in ("e" * 32, "f" * 32, "d" * 32):                                     # d: no row at all
        (store.root / "sessions" / sid).write_bytes(b"p" * 40)
    (store.tmp / "killed-writer.part").write_bytes(b"t" * 11)
    for p in [store.path(x[0]) for x in (*kept.values(), orphan, renewed)] + \
             [store.root / "sessions" / sid for sid in ("e" * 32, "f" * 32, "d" * 32)] + [store.tmp / "killed-writer.part"]:
        _age(p, cfg.gc_grace_s + 60)
    assert store.put_chunks([b"r" * 3000]) == renewed            # a writer stored the same bytes again
    freed = collect_garbage(cfg, engine)
    assert freed == {"expired_uploads": 1, "stray_files": 2, "blobs": 1, "bytes": 5000 + 40 + 40 + 11}
    assert not store.exists(orphan[0]) and store.exists(young[0]) and store.exists(renewed[0])
    assert all(store.exists(x[0]) for x in kept.values())
    assert sorted(p.name for p in (store.root / "sessions").iterdir()) == ["f" * 32]
    with engine.connect() as conn:
        assert conn.execute(select(UploadSession.id)).scalars().all() == ["f" * 32]
        assert conn.execute(select(Audit.target).where(Audit.action == "upload.expire")).scalar() == "e" * 32
    assert collect_garbage(cfg, engine)["bytes"] == 0                   # nothing left to do
    with write_session(engine) as s:                                    # the model forgotten:
        s.delete(s.scalar(select(Model)))
    freed = collect_garbage(cfg, engine)                                # its file and picture go
    assert freed["blobs"] == 2 and not store.exists(kept["model"][0]) and not store.exists(kept["picture"][0])
    assert store.exists(kept["upload"][0])


def test_token_revocation(live_server, foundry):
    cfg, engine = foundry
    _, a_tok = add_user(engine, "hana")
    _, b_tok = add_user(engine, "ivo")
    with httpx.Client(base_url=live_server, verify=False) as http:
        assert http.get("/api/me", headers=bearer(a_tok)).status_code == 200
        job = http.post("/api/jobs", headers=bearer(a_tok), json={"kind": "virtual", "options": {"object": "pot"}})
        assert http.post("/api/me/revoke", headers=bearer(a_tok)).status_code == 204
        r = http.get("/api/me", headers=bearer(a_tok))
        assert r.status_code == 401 and "revoked" in r.json()["detail"]          # at once, cache or not
        assert http.post("/login", data={"token": a_tok}).status_code == 401      # the pages too
        _, fresh = revoke_token(engine, "hana", new_token=True)
        assert fresh != a_tok and http.get("/api/me", headers=bearer(a_tok)).status_code == 401
        jobs = http.get("/api/jobs", headers=bearer(fresh)).json()
        assert [j["id"] for j in jobs] == [job.json()["id"]]                    # still hers
        revoke_token(engine, "ivo")                                             # from the CLI, before ivo's first call
        assert http.get("/api/me", headers=bearer(b_tok)).status_code == 401
    with engine.connect() as conn:
        actions = conn.execute(select(Audit.action)).scalars().all()
    assert actions.count("user.revoke") == 2 and actions.count("user.new_token") == 1


def test_serve_start_leaves_a_live_upload_in_progress_alone(tmp_path):
    """``serve`` cleans temporary blob files at start with the GC grace: a killed writer's old
    file goes, a file another server or a worker on another machine is writing now stays."""
    store = BlobStore(tmp_path / "blobs")
    old, live = store.tmp / "old.part", store.tmp / "live.part"
    old.write_bytes(b"x")
    live.write_bytes(b"y")
    os.utime(old, (time.time() - 7200, time.time() - 7200))
    assert store.clean_temporary(older_than_s=3600) == 1
    assert not old.exists() and live.exists()
    assert store.clean_temporary() == 1 and not live.exists()
