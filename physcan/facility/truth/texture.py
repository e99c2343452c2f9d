"""Ground-truth contact texture: friction μ_e(x) along a path on the true surface (paper §6).

Truth, for grading and for the rubbing instrument only — no ``fit`` may call this module.
From ``obj.maps``: μ(x) is ``maps.mu``; the roughness row (a1, a2, σ, period_m) of the
surface under each cell of the grid s_k = kΔ (Δ = ``maps.roughness_step``) along the path's
arc coordinate s defines μ̃ there (a time-varying AR process, so a path across a region
boundary changes roughness where it changes friction):

    μ̃(k) = a1_k μ̃(k−1) + a2_k μ̃(k−2) + σ_k ε(k)  +  G σ_k sin(2π kΔ / period_k + φ)  (period_k > 0)

with the groove amplitude G = ``GROOVE_AMPLITUDE_PER_SIGMA``; μ_e(x) = μ(x) + μ̃(s(x)), μ̃ held
constant on each cell [kΔ, (k+1)Δ) of the arc coordinate s measured from the rub's planned
start point (the roughness is defined at the resolution Δ; a linear interpolation would add
an MA part that no AR(p) on the same step reproduces). The same realisation serves every stroke of one rub, so
forward and reverse strokes feel the same surface. Also the true surface normal (Phong
interpolation of crease-aware corner normals) and the true per-vertex model on a mesh.
"""
from __future__ import annotations

import numpy as np
import trimesh
from scipy.spatial import cKDTree

from physcan.contact_texture.ar import ar_to_reflection, stable_reflection
from physcan.contact_texture.model import ContactTexture

GROOVE_AMPLITUDE_PER_SIGMA = 2.0
CREASE_ANGLE_DEG = 30.0
_BURN_IN = 200
_FACING_CANDIDATES = 48    # nearest faces (by centroid) searched for one turned toward the probe
_CACHE: dict = {}


def _surface(obj):
    key = id(obj.surface_faces)
    if key not in _CACHE:
        tm = trimesh.Trimesh(obj.surface_vertices, obj.surface_faces, process=False)
        fn = np.asarray(tm.face_normals, dtype=np.float64)
        area = np.asarray(tm.area_faces, dtype=np.float64)
        f = np.asarray(obj.surface_faces)
        corner = np.zeros((len(f), 3, 3))
        cos_c = np.cos(np.radians(CREASE_ANGLE_DEG))
        inc = [[] for _ in range(len(obj.surface_vertices))]
        for fi, tri in enumerate(f):
            for v in tri:
                inc[v].append(fi)
        for fi, tri in enumerate(f):
            for c, v in enumerate(tri):
                g = np.asarray(inc[v])
                w = area[g] * (fn[g] @ fn[fi] > cos_c)
                n = w @ fn[g]
                corner[fi, c] = n / max(np.linalg.norm(n), 1e-30)
        _CACHE[key] = (tm, corner)
    return _CACHE[key]


def _frame(tm, corner, tri, closest):
    bary = trimesh.triangles.points_to_barycentric(tm.triangles[tri], closest)
    n = np.einsum("tc,tcj->tj", np.clip(bary, 0, 1), corner[tri])
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-30)


def _closest_facing(tm, pts, facing):
    """Closest points on faces whose normal has a positive component along ``facing`` (T, 3)."""
    key = ("centroids", id(tm))
    if key not in _CACHE:
        _CACHE[key] = cKDTree(np.asarray(tm.triangles_center))
    k = min(_FACING_CANDIDATES, len(tm.faces))
    _, cand = _CACHE[key].query(pts, k=k)
    cand = cand.reshape(len(pts), k)
    fn = np.asarray(tm.face_normals)
    T = len(pts)
    tris = tm.triangles[cand.ravel()]
    cp = trimesh.triangles.closest_point(tris, np.repeat(pts, k, axis=0)).reshape(T, k, 3)
    dist = np.linalg.norm(cp - pts[:, None], axis=2)
    dist[np.einsum("tkj,tj->tk", fn[cand], facing) <= 0] = np.inf
    j = np.argmin(dist, axis=1)
    ok = np.isfinite(dist[np.arange(T), j])
    return cp[np.arange(T), j], cand[np.arange(T), j], ok


def true_surface_frame(obj, points, facing=None) -> tuple[np.ndarray, np.ndarray]:
    """Closest points (T, 3) m on the true surface to ``points`` (T, 3) m and the true unit
    normals (T, 3) there (smooth within faces, sharp across creases > 30°).

    ``facing`` (3,) or (T, 3): the side the probe comes from (e.g. the mesh normal). Where the
    closest point's normal points away from it — the far side of a thin wall, the pot's rim —
    the closest point on a face turned toward ``facing`` is taken instead."""
    tm, corner = _surface(obj)
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    closest, _, tri = trimesh.proximity.closest_point(tm, pts)
    n = _frame(tm, corner, tri, closest)
    if facing is not None:
        fac = np.broadcast_to(np.asarray(facing, dtype=np.float64).reshape(-1, 3), pts.shape)
        bad = np.flatnonzero(np.sum(n * fac, axis=1) <= 0)
        if len(bad):
            cp, ft, ok = _closest_facing(tm, pts[bad], fac[bad])
            b = bad[ok]
            closest[b], tri[b] = cp[ok], ft[ok]
            n[b] = _frame(tm, corner, tri[b], closest[b])
    return closest, n


def simulate_roughness(row, step: float, n: int, rng: np.random.Generator) -> np.ndarray:
    """μ̃ on n grid points of spacing ``step`` m for roughness row(s) (a1, a2, σ, period_m):
    one row (4,) for the whole grid or one per grid point (n, 4); started in the stationary
    regime of the first row (burn-in), groove phase random."""
    rows = np.asarray(row, dtype=np.float64)
    rows = np.broadcast_to(rows.reshape(-1, 4), (n, 4)) if rows.size == 4 else rows.reshape(n, 4)
    full = np.concatenate([np.repeat(rows[:1], _BURN_IN, axis=0), rows])
    a1, a2, sigma, period = full.T
    e = rng.standard_normal(n + _BURN_IN) * sigma
    x = np.zeros(n + _BURN_IN)
    for k in range(2, n + _BURN_IN):
        x[k] = a1[k] * x[k - 1] + a2[k] * x[k - 2] + e[k]
    x = x[_BURN_IN:]
    phase = rng.uniform(0, 2 * np.pi)
    per = rows[:, 3]
    groove = np.where(per > 0, np.sin(2 * np.pi * np.arange(n) * step / np.where(per > 0, per, 1.0)
                                      + phase), 0.0)
    return x + GROOVE_AMPLITUDE_PER_SIGMA * rows[:, 2] * groove


def true_mu_e(obj, points, s, *, seed: int, center=None) -> np.ndarray:
    """True effective friction μ_e (T,) at surface ``points`` (T, 3) m with arc coordinate
    ``s`` (T,) m along one path (from the planned start point); ``seed`` fixes the rub's
    roughness realisation. Roughness parameters are those of the surface under each grid cell
    (the first point falling in it; empty cells take the nearest filled one), or, when
    ``center`` (3,) m is given, of that one point for the whole path."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    s = np.asarray(s, dtype=np.float64).ravel()
    step = float(obj.maps.roughness_step)
    s0 = np.floor(s.min() / step) * step
    n = int(np.ceil((s.max() - s0) / step)) + 2
    idx = np.clip(np.floor((s - s0) / step).astype(np.int64), 0, n - 1)
    if center is not None:
        rows = np.asarray(obj.maps.roughness(np.asarray(center, dtype=np.float64)[None]),
                          dtype=np.float64).reshape(4)
    else:
        cells, first = np.unique(idx, return_index=True)
        cell_rows = np.asarray(obj.maps.roughness(pts[first]), dtype=np.float64).reshape(-1, 4)
        near = np.clip(np.searchsorted(cells, np.arange(n)), 0, len(cells) - 1)
        left = np.clip(near - 1, 0, len(cells) - 1)
        pick = np.where(np.abs(cells[left] - np.arange(n)) < np.abs(cells[near] - np.arange(n)), left, near)
        rows = cell_rows[pick]
    grid = simulate_roughness(rows, step, n, np.random.default_rng(seed))
    return np.asarray(obj.maps.mu(pts), dtype=np.float64) + grid[idx]


def true_contact_texture(obj, mesh) -> ContactTexture:
    """The true per-vertex model on every vertex of ``mesh``'s finest level: μ and the AR(2)
    part (a1, a2, σ) of the map at the vertex position (the groove is not an AR(2) component
    and is listed in ``diagnostics['period_m']``)."""
    v = np.asarray(mesh.vertices, dtype=np.float64)
    mu = np.asarray(obj.maps.mu(v), dtype=np.float64)
    rough = np.asarray(obj.maps.roughness(v), dtype=np.float64).reshape(-1, 4)
    refl = np.zeros((len(v), 2))
    for i, (a1, a2, _, _) in enumerate(rough):
        try:
            refl[i] = ar_to_reflection([a1, a2])
        except ValueError:
            refl[i] = stable_reflection([a1, a2])
    return ContactTexture(
        vertex_ids=np.arange(len(v), dtype=np.uint32), mu=mu.astype(np.float32),
        reflection=refl.astype(np.float32), order=np.full(len(v), 2, np.uint8),
        sigma=rough[:, 2].astype(np.float32), step=float(obj.maps.roughness_step),
        measured=np.ones(len(v), np.uint8),
        diagnostics={"source": "truth", "a": rough[:, :2].tolist(),
                     "period_m": rough[:, 3].tolist(),
                     "region": np.asarray(obj.maps.region(v)).astype(int).tolist()})
