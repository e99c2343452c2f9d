"""Audio as 16-bit PCM mono WAV (stdlib ``wave``).

Samples are int16; records hold float64 ``int16 / 32768`` in [−1, 1). A recording is
*clipped* where at least ``layout.CLIP_RUN`` (3) consecutive samples sit at full scale
(int16 value +32767 or −32768): the converter saturated, so the waveform there is lost.
"""
from __future__ import annotations

import io
import wave

import numpy as np

from physcan.errors import BundleError
from physcan.bundle import layout

FULL_SCALE = 32768.0


def quantize(samples: np.ndarray) -> np.ndarray:
    """float samples (T,) in [−1, 1] → int16 (T,) = round(32768·x), saturated."""
    x = np.round(np.asarray(samples, dtype=np.float64) * FULL_SCALE)
    return np.clip(x, -32768, 32767).astype("<i2")


def clipped_at(pcm: np.ndarray) -> int | None:
    """Index of the first sample of the first run of ≥ CLIP_RUN full-scale samples, or None."""
    at_rail = (pcm >= 32767) | (pcm <= -32768)
    if layout.CLIP_RUN <= 1:
        hits = np.flatnonzero(at_rail)
        return int(hits[0]) if len(hits) else None
    # a run of length n starts at i where n consecutive flags are set
    run = np.convolve(at_rail.astype(np.int32), np.ones(layout.CLIP_RUN, np.int32), "valid")
    hits = np.flatnonzero(run == layout.CLIP_RUN)
    return int(hits[0]) if len(hits) else None


def encode_wav(samples: np.ndarray, sample_rate: float) -> bytes:
    """float samples (T,) in [−1, 1] → WAV bytes at integer ``sample_rate`` Hz."""
    buf = io.BytesIO()
    with wave.open(buf, "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(int(sample_rate))
        w.writeframes(quantize(samples).tobytes())
    return buf.getvalue()


def decode_wav(data: bytes, name: str, sample_rate: float) -> np.ndarray:
    """WAV bytes → float64 samples (T,) = int16 / 32768.

    Raises
    ------
    BundleError
        Not a PCM WAV, not 16-bit, not mono, a sample rate other than ``sample_rate`` Hz,
        or clipped (see module docstring).
    """
    try:
        with wave.open(io.BytesIO(data), "rb") as w:
            channels, width, rate = w.getnchannels(), w.getsampwidth(), w.getframerate()
            frames = w.readframes(w.getnframes())
    except (wave.Error, EOFError) as exc:
        raise BundleError(name, "(format)", str(exc), "16-bit PCM mono WAV",
                          "write plain PCM (WAVE_FORMAT_PCM), not float or extensible") from None
    if width != 2:
        raise BundleError(name, "bits_per_sample", 8 * width, "16",
                          "convert to 16-bit PCM; record the scale in microphone.gain_pa_per_full_scale")
    if channels != 1:
        raise BundleError(name, "channels", channels, "1 (mono)", "write one WAV per microphone")
    if float(rate) != float(sample_rate):
        raise BundleError(name, "sample_rate", rate, f"{sample_rate:g} Hz (sound.sample_rate_hz)",
                          "resample, or record every WAV at the rate declared in bundle.json")
    pcm = np.frombuffer(frames, dtype="<i2")
    at = clipped_at(pcm)
    if at is not None:
        raise BundleError(name, f"sample {at}", int(pcm[at]),
                          f"fewer than {layout.CLIP_RUN} consecutive samples at full scale",
                          "the recording clipped: lower the microphone gain and re-record")
    return pcm.astype(np.float64) / FULL_SCALE
