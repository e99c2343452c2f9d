"""Rendered WAVs go through physcan's one WAV codec (physcan.bundle.wav, libsndfile) and
physcan.atomic: the Pa-per-full-scale gain round-trips, integer PCM is scaled by 2^15 like a
bundle's, the file gets the usual permissions (not mkstemp's 0600) and its bytes are the same
every time (no PEAK chunk with a timestamp)."""
import os
import time

import numpy as np
import pytest
import soundfile as sf

from physcan.bundle.wav import encode_wav, read_audio
from physcan.sound.wav import PEAK_DBFS, read_rendered_wav, write_rendered_wav

FS = 44100


def _pressure():
    t = np.arange(FS // 4) / FS
    return 0.37 * np.exp(-8 * t) * np.sin(2 * np.pi * 523.0 * t)            # Pa


@pytest.mark.parametrize("fmt, lsb", [("pcm16", 2.0 ** -15), ("float32", 1e-7)])
def test_rendered_wav_round_trips_pascals_with_the_bundle_scale(tmp_path, fmt, lsb):
    p = _pressure()
    G = write_rendered_wav(tmp_path / "a.wav", p, FS, fmt=fmt)
    assert G == pytest.approx(np.abs(p).max() / 10 ** (PEAK_DBFS / 20))
    x, fs, G2 = read_rendered_wav(tmp_path / "a.wav")
    assert fs == FS and G2 == G
    assert np.abs(x * G - p).max() <= 0.5 * lsb * G * (1 + 1e-9)
    if fmt == "pcm16":        # a second reader: soundfile's int16 view is round(p / G · 2^15)
        raw, _ = sf.read(tmp_path / "a.wav", dtype="int16")
        np.testing.assert_array_equal(raw, np.round(p / G * 32768).astype(np.int16))


def test_rendered_wav_is_written_atomically_with_normal_permissions(tmp_path):
    out = tmp_path / "b.wav"
    write_rendered_wav(out, _pressure(), FS)
    umask = os.umask(0)
    os.umask(umask)
    assert out.stat().st_mode & 0o777 == 0o666 & ~umask
    assert [p.name for p in tmp_path.iterdir()] == ["b.wav"]               # no temporary left
    with pytest.raises(ValueError, match="NaN"):
        write_rendered_wav(out, np.array([0.0, np.nan]), FS)
    assert read_rendered_wav(out)[0].size == FS // 4                          # the old file is intact


def test_float_wav_bytes_are_deterministic_and_lossless():
    x = np.random.default_rng(0).uniform(-1, 1, 1000).astype(np.float32).astype(np.float64)
    a = encode_wav(x, FS)
    time.sleep(1.1)                                                           # libsndfile's PEAK holds a time
    assert encode_wav(x, FS) == a and b"PEAK" not in a
    got = read_audio(a, "x.wav")
    assert got.subtype == "FLOAT" and np.array_equal(got.samples[:, 0], x)
