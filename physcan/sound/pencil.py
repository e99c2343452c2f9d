"""Banded matrix-pencil estimator with poles shared by all recordings (the "better method").

Hua & Sarkar, "Matrix pencil method for estimating parameters of exponentially damped/
undamped sinusoids in noise", IEEE Trans. ASSP 38 (1990), with the multi-channel form
(one pole set, many recordings) and per-band decimation (FIELD-NOTES: a full-rate
full-SVD pencil is too slow). Per band of width W:
1. demodulate every vertex's recording to the band (``bands.py``, Kaiser FIR, decimate);
2. compress the K recordings to the r strongest principal components (they span the same
   damped exponentials — shared poles);
3. stack their Hankel matrices, SVD, and keep the singular values above the noise edge
   κσ(√rows + √cols) — the model order comes from the data; a band whose recordings' largest
   singular value is not above the edge of pure noise, σ(√M + √K), is skipped before this
   (the costly) step;
4. the poles are the eigenvalues of the shift-invariance pencil of the right singular
   vectors; keep those whose frequency lies in the band's centre.
"""
from __future__ import annotations

import numpy as np

from ..parallel import ordered_map
from .bands import demodulate, design_lowpass


def band_centres(f_lo: float, f_hi: float, width: float) -> np.ndarray:
    n = int(np.ceil((f_hi - f_lo) / width))
    return f_lo + width * (np.arange(n) + 0.5)


def _band_poles(fc, *, Y, fs, h, D, width, noise_psd, f_range, max_rows, pencil, kappa):
    """``(model order or None when the band is too short, its poles)`` of the band centred on
    ``fc`` Hz: steps 1-4 above."""
    fd = fs / D
    none = np.zeros(0, dtype=np.complex128)
    Z, j0 = demodulate(Y, fs, fc, h, D)
    Z = Z[:, j0:]
    M = Z.shape[1]
    sigma = np.sqrt(np.mean(noise_psd(fc + np.linspace(-width / 2, width / 2, 9))) * fs / 2
                    * np.sum(h ** 2))
    U, S, Vh = np.linalg.svd(Z, full_matrices=False)
    if S[0] <= sigma * (np.sqrt(M) + np.sqrt(Z.shape[0])):
        return 0, none                     # the band's loudest direction is at the pure-noise
                                           # edge (Marchenko–Pastur): skip the Hankel stage
    r = int(min(max_rows, max(1, np.sum(S > 3 * sigma * (np.sqrt(M) + np.sqrt(Z.shape[0]))))))
    X = S[:r, None] * Vh[:r]
    L = int(min(pencil, M // 3))           # L ≈ M/3 is near-efficient (Hua & Sarkar)
    if L < 4:
        return None, none
    idx = np.arange(M - L)[:, None] + np.arange(L + 1)[None, :]
    Hs = np.concatenate([x[idx] for x in X], axis=0)
    # R of a QR has Hs's singular values and right vectors, without forming U (2× faster)
    _, Sh, Vhh = np.linalg.svd(np.linalg.qr(Hs, mode="r"))
    thr = kappa * sigma * (np.sqrt(Hs.shape[0]) + np.sqrt(Hs.shape[1]))
    n = int(min(np.sum(Sh > max(thr, Sh[0] * 1e-13)), L // 2))
    if n == 0:
        return n, none
    W = Vhh[:n].T
    Phi = np.linalg.lstsq(W[:-1], W[1:], rcond=None)[0]
    z = np.linalg.eigvals(Phi)
    z = z[np.abs(z) > 0]
    s = np.log(z) * fd + 2j * np.pi * fc
    f = s.imag / (2 * np.pi)
    keep = (np.abs(f - fc) <= width / 2) & (s.real < 0) & (f >= f_range[0]) & (f <= f_range[1])
    return n, s[keep]


def pencil_poles(Y: np.ndarray, fs: float, noise_psd, *, f_range=(20.0, 20000.0), width: float = 1000.0,
                 guard: float = 150.0, max_rows: int = 6, pencil: int = 400, kappa: float = 2.0,
                 progress=None) -> tuple[np.ndarray, dict]:
    """Poles s = −d + 2πi f (N,) complex, 1/s, shared by the recordings Y (K, T) Pa (from onset).

    noise_psd : callable f (Hz) → one-sided noise PSD (Pa²/Hz) of the rows of Y
    """
    Y = np.atleast_2d(Y)
    D = max(1, int(fs // (2.6 * width)))
    fd = fs / D
    h = design_lowpass(fs, width / 2 + guard, fd - width / 2 - guard)
    centres = band_centres(f_range[0], min(f_range[1], 0.5 * fs - width / 2), width)
    poles, orders = [], []
    bands = ordered_map(_band_poles, centres, Y=Y, fs=fs, h=h, D=D, width=width, noise_psd=noise_psd,
                        f_range=f_range, max_rows=max_rows, pencil=pencil, kappa=kappa)
    for i, (n, band) in enumerate(bands):
        if n is not None:
            orders.append(n)
        poles.extend(band)
        if progress and n:
            progress((i + 1) / len(centres), f"sound: band {i + 1}/{len(centres)}")
    poles = np.array(sorted(poles, key=lambda z: z.imag), dtype=np.complex128)
    return poles, {"bands": int(len(centres)), "decimation": D, "taps": int(len(h)), "band_orders": orders}
