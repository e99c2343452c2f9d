"""Fill unmeasured vertices with models interpolated from measured neighbours (paper §6).

Harmonic interpolation on the finest level's edge graph: each unmeasured value is the mean
of its neighbours, measured values fixed. The solution is a convex combination of measured
values (the system is an M-matrix whose rows sum to one), so μ stays in the measured range,
σ stays positive and reflection coefficients stay in (−1, 1): every filled filter is stable.
A vertex in a component with no measurement gets the global mean (tiny regulariser ε).
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

_EPS = 1e-9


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
