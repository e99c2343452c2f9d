"""Catalog thumbnails: a picture of the model's surface, rendered on the CPU, as a PNG blob.

Why this renderer: the foundry runs on servers with no GPU and often no display, so
neither an OpenGL off-screen context (pyrender/pyglet need EGL or OSMesa) nor trimesh's
``scene.save_image`` (pyglet, a window) can be counted on; a headless Chromium running the
viewer would work but means a browser process per model in the worker. matplotlib's 3-D
axes sort whole faces (the painter's algorithm: wrong occlusion where faces interlock) and
build one Python polygon per face. So the picture is made with numpy alone, by *surface
splatting* (Pfister et al., "Surfels: surface elements as rendering primitives", SIGGRAPH
2000, in its simplest form): the surface is sampled uniformly by area
(``trimesh.sample.sample_surface``, with the base-colour texture looked up at each sample),
the samples are projected orthographically, a z-buffer keeps the nearest per pixel, a pixel
that most of its neighbours are in front of (a gap between splats, through which the
background or a surface behind shows) takes the nearest neighbour's colour, and the image,
rendered at 1.5 times the size, is reduced by a Lanczos filter (anti-aliasing). Shading:
Lambert with a head light from the upper left plus ambient, two-sided (scanned meshes are
not always consistently oriented). Cost: linear in the pixel count, not the face count
(0.7-0.9 CPU-s for 256 px at load ~17 on the 2-core development machine, a dragon of
20,000 faces and an armadillo of 52,000 alike).

``render_thumbnail(path) -> PNG bytes``; ``draw_thumbnail`` stores it as a blob and
``set_thumbnail`` records it (``models.thumbnail_sha256``): the worker draws the picture
from the model file before the job shows succeeded and records it after its work directory
is gone; ``attach_thumbnail`` does both from the stored model, for the API, for a model that
has none (made before, or its worker killed in between).
"""
from __future__ import annotations

import io
from pathlib import Path

import numpy as np

SIZE_PX = 256
#: View direction (from the camera towards the object): azimuth 35°, elevation 25°, y up.
_AZIMUTH, _ELEVATION = np.radians(35.0), np.radians(25.0)
_LIGHT = np.array([-0.45, 0.6, 0.66])          # in camera coordinates, towards the light
_GRAY = np.array([0.72, 0.72, 0.70])


def _view_rotation() -> np.ndarray:
    """Rotation taking world coordinates to camera coordinates (x right, y up, z towards the viewer)."""
    ca, sa, ce, se = np.cos(_AZIMUTH), np.sin(_AZIMUTH), np.cos(_ELEVATION), np.sin(_ELEVATION)
    yaw = np.array([[ca, 0, -sa], [0, 1, 0], [sa, 0, ca]])
    pitch = np.array([[1, 0, 0], [0, ce, -se], [0, se, ce]])
    return pitch @ yaw


def _surface(path):
    """The model's surface as one Trimesh in world coordinates (scene transforms applied)."""
    import trimesh
    if hasattr(path, "read"):                # an open .glb (a verified blob)
        scene = trimesh.load(path, file_type="glb", force="scene")
    else:
        scene = trimesh.load(str(path), force="scene")
    meshes = [g for g in scene.dump() if isinstance(g, trimesh.Trimesh) and len(g.faces)]
    if not meshes:
        raise ValueError(f"{path}: no triangle mesh to draw")
    return meshes


def _samples(meshes, count: int, rng):
    """``(points (n, 3) m, normals (n, 3), colours (n, 3) in 0…1)`` spread over all meshes by area."""
    from trimesh.sample import sample_surface
    areas = np.array([m.area for m in meshes])
    counts = np.maximum(1, np.round(count * areas / areas.sum()).astype(int))
    pts, nrm, col = [], [], []
    for mesh, n in zip(meshes, counts):
        colour = None
        try:
            p, face, colour = sample_surface(mesh, int(n), sample_color=True, seed=rng)
        except (AttributeError, TypeError, ValueError, IndexError):
            p, face = sample_surface(mesh, int(n), seed=rng)
        if colour is None or len(colour) != len(p):
            base = getattr(getattr(mesh.visual, "material", None), "baseColorFactor", None)
            colour = np.tile(np.asarray(base[:3], float) / (255.0 if np.max(base[:3]) > 1 else 1.0)
                             if base is not None else _GRAY, (len(p), 1))
        else:
            colour = np.asarray(colour, float)[:, :3] / 255.0
        pts.append(p)
        nrm.append(mesh.face_normals[face])
        col.append(colour)
    return np.concatenate(pts), np.concatenate(nrm), np.concatenate(col)


def _close_gaps(rgb: np.ndarray, depth: np.ndarray, tol: float, rounds: int = 2):
    """Fill the gaps between splats: a pixel that at least 5 of its 8 neighbours are in front
    of by more than ``tol`` (m; an empty pixel counts as infinitely far) shows the nearest of
    them instead — a pixel of the front surface that no sample hit, whether the background or
    a surface behind showed through. At a silhouette at most 3-4 neighbours are in front, so
    outlines stay where they are."""
    h, w = depth.shape
    for _ in range(rounds):
        pad_d = np.pad(depth, 1, constant_values=-np.inf)
        pad_c = np.pad(rgb, ((1, 1), (1, 1), (0, 0)))
        shifts = [(dy, dx) for dy in (0, 1, 2) for dx in (0, 1, 2) if (dy, dx) != (1, 1)]
        nd = np.stack([pad_d[dy:dy + h, dx:dx + w] for dy, dx in shifts])
        in_front = (nd > depth + tol).sum(0)
        best = nd.argmax(0)
        hole = in_front >= 5
        if not hole.any():
            break
        yy, xx = np.nonzero(hole)
        dy, dx = np.array(shifts)[best[hole]].T
        rgb[hole] = pad_c[yy + dy, xx + dx]
        depth = depth.copy()
        depth[hole] = pad_d[yy + dy, xx + dx]
    return rgb, depth


def render_thumbnail(path, size: int = SIZE_PX, seed: int = 0) -> bytes:
    """A ``size`` × ``size`` px RGBA PNG of the model (.glb, or any mesh trimesh reads) at
    ``path``: its whole surface, seen from the front-right and above, on a transparent
    background. Deterministic for a given ``seed``.

    Raises
    ------
    ValueError
        If the file holds no triangle mesh.
    """
    from PIL import Image
    meshes = _surface(path)
    w = (3 * size) // 2                                  # rendered at 1.5×, reduced at the end
    pts, nrm, col = _samples(meshes, 2 * w * w, np.random.default_rng(seed))
    rot = _view_rotation()
    cam, ncam = pts @ rot.T, nrm @ rot.T
    lo, hi = cam[:, :2].min(0), cam[:, :2].max(0)
    scale = 0.9 * w / max(float(np.max(hi - lo)), 1e-12)
    centre = (lo + hi) / 2
    ix = np.clip(((cam[:, 0] - centre[0]) * scale + w / 2).astype(int), 0, w - 1)
    iy = np.clip((w / 2 - (cam[:, 1] - centre[1]) * scale).astype(int), 0, w - 1)
    pixel = iy * w + ix
    # The nearest sample per pixel (largest z: towards the viewer): a z-buffer in one pass.
    zbuf = np.full(w * w, -np.inf)
    np.maximum.at(zbuf, pixel, cam[:, 2])
    first = np.flatnonzero(cam[:, 2] >= zbuf[pixel])
    light = _LIGHT / np.linalg.norm(_LIGHT)
    shade = 0.3 + 0.7 * np.abs(ncam[first] @ light)
    rgb = np.zeros((w * w, 3))
    rgb[pixel[first]] = np.clip(col[first] * shade[:, None], 0, 1)
    depth = np.full(w * w, -np.inf)
    depth[pixel[first]] = cam[first, 2]
    rgb, depth = _close_gaps(rgb.reshape(w, w, 3), depth.reshape(w, w), tol=4.0 / scale)
    alpha = np.isfinite(depth).astype(float)
    rgba = (np.dstack([rgb, alpha]) * 255).round().astype(np.uint8)
    image = Image.fromarray(rgba, "RGBA").resize((size, size), Image.LANCZOS)
    out = io.BytesIO()
    image.save(out, format="PNG", optimize=True)
    return out.getvalue()


def draw_thumbnail(store, source) -> str | None:
    """Render the model ``source`` (a path, or a .glb file object) and store the PNG as a
    blob; its sha256, or None when the model cannot be drawn (logged; the catalog then shows
    a placeholder tile). Never raises for a bad model: a picture is never worth a failed job."""
    try:
        png = render_thumbnail(source)
    except Exception as err:                 # a model trimesh cannot draw
        import logging
        logging.getLogger(__name__).warning("thumbnail of %s: %s: %s", source, type(err).__name__, err)
        return None
    return store.put_chunks([png])[0]


def set_thumbnail(engine, model_id: str, sha256: str) -> None:
    """Record blob ``sha256`` as model ``model_id``'s picture."""
    from sqlalchemy import update

    from .db import Model, write_session
    with write_session(engine) as s:
        s.execute(update(Model).where(Model.id == model_id).values(thumbnail_sha256=sha256))


def attach_thumbnail(engine, store, model_id: str) -> str | None:
    """Draw model ``model_id``'s picture from its verified blob and record it (a model made
    before thumbnails, or whose worker was killed between storing it and drawing it); its
    sha256, or None."""
    from .db import Model, read_session
    with read_session(engine) as s:
        model = s.get(Model, model_id)
    if model is None:
        return None
    with store.open_verified(model.sha256) as f:
        sha256 = draw_thumbnail(store, f)
    if sha256 is not None:
        set_thumbnail(engine, model_id, sha256)
    return sha256
