"""Models for vertices that were not rubbed: from the rubs' friction profiles, region-aware (paper §6).

"Vertices not rubbed get models interpolated from neighbours." A 10 mm rub measures friction
along its whole path, not only at its vertex: every homogeneous stretch of it (between the
creases and friction steps ``segment.find_changes`` found) is a friction measurement at the
points it covered. On a surface with crisp region boundaries (glazed / unglazed clay), the
best guess for an unrubbed vertex is the stretch measured closest to it — a Voronoi
(nearest-neighbour) classification on a sample ~10× denser than the rubbed vertices, which
never blends the two sides of a boundary into a friction that exists nowhere.

1. μ (``profile_fill``): the μ of the stretch whose profile point is nearest (Euclidean)
   among those on the same side of the surface (stretch normal · vertex normal > 0, so a
   value never crosses a thin wall) within ``radius``; elsewhere the geodesic fill.
2. Roughness (``region_aware_fill``): the 1/d² geodesic mean over the ``k`` nearest rubbed
   vertices whose μ matches the vertex's μ within ``tol`` (the same region), all ``k`` when
   none does. Weights are non-negative and sum to one, so reflection coefficients stay in
   (−1, 1) (stable filters) and σ ≥ 0.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import cKDTree

PROFILE_CANDIDATES = 16


def profile_fill(points, values, normals, X, Xn, radius: float):
    """μ at vertices from the nearest profile point on the same side of the surface.

    Parameters
    ----------
    points : (M, 3) m, profile points of the rubs' stretches; values : (M,) their μ
    normals : (M, 3) unit, the stretch's measured normal (force bisector)
    X : (V, 3) m vertices; Xn : (V, 3) unit vertex normals; radius : float, m, largest distance used

    Returns
    -------
    (values (V,), found (V,) bool, distance (V,) m — inf where none was found)
    """
    P = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    V = len(X)
    out, dist = np.zeros(V), np.full(V, np.inf)
    if len(P) == 0:
        return out, np.zeros(V, bool), dist
    k = min(PROFILE_CANDIDATES, len(P))
    d, j = cKDTree(P).query(np.asarray(X, dtype=np.float64), k=k)
    d, j = d.reshape(V, k), j.reshape(V, k)
    same = np.einsum("vkc,vc->vk", np.asarray(normals, float)[j], np.asarray(Xn, float)) > 0
    d = np.where(same & (d <= radius), d, np.inf)
    best = np.argmin(d, axis=1)
    dist = d[np.arange(V), best]
    found = np.isfinite(dist)
    out[found] = np.asarray(values, float)[j[np.arange(V), best]][found]
    return out, found, dist


def region_aware_fill(lengths, known_ids, known_values, known_mu, target_mu, *, k: int = 4,
                      tol: float = 0.02) -> np.ndarray:
    """Values (V, C) everywhere: known rows at ``known_ids`` (K,), elsewhere the 1/d² geodesic
    mean of the ``k`` nearest known vertices (graph ``lengths``, as ``meshops.edge_lengths``)
    whose ``known_mu`` (K,) lies within ``tol`` of ``target_mu`` (V,), or of all k if none."""
    ids = np.asarray(known_ids, dtype=np.int64)
    kv = np.asarray(known_values, dtype=np.float64).reshape(len(ids), -1)
    D = dijkstra(sp.csr_matrix(lengths), directed=False, indices=ids)     # (K, V)
    V = D.shape[1]
    k = min(int(k), len(ids))
    near = np.argpartition(D, k - 1, axis=0)[:k] if k < len(ids) else np.tile(
        np.arange(len(ids))[:, None], (1, V))
    d = np.take_along_axis(D, near, axis=0)                                 # (k, V)
    w = np.where(np.isfinite(d), 1.0 / np.maximum(d, 1e-9) ** 2, 0.0)
    match = np.abs(np.asarray(known_mu, float)[near] - np.asarray(target_mu, float)[None]) <= tol
    any_match = np.any(match & (w > 0), axis=0)
    w = np.where(any_match[None], w * match, w)
    tot = w.sum(axis=0)
    out = np.einsum("kv,kvc->vc", w, kv[near]) / np.maximum(tot, 1e-300)[:, None]
    out[tot == 0] = kv.mean(axis=0)
    out[ids] = kv
    return out
