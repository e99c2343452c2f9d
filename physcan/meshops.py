"""Mesh-graph interpolation shared by the modalities: fill unmeasured vertices from measured ones.
Used for per-vertex contact-texture models (paper §6) and modal gains (§7) alike.

Default (``geodesic_fill``): inverse-square-distance weights over the ``GEODESIC_K`` nearest
measured vertices, distance measured along the mesh's edge graph (so a value never leaks
through a thin wall, e.g. from a pot's glazed inside to its unglazed outside). Weights are
non-negative and sum to one, so the result is a convex combination of measured values: μ stays
in the measured range, σ positive, reflection coefficients in (−1, 1) (stable filters). It
keeps region boundaries where the rubs put them; the harmonic fill below blurs sparse
samples into a near-uniform field (on a 2,400-vertex level with 135 rubs, every unmeasured
value drifted to the global mean, with dark dimples at the rubs).

Alternative (``harmonic_fill``): harmonic interpolation on the finest level's edge graph: each unmeasured value is the mean
of its neighbours, measured values fixed. The solution is a convex combination of measured
values (the system is an M-matrix whose rows sum to one), so μ stays in the measured range,
σ stays positive and reflection coefficients stay in (−1, 1): every filled filter is stable.
A vertex in a component with no measurement gets the global mean (tiny regulariser ε).
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.sparse.csgraph import dijkstra

_EPS = 1e-9
GEODESIC_K = 4


def mesh_adjacency(mesh, level: int = -1) -> sp.csr_matrix:
    """Symmetric 0/1 vertex adjacency (V_l, V_l) of mesh level ``level``."""
    v, f = mesh.level(level)
    f = np.asarray(f, dtype=np.int64)
    i = np.concatenate([f[:, 0], f[:, 1], f[:, 2]])
    j = np.concatenate([f[:, 1], f[:, 2], f[:, 0]])
    A = sp.coo_matrix((np.ones(len(i)), (i, j)), shape=(len(v), len(v))).tocsr()
    A = ((A + A.T) > 0).astype(np.float64)
    return A.tocsr()


def harmonic_fill(adjacency, known_ids, known_values) -> np.ndarray:
    """Values (V, C) on every vertex: ``known_values`` (K, C) at ``known_ids`` (K,), the rest
    harmonic (discrete Laplace equation), a convex combination of the known values."""
    A = sp.csr_matrix(adjacency)
    V = A.shape[0]
    kv = np.asarray(known_values, dtype=np.float64)
    kv = kv.reshape(len(kv), -1)
    ids = np.asarray(known_ids, dtype=np.int64)
    out = np.zeros((V, kv.shape[1]))
    if len(ids) == 0:
        raise ValueError("harmonic_fill needs at least one known vertex")
    out[ids] = kv
    unk = np.setdiff1d(np.arange(V), ids)
    if len(unk) == 0:
        return out
    deg = np.asarray(A.sum(axis=1)).ravel()
    L = (sp.diags(deg) - A).tocsr()
    Luu = L[unk][:, unk] + _EPS * sp.identity(len(unk))
    rhs = -(L[unk][:, ids] @ kv) + _EPS * kv.mean(axis=0)[None]
    sol = spla.splu(Luu.tocsc()).solve(rhs)
    out[unk] = sol
    return out


def edge_lengths(mesh, level: int = -1) -> sp.csr_matrix:
    """Symmetric sparse matrix (V_l, V_l) of edge lengths (m) of mesh level ``level``."""
    v, _ = mesh.level(level)
    A = mesh_adjacency(mesh, level).tocoo()
    x = np.asarray(v, dtype=np.float64)
    d = np.linalg.norm(x[A.row] - x[A.col], axis=1)
    return sp.csr_matrix((np.maximum(d, 1e-12), (A.row, A.col)), shape=A.shape)


def geodesic_fill(lengths, known_ids, known_values, k: int = GEODESIC_K) -> np.ndarray:
    """Values (V, C) on every vertex: ``known_values`` (K, C) at ``known_ids`` (K,), elsewhere
    the 1/d² weighted mean over the ``k`` nearest known vertices along the graph ``lengths``
    (from ``edge_lengths``). A vertex no known vertex reaches gets the mean of the known values."""
    ids = np.asarray(known_ids, dtype=np.int64)
    kv = np.asarray(known_values, dtype=np.float64)
    kv = kv.reshape(len(kv), -1)
    if len(ids) == 0:
        raise ValueError("geodesic_fill needs at least one known vertex")
    D = dijkstra(sp.csr_matrix(lengths), directed=False, indices=ids)   # (K, V)
    V = D.shape[1]
    k = min(int(k), len(ids))
    near = np.argpartition(D, k - 1, axis=0)[:k] if k < len(ids) else np.tile(np.arange(len(ids))[:, None], (1, V))
    d = np.take_along_axis(D, near, axis=0)                               # (k, V)
    w = np.where(np.isfinite(d), 1.0 / np.maximum(d, 1e-9) ** 2, 0.0)
    tot = w.sum(axis=0)
    out = np.einsum("kv,kvc->vc", w, kv[near]) / np.maximum(tot, 1e-300)[:, None]
    out[tot == 0] = kv.mean(axis=0)
    out[ids] = kv
    return out


def nearest_source(faces: np.ndarray, vertex_count: int, sources: np.ndarray) -> np.ndarray:
    """For every vertex, the index into ``sources`` of the nearest source in edge hops.

    A multi-source breadth-first search in the exact traversal order of the viewer's
    ``VertexGraph.nearestSource`` (viewer/src/model/VertexGraph.ts): sources in the given
    order, neighbours in face order, so both languages break ties identically.

    Parameters
    ----------
    faces : (F, 3) int, triangles; vertex_count : int, V
    sources : (K,) int vertex ids

    Returns
    -------
    (V,) int64, −1 where no source is reachable.
    """
    faces = np.asarray(faces, dtype=np.int64)
    a = faces.reshape(-1)
    b = faces[:, [1, 2, 0]].reshape(-1)
    # CSR with neighbours in the order VertexGraph fills them: per face, per edge, a→b then b→a
    ends = np.empty(2 * len(a), dtype=np.int64)
    starts = np.empty_like(ends)
    starts[0::2], ends[0::2] = a, b
    starts[1::2], ends[1::2] = b, a
    order = np.argsort(starts, kind="stable")
    nb = ends[order]
    off = np.zeros(vertex_count + 1, dtype=np.int64)
    np.add.at(off, starts + 1, 1)
    off = np.cumsum(off)
    out = np.full(vertex_count, -1, dtype=np.int64)
    queue = []
    for k, v in enumerate(np.asarray(sources, dtype=np.int64)):
        if v < vertex_count and out[v] < 0:
            out[v] = k
            queue.append(int(v))
    head = 0
    while head < len(queue):
        v = queue[head]
        head += 1
        for w in nb[off[v]:off[v + 1]]:
            if out[w] < 0:
                out[w] = out[v]
                queue.append(int(w))
    return out
