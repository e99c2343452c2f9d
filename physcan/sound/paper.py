"""The paper's estimator (§7 "Parameter estimation"): peaks, then Steiglitz–McBride refinement.

For each peak f_p of the noise-corrected average power spectrum (``peaks.py``), the
windowed Fourier transform at f_p (20 ms Hann window, hop H ≈ fs/5500) of the strongest
recording is a complex trajectory X(m) = Σ β_n w_n^m, w_n = e^{(s_n − 2πi f_p)H/fs}: a sum
of damped exponentials ("phase reconstruction", [3]). A few of them (3) are fitted by
Steiglitz–McBride (``stmcb.py``); poles inside the window's main lobe with a significant
share of the trajectory's energy are kept, which resolves closely spaced modes. Poles
found from several peaks are merged.
"""
from __future__ import annotations

import numpy as np

from .bands import demodulate
from .peaks import average_power_spectrum, pick_peaks
from .stmcb import stmcb


def paper_poles(Y: np.ndarray, fs: float, noise_psd, *, f_range=(20.0, 20000.0), window_s: float = 0.02,
                n_exp: int = 3, min_share: float = 1e-3, progress=None) -> tuple[np.ndarray, dict]:
    """Poles s = −d + 2πi f (N,) complex, 1/s, of recordings Y (K, T) Pa sampled from the onset.

    noise_psd : callable f (Hz) → one-sided noise PSD of the rows of Y (Pa²/Hz)
    """
    f, P, Prow = average_power_spectrum(Y, fs, window_s, per_row=True)
    fp, _ = pick_peaks(f, P, noise_psd(f), f_range=f_range)
    Nw = int(round(window_s * fs))
    h = np.hanning(Nw + 2)[1:-1]
    h /= h.sum()
    H = max(1, int(round(fs / 5512.5)))
    lobe = 2.0 / window_s
    cands = []
    for i, fc in enumerate(fp):
        k = int(np.argmax(Prow[:, int(np.argmin(np.abs(f - fc)))]))   # the loudest recording
        Z, j0 = demodulate(Y[k:k + 1], fs, fc, h, H)
        x = Z[0, j0:]
        # keep the part of the trajectory above the noise
        sig = np.sqrt(noise_psd(np.array([fc]))[0] * fs / 2 * np.sum(h ** 2))
        above = np.flatnonzero(np.abs(x) > 3 * sig)
        end = max(int(above[-1]) + 1 if above.size else 0, 8 * (2 * n_exp + 1))
        x = x[:min(end, len(x))]
        try:
            _, a = stmcb(x, n_exp - 1, n_exp)
        except (ValueError, np.linalg.LinAlgError):
            continue
        w = np.roots(a)
        w = w[(np.abs(w) < 1) & (np.abs(w) > 0)]
        if not w.size:
            continue
        m = np.arange(len(x))
        V = w[None, :] ** m[:, None]
        beta = np.linalg.lstsq(V, x, rcond=None)[0]
        energy = np.abs(beta) ** 2 / np.maximum(1 - np.abs(w) ** 2, 1e-12)
        s = np.log(w) * fs / H + 2j * np.pi * fc
        keep = (energy >= min_share * energy.max()) & (np.abs(s.imag / (2 * np.pi) - fc) < lobe)
        for sn, en in zip(s[keep], energy[keep]):
            cands.append((sn, en, abs(sn.imag / (2 * np.pi) - fc)))
        if progress:
            progress((i + 1) / max(len(fp), 1), f"sound: refined {i + 1}/{len(fp)} peaks")
    poles = _merge(cands)
    return poles, {"n_peaks": int(len(fp)), "hop": H, "window_s": window_s}


def _merge(cands) -> np.ndarray:
    """One pole per mode: candidates closer than a tenth of their half-power bandwidth
    are the same mode; keep the one fitted nearest its trajectory's centre."""
    out = []
    for s, en, off in sorted(cands, key=lambda c: c[2]):
        d = -s.real
        if d <= 0:
            continue
        if any(abs(s.imag - o.imag) < 0.1 * max(d, -o.real) for o in out):
            continue
        out.append(s)
    return np.array(sorted(out, key=lambda z: z.imag), dtype=np.complex128)
