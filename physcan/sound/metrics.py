"""Resynthesis errors of a modal model against a recording (benchmarks/sound_real, the report).

- ``lsd_db``: log-spectral distance, dB. STFT (Hann 2048, hop 512), per frame
  sqrt(mean_bins (10 log10 (|X|² + ε) − 10 log10 (|Ŷ|² + ε))²) over 50 Hz–16 kHz, ε = 1e-8 ×
  the recording's peak bin power, averaged over frames whose energy is within 60 dB of the
  loudest. Every bin counts alike, so the floor between partials (weak partials, the
  strike's broadband transient, room sound) weighs as much as the partials themselves.
- ``edc_error_db``: Schroeder energy-decay curve EDC(t) = 10 log10 (∫_t^∞ y² / ∫_0^∞ y²) of
  both, RMS difference over the times where the recording's EDC is above −40 dB.
"""
from __future__ import annotations

import numpy as np
from scipy.signal import stft


def lsd_db(x: np.ndarray, y: np.ndarray, fs: float) -> float:
    """LSD (dB) of the model's rendering y (T,) against the recording x (T,), fs in Hz."""
    f, _, X = stft(x, fs, nperseg=2048, noverlap=2048 - 512)
    _, _, Y = stft(y, fs, nperseg=2048, noverlap=2048 - 512)
    band = (f >= 50) & (f <= 16000)
    Px, Py = np.abs(X[band]) ** 2, np.abs(Y[band]) ** 2
    eps = 1e-8 * Px.max()
    frame_e = Px.sum(axis=0)
    use = frame_e >= 1e-6 * frame_e.max()
    d = 10 * np.log10(Px[:, use] + eps) - 10 * np.log10(Py[:, use] + eps)
    return float(np.mean(np.sqrt(np.mean(d ** 2, axis=0))))


def edc_db(y: np.ndarray) -> np.ndarray:
    """Schroeder energy-decay curve (T,) dB re the total energy."""
    e = np.cumsum((y ** 2)[::-1])[::-1]
    return 10 * np.log10(np.maximum(e / e[0], 1e-30))


def edc_error_db(x: np.ndarray, y: np.ndarray) -> float:
    """RMS EDC difference (dB) over the times the recording x's EDC is above −40 dB."""
    ex, ey = edc_db(x), edc_db(y)
    use = ex > -40
    return float(np.sqrt(np.mean((ex[use] - ey[use]) ** 2)))
