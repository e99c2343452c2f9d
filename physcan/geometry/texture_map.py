"""Texture map from calibrated color images (paper §4, "Texture").

The finest mesh is projected into every image; a triangle counts as seen when it faces
the camera, projects inside the image and is the first surface on the camera's ray to
its centroid (visibility test by ray casting, Embree via trimesh). Each seen
(triangle, image) pair scores its image area × cos(view, normal); the best image gets
the triangle, as in the paper. The images' global brightness is equalised (one gain per
image, least squares on the log luminance of triangles seen twice), and to hide seams
the texels blend the images with weights (score / best score)⁴ interpolated from the
triangle's vertices, so neighbouring triangles that chose different images meet without
a brightness step.

The atlas gives each finest-level triangle its own ``cell_px``² cell (a right triangle
inset 1.5 px, the rest of the cell filled from the nearest triangle point as a gutter),
so texture coordinates are per triangle corner: ``corner_uv`` (F, 3, 2). MultiresMesh's
per-vertex ``uv`` cannot hold that (its vertex numbering is nested across levels):
``split_corners`` turns it into a render mesh with seam vertices duplicated.
"""
from __future__ import annotations

import io

import numpy as np
import trimesh
from PIL import Image

from physcan.bundle.scan_records import from_srgb8, to_srgb8

_INSET = 1.5  # px between a triangle and its cell border


def texture_map(mesh, images: list, cameras: list, *, cell_px: int = 8) -> tuple[np.ndarray, bytes]:
    """Per-corner texture coordinates and an atlas PNG for the finest level.

    Parameters
    ----------
    mesh : MultiresMesh
    images : list of ColorImage (``camera`` ids, rgb (H, W, 3) uint8 sRGB)
    cameras : list of Camera
    cell_px : int ≥ 6, atlas cell size per triangle, px

    Returns
    -------
    corner_uv : (F_L, 3, 2) float32, glTF convention (u right, v down, in [0, 1])
    texture_png : bytes, sRGB

    Raises
    ------
    ValueError
        On no images, an image naming an unknown camera, or an image whose size does not
        match its camera's calibration.
    """
    if not images:
        raise ValueError("images is empty; a texture map needs at least one color image")
    cams = {int(c.id): c for c in cameras}
    for k, im in enumerate(images):
        if int(im.camera) not in cams:
            raise ValueError(f"images[{k}].camera = {im.camera!r} is not among the camera ids {sorted(cams)}")
        c = cams[int(im.camera)]
        c.validate(f"camera {c.id}")
        if np.shape(im.rgb) != (c.height, c.width, 3):
            raise ValueError(f"images[{k}] is {np.shape(im.rgb)} but camera {c.id} is calibrated for "
                             f"({c.height}, {c.width}, 3); the calibration does not match the image size")
    if int(cell_px) < 6:
        raise ValueError(f"cell_px must be ≥ 6; got {cell_px!r}")
    v, f = mesh.level(-1)
    v, f = np.asarray(v, np.float64), np.asarray(f, np.int64)
    tm = trimesh.Trimesh(v, f, process=False)
    cen, fn = tm.triangles_center, tm.face_normals
    lin = [from_srgb8(im.rgb) for im in images]
    score = np.zeros((len(images), len(f)))
    lum = np.full((len(images), len(f)), np.nan)
    for i, im in enumerate(images):
        score[i], lum[i] = _score(tm, cen, fn, cams[int(im.camera)], lin[i])
    gains = _gains(score, lum)
    best = score.max(axis=0)
    wf = np.where(best > 0, (score / np.maximum(best, 1e-30)) ** 4, 0.0)  # (I, F)
    wv = np.zeros((len(images), len(v)))
    cnt = np.zeros(len(v))
    for k in range(3):
        np.add.at(wv.T, f[:, k], wf.T)
        np.add.at(cnt, f[:, k], 1.0)
    wv /= np.maximum(cnt, 1.0)
    cols = int(np.ceil(np.sqrt(len(f))))
    size = cols * cell_px
    corner_px, bary, face_of, texel = _atlas_layout(len(f), cols, cell_px)
    pts = np.einsum("nk,nkj->nj", bary, v[f[face_of]])
    acc = np.zeros((len(texel), 3))
    wsum = np.zeros(len(texel))
    for i, im in enumerate(images):
        seen = score[i, face_of] > 0
        if not np.any(seen):
            continue
        w = np.einsum("nk,nk->n", bary[seen], wv[i][f[face_of[seen]]])
        uv, _ = cams[int(im.camera)].project(pts[seen])
        acc[seen] += (w * gains[i])[:, None] * _bilinear(lin[i], uv)
        wsum[seen] += w
    color = np.where(wsum[:, None] > 0, acc / np.maximum(wsum, 1e-30)[:, None], 0.5)
    atlas = np.zeros((size, size, 3))
    atlas[texel[:, 1], texel[:, 0]] = color
    buf = io.BytesIO()
    Image.fromarray(to_srgb8(atlas)).save(buf, format="PNG")
    return (corner_px / size).astype(np.float32), buf.getvalue()


def split_corners(vertices: np.ndarray, faces: np.ndarray, corner_uv: np.ndarray):
    """A render mesh with one vertex per distinct (vertex, uv) pair.

    Returns vertices (V', 3), faces (F, 3) int64, uv (V', 2) float32 and ``source`` (V',)
    int64, the original vertex of each new one.
    """
    f = np.asarray(faces, dtype=np.int64)
    key = np.concatenate([f.reshape(-1, 1).astype(np.float64), np.asarray(corner_uv, np.float64).reshape(-1, 2)], 1)
    uniq, inv = np.unique(key, axis=0, return_inverse=True)
    src = uniq[:, 0].astype(np.int64)
    return np.asarray(vertices)[src], inv.reshape(-1, 3), uniq[:, 1:].astype(np.float32), src


def _score(tm, cen, fn, cam, img):
    """Image area × cos per face (0 where unseen) and the face centroid's luminance."""
    c = cam.center()
    to_cam = c - cen
    dist = np.linalg.norm(to_cam, axis=1)
    cos = np.einsum("ij,ij->i", fn, to_cam) / dist
    uvc, depth = cam.project(cen)
    inside = (depth > 0) & (uvc[:, 0] >= 0) & (uvc[:, 0] <= cam.width - 1) & (uvc[:, 1] >= 0) & (uvc[:, 1] <= cam.height - 1)
    cand = np.flatnonzero(inside & (cos > 0.1))
    score = np.zeros(len(cen))
    lum = np.full(len(cen), np.nan)
    if len(cand) == 0:
        return score, lum
    dirs = -to_cam[cand] / dist[cand, None]
    first = tm.ray.intersects_first(np.repeat(c[None], len(cand), 0), dirs)
    vis = cand[first == cand]
    uvv, _ = cam.project(tm.vertices)
    t = uvv[tm.faces[vis]]
    area = 0.5 * np.abs(np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]))
    score[vis] = area * cos[vis]
    lum[vis] = _bilinear(img, uvc[vis]) @ np.array([0.2126, 0.7152, 0.0722])
    return score, lum


def _gains(score, lum):
    """One brightness gain per image: log g_i − log g_j = log(L_j / L_i) on shared faces, mean log g = 0."""
    n = len(score)
    rows, rhs = [], []
    best = np.argmax(score, axis=0)
    for i in range(n):
        shared = (score[i] > 0) & (score[best, np.arange(score.shape[1])] > 0) & (best != i) & (lum[i] > 1e-3)
        for j in np.unique(best[shared]):
            s = shared & (best == j) & (lum[j] > 1e-3)
            if s.sum() < 20:
                continue
            r = np.zeros(n)
            r[i], r[j] = 1.0, -1.0
            rows.append(r)
            rhs.append(float(np.median(np.log(lum[j, s] / lum[i, s]))))
    rows.append(np.ones(n))
    rhs.append(0.0)
    sol, *_ = np.linalg.lstsq(np.array(rows), np.array(rhs), rcond=None)
    return np.exp(sol)


def _atlas_layout(n_faces, cols, cell):
    """Corner pixels (F, 3, 2) and, per texel of every cell, clamped barycentrics (T, 3),
    its face (T,) and its pixel (T, 2) (x, y)."""
    k = np.arange(n_faces)
    origin = np.stack([k % cols, k // cols], axis=1) * cell
    tri = np.array([[_INSET, _INSET], [cell - _INSET, _INSET], [_INSET, cell - _INSET]])
    corner = origin[:, None, :] + tri[None]
    gx, gy = np.meshgrid(np.arange(cell) + 0.5, np.arange(cell) + 0.5)
    local = np.stack([gx.ravel(), gy.ravel()], axis=1)  # texel centres in a cell
    leg = cell - 2 * _INSET
    b1 = np.clip((local[:, 0] - _INSET) / leg, 0.0, 1.0)
    b2 = np.clip((local[:, 1] - _INSET) / leg, 0.0, 1.0)
    over = b1 + b2 > 1.0
    s = np.where(over, b1 + b2, 1.0)
    b1, b2 = b1 / s, b2 / s
    bary = np.stack([1.0 - b1 - b2, b1, b2], axis=1)
    face_of = np.repeat(k, len(local))
    texel = (origin[face_of] + np.tile(local - 0.5, (n_faces, 1))).astype(np.int64)
    return corner, np.tile(bary, (n_faces, 1)), face_of, texel


def _bilinear(img, uv):
    """Sample img (H, W, C) at (P, 2) (col, row) pixel coordinates, clamped to the image."""
    h, w = img.shape[:2]
    x = np.clip(uv[:, 0], 0, w - 1)
    y = np.clip(uv[:, 1], 0, h - 1)
    x0, y0 = np.minimum(np.floor(x).astype(int), w - 2), np.minimum(np.floor(y).astype(int), h - 2)
    fx, fy = (x - x0)[:, None], (y - y0)[:, None]
    return ((1 - fx) * (1 - fy) * img[y0, x0] + fx * (1 - fy) * img[y0, x0 + 1]
            + (1 - fx) * fy * img[y0 + 1, x0] + fx * fy * img[y0 + 1, x0 + 1])


def split_corners_nested(vertices: np.ndarray, faces: np.ndarray, corner_uv: np.ndarray):
    """Like ``split_corners``, but render vertex i is mesh vertex i for i < V (with one of
    its corners' uv), and the extra seam copies follow, so mesh vertex ids stay render ids.

    Returns render vertices (V', 3), faces (F, 3) int64, uv (V', 2) float32 and
    ``source`` (V',) int64 with ``source[:V] = arange(V)``.
    """
    v = np.asarray(vertices)
    f = np.asarray(faces, dtype=np.int64)
    cuv = np.asarray(corner_uv, dtype=np.float32).reshape(-1, 2)
    key = np.concatenate([f.reshape(-1, 1).astype(np.float64), cuv.astype(np.float64)], 1)
    uniq, inv = np.unique(key, axis=0, return_inverse=True)
    src = uniq[:, 0].astype(np.int64)
    first = np.ones(len(uniq), bool)
    first[1:] = src[1:] != src[:-1]          # uniq is sorted by vertex id first
    new_id = np.empty(len(uniq), dtype=np.int64)
    new_id[first] = src[first]
    extra = np.flatnonzero(~first)
    new_id[extra] = len(v) + np.arange(len(extra))
    uv = np.zeros((len(v) + len(extra), 2), dtype=np.float32)
    source = np.concatenate([np.arange(len(v)), src[extra]])
    uv[new_id] = uniq[:, 1:].astype(np.float32)
    return v[source], new_id[inv.ravel()].reshape(-1, 3), uv, source
