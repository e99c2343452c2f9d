"""WAV files for rendered sound: write (16-bit PCM or 32-bit float) atomically, read back.

A rendered signal is sound pressure in Pa. It is stored normalised: sample = p / G with
G = ``pa_per_full_scale`` (Pa at digital full scale ±1). By default G puts the peak at
−1 dBFS (G = max|p| / 10^(−1/20)); the gain is written into the file as its comment (WAV
``LIST/INFO`` ``ICMT``: ``physcan pa_per_full_scale=<G>``; any player ignores it) and
returned, so ``read_rendered_wav`` recovers Pa. Encoding and decoding are physcan's one WAV
codec, ``physcan.bundle.wav`` (libsndfile; integer PCM scaled by 2^(bits−1)); the file
appears atomically (``physcan.atomic``).
"""
from __future__ import annotations

import re

import numpy as np

from physcan.atomic import write_bytes_atomic
from physcan.bundle.wav import encode_wav, read_audio

#: Peak level of a normalised file, dBFS (headroom for resampling players).
PEAK_DBFS = -1.0
#: Rendered formats → libsndfile subtypes.
FORMATS = {"pcm16": "PCM_16", "float32": "FLOAT"}
_TAG = re.compile(r"physcan pa_per_full_scale=([0-9eE+\-.]+)")


def full_scale_for(pressure_pa: np.ndarray) -> float:
    """G (Pa at full scale) that puts the peak of ``pressure_pa`` at ``PEAK_DBFS``; 1 for silence."""
    peak = float(np.max(np.abs(np.asarray(pressure_pa, dtype=np.float64)), initial=0.0))
    return peak / 10 ** (PEAK_DBFS / 20) if peak > 0 else 1.0


def write_rendered_wav(path, pressure_pa: np.ndarray, fs: float, *, fmt: str = "pcm16",
                       pa_per_full_scale: float | None = None) -> float:
    """Write sound pressure (T,) Pa to ``path`` as a mono WAV; return G (Pa at full scale).

    Parameters
    ----------
    pressure_pa : (T,) float, Pa
    fs : Hz, an integer rate
    fmt : "pcm16" (default) or "float32"
    pa_per_full_scale : G, or None for peak normalisation to ``PEAK_DBFS`` (``full_scale_for``)

    Raises
    ------
    ValueError
        Non-finite samples, an unknown format, a non-integer or non-positive rate, G ≤ 0.
    """
    p = np.asarray(pressure_pa, dtype=np.float64).ravel()
    if fmt not in FORMATS:
        raise ValueError(f"fmt={fmt!r}; allowed: {', '.join(FORMATS)}")
    if not (fs > 0 and float(fs) == int(fs)):
        raise ValueError(f"fs={fs!r} Hz; a WAV stores a positive integer rate")
    if not np.all(np.isfinite(p)):
        raise ValueError("pressure contains NaN or inf; nothing written")
    if pa_per_full_scale is None:
        G = full_scale_for(p)
    else:
        G = float(pa_per_full_scale)
        if not (np.isfinite(G) and G > 0):
            raise ValueError(f"pa_per_full_scale={pa_per_full_scale!r} Pa; must be > 0")
    write_bytes_atomic(path, encode_wav(p / G, int(fs), subtype=FORMATS[fmt],
                                        comment=f"physcan pa_per_full_scale={G!r}"))
    return G


def read_rendered_wav(path) -> tuple[np.ndarray, int, float | None]:
    """A mono WAV written by ``write_rendered_wav`` (or any mono audio file libsndfile reads):
    (samples (T,) float64 in full-scale units, fs Hz, G Pa per full scale or None).

    Raises
    ------
    BundleError
        Unreadable, truncated or not mono, naming the file.
    """
    from physcan.errors import BundleError
    a = read_audio(path)
    if a.samples.shape[1] != 1:
        raise BundleError(str(path), "channels", a.samples.shape[1], "1 (mono)")
    m = _TAG.search(a.comment)
    return a.samples[:, 0], a.sample_rate, float(m.group(1)) if m else None
