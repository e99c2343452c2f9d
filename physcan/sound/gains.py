"""Gains from known poles: linear least squares, pulse correction and mode selection (§7).

With the poles fixed, every recording is linear in the complex amplitudes c_n:
y(t) = Σ_n Im(c_n e^{s_n t}) (+ background lines). After a pulse with transfer P(s)
(``pulse.py``), c_n = a_n P(s_n), so a_n = ±|c_n / P(s_n)| (sign of Re(c/P)) in Pa/(N·s)
once the microphone calibration has turned samples into Pa. A mode is kept if its
matched-filter SNR, energy / noise density = |c|² / (2 d S(f)), clears ``snr_min_db`` at
some vertex (it stands above the noise floor).
"""
from __future__ import annotations

import numpy as np

from .pulse import pulse_transfer


def fit_amplitudes(Y: np.ndarray, t: np.ndarray, poles: np.ndarray,
                   lines_hz: np.ndarray = np.zeros(0)) -> tuple[np.ndarray, np.ndarray]:
    """Complex amplitudes (K, N) and the residual (K, T) of y ≈ Σ Im(c e^{s t}) plus lines.

    Y : (K, T) Pa; t : (T,) s since the onset; poles : (N,) 1/s; lines_hz : (Lh,) undamped
    nuisance sinusoids (hum) fitted and dropped.
    """
    Y = np.atleast_2d(Y)
    s = np.concatenate([poles, 2j * np.pi * np.asarray(lines_hz, dtype=np.float64)])
    E = np.exp(np.outer(t, s))
    A = np.concatenate([E.imag, E.real], axis=1)
    scale = np.maximum(np.linalg.norm(A, axis=0), 1e-300)
    sol = np.linalg.lstsq(A / scale, Y.T, rcond=None)[0] / scale[:, None]
    n = len(s)
    c = (sol[:n] + 1j * sol[n:]).T
    resid = Y - (A @ sol).T
    return c[:, :len(poles)], resid


def modal_snr(c: np.ndarray, poles: np.ndarray, noise_psd, duration_s: float | None = None) -> np.ndarray:
    """Matched-filter SNR (K, N) of each mode at each vertex (linear power ratio).

    SNR = |c|² (1 − e^{−2dT}) / (2 d S(f)) for a recording of ``duration_s`` = T seconds
    (T = None: the infinite-record limit |c|²/(2dS)). The finite-T form keeps a
    near-undamped noise pole (d → 0) from looking loud: its energy is bounded by |c|²T/2.
    """
    d = np.maximum(-poles.real, 1e-12)
    S = np.maximum(noise_psd(poles.imag / (2 * np.pi)), 1e-300)
    frac = 1.0 if duration_s is None else -np.expm1(-2 * d * float(duration_s))
    return np.abs(c) ** 2 * frac / (2 * d * S)[None, :]


def amplitudes_to_gains(c: np.ndarray, poles: np.ndarray, width_s: float | None,
                        impulse_n_s: float) -> np.ndarray:
    """Signed gains (N, K) Pa/(N·s) from complex amplitudes (K, N) Pa of a nominal pulse."""
    q = c / pulse_transfer(poles, width_s, impulse_n_s)[None, :]
    return (np.abs(q) * np.where(q.real >= 0, 1.0, -1.0)).T


def amplitudes_to_residues(c: np.ndarray, poles: np.ndarray, width_s: float | None,
                           impulse_n_s: float) -> tuple[np.ndarray, np.ndarray]:
    """Signed gains (N, K) Pa/(N·s) and phases (N, K) rad of the complex residues
    q = c / P(s) = a·e^{iφ}, φ folded into (−π/2, π/2] with the sign carried by a (so
    dropping φ gives ``amplitudes_to_gains``' real-gain model)."""
    q = (c / pulse_transfer(poles, width_s, impulse_n_s)[None, :]).T
    sign = np.where(q.real >= 0, 1.0, -1.0)
    return np.abs(q) * sign, np.angle(q * sign)
