"""FAST-LTS subset selection for one probed vertex (paper §5; Rousseeuw & Van Driessen 1999).

The M probes of vertex j give P (M, 3) tractions and Y (M, N) displacements of N outputs.
One least-trimmed-squares fit per probed vertex, the subset shared by all outputs
(FIELD-NOTES: 0.006 error vs 0.04 for a per-block LTS): minimise the sum of the h smallest
probe residuals r_m = Σ_o (Y_mo − P_m X_o)², h = ⌊(M + p + 1)/2⌋ with p = 3, so the fit
survives up to M − h = (M − 4)/2 spoiled probes. Starts are all (or ``n_starts`` random)
3-probe subsets, each improved by C-steps (refit on the h smallest residuals; the
objective never increases); the best 10 are iterated to convergence. A reweighting step
then readmits every probe whose outputs mostly fit within ``cutoff`` robust σ (leverage
corrected), as ``robustbase::ltsReg`` reweights, so efficiency returns to that of least
squares. Squared residuals are clipped per output at (clip·σ)² in the LTS objective, so a
probe with only a local patch of bad flow outputs is not mistaken for a spoiled one.
``column.py`` takes the raw subset (``refine=False``) and decides spoiled probes by its own
traction test instead of this reweighting.
"""
from __future__ import annotations

from itertools import combinations
from math import comb

import numpy as np


def _fit(P, Y, H):
    """Batched least squares on row subsets H (S, h): X (S, 3, N)."""
    return np.linalg.pinv(P[H]) @ Y[H]


def _resid(P, Y, X, clip2=np.inf, w=None):
    """Per-probe residuals (S, M): Σ_o w_o min(e², clip2), so a probe whose only fault is a
    local patch of bad outputs costs little, while a spoiled probe (every output wrong, or
    its strongest outputs) costs a lot."""
    E = np.minimum((Y[None] - P[None] @ X) ** 2, clip2)
    return np.sum(E, axis=2) if w is None else E @ w


def _clip2(P, Y, X, clip):
    """(clip · σ)², σ = 1.4826 · median |e| of the best start (the robust residual scale)."""
    E = np.abs(Y[None] - P[None] @ X).reshape(len(X), -1)
    sigma = 1.4826 * float(np.min(np.median(E, axis=1)))
    return (clip * sigma) ** 2 if sigma > 0 else np.inf


def lts_subset(P: np.ndarray, Y: np.ndarray, *, h: int | None = None, n_starts: int = 500,
               seed: int = 0, cutoff: float = 3.0, max_csteps: int = 20, clip: float = 3.0,
               weights=None, scale: float | None = None, refine: bool = True) -> np.ndarray:
    """Boolean mask (M,) of the probes kept (the reweighted LTS subset; ``refine=False``:
    the raw h-subset, for a caller with its own reweighting).

    Parameters
    ----------
    P : (M, 3) tractions, Pa; Y : (M, N) displacements, m (finite)
    h : subset size, default ⌊(M + 4)/2⌋
    n_starts : random 3-subsets when there are more than this many
    cutoff : reweighting threshold (ratio to the median leverage-corrected residual)
    clip : squared residuals are clipped at (clip · σ)² per output (see ``_resid``)
    weights : (N,) per-output weights of the objective and of ``reweight``'s vote
    scale : a known residual scale, passed to ``reweight``

    Raises
    ------
    ValueError
        If M < 4, shapes disagree or inputs are not finite.
    """
    P = np.asarray(P, dtype=np.float64)
    Y = np.asarray(Y, dtype=np.float64)
    M = len(P)
    if P.ndim != 2 or P.shape[1] != 3 or Y.ndim != 2 or len(Y) != M:
        raise ValueError(f"P must be (M, 3) and Y (M, N); got {P.shape}, {Y.shape}")
    if M < 4:
        raise ValueError(f"LTS needs at least 4 probes per vertex, got M={M}")
    if not (np.all(np.isfinite(P)) and np.all(np.isfinite(Y))):
        raise ValueError("P and Y must be finite for LTS")
    h = (M + 4) // 2 if h is None else int(h)
    w = None if weights is None else np.asarray(weights, dtype=np.float64)
    if comb(M, 3) <= n_starts:
        starts = np.array(list(combinations(range(M), 3)))
    else:
        rng = np.random.default_rng(seed)
        starts = np.array([rng.choice(M, 3, replace=False) for _ in range(n_starts)])
    X = _fit(P, Y, starts)
    c2 = np.inf
    for _ in range(2):                                            # two C-steps for every start
        c2 = _clip2(P, Y, X, clip)
        H = np.argsort(_resid(P, Y, X, c2, w), axis=1)[:, :h]
        X = _fit(P, Y, H)
    c2 = _clip2(P, Y, X, clip)
    obj = np.sort(_resid(P, Y, X, c2, w), axis=1)[:, :h].sum(1)
    best = np.argsort(obj)[:10]
    X = X[best]
    H = np.sort(np.argsort(_resid(P, Y, X, c2, w), axis=1)[:, :h], axis=1)
    for _ in range(max_csteps):
        X = _fit(P, Y, H)
        H2 = np.sort(np.argsort(_resid(P, Y, X, c2, w), axis=1)[:, :h], axis=1)
        if np.array_equal(H2, H):
            break
        H = H2
    r = _resid(P, Y, X, c2, w)
    k = int(np.argmin(np.sort(r, axis=1)[:, :h].sum(1)))
    keep = np.zeros(M, dtype=bool)
    keep[H[k]] = True
    if not refine:
        return keep
    return reweight(P, Y, keep, cutoff, c2, weights=weights, scale=scale)


def reweight(P: np.ndarray, Y: np.ndarray, keep: np.ndarray, cutoff: float = 3.0,
             clip2: float = np.inf, max_outlying: float = 0.25, *, weights=None,
             scale: float | None = None) -> np.ndarray:
    """Probes (M,) bool consistent with the fit on ``keep``.

    An output of probe m is outlying if its residual exceeds ``cutoff`` robust σ, scaled by
    √(1 − h_m) inside the subset and √(1 + h_m) outside (h_m the leverage); a probe is
    spoiled if more than ``max_outlying`` of its outputs are, each output counted with its
    ``weights`` (N,) (default 1; ``column.py`` passes the outputs' SNR) — a local flow patch
    is not: its entries are dropped one by one later. ``scale``: a known residual scale (Y
    whitened: 1), used as a floor under the robust σ, so noise-free data trims nothing.
    ``clip2`` is unused here, kept for symmetry.
    """
    X = np.linalg.pinv(P[keep]) @ Y[keep]
    E = Y - P @ X
    G = np.linalg.pinv(P[keep].T @ P[keep])
    lev = np.einsum("mi,ij,mj->m", P, G, P)
    lev_scale = np.sqrt(np.where(keep, np.maximum(1 - lev, 1e-3), 1 + lev))
    Z = np.abs(E) / lev_scale[:, None]
    sigma = max(1.4826 * float(np.median(Z[keep])), 0.0 if scale is None else float(scale))
    if not sigma > 0:
        return keep.copy()
    if weights is None:
        return np.mean(Z > cutoff * sigma, axis=1) <= max_outlying
    # weighted outputs: each output's own robust scale (model error differs per output)
    sig_o = np.maximum(1.4826 * np.median(Z[keep], axis=0), sigma)
    w = np.asarray(weights, dtype=np.float64)
    return (Z > cutoff * sig_o) @ w <= max_outlying * w.sum()
