"""Steiglitz–McBride fit of a rational model to a (complex) impulse response.

Steiglitz & McBride, "A technique for the identification of linear systems", IEEE Trans.
Automatic Control 10 (1965) — the iteration used by the paper (§7, [36]) to fit the
windowed-Fourier trajectories with a few damped exponentials. Same conventions as
MATLAB's ``stmcb(x, q, p)``: x ≈ impulse response of B(z)/A(z), deg B = q, deg A = p, a₀ = 1.
scipy has no stmcb, so it is written here.
"""
from __future__ import annotations

import numpy as np
from scipy.signal import lfilter


def _prony_denominator(x: np.ndarray, q: int, p: int) -> np.ndarray:
    """Prony / covariance start: x[n] + Σ a_k x[n−k] = 0 for n > q, least squares."""
    n = np.arange(q + 1, len(x))
    X = np.stack([x[n - k] for k in range(1, p + 1)], axis=1)
    a = np.linalg.lstsq(X, -x[n], rcond=None)[0]
    return np.concatenate([[1.0], a])


def stmcb(x: np.ndarray, q: int, p: int, n_iter: int = 8) -> tuple[np.ndarray, np.ndarray]:
    """Numerator b (q+1,) and denominator a (p+1,) with a[0] = 1 fitting x (M,) (complex ok).

    Raises
    ------
    ValueError
        If x is shorter than 2(p + q + 1) samples or the orders are negative / p < 1.
    """
    x = np.asarray(x)
    if p < 1 or q < 0:
        raise ValueError(f"stmcb orders q={q}, p={p}; need q ≥ 0 and p ≥ 1")
    if len(x) < 2 * (p + q + 1):
        raise ValueError(f"stmcb needs at least {2 * (p + q + 1)} samples, got {len(x)}")
    dt = np.result_type(x.dtype, np.float64)
    x = x.astype(dt)
    delta = np.zeros(len(x), dtype=dt)
    delta[0] = 1.0
    a = _prony_denominator(x, q, p)
    b = np.zeros(q + 1, dtype=dt)
    M = len(x)
    for _ in range(n_iter):
        xf = lfilter([1.0], a, x)
        uf = lfilter([1.0], a, delta)
        cols = [np.concatenate([np.zeros(k, dt), uf[:M - k]]) for k in range(q + 1)]
        cols += [-np.concatenate([np.zeros(k, dt), xf[:M - k]]) for k in range(1, p + 1)]
        sol = np.linalg.lstsq(np.stack(cols, axis=1), xf, rcond=None)[0]
        b, a_new = sol[:q + 1], np.concatenate([[1.0], sol[q + 1:]])
        if np.allclose(a_new, a, rtol=0, atol=1e-15):
            a = a_new
            break
        a = a_new
    return b, a
