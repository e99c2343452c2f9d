"""Truncated-SVD least squares for one Green's function block column (paper §5).

Solves P X ≈ Y for X (3, N) with P (m, 3) tractions (Pa) and Y (m, N) displacements (m).
The paper truncates "at the approximate resolution of the traction measurements"; here a
singular value is kept only if it exceeds ``tau`` times the spectral size of the measured
traction noise, σ_p (√m + √3) (the largest singular value of an m × 3 noise matrix), and the
discrepancy principle (Morozov) then keeps the fewest directions whose residual stays within
``discrepancy`` × the noise level estimated from the full-rank residual. Dropped directions
give X no component along them (zero, not noise): "not identifiable".

The fit (``column.py``) passes ``rank`` from the tractions alone: the discrepancy test pools
every output, and on an object with a local response (most outputs far-field noise) it
truncated well-measured self blocks (issue 11); it is kept for direct calls.
"""
from __future__ import annotations

import numpy as np


def tsvd_solve(P: np.ndarray, Y: np.ndarray, traction_noise: float, *, tau: float = 3.0,
               discrepancy: float = 1.1, rank: int | None = None) -> tuple[np.ndarray, int]:
    """X (3, N) and the kept rank k ∈ {0, 1, 2, 3}.

    Parameters
    ----------
    P : (m, 3) Pa; Y : (m, N) m; traction_noise : σ_p, Pa, per component of one traction
    tau, discrepancy : truncation factors (see module docstring)
    rank : int, optional: use at most this rank and skip the discrepancy test (a rank chosen
        once per vertex from its fully observed outputs, applied to partially observed ones)

    Raises
    ------
    ValueError
        If shapes disagree, inputs are not finite or ``traction_noise`` < 0.
    """
    P = np.asarray(P, dtype=np.float64)
    Y = np.asarray(Y, dtype=np.float64)
    if P.ndim != 2 or P.shape[1] != 3 or Y.ndim != 2 or Y.shape[0] != P.shape[0]:
        raise ValueError(f"P must be (m, 3) and Y (m, N); got {P.shape} and {Y.shape}")
    if not (np.all(np.isfinite(P)) and np.all(np.isfinite(Y))):
        raise ValueError("P and Y must be finite (NaN/inf found); drop unobserved rows first")
    if not traction_noise >= 0:
        raise ValueError(f"traction_noise={traction_noise!r} Pa; must be ≥ 0")
    m = len(P)
    W, s, Vt = np.linalg.svd(P, full_matrices=False)
    k = int(np.sum(s > tau * traction_noise * (np.sqrt(m) + np.sqrt(3)) + 1e-300))
    C = W.T @ Y                                   # (r, N) coefficients
    if rank is not None:
        k = min(k, int(rank))
    elif k == 3 and m > 3:
        r3 = float(np.sum(Y * Y) - np.sum(C[:3] ** 2))
        delta2 = r3 * m / (m - 3)                 # m·N·σ̂²
        for kk in range(0, 3):
            if np.sum(Y * Y) - np.sum(C[:kk] ** 2) <= discrepancy ** 2 * delta2:
                k = kk
                break
    X = Vt[:k].T @ (C[:k] / s[:k, None])
    return X, k
