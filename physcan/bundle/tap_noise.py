"""A background-noise recording made from the taps themselves, for ``import_sound`` when the
user recorded no room tone.

The samples before each tap's onset are noise and nothing else: when they add up to at
least ``MIN_PRE_ONSET_S`` they are the background, as recorded (mains hum included, so the
fit's hum detector still sees it). Otherwise (impulse responses that start at t = 0, taps
cut right at the onset) the noise comes from the last ``TAIL_FRACTION`` of each tap, where
the longest-ringing modes may still sound: the tails' Welch spectrum is taken through a
running ``FLOOR_PERCENTILE``-th percentile over ``FLOOR_OCTAVES`` octave (divided by that
percentile of the χ² spread of a pure-noise spectrum, so noise alone comes out unbiased),
which ignores narrow modal lines and their window leakage and keeps the broadband floor, and a noise signal with that
spectrum (seeded, so imports are reproducible) is written as the background.
"""
from __future__ import annotations

import numpy as np
from scipy.ndimage import percentile_filter
from scipy.signal import welch
from scipy.stats import chi2

MIN_PRE_ONSET_S = 0.05
TAIL_FRACTION = 0.1
FLOOR_OCTAVES = 1.0
FLOOR_PERCENTILE = 10
SEED = 20010812


def noise_from_taps(before: list, taps: list, fs: float) -> tuple[np.ndarray, str]:
    """(background samples (T,) full-scale units, how they were made) from the pre-onset
    segments ``before`` and the cut taps ``taps`` (lists of (T_i,) arrays)."""
    pre = np.concatenate(before) if before else np.zeros(0)
    if len(pre) >= MIN_PRE_ONSET_S * fs:
        return pre, "from the taps' pre-onset samples"
    tails = [x[len(x) - int(TAIL_FRACTION * len(x)):] for x in taps]
    n = min(min(len(t) for t in tails), int(0.1 * fs))
    if n < 16:
        return np.zeros(0), "none (taps too short)"
    # one spectrum per tail, averaged: joining them would add a broadband step at each seam
    f, P = welch(np.stack([t[:n] for t in tails]), fs=fs, nperseg=n, noverlap=n // 2, axis=-1)
    P = P.mean(axis=0)
    dof = 2 * len(tails)                  # one Hann segment per tail, χ² with 2 dof each
    # a window of MEDIAN_OCTAVES at the band's centre frequency, in bins, on a log-spaced copy
    logf = np.geomspace(max(f[1], 1.0), f[-1], 4 * len(f))
    logP = np.interp(logf, f, P)
    width = max(3, int(round(FLOOR_OCTAVES / np.log2(logf[1] / logf[0]))))
    low = percentile_filter(logP, FLOOR_PERCENTILE, size=width, mode="nearest")
    floor = np.interp(f, logf, low) / (chi2.ppf(FLOOR_PERCENTILE / 100, dof) / dof)   # unbiased for noise
    T = len(np.concatenate(tails))
    rng = np.random.default_rng(SEED)
    spec = np.fft.rfft(rng.standard_normal(T))
    fT = np.fft.rfftfreq(T, 1 / fs)
    shaped = np.fft.irfft(spec * np.sqrt(np.interp(fT, f, floor) * fs / 2), T)
    return np.clip(shaped, -1.0, 1.0), "synthetic, with the spectrum of the taps' tails (10th percentile over an octave)"
