"""Several taps at one vertex fitted jointly (not averaged) on shared poles.

Tap r at vertex k is modelled as x_r(t) = α_r Σ_n Im(c_kn e^{s_n t}) + hum: one complex
amplitude vector c_k per vertex (the vertex's residues), one real strength α_r per tap
(a hand tap's force is unknown; with a calibrated impulse every α_r = 1). Each tap enters
at its own length T_r, so a long tap's tail is used instead of being cut to the shortest,
and a strong tap weighs more than a weak one — what averaging the taps cannot do.

In the real columns [Im e^{s t}, Re e^{s t}] (2N of them) with tap r's Gram matrix G_r
(closed form, ``budget.mode_gram``, at its own T_r) and correlations b_r = A_rᵀ x_r:
    c_k = (Σ_r α_r² G_r)⁻¹ Σ_r α_r b_r,    α_r = c_kᵀ b_r / c_kᵀ G_r c_k,
alternated (a rank-one least-squares problem; Golub & Van Loan, Matrix Computations,
§6.4 on separable/alternating least squares) with the strengths normalised to mean 1 per
vertex, so c_k is the vertex's response to its mean tap. Each tap's hum lines are fitted
with the modes on that tap alone and removed first (their phase differs from tap to tap).
"""
from __future__ import annotations

import numpy as np

from .budget import mode_gram
from .gains import fit_amplitudes

#: Alternations of the rank-one problem (strengths converge in a few)
STRENGTH_ITERATIONS = 20


def fit_tap_amplitudes(taps, rows, n_vertices: int, t0: float, fs: float, poles: np.ndarray,
                       lines_hz=np.zeros(0), *, free_strength: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Complex amplitudes (K, N) per vertex and strengths (R,) per tap, fitted jointly.

    Parameters
    ----------
    taps : sequence of R arrays (T_r,) Pa, each starting at time t0 (s) of the model's axis
        (sample m at t0 + m/fs); rows : (R,) int, the vertex row (0 ≤ row < n_vertices) of each
    poles : (N,) complex 1/s shared by all taps; lines_hz : (L,) hum lines fitted per tap
    free_strength : fit α_r (unknown tap forces) or hold every α_r = 1 (a calibrated impulse)

    Raises
    ------
    ValueError
        On len(taps) != len(rows), a row outside [0, n_vertices), or a vertex with no tap.
    """
    rows = np.asarray(rows, dtype=np.int64)
    if len(taps) != len(rows):
        raise ValueError(f"{len(taps)} taps but {len(rows)} rows; need one row per tap")
    if rows.size and (rows.min() < 0 or rows.max() >= n_vertices):
        raise ValueError(f"tap rows span {rows.min()}…{rows.max()}; allowed 0…{n_vertices - 1}")
    missing = sorted(set(range(n_vertices)) - set(rows.tolist()))
    if missing:
        raise ValueError(f"vertex rows {missing} have no tap; every vertex needs at least one")
    poles = np.asarray(poles, dtype=np.complex128)
    N = len(poles)
    G, b = [], []
    for x in taps:
        x = np.asarray(x, dtype=np.float64)
        t = t0 + np.arange(len(x)) / fs
        if len(lines_hz):                      # remove this tap's hum, fitted with the modes
            c_all, resid = fit_amplitudes(x[None], t, poles, lines_hz)
            E = np.exp(np.outer(t, poles))
            x = resid[0] + np.sum(np.imag(c_all[0][None, :] * E), axis=1)
        G.append(mode_gram(poles, t0, fs, len(x)))
        E = np.exp(np.outer(t, poles))
        b.append(np.concatenate([E.imag.T @ x, E.real.T @ x]))
    alpha = np.ones(len(taps))
    C = np.zeros((n_vertices, N), dtype=np.complex128)
    ridge = 1e-12 * np.eye(2 * N)
    for k in range(n_vertices):
        mine = np.flatnonzero(rows == k)
        scale = max(max(float(np.trace(G[r])) for r in mine) / (2 * N), 1e-300)
        for _ in range(STRENGTH_ITERATIONS if free_strength and len(mine) > 1 else 1):
            lhs = sum(alpha[r] ** 2 * G[r] for r in mine) + ridge * scale
            u = np.linalg.solve(lhs, sum(alpha[r] * b[r] for r in mine))
            if not (free_strength and len(mine) > 1):
                break
            a = np.array([(u @ b[r]) / max(float(u @ G[r] @ u), 1e-300) for r in mine])
            a = a / np.mean(a) if np.mean(a) > 0 else np.ones(len(mine))
            done = np.allclose(a, alpha[mine], rtol=1e-9, atol=0)
            alpha[mine] = a
            if done:
                break
        C[k] = u[:N] + 1j * u[N:]
    return C, alpha
