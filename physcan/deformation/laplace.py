"""Fill unestimated entries of Green's function columns by Laplace's equation (paper §5).

"We currently interpolate missing displacements by solving Laplace's equation over the set
of unestimated vertices": for each column, the unestimated free vertices are unknowns of
the graph Laplacian (uniform weights) of the level mesh, with the estimated vertices and
the fixed vertices (zero displacement) as Dirichlet boundary. Columns with the same set of
unestimated vertices share one sparse factorisation.
"""
from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from .topology import adjacency


def laplace_fill(values: np.ndarray, faces: np.ndarray, fixed: np.ndarray) -> np.ndarray:
    """Columns with NaN rows filled harmonically.

    Parameters
    ----------
    values : (V, k) float, one scalar field per column over all V vertices of the level;
        NaN = unestimated. Rows of ``fixed`` vertices are taken as 0.
    faces : (F, 3) int, the level's triangles
    fixed : (n_f,) int, fixture vertex ids

    Returns
    -------
    (V, k) float64 without NaN (an unknown region touching no boundary is set to 0).
    """
    X = np.array(values, dtype=np.float64)
    V = len(X)
    X[np.asarray(fixed, dtype=np.int64)] = 0.0
    A = adjacency(faces, V)
    L = (sp.diags(np.asarray(A.sum(1)).ravel()) - A).tocsr()
    miss = np.isnan(X)
    cols = np.flatnonzero(miss.any(0))
    if not len(cols):
        return X
    keys = np.packbits(miss[:, cols], axis=0).T
    _, group = np.unique(keys, axis=0, return_inverse=True)
    for g in np.unique(group):
        cs = cols[group.ravel() == g]
        u = np.flatnonzero(miss[:, cs[0]])
        b = np.flatnonzero(~miss[:, cs[0]])
        Luu = L[u][:, u].tocsc() + sp.identity(len(u), format="csc") * 1e-12
        rhs = -(L[u][:, b] @ X[np.ix_(b, cs)])
        X[np.ix_(u, cs)] = spla.splu(Luu).solve(np.asarray(rhs))
    return X
