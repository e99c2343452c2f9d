"""Complex demodulation of recordings into narrow bands (shared by both estimators).

A band centred at f_c is obtained by heterodyning (× e^{−2πi f_c n/fs}), low-pass FIR
filtering with taps h and keeping every D-th output: v[j] = Σ_k h[k] u[jD − k]. A damped
mode (c/2i)e^{s t} of the real signal becomes β w^j with w = e^{(s − 2πi f_c) D/fs} — still
exactly a damped exponential once the filter has filled (jD ≥ len(h) − 1). The paper's
"windowed Fourier transform trajectory" is the special case h = Hann window (§7).
"""
from __future__ import annotations

import numpy as np
from scipy.signal import firwin, kaiserord, upfirdn


def design_lowpass(fs: float, pass_hz: float, stop_hz: float, atten_db: float = 110.0) -> np.ndarray:
    """Kaiser-window FIR taps (L,) float64 with unit DC gain: passes |f| < pass_hz, rejects > stop_hz."""
    numtaps, beta = kaiserord(atten_db, (stop_hz - pass_hz) / (0.5 * fs))
    numtaps |= 1
    h = firwin(numtaps, 0.5 * (pass_hz + stop_hz), window=("kaiser", beta), fs=fs)
    return h / h.sum()


def demodulate(Y: np.ndarray, fs: float, f_c: float, h: np.ndarray, D: int) -> tuple[np.ndarray, int]:
    """Band signals (K, M) complex of recordings Y (K, T) and the first valid index j0.

    Sample n of Y is at n/fs; output j is at full-rate index j·D (only j ≥ j0 are exact).
    """
    Y = np.atleast_2d(np.asarray(Y, dtype=np.float64))
    T = Y.shape[1]
    u = Y * np.exp(-2j * np.pi * f_c * np.arange(T) / fs)[None, :]
    v = upfirdn(h, u, up=1, down=D, axis=1)
    M = (T - 1) // D + 1                       # outputs whose index jD lies inside the input
    j0 = -(-(len(h) - 1) // D)
    return v[:, :M], j0


def fir_response(h: np.ndarray, sigma: np.ndarray, fs: float) -> np.ndarray:
    """H(σ) = Σ_k h[k] e^{−σ k/fs} for complex σ (1/s): the filter's gain on a damped exponential."""
    k = np.arange(len(h))
    return np.exp(-np.outer(np.atleast_1d(sigma), k) / fs) @ h
