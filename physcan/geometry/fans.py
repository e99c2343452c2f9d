"""Edges and vertex fans of a triangle mesh: the local test of a 2-manifold.

A closed 2-manifold has every edge in exactly two faces and the faces around each vertex
forming one fan (a disc). trimesh's ``is_watertight`` and manifold3d check the edges only,
so a vertex where two fans meet (two parts touching at a point, a pinch) passes both; the
fans are counted here.
"""
from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components


def edge_keys(f: np.ndarray):
    """Edges of faces (F, 3): the directed edge of each corner (3F, 2), one int64 key per
    undirected edge (E,), each corner's index into the keys (3F,), and each key's count (E,)."""
    e = np.stack([f, np.roll(f, -1, axis=1)], axis=2).reshape(-1, 2)
    n = int(f.max()) + 1 if len(f) else 1
    # one int64 per undirected edge: 1-D unique is far faster than unique rows
    key = np.minimum(e[:, 0], e[:, 1]) * n + np.maximum(e[:, 0], e[:, 1])
    uniq, inv, cnt = np.unique(key, return_inverse=True, return_counts=True)
    return e, uniq, inv.ravel(), cnt


def split_non_manifold_vertices(v: np.ndarray, f: np.ndarray):
    """Give each fan of faces around a vertex its own copy of the vertex.

    Returns (vertices (V', 3), faces (F, 3), copies added: one per extra fan). Two
    corners of one vertex are in the same fan when their faces share an edge through it
    (whatever the faces' orientation).
    """
    nf = len(f)
    e, _, inv, cnt = edge_keys(f)
    start = np.arange(3 * nf)
    end = np.roll(start.reshape(nf, 3), -1, axis=1).ravel()    # corner at e[h, 1]
    lo_first = e[:, 0] < e[:, 1]
    at_lo, at_hi = np.where(lo_first, start, end), np.where(lo_first, end, start)
    order = np.argsort(inv, kind="stable")
    pair = (inv[order][1:] == inv[order][:-1]) & (cnt[inv[order][1:]] == 2)
    h1, h2 = order[:-1][pair], order[1:][pair]
    rows = np.concatenate([at_lo[h1], at_hi[h1]])
    cols = np.concatenate([at_lo[h2], at_hi[h2]])
    g = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(3 * nf, 3 * nf))
    _, label = connected_components(g, directed=False)   # one label per fan
    vert_of_corner = f.ravel()
    # a fan is one connected set of corners, all at one vertex: its label names it
    uniq, first, inv_c = np.unique(label, return_index=True, return_inverse=True)
    split = len(uniq) - len(np.unique(vert_of_corner))
    return v[vert_of_corner[first]], inv_c.ravel().reshape(nf, 3).astype(np.int64), int(split)


def has_non_manifold_vertex(faces: np.ndarray) -> bool:
    """True if the faces around some vertex form more than one fan."""
    f = np.asarray(faces, dtype=np.int64)
    return len(f) > 0 and split_non_manifold_vertices(np.zeros((int(f.max()) + 1, 3)), f)[2] > 0
