"""1:4 midpoint subdivision with subdivision connectivity (paper §4).

Each triangle (a, b, c) is split into four by one new vertex per edge. The old vertices
keep their indices and come first; the new vertices follow, one per unique edge, in the
lexicographic order of the edge's sorted endpoint pair (``unique_edges``), so the order
depends only on the mesh's edge set, not on the order of its faces. On a closed
manifold, V_{l+1} = V_l + E_l and F_{l+1} = 4 F_l; for genus 0 that is V_{l+1} = 4 V_l − 6.
"""
from __future__ import annotations

import numpy as np


def unique_edges(faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unique undirected edges of a triangle mesh and each face's edge ids.

    Parameters
    ----------
    faces : (F, 3) int
        Triangles.

    Returns
    -------
    edges : (E, 2) int64
        Endpoint pairs with ``edges[:, 0] < edges[:, 1]``, sorted lexicographically.
    face_edges : (F, 3) int64
        Edge id of each face's edges (b, c), (c, a), (a, b) — the edge opposite corner k.
    """
    f = np.asarray(faces, dtype=np.int64)
    # directed edges opposite corner 0, 1, 2
    e = np.stack([f[:, [1, 2]], f[:, [2, 0]], f[:, [0, 1]]], axis=1).reshape(-1, 2)
    e.sort(axis=1)
    edges, inverse = np.unique(e, axis=0, return_inverse=True)
    return edges, inverse.reshape(-1, 3)


def subdivide_midpoint(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Split every triangle into four at its edge midpoints.

    Parameters
    ----------
    vertices : (V, 3) float, m
        Positions.
    faces : (F, 3) int
        Triangles, counter-clockwise seen from outside.

    Returns
    -------
    vertices : (V + E, 3) float64, m
        The old vertices unchanged at indices 0…V−1, then the midpoint of edge k
        (of ``unique_edges(faces)``) at index V + k.
    faces : (4 F, 3) int64
        Face i's children are rows 4i…4i+3: the corners at a, b, c, then the centre
        triangle; the orientation of the parent is kept.

    Raises
    ------
    ValueError
        If ``vertices`` is not (V, 3) or ``faces`` is not (F, 3) with indices in [0, V).
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3:
        raise ValueError(f"vertices must have shape (V, 3); got {v.shape}")
    if f.ndim != 2 or f.shape[1] != 3:
        raise ValueError(f"faces must have shape (F, 3); got {f.shape}")
    if len(f) and (f.min() < 0 or f.max() >= len(v)):
        raise ValueError(f"faces index vertices in [{f.min()}, {f.max()}]; allowed: [0, {len(v)})")
    edges, fe = unique_edges(f)
    v2 = np.concatenate([v, 0.5 * (v[edges[:, 0]] + v[edges[:, 1]])])
    n = len(v)
    a, b, c = f[:, 0].astype(np.int64), f[:, 1].astype(np.int64), f[:, 2].astype(np.int64)
    mbc, mca, mab = n + fe[:, 0], n + fe[:, 1], n + fe[:, 2]
    children = np.stack(
        [
            np.stack([a, mab, mca], axis=1),
            np.stack([mab, b, mbc], axis=1),
            np.stack([mca, mbc, c], axis=1),
            np.stack([mab, mbc, mca], axis=1),
        ],
        axis=1,
    )
    return v2, children.reshape(-1, 3)
