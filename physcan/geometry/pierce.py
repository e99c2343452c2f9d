"""Normal piercing: move points onto a reference surface along a line (paper §4).

This is the placement step of displaced subdivision surfaces (Lee, Moreton, Hoppe,
SIGGRAPH 2000, §4.2) and normal meshes (Guskov et al. 2000): each new vertex casts a
line along ± its interpolated normal and lands on the nearest intersection with the
reference surface within a reach; where the line meets nothing (a hole in a raw scan,
a reach too short) the vertex falls back to the closest point on the surface.

Intersections are exact Möller–Trumbore tests (Möller & Trumbore 1997) against the
candidate triangles an R-tree (``rtree``, via trimesh) returns for each segment's
bounding box, vectorized over all (segment, triangle) pairs: 8k segments on a
20k-triangle surface take a fraction of a second.
"""
from __future__ import annotations

import numpy as np
import trimesh

# Barycentric slack, so that a line through an edge or a vertex still hits one of the
# triangles sharing it.
_BARY_TOL = 1e-9
# Segment pieces queried in the R-tree, in mean reference edge lengths, and at most this many.
_CHUNK_EDGES = 4.0
_MAX_CHUNKS = 256


def pierce_surface(
    points: np.ndarray,
    directions: np.ndarray,
    ref_vertices: np.ndarray,
    ref_faces: np.ndarray,
    max_distance: float | np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Nearest intersection of each line ``points + t · directions`` with a surface.

    Parameters
    ----------
    points : (P, 3) float, m
        Line origins (the unpierced vertex positions).
    directions : (P, 3) float
        Line directions (need not be unit; the sign does not matter: both ways are cast).
    ref_vertices : (V, 3) float, m
        Reference surface vertices (may be a raw, open, messy scan mesh).
    ref_faces : (F, 3) int
        Reference surface triangles.
    max_distance : float or (P,) float, m, optional
        Reach: intersections farther than this from the origin are ignored. Default
        10 % of the reference bounding-box diagonal.

    Returns
    -------
    positions : (P, 3) float64, m
        The nearest intersection within reach (the smallest |t|), or else the closest
        point on the reference surface.
    hit_mask : (P,) bool
        True where a line hit the surface within reach; False where the closest point
        was used (including zero directions).

    Raises
    ------
    ValueError
        On shapes that are not (P, 3) / (F, 3), face indices out of range, or a
        non-positive ``max_distance``.
    """
    o = np.asarray(points, dtype=np.float64)
    d = np.asarray(directions, dtype=np.float64)
    rv = np.asarray(ref_vertices, dtype=np.float64)
    rf = np.asarray(ref_faces, dtype=np.int64)
    for name, a in (("points", o), ("directions", d), ("ref_vertices", rv), ("ref_faces", rf)):
        if a.ndim != 2 or a.shape[1] != 3:
            raise ValueError(f"{name} must have shape (N, 3); got {a.shape}")
    if d.shape != o.shape:
        raise ValueError(f"directions must match points' shape {o.shape}; got {d.shape}")
    if len(rf) == 0:
        raise ValueError("ref_faces is empty; the reference surface needs at least one triangle")
    if rf.min() < 0 or rf.max() >= len(rv):
        raise ValueError(f"ref_faces index vertices in [{rf.min()}, {rf.max()}]; allowed: [0, {len(rv)})")
    if max_distance is None:
        max_distance = 0.1 * float(np.linalg.norm(np.ptp(rv, axis=0)))
    reach = np.broadcast_to(np.asarray(max_distance, dtype=np.float64), (len(o),)).copy()
    if np.any(~(reach > 0)):
        raise ValueError(f"max_distance must be > 0 m; got min {reach.min()!r}")

    mesh = trimesh.Trimesh(rv, rf, process=False, validate=False)
    positions = o.copy()
    hit = np.zeros(len(o), dtype=bool)
    if len(o) == 0:
        return positions, hit
    norm = np.linalg.norm(d, axis=1)
    cast = norm > 0
    u = np.zeros_like(d)
    u[cast] = d[cast] / norm[cast, None]

    t_hit = _nearest_hits(o, u, reach, cast, mesh)
    hit = np.isfinite(t_hit)
    positions[hit] = o[hit] + t_hit[hit, None] * u[hit]
    if np.any(~hit):
        closest, _, _ = trimesh.proximity.closest_point(mesh, o[~hit])
        positions[~hit] = closest
    return positions, hit


def _candidate_pairs(o, u, reach, mesh) -> tuple[np.ndarray, np.ndarray]:
    """(line, triangle) pairs whose bounding boxes overlap.

    A long segment's box holds many triangles it never meets, so each segment is cut
    into pieces about ``_CHUNK_EDGES`` reference edges long and the pieces are queried.
    """
    chunk = _CHUNK_EDGES * float(np.mean(mesh.edges_unique_length))
    n = np.clip(np.ceil(2.0 * reach / chunk), 1, _MAX_CHUNKS).astype(np.int64)
    line = np.repeat(np.arange(len(o)), n)
    k = np.arange(len(line)) - np.repeat(np.cumsum(n) - n, n)
    step = (2.0 * reach / n)[line]
    a = o[line] + ((-reach[line] + k * step)[:, None]) * u[line]
    b = a + step[:, None] * u[line]
    pad = 1e-9 * float(np.linalg.norm(mesh.extents))
    ids, counts = mesh.triangles_tree.intersection_v(np.minimum(a, b) - pad, np.maximum(a, b) + pad)
    ids = ids.astype(np.int64)
    line = np.repeat(line, counts.astype(np.int64))
    if np.any(n > 1):
        key = np.unique(line * len(mesh.faces) + ids)
        line, ids = key // len(mesh.faces), key % len(mesh.faces)
    return line, ids


def _nearest_hits(o, u, reach, cast, mesh) -> np.ndarray:
    """Signed parameter t of the nearest hit per line within reach (inf where none)."""
    t_best = np.full(len(o), np.inf)
    rays = np.flatnonzero(cast)
    if len(rays) == 0:
        return t_best
    ray, ids = _candidate_pairs(o[rays], u[rays], reach[rays], mesh)
    if len(ids) == 0:
        return t_best
    ray = rays[ray]
    tri = mesh.triangles[ids]
    v0, e1, e2 = tri[:, 0], tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
    dr = u[ray]
    pvec = np.cross(dr, e2)
    det = np.einsum("ij,ij->i", e1, pvec)
    scale = np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1)
    ok = np.abs(det) > 1e-12 * scale  # lines parallel to the triangle never count as hits
    inv = np.zeros_like(det)
    inv[ok] = 1.0 / det[ok]
    tvec = o[ray] - v0
    bu = np.einsum("ij,ij->i", tvec, pvec) * inv
    qvec = np.cross(tvec, e1)
    bw = np.einsum("ij,ij->i", dr, qvec) * inv
    t = np.einsum("ij,ij->i", e2, qvec) * inv
    ok &= (bu >= -_BARY_TOL) & (bw >= -_BARY_TOL) & (bu + bw <= 1 + _BARY_TOL)
    ok &= np.abs(t) <= reach[ray]
    # Only front-facing hits (surface normal along the line's outward normal: det < 0 here,
    # since det = −u·(e1 × e2)). On a thin wall the nearest hit is often the far side of
    # the wall, facing the other way; landing there folds the mesh inside out.
    ok &= det < 0
    if not np.any(ok):
        return t_best
    ray, t = ray[ok], t[ok]
    order = np.lexsort((np.abs(t), ray))
    ray, t = ray[order], t[order]
    first = np.ones(len(ray), dtype=bool)
    first[1:] = ray[1:] != ray[:-1]
    t_best[ray[first]] = t[first]
    return t_best
