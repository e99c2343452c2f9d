"""Offline deformation rendering: u = U p (paper §5, Eq. 1), and display at finer levels."""
from __future__ import annotations

import numpy as np

from ..geometry.model import MultiresMesh
from .model import GreensFunction
from .topology import odd_vertex_parents


def render_deformation(gf: GreensFunction, loads: np.ndarray) -> np.ndarray:
    """Displacements of the free vertices for given tractions.

    Parameters
    ----------
    loads : (n, 3) Pa, one traction per free vertex (``gf.free_ids`` order), or (3n, k)
        stacked load cases

    Returns
    -------
    (n, 3) m, or (3n, k) m for stacked cases

    Raises
    ------
    ValueError
        If the shape does not match the model or a load is not finite.
    """
    p = np.asarray(loads, dtype=np.float64)
    n = len(gf.free_ids)
    if not np.all(np.isfinite(p)):
        raise ValueError("loads must be finite tractions in Pa (NaN/inf found)")
    U = np.asarray(gf.U, dtype=np.float64)
    if p.shape == (n, 3):
        return (U @ p.reshape(-1)).reshape(n, 3)
    if p.ndim == 2 and p.shape[0] == 3 * n:
        return U @ p
    raise ValueError(f"loads must be (n, 3) = ({n}, 3) or (3n, k) = ({3 * n}, k) Pa; got {p.shape}")


def point_force_load(gf: GreensFunction, vertex: int, force: np.ndarray) -> np.ndarray:
    """(n, 3) tractions (Pa) for a force (3,) N at level vertex id ``vertex`` (p = f / A)."""
    free = np.asarray(gf.free_ids, dtype=np.int64)
    k = np.searchsorted(free, vertex)
    if k >= len(free) or free[k] != vertex:
        raise ValueError(f"vertex={vertex} is not a free vertex of level {gf.level} (fixed or out of range)")
    p = np.zeros((len(free), 3))
    p[k] = np.asarray(force, dtype=np.float64) / float(gf.vertex_areas[k])
    return p


def displacement_at_level(gf: GreensFunction, mesh: MultiresMesh, u_free: np.ndarray,
                          level: int = -1) -> np.ndarray:
    """Vertex displacements (V_level, 3) m from the model level's (n, 3), for display.

    Fixed vertices get zero; each odd vertex of a finer level the mean of its parent edge
    (linear subdivision of the displacement field).
    """
    level = level % mesh.levels
    if level < gf.level:
        raise ValueError(f"level={level} is coarser than the model level {gf.level}")
    u = np.zeros((mesh.level_vertex_counts[gf.level], 3))
    u[np.asarray(gf.free_ids, dtype=np.int64)] = np.asarray(u_free, dtype=np.float64).reshape(-1, 3)
    for l in range(gf.level + 1, level + 1):
        par = odd_vertex_parents(mesh, l)
        u = np.concatenate([u, 0.5 * (u[par[:, 0]] + u[par[:, 1]])])
    return u
