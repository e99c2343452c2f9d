"""Peak picking on the noise-corrected average power spectrum (paper §7, Fig. 10).

The modal frequencies are first estimated from the average power spectrum of the
recordings corrected for the background noise, by peak identification with quadratic
interpolation of the windowed DFT (a 20 ms window gives errors of tens of Hz; the
refinement in ``paper.py`` removes them). Also finds the background's spectral lines
(mains hum), which no estimator may report as modes.
"""
from __future__ import annotations

import numpy as np
from scipy.ndimage import median_filter
from scipy.signal import find_peaks, welch


def average_power_spectrum(Y: np.ndarray, fs: float, window_s: float = 0.02, *, per_row: bool = False):
    """Frequencies (F,) Hz and the Welch power spectral density (F,) Pa²/Hz averaged over rows
    of Y (K, T) (with ``per_row`` also the (K, F) spectra of each row)."""
    nper = min(int(round(window_s * fs)), np.atleast_2d(Y).shape[1])
    f, P = welch(np.atleast_2d(Y), fs=fs, window="hann", nperseg=nper, noverlap=nper // 2, axis=1)
    return (f, np.mean(P, axis=0), P) if per_row else (f, np.mean(P, axis=0))


def pick_peaks(f: np.ndarray, P: np.ndarray, P_noise: np.ndarray, *, snr_db: float = 6.0,
               prominence_db: float = 3.0, f_range=(20.0, 20000.0)) -> tuple[np.ndarray, np.ndarray]:
    """Peaks of the corrected spectrum P − P_noise standing ``snr_db`` above the noise and
    ``prominence_db`` above their surroundings ("local height"); quadratic interpolation of
    the log spectrum gives sub-bin frequencies.

    Returns (f_peak (Np,) Hz, height (Np,) Pa²/Hz), strongest first.
    """
    floor = np.maximum(P_noise, 1e-300)
    Pc = np.maximum(P - P_noise, 1e-300)
    L = 10 * np.log10(Pc)
    idx, props = find_peaks(L, prominence=prominence_db)
    ok = (Pc[idx] > floor[idx] * 10 ** (snr_db / 10)) & (f[idx] >= f_range[0]) & (f[idx] <= f_range[1])
    ok &= (idx > 0) & (idx < len(f) - 1)
    idx = idx[ok]
    a, b, c = L[idx - 1], L[idx], L[idx + 1]
    den = a - 2 * b + c
    delta = np.where(den < 0, 0.5 * (a - c) / np.where(den < 0, den, -1.0), 0.0)
    fp = f[idx] + np.clip(delta, -0.5, 0.5) * (f[1] - f[0])
    order = np.argsort(-Pc[idx])
    return fp[order], Pc[idx][order]


def noise_lines(background: np.ndarray, fs: float, *, threshold_db: float = 12.0,
                window_s: float = 0.25) -> tuple[np.ndarray, float]:
    """Frequencies (Lh,) Hz of narrow lines (mains hum) in the background recording, and the
    resolution (Hz) they are known to. At least 8 Welch segments are averaged so that noise
    alone does not cross ``threshold_db`` above the median-smoothed spectrum."""
    x = np.asarray(background, dtype=np.float64)
    if x.size < 2048 or not np.any(x):
        return np.zeros(0), 0.0
    nper = max(256, min(int(round(window_s * fs)), len(x) // 8))
    f, P = welch(x, fs=fs, window="hann", nperseg=nper, noverlap=nper // 2)
    smooth = median_filter(P, size=31, mode="nearest")
    L = 10 * np.log10(np.maximum(P, 1e-300) / np.maximum(smooth, 1e-300))
    idx, _ = find_peaks(L, height=threshold_db)
    idx = idx[(idx > 0) & (idx < len(f) - 1)]
    a, b, c = L[idx - 1], L[idx], L[idx + 1]
    den = a - 2 * b + c
    delta = np.where(den < 0, 0.5 * (a - c) / np.where(den < 0, den, -1.0), 0.0)
    return f[idx] + np.clip(delta, -0.5, 0.5) * (f[1] - f[0]), float(f[1] - f[0])
