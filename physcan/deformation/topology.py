"""Mesh relations the deformation model needs on one MultiresMesh level (paper §5).

Vertex one-rings, the parent edge of each odd vertex (subdivision connectivity, §4), the
fixture's vertices, and a quadrature of the vertex hat functions φ_i (the paper distributes
a vertex traction "linearly over the area as a hat function located at the vertex").
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ..geometry.model import MultiresMesh

#: centroids of the 9 sub-triangles of a 3 × 3 split, in barycentric coordinates; with equal
#: weights 1/9 they integrate linear functions exactly (so Σ_s w_s φ_i = vertex area A_i).
_K = 3
HAT_BARY = np.array([[(i + 1 / 3) / _K, (j + 1 / 3) / _K, 1 - (i + j + 2 / 3) / _K]
                     for i in range(_K) for j in range(_K - i)]
                    + [[(i + 2 / 3) / _K, (j + 2 / 3) / _K, 1 - (i + j + 4 / 3) / _K]
                       for i in range(_K - 1) for j in range(_K - 1 - i)])


def check_level(mesh: MultiresMesh, level: int, name: str = "level") -> int:
    """``level`` as a non-negative int, or ValueError naming the allowed range."""
    if not isinstance(mesh, MultiresMesh):
        raise ValueError(f"mesh must be a MultiresMesh, got {type(mesh).__name__}")
    if not isinstance(level, (int, np.integer)) or not 0 <= level < mesh.levels:
        raise ValueError(f"{name}={level!r}; allowed: an int in [0, {mesh.levels - 1}]")
    return int(level)


def support_vertices(mesh: MultiresMesh, level: int, tol: float | None = None) -> np.ndarray:
    """Ids (n_f,) int64 of level-``level`` vertices on the fixture (z ≤ tol, the support at z = 0).

    ``tol`` defaults to 1 % of the mesh's height (m): the rig knows where its fixture is.
    """
    v, _ = mesh.level(check_level(mesh, level))
    if tol is None:
        tol = 0.01 * float(np.ptp(mesh.vertices[:, 2]))
    return np.flatnonzero(v[:, 2] <= tol).astype(np.int64)


def adjacency(faces: np.ndarray, n: int) -> sp.csr_matrix:
    """Symmetric vertex adjacency (n, n) csr of 0/1 from triangles (F, 3)."""
    f = np.asarray(faces, dtype=np.int64)
    i = np.concatenate([f[:, 0], f[:, 1], f[:, 2], f[:, 1], f[:, 2], f[:, 0]])
    j = np.concatenate([f[:, 1], f[:, 2], f[:, 0], f[:, 0], f[:, 1], f[:, 2]])
    a = sp.csr_matrix((np.ones(len(i)), (i, j)), shape=(n, n))
    a.data[:] = 1.0
    return a


def odd_vertex_parents(mesh: MultiresMesh, level: int) -> np.ndarray:
    """Parent edge (V_l − V_{l−1}, 2) int64 of each odd vertex of ``level`` ≥ 1.

    The parents of an odd vertex are its two neighbours that are even (exist at level − 1).

    Raises
    ------
    ValueError
        If ``level`` < 1 or an odd vertex does not have exactly two even neighbours (the
        mesh lacks subdivision connectivity).
    """
    level = check_level(mesh, level)
    if level < 1:
        raise ValueError(f"level={level}; odd vertices exist only at level ≥ 1")
    n_even = mesh.level_vertex_counts[level - 1]
    v, f = mesh.level(level)
    a = adjacency(f, len(v))[n_even:, :n_even].tocsr()
    counts = np.diff(a.indptr)
    if np.any(counts != 2):
        bad = int(np.flatnonzero(counts != 2)[0]) + n_even
        raise ValueError(f"odd vertex {bad} of level {level} has {counts[bad - n_even]} even "
                         "neighbours; subdivision connectivity needs exactly 2")
    return a.indices.reshape(-1, 2).astype(np.int64)


def hat_samples(vertices: np.ndarray, faces: np.ndarray):
    """Quadrature of the hat functions over the triangles.

    Returns
    -------
    points : (F·S, 3) float64 m, sample positions; weights : (F·S,) m², area per sample;
    corners : (F·S, 3) int64 the sample's triangle's vertices; phi : (F·S, 3) hat values
    of those three vertices at the sample.
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    tri = v[f]
    area = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    s = len(HAT_BARY)
    points = np.einsum("sk,fkd->fsd", HAT_BARY, tri).reshape(-1, 3)
    weights = np.repeat(area / s, s)
    corners = np.repeat(f, s, axis=0)
    phi = np.tile(HAT_BARY, (len(f), 1))
    return points, weights, corners, phi
