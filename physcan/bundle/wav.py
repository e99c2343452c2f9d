"""Audio files for bundles: read any common format (libsndfile), write WAV losslessly.

Reading goes through ``soundfile`` (libsndfile): WAV PCM 16/24/32-bit, IEEE float 32/64,
WAVE_FORMAT_EXTENSIBLE, FLAC, OGG/Vorbis and the other containers libsndfile knows.
Samples come back as float64 in full-scale units: integer PCM is ``int / 2^(bits−1)``
(so −1 is the negative rail), float files are kept as they are. libsndfile quietly reads
a truncated WAV up to where it ends, so RIFF files are first checked chunk by chunk
(``check_riff``): a data chunk that runs past the end of the file is refused even when the
file was cut at a whole sample.

Writing (``encode_wav``, also through ``soundfile``) picks the narrowest lossless WAV for the
samples it is given: 16-bit PCM if every sample is a multiple of 2^−15 (what the facility's
16-bit microphone writes: byte-identical to the stdlib ``wave`` module), 24-bit PCM for
multiples of 2^−23, else 32-bit float if float32 holds them exactly, else 64-bit float — or
the subtype asked for (rendered sound: ``physcan.sound.wav``). A 24-bit or float recording
therefore keeps its precision through a bundle. Integer PCM is ``round(x · 2^(bits−1))``,
saturated: the scale reading divides by. The bytes carry no timestamps (libsndfile's ``PEAK``
chunk, which holds one, is dropped). This is physcan's one WAV codec.

Clipping is not judged here: ``physcan.sound.preconditions.clip_extent`` is the one rule
(import, ``bundle validate`` and ``fit`` all use it); a read refuses only a recording that
rule leaves too little of.
"""
from __future__ import annotations

import io
import struct
from dataclasses import dataclass

import numpy as np

from physcan.errors import BundleError

#: libsndfile subtypes read, with the precision each keeps (bits; "f" for floating point)
PRECISION = {"PCM_16": "16", "PCM_24": "24", "PCM_32": "32", "FLOAT": "32f", "DOUBLE": "64f",
             "VORBIS": "32f", "OPUS": "32f"}
_ALLOWED = "mono or multichannel WAV (PCM 16/24/32-bit, float 32/64, extensible), FLAC or OGG"


@dataclass(frozen=True)
class Audio:
    """samples (T, C) float64 in full-scale units; sample_rate Hz; subtype (libsndfile name,
    e.g. "PCM_24"); format ("WAV", "FLAC", "OGG", ...); comment the file's comment text
    (WAV: LIST/INFO ICMT), "" if none."""

    samples: np.ndarray
    sample_rate: int
    subtype: str
    format: str
    comment: str = ""

    @property
    def precision(self) -> str:
        return PRECISION.get(self.subtype, self.subtype)


def to_precision(samples: np.ndarray, precision: str) -> np.ndarray:
    """Samples rounded onto the grid of ``precision`` ("16", "24", "32", "32f", "64f")."""
    x = np.asarray(samples, dtype=np.float64)
    if precision.endswith("f"):
        return x.astype(np.float32).astype(np.float64) if precision == "32f" else x
    q = float(1 << (int(precision) - 1))
    return np.clip(np.round(x * q), -q, q - 1) / q


def check_riff(data: bytes, name: str) -> None:
    """Refuse a RIFF/WAVE file whose chunks do not fit in it (a truncated download or copy).

    Raises
    ------
    BundleError
        The RIFF size or a chunk's size runs past the end of the file, or no data chunk.
    """
    if len(data) < 12 or data[:4] not in (b"RIFF", b"RIFX") or data[8:12] != b"WAVE":
        return                                   # not RIFF/WAVE: libsndfile judges it
    riff = struct.unpack("<I", data[4:8])[0]
    streaming = riff in (0, 0xFFFFFFFF)          # a recorder that never closed the file
    if not streaming and riff + 8 > len(data):
        raise BundleError(name, "RIFF size", riff + 8, f"≤ the file's {len(data)} bytes",
                          "the file is truncated (an interrupted copy or download): export it again")
    pos, found = 12, False
    while pos + 8 <= len(data):
        tag, size = data[pos:pos + 4], struct.unpack("<I", data[pos + 4:pos + 8])[0]
        if tag == b"data":
            found = True
            if not streaming and size != 0xFFFFFFFF and pos + 8 + size > len(data):
                raise BundleError(name, "data chunk size", size,
                                  f"≤ the {len(data) - pos - 8} bytes left in the file",
                                  "the file is truncated (an interrupted copy or download): export it again")
        pos += 8 + size + (size % 2)
    if not found:
        raise BundleError(name, "(format)", "no data chunk", _ALLOWED)


def read_audio(source, name: str | None = None) -> Audio:
    """A file path or the file's bytes → :class:`Audio` (every channel, full-scale float64).

    Raises
    ------
    BundleError
        Missing, truncated (``check_riff``) or unreadable file, an unsupported encoding
        (e.g. 8-bit PCM, µ-law), or no samples.
    """
    import soundfile as sf
    if isinstance(source, (bytes, bytearray)):
        data, name = bytes(source), name or "(audio bytes)"
    else:
        name = name or str(source)
        try:
            with open(source, "rb") as fh:
                data = fh.read()
        except OSError as exc:
            raise BundleError(name, "(file)", type(exc).__name__, "an existing, readable audio file",
                              "check the path") from None
    check_riff(data, name)
    try:
        with sf.SoundFile(io.BytesIO(data)) as f:
            subtype, fmt, fs, comment = f.subtype, f.format, f.samplerate, f.comment or ""
            x = f.read(dtype="float64", always_2d=True)
    except (sf.LibsndfileError, RuntimeError, TypeError) as exc:
        raise BundleError(name, "(format)", str(exc), _ALLOWED,
                          "export as WAV (PCM or float) or FLAC; MP3/AAC/M4A are not read") from None
    if subtype not in PRECISION:
        bits = {"PCM_S8": 8, "PCM_U8": 8}.get(subtype, subtype)
        raise BundleError(name, "bits_per_sample", bits, "PCM 16/24/32-bit, float 32/64 or Vorbis/Opus",
                          "export as 16- or 24-bit PCM or 32-bit float")
    if len(x) == 0:
        raise BundleError(name, "frames", 0, "a non-empty recording")
    return Audio(samples=x, sample_rate=int(fs), subtype=subtype, format=fmt, comment=comment)


def _lossless_subtype(x: np.ndarray) -> str:
    for bits in (16, 24):
        q = x * float(1 << (bits - 1))
        if np.all(q == np.round(q)) and np.all(np.abs(q) <= 1 << (bits - 1)):
            return f"PCM_{bits}"
    return "FLOAT" if np.all(x.astype(np.float32) == x) else "DOUBLE"


def _without_peak_chunk(data: bytes) -> bytes:
    """RIFF/WAVE bytes without libsndfile's PEAK chunk (it stores the time of writing)."""
    out, pos = [data[:12]], 12
    while pos + 8 <= len(data):
        size = struct.unpack("<I", data[pos + 4:pos + 8])[0]
        end = pos + 8 + size + (size % 2)
        if data[pos:pos + 4] != b"PEAK":
            out.append(data[pos:end])
        pos = end
    body = b"".join(out)
    return body[:4] + struct.pack("<I", len(body) - 8) + body[8:]


def encode_wav(samples: np.ndarray, sample_rate: float, *, subtype: str | None = None,
               comment: str | None = None, container: str = "WAV") -> bytes:
    """float samples (T,) in [−1, 1] → mono WAV bytes at integer ``sample_rate`` Hz: the
    narrowest lossless encoding (module docstring), or ``subtype`` ("PCM_16", "PCM_24",
    "PCM_32", "FLOAT", "DOUBLE"); ``comment`` goes into the LIST/INFO ICMT chunk.
    ``container="FLAC"``: the same samples losslessly in FLAC (integer PCM 16/24 only; a
    bundle 1.1's pings, about a third of the WAV bytes).

    Raises
    ------
    ValueError
        An unknown subtype or container, or FLAC for samples that need 32-bit or float.
    """
    import soundfile as sf
    x = np.asarray(samples, dtype=np.float64).ravel()
    kind = subtype or _lossless_subtype(x)
    if kind not in PRECISION or kind in ("VORBIS", "OPUS"):
        raise ValueError(f"subtype={subtype!r}; allowed: PCM_16, PCM_24, PCM_32, FLOAT, DOUBLE")
    if container not in ("WAV", "FLAC") or (container == "FLAC" and kind not in ("PCM_16", "PCM_24")):
        raise ValueError(f"container={container!r} with subtype {kind}; allowed: WAV, or FLAC with PCM_16/PCM_24")
    if kind.startswith("PCM"):          # round onto the grid here: libsndfile's own rounding of ±1 differs
        x = to_precision(x, PRECISION[kind])
    buf = io.BytesIO()
    level = {"compression_level": 1.0} if container == "FLAC" else {}     # smallest; decoding as fast
    with sf.SoundFile(buf, "w", int(sample_rate), 1, subtype=kind, format=container, **level) as f:
        if comment:
            f.comment = comment
        f.write(x)
    return _without_peak_chunk(buf.getvalue()) if container == "WAV" else buf.getvalue()


def decode_wav(data: bytes, name: str, sample_rate: float) -> np.ndarray:
    """A bundle's WAV bytes → float64 samples (T,) in full-scale units.

    Raises
    ------
    BundleError
        Unreadable or truncated, not mono, a sample rate other than ``sample_rate`` Hz, or
        clipped so badly that too little is left to fit
        (``physcan.sound.preconditions.clip_extent``).
    """
    from physcan.sound.preconditions import clip_finding
    a = read_audio(data, name)
    if a.samples.shape[1] != 1:
        raise BundleError(name, "channels", a.samples.shape[1], "1 (mono)", "write one WAV per microphone")
    if float(a.sample_rate) != float(sample_rate):
        raise BundleError(name, "sample_rate", a.sample_rate, f"{sample_rate:g} Hz (sound.sample_rate_hz)",
                          "resample, or record every WAV at the rate declared in bundle.json")
    x = a.samples[:, 0]
    clip = clip_finding(x, name)
    if clip is not None and clip.level == "error":
        raise clip.to_error()
    return x
