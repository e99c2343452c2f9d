"""Multiresolution inference of odd-vertex responses (paper §5, last paragraph; Fig. 6).

The k-th odd vertex of level l, on the parent edge (k1, k2) of level l − 1, gets
U_:k = ½ (U_:k1 + U_:k2) for the far field. The local responses (U_kk and U_jk for j in the
one-ring of k) sit on the cusp of the displacement field, so they are instead averaged from
the parents' local responses *translated* from k* to k: U_kk = ½ (U_k1k1 + U_k2k2) and
U_jk = ½ Σ U_{j*,k*} with j* the vertex near k* at the same offset as j from k. A fixed
parent contributes a zero response (the fixture does not move). Because U is per unit
traction, a parent's response is first rescaled to the odd vertex's area (its force): far
field and local blocks by A_k / A_k* (see ``area_scaling``); on the virtual tiger's
irregular level 1 this took the far-field error of inferred columns from 24 % to 4 %. ``method="plain"`` skips
the shift (plain interpolation, for comparison: on FEM truth it misses the self-response by
~1.5×, FIELD-NOTES).
"""
from __future__ import annotations

import numpy as np

from ..geometry.model import MultiresMesh
from .topology import adjacency, odd_vertex_parents


def infer_odd_columns(U: np.ndarray, free_ids: np.ndarray, have: np.ndarray, mesh: MultiresMesh,
                      level: int, method: str = "shifted", area_scaling: bool = True,
                      far_exp: float = 1.0, local_exp: float = 1.0) -> np.ndarray:
    """Fill block columns of odd vertices in place; returns the bool mask (n,) of inferred columns.

    Parameters
    ----------
    U : (3n, 3n) float, m/Pa, block columns of ``have`` filled
    free_ids : (n,) level vertex ids of the free vertices (U's block order)
    have : (n,) bool, which columns are known (measured)
    method : "shifted" (the paper) or "plain"
    area_scaling : bool, rescale each parent's response to the odd vertex's area: U is per
        unit *traction*, so a parent with a larger area carries more force; the far field
        scales with the force, (A_k / A_k*)^far_exp, and so does the local response,
        (A_k / A_k*)^local_exp, while the load patch is not small against the body's local
        thickness (the tiger at level 1: self blocks 5.6 % off with 1, 12 % with ½); on a
        half-space a pressed disc of radius r sinks ∝ p r / E, i.e. local_exp = ½
    """
    if method not in ("shifted", "plain"):
        raise ValueError(f"method={method!r}; allowed: 'shifted' or 'plain'")
    if level < 1:
        return np.zeros(len(free_ids), dtype=bool)
    n_even = mesh.level_vertex_counts[level - 1]
    parents = odd_vertex_parents(mesh, level)
    v, f = mesh.level(level)
    x = v.astype(np.float64)
    A = adjacency(f, len(v))
    pos = np.full(len(v), -1, dtype=np.int64)
    pos[np.asarray(free_ids, dtype=np.int64)] = np.arange(len(free_ids))
    inferred = np.zeros(len(free_ids), dtype=bool)
    areas = mesh.vertex_areas(level)
    for c, k in enumerate(np.asarray(free_ids, dtype=np.int64)):
        if k < n_even or have[c]:
            continue
        par = parents[k - n_even]
        pc = pos[par]
        if np.any((pc >= 0) & ~have[np.maximum(pc, 0)]) or np.all(pc < 0):
            continue                                   # a free parent is unknown: cannot infer
        ratio = [areas[k] / areas[p] if area_scaling else 1.0 for p in par]
        cols = [U[:, 3 * p:3 * p + 3] * r ** far_exp if p >= 0 else np.zeros((len(U), 3))
                for p, r in zip(pc, ratio)]
        col = 0.5 * (cols[0] + cols[1])
        if method == "shifted":
            ring = A.indices[A.indptr[k]:A.indptr[k + 1]]
            for j in np.concatenate([[k], ring]):
                if pos[j] < 0:
                    continue
                acc = np.zeros((3, 3))
                for p, pcol, r in zip(par, pc, ratio):
                    if pcol < 0:
                        continue
                    # the parent's vertex at the same offset (nearest; barycentric reading
                    # over the parent's fan measured worse on the block, no better on the tiger)
                    cand = np.concatenate([[p], A.indices[A.indptr[p]:A.indptr[p + 1]]])
                    target = x[p] + (x[j] - x[k])
                    js = cand[np.argmin(np.linalg.norm(x[cand] - target, axis=1))]
                    if pos[js] >= 0:
                        acc += U[3 * pos[js]:3 * pos[js] + 3, 3 * pcol:3 * pcol + 3] * r ** local_exp
                col[3 * pos[j]:3 * pos[j] + 3] = 0.5 * acc
        U[:, 3 * c:3 * c + 3] = col
        inferred[c] = True
    return inferred
