"""The true surface Green's function of a fixtured object on a MultiresMesh level (§5).

Loads and readout use the paper's definition of a vertex traction: traction p_j at mesh
vertex j is distributed as the hat function φ_j over its one-ring, so the total force is
p_j·A_j (A_j = one third of the adjacent triangles' area). Each hat quadrature point is
projected to the closest point of the true surface and its load spread to that triangle's
nodes with barycentric weights (a pressure mask, not a single-node load: FIELD-NOTES, single
node loads are mesh dependent). The displacement of mesh vertex i is the work-conjugate hat
average (1/A_i)∫φ_i u dA, so diag(A)·U is exactly symmetric (Betti reciprocity).

With B (3Nn, 3n) the hat load matrix for unit tractions: U = diag(1/A) Bᵀ K⁻¹ B (m/Pa).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
import scipy.sparse as sp
import trimesh

from ...deformation.model import GreensFunction
from ...deformation.topology import check_level, hat_samples, support_vertices
from ...geometry.model import MultiresMesh
from ..objects.virtual_object import VirtualObject
from .fem import FemSystem, assemble_elasticity, solve_static


@lru_cache(maxsize=4)
def fem_system(obj: VirtualObject) -> FemSystem:
    """The assembled and factorised elasticity of ``obj`` (cached per object)."""
    system = assemble_elasticity(obj)
    system.factor()
    return system


@lru_cache(maxsize=4)
def _surface(obj: VirtualObject) -> trimesh.Trimesh:
    return trimesh.Trimesh(obj.surface_vertices, obj.surface_faces, process=False)


def surface_weights(obj: VirtualObject, points: np.ndarray) -> sp.csr_matrix:
    """Barycentric interpolation (P, Nn) csr from tet nodes to the closest true-surface points."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    surf = _surface(obj)
    closest, _, tri = trimesh.proximity.closest_point(surf, pts)
    bary = trimesh.triangles.points_to_barycentric(surf.triangles[tri], closest)
    bary = np.clip(bary, 0.0, None)
    bary /= bary.sum(axis=1, keepdims=True)
    nodes = obj.surface_node[obj.surface_faces[tri]]
    rows = np.repeat(np.arange(len(pts)), 3)
    return sp.csr_matrix((bary.ravel(), (rows, nodes.ravel())), shape=(len(pts), len(obj.tet_nodes)))


def hat_load_matrix(obj: VirtualObject, mesh: MultiresMesh, level: int) -> sp.csr_matrix:
    """B (Nn, V_l) csr, N per Pa: nodal force of a unit traction's hat load at each vertex.

    Column sums equal the vertex areas A (m²).
    """
    v, f = mesh.level(check_level(mesh, level))
    points, w, corners, phi = hat_samples(v, f)
    S = surface_weights(obj, points)                            # (Ps, Nn)
    rows = corners.ravel()
    cols = np.repeat(np.arange(len(points)), 3)
    H = sp.csr_matrix(((w[:, None] * phi).ravel(), (rows, cols)), shape=(len(v), len(points)))
    return (H @ S).T.tocsr()


def _expand(B: sp.spmatrix) -> sp.csr_matrix:
    """Scalar node weights (Nn, k) → vector loads (3Nn, 3k), same weight per component."""
    return sp.kron(B, sp.identity(3), format="csr")


def true_greens_function(obj: VirtualObject, mesh: MultiresMesh, level: int,
                         columns=None, *, support_tol: float | None = None) -> GreensFunction:
    """The FEM truth U (m/Pa) over the free vertices of ``mesh`` level ``level``.

    Parameters
    ----------
    obj : VirtualObject, the ground truth
    mesh : MultiresMesh registered to ``obj``
    level : int, mesh level
    columns : iterable of level vertex ids, optional
        Compute only these block columns (others are NaN, ``measured`` 0); default all.
    support_tol : float, m, optional, see ``support_vertices``

    Returns
    -------
    GreensFunction
        ``U`` float32 (3n, 3n); ``measured`` 2 on computed columns;
        ``diagnostics["max_asymmetry"]``: max |AU − (AU)ᵀ| / max |AU|.
    """
    level = check_level(mesh, level)
    nv = mesh.level_vertex_counts[level]
    fixed = support_vertices(mesh, level, support_tol)
    free = np.setdiff1d(np.arange(nv), fixed)
    areas = mesh.vertex_areas(level)[free]
    B = hat_load_matrix(obj, mesh, level)[:, free]               # (Nn, n)
    Bv = _expand(B)                                             # (3Nn, 3n)
    if columns is None:
        cols = np.arange(len(free))
    else:
        ids = np.asarray(list(columns), dtype=np.int64)
        pos = np.searchsorted(free, ids)
        if np.any(pos >= len(free)) or np.any(free[np.minimum(pos, len(free) - 1)] != ids):
            raise ValueError(f"columns must be free vertex ids of level {level}; "
                             f"{ids[~np.isin(ids, free)][:5].tolist()} are fixed or out of range")
        cols = pos
    dof_cols = (3 * cols[:, None] + np.arange(3)).ravel()
    system = fem_system(obj)
    u_nodes = solve_static(system, Bv[:, dof_cols].toarray())   # (3Nn, 3k)
    read = (Bv.T @ u_nodes) / np.repeat(areas, 3)[:, None]       # (3n, 3k)
    U = np.full((3 * len(free), 3 * len(free)), np.nan, dtype=np.float64)
    U[:, dof_cols] = read
    measured = np.zeros(len(free), dtype=np.uint8)
    measured[cols] = 2
    diag = {"source": "fem-truth"}
    if columns is None:
        AU = np.repeat(areas, 3)[:, None] * U
        diag["max_asymmetry"] = float(np.abs(AU - AU.T).max() / np.abs(AU).max())
    return GreensFunction(level=level, free_ids=free.astype(np.uint32),
                          fixed_ids=fixed.astype(np.uint32), vertex_areas=areas.astype(np.float32),
                          U=U.astype(np.float32), measured=measured, diagnostics=diag)


def true_poke_displacement(obj: VirtualObject, mesh: MultiresMesh, level: int, vertex: int,
                           force) -> np.ndarray:
    """FEM truth of a point force (3,) N at level vertex ``vertex``: displacements (n, 3) m
    of the level's free vertices (order of ``support_vertices``' complement), from one hat
    load (one column of the true U), for grading a fitted model's poke."""
    gf = true_greens_function(obj, mesh, level, columns=[vertex])
    k = int(np.searchsorted(gf.free_ids, vertex))
    col = np.asarray(gf.U[:, 3 * k:3 * k + 3], dtype=np.float64)
    return (col @ (np.asarray(force, dtype=np.float64) / float(gf.vertex_areas[k]))).reshape(-1, 3)
