"""Cramér–Rao bound for damped sinusoids in white Gaussian noise (the benchmark's yardstick).

Model (paper Eq. 3 with complex amplitudes): y_k(t) = Σ_n Im(c_nk e^{s_n t}) + e_k(t),
s_n = −d_n + iω_n shared by the K recordings, e white with variance σ². The Fisher
information is JᵀJ/σ² with J the Jacobian over (ω_n, d_n, Re c_nk, Im c_nk); the bound on
f_n is √C[ω_n, ω_n]/(2π) (Hz), on d_n √C[d_n, d_n] (1/s).
"""
from __future__ import annotations

import numpy as np


def crb_damped_sinusoids(poles: np.ndarray, c: np.ndarray, t: np.ndarray, sigma: float):
    """(σ_f (N,) Hz, σ_d (N,) 1/s) for poles (N,) 1/s, amplitudes c (K, N), times t (T,) s."""
    poles = np.asarray(poles, dtype=np.complex128)
    c = np.atleast_2d(np.asarray(c, dtype=np.complex128))
    K, N = c.shape
    E = np.exp(np.outer(t, poles))                               # (T, N)
    T = len(t)
    cols = 2 * N + 2 * N * K
    J = np.zeros((K * T, cols))
    for k in range(K):
        rows = slice(k * T, (k + 1) * T)
        ct = c[k][None, :] * t[:, None] * E
        J[rows, 0:2 * N:2] = ct.real                             # ∂/∂ω = Im(i t c e^{st})
        J[rows, 1:2 * N:2] = -ct.imag                            # ∂/∂d = Im(−t c e^{st})
        base = 2 * N + 2 * N * k
        J[rows, base:base + 2 * N:2] = E.imag                    # ∂/∂Re c
        J[rows, base + 1:base + 2 * N:2] = E.real                # ∂/∂Im c
    C = np.linalg.inv(J.T @ J) * sigma ** 2
    v = np.diag(C)[:2 * N]
    return np.sqrt(v[0::2]) / (2 * np.pi), np.sqrt(v[1::2])
