"""harminv (Debian ``harminv`` / ``libharminv3``, filter diagonalization) as a pole estimator.

Mandelshtam & Taylor, J. Chem. Phys. 107 (1997); S. G. Johnson's harminv 1.4.1. The library
is called through ctypes so the poles keep full float64 precision (the CLI prints 6
significant digits — FIELD-NOTES); the CLI is the fallback. To make harminv do its best
(FIELD-NOTES: one full-band run found 36/50 modes, banded runs 50/50) it gets exactly the
pencil's bands: each 1 kHz band is heterodyned to 0 Hz, low-pass filtered and decimated
(``physcan.sound.bands``), the vertices' band signals are compressed to their principal
components above the noise, and harminv runs on each component with no Q filter
(``-Q 0``) and no error filter; the poles of all components are merged (one per mode).
Modes with d ≤ 0 are dropped (harminv returns them on real data).
"""
from __future__ import annotations

import ctypes
import shutil
import subprocess

import numpy as np

from physcan.sound.bands import demodulate, design_lowpass
from physcan.sound.pencil import band_centres

_LIB = None


def _lib():
    global _LIB
    if _LIB is None:
        for name in ("libharminv.so.3", "/usr/lib/libharminv.so.3", "libharminv.so"):
            try:
                lib = ctypes.CDLL(name)
                break
            except OSError:
                lib = None
        if lib is not None:
            lib.harminv_data_create.restype = ctypes.c_void_p
            lib.harminv_data_create.argtypes = [ctypes.c_int, ctypes.c_void_p, ctypes.c_double,
                                                ctypes.c_double, ctypes.c_int]
            for fn in ("harminv_solve", "harminv_data_destroy"):
                getattr(lib, fn).argtypes = [ctypes.c_void_p]
            lib.harminv_get_num_freqs.argtypes = [ctypes.c_void_p]
            for fn in ("harminv_get_freq", "harminv_get_decay"):
                getattr(lib, fn).restype = ctypes.c_double
                getattr(lib, fn).argtypes = [ctypes.c_void_p, ctypes.c_int]
        _LIB = lib or False
    return _LIB


def ensure_harminv() -> str:
    """'library' or 'cli' — installs Debian harminv with apt-get if neither is present."""
    if _lib():
        return "library"
    if shutil.which("harminv") is None:
        subprocess.run(["apt-get", "install", "-y", "harminv", "libharminv3"], check=True,
                       stdout=subprocess.DEVNULL)
        global _LIB
        _LIB = None
        if _lib():
            return "library"
    if shutil.which("harminv") is None:
        raise RuntimeError("harminv is not installed and apt-get could not install it")
    return "cli"


def harminv_complex(x: np.ndarray, dt: float, f_lo: float, f_hi: float, nf: int = 100) -> np.ndarray:
    """Poles s (1/s) of x[j] ≈ Σ b e^{s j dt} (complex x), frequencies searched in [f_lo, f_hi] Hz."""
    x = np.ascontiguousarray(x, dtype=np.complex128)
    lib = _lib()
    # harminv's convention is e^{−iωt}: search the mirrored range and flip the sign back
    if lib:
        d = lib.harminv_data_create(len(x), x.ctypes.data, -f_hi * dt, -f_lo * dt, nf)
        lib.harminv_solve(d)
        n = lib.harminv_get_num_freqs(d)
        out = np.array([-lib.harminv_get_decay(d, k) / dt - 2j * np.pi * lib.harminv_get_freq(d, k) / dt
                        for k in range(n)], dtype=np.complex128)
        lib.harminv_data_destroy(d)
        return out
    txt = "\n".join(f"{v.real:.17g}{v.imag:+.17g}i" for v in x)
    r = subprocess.run(["harminv", "-t", repr(dt), "-Q", "0", "-e", "1e300", "--", f"{-f_hi}-{-f_lo}"],
                       input=txt, capture_output=True, text=True, check=True)
    rows = [ln.split(",") for ln in r.stdout.splitlines()[1:] if ln.strip() and not ln.startswith("#")]
    return np.array([-float(c[1]) - 2j * np.pi * float(c[0]) for c in rows], dtype=np.complex128)


def harminv_poles(Y: np.ndarray, fs: float, noise_psd, *, f_range=(20.0, 20000.0), width: float = 1000.0,
                  guard: float = 150.0, max_rows: int = 6, progress=None) -> tuple[np.ndarray, dict]:
    """Banded harminv with the pole-estimator interface of ``physcan.sound.pencil.pencil_poles``."""
    Y = np.atleast_2d(Y)
    D = max(1, int(fs // (2.6 * width)))
    fd = fs / D
    h = design_lowpass(fs, width / 2 + guard, fd - width / 2 - guard)
    centres = band_centres(f_range[0], min(f_range[1], 0.5 * fs - width / 2), width)
    poles = []
    for i, fc in enumerate(centres):
        Z, j0 = demodulate(Y, fs, fc, h, D)
        Z = Z[:, j0:]
        M = Z.shape[1]
        sigma = np.sqrt(np.mean(noise_psd(fc + np.linspace(-width / 2, width / 2, 9))) * fs / 2 * np.sum(h ** 2))
        U, S, Vh = np.linalg.svd(Z, full_matrices=False)
        r = int(min(max_rows, max(1, np.sum(S > 3 * sigma * (np.sqrt(M) + np.sqrt(Z.shape[0]))))))
        found = []                                     # (pole, energy) from every component
        for x in S[:r, None] * Vh[:r]:
            s = harminv_complex(x, D / fs, -width / 2 - guard, width / 2 + guard)
            s = s[np.isfinite(s) & (s.real < 0)]          # d > 0 only
            if not s.size:
                continue
            V = np.exp(np.outer(np.arange(M) * D / fs, s))
            b = np.linalg.lstsq(V, x, rcond=None)[0]
            energy = np.abs(b) ** 2 * np.sum(np.abs(V) ** 2, axis=0)
            # harminv returns ~nf modes, most of them noise: keep those whose energy in the
            # band signal clears the fit's own 15 dB acceptance (else the gains' least
            # squares on hundreds of noise poles dominates the run time)
            ok = energy >= 10 ** 1.5 * sigma ** 2
            found += list(zip(s[ok] + 2j * np.pi * fc, energy[ok]))
        kept = []
        for s, e in sorted(found, key=lambda p: -p[1]):
            f = s.imag / (2 * np.pi)
            if s.real >= 0 or abs(f - fc) > width / 2 or not f_range[0] <= f <= f_range[1]:
                continue
            if any(abs(s - o) < 0.1 * max(-s.real, -o.real) for o in kept):
                continue
            kept.append(s)
        poles += kept
        if progress:
            progress((i + 1) / len(centres), f"harminv: band {i + 1}/{len(centres)}")
    poles = np.array(sorted(poles, key=lambda z: z.imag), dtype=np.complex128)
    return poles, {"bands": int(len(centres)), "decimation": D, "backend": "library" if _lib() else "cli"}
