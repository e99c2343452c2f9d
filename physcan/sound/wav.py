"""WAV files for rendered sound: write (16-bit PCM or 32-bit float) atomically, read back.

A rendered signal is sound pressure in Pa. It is stored normalised: sample = p / G with
G = ``pa_per_full_scale`` (Pa at digital full scale ±1). By default G puts the peak at
−1 dBFS (G = max|p| / 10^(−1/20)); the gain is written into the file as a RIFF
``LIST/INFO`` ``ICMT`` comment ``physcan pa_per_full_scale=<G>`` (any player ignores it) and
returned, so ``read_wav`` recovers Pa. Written with plain RIFF chunks (no soundfile needed);
the file appears atomically (temporary sibling, then ``os.replace``).
"""
from __future__ import annotations

import os
import re
import struct
import tempfile
from pathlib import Path

import numpy as np

#: Peak level of a normalised file, dBFS (headroom for resampling players).
PEAK_DBFS = -1.0
FORMATS = ("pcm16", "float32")
_TAG = re.compile(rb"physcan pa_per_full_scale=([0-9eE+\-.]+)")


def _chunk(tag: bytes, data: bytes) -> bytes:
    pad = b"\0" if len(data) % 2 else b""
    return tag + struct.pack("<I", len(data)) + data + pad


def encode_rendered_wav(samples: np.ndarray, fs: int, fmt: str, comment: str) -> bytes:
    """Normalised samples (T,) in [−1, 1] → WAV bytes (mono, ``fmt`` "pcm16" | "float32")."""
    x = np.asarray(samples, dtype=np.float64)
    if fmt == "pcm16":
        data = np.clip(np.round(x * 32767.0), -32768, 32767).astype("<i2").tobytes()
        fmt_chunk = struct.pack("<HHIIHH", 1, 1, fs, fs * 2, 2, 16)
    else:
        data = x.astype("<f4").tobytes()
        fmt_chunk = struct.pack("<HHIIHHH", 3, 1, fs, fs * 4, 4, 32, 0)
    info = _chunk(b"LIST", b"INFO" + _chunk(b"ICMT", comment.encode("ascii") + b"\0"))
    body = b"WAVE" + _chunk(b"fmt ", fmt_chunk) + info + _chunk(b"data", data)
    return b"RIFF" + struct.pack("<I", len(body)) + body


def write_rendered_wav(path, pressure_pa: np.ndarray, fs: float, *, fmt: str = "pcm16",
                       pa_per_full_scale: float | None = None) -> float:
    """Write sound pressure (T,) Pa to ``path`` as a mono WAV; return G (Pa at full scale).

    Parameters
    ----------
    pressure_pa : (T,) float, Pa
    fs : Hz, an integer rate
    fmt : "pcm16" (default) or "float32"
    pa_per_full_scale : G, or None for peak normalisation to ``PEAK_DBFS``; a silent signal
        gets G = 1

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
    peak = float(np.max(np.abs(p), initial=0.0))
    if pa_per_full_scale is None:
        G = peak / 10 ** (PEAK_DBFS / 20) if peak > 0 else 1.0
    else:
        G = float(pa_per_full_scale)
        if not (np.isfinite(G) and G > 0):
            raise ValueError(f"pa_per_full_scale={pa_per_full_scale!r} Pa; must be > 0")
    data = encode_rendered_wav(p / G, int(fs), fmt, f"physcan pa_per_full_scale={G!r}")
    target = Path(path).absolute()
    target.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, target)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise
    return G


def read_rendered_wav(path) -> tuple[np.ndarray, int, float | None]:
    """A mono WAV written by ``write_rendered_wav`` (or any 16-bit PCM / float32 WAV):
    (samples (T,) float64 in full-scale units, fs Hz, G Pa per full scale or None)."""
    raw = Path(path).read_bytes()
    if raw[:4] != b"RIFF" or raw[8:12] != b"WAVE":
        raise ValueError(f"{path}: not a RIFF/WAVE file")
    pos, fmt, data, G = 12, None, None, None
    while pos + 8 <= len(raw):
        tag, size = raw[pos:pos + 4], struct.unpack("<I", raw[pos + 4:pos + 8])[0]
        body = raw[pos + 8:pos + 8 + size]
        if tag == b"fmt ":
            fmt = struct.unpack("<HHIIHH", body[:16])
        elif tag == b"data":
            data = body
        elif tag == b"LIST":
            m = _TAG.search(body)
            G = float(m.group(1)) if m else G
        pos += 8 + size + (size % 2)
    if fmt is None or data is None:
        raise ValueError(f"{path}: WAV without fmt or data chunk")
    code, ch, fs, _, _, bits = fmt
    if ch != 1 or (code, bits) not in ((1, 16), (3, 32)):
        raise ValueError(f"{path}: {ch} channels, format {code}, {bits} bits; expected mono "
                         "16-bit PCM or 32-bit float")
    x = (np.frombuffer(data, "<i2") / 32767.0) if code == 1 else np.frombuffer(data, "<f4").astype(np.float64)
    return x, int(fs), G
