"""physcan/bundle/import_sound.py: a phone-and-pen tap session → a bundle → fit_sound."""
import wave

import numpy as np
import pytest
import trimesh

from physcan.bundle import read_bundle
from physcan.bundle.import_sound import import_sound
from physcan.errors import BundleError
from physcan.geometry.fit import fit_geometry
from physcan.sound.fit import fit_sound

FS = 48000                      # a phone's rate (not 44.1 kHz on purpose)
F = np.array([612.0, 1587.0, 3904.0])
D = np.array([9.0, 15.0, 30.0])
GAINS = np.array([[1.0, 0.4], [0.5, 1.0], [0.3, 0.2]])   # (N, 2 vertices), Pa/(N·s)·J
TAP_VERTICES = (3, 17)
F_REL_TOL = 1e-5                # imported taps: relative frequency error
D_REL_TOL = 1e-3                # relative decay error (16-bit noise; measured ≤ 2e-5)
GAIN_RATIO_DB = 0.05            # vertex-to-vertex gain ratio per mode (unaligned repeats: 0.12 dB)
GAIN_REL_TOL = 1e-3             # t0 = start: gains of impulse responses, relative (16-bit noise)


def _write_wav(path, x, fs=FS, channels=1):
    pcm = np.clip(np.round(np.asarray(x) * 32768), -32768, 32767).astype("<i2")
    if channels == 2:
        pcm = np.repeat(pcm[:, None], 2, axis=1)
    with wave.open(str(path), "wb") as w:
        w.setnchannels(channels)
        w.setsampwidth(2)
        w.setframerate(fs)
        w.writeframes(pcm.tobytes())


def _tap(col, delay_s, rng, T=0.3, fs=FS, scale=1.0):
    t = np.arange(int(T * fs)) / fs - delay_s
    y = np.where(t >= 0, np.sum(GAINS[:, col, None] * np.exp(-D[:, None] * np.clip(t, 0, None))
                                * np.sin(2 * np.pi * F[:, None] * t), axis=0), 0.0)
    return 0.4 * scale * y / 1.7 + 1e-4 * rng.normal(size=len(t))


@pytest.fixture()
def session(tmp_path):
    rng = np.random.default_rng(7)
    sphere = trimesh.creation.icosphere(1, radius=0.06)
    sphere.export(tmp_path / "obj.ply")
    taps = []
    for i, (col, delay) in enumerate([(0, 0.0501234), (0, 0.0623457), (1, 0.0409876), (1, 0.0555555)]):
        p = tmp_path / f"tap{i}.wav"
        _write_wav(p, _tap(col, delay, rng), channels=2 if i == 1 else 1)
        where = TAP_VERTICES[col] if i != 3 else tuple(sphere.vertices[TAP_VERTICES[1]] * 1.01)
        taps.append((p, where))
    _write_wav(tmp_path / "bg.wav", 1e-4 * rng.normal(size=FS // 2))
    return tmp_path, taps, sphere


def test_imported_taps_fit_to_the_true_modes(session):
    tmp, taps, sphere = session
    out = import_sound(tmp / "obj.ply", taps, tmp / "bg.wav", tmp / "obj.bundle")
    b = read_bundle(out)
    assert b.geometry.source == "user-mesh" and len(b.geometry.level_faces) == 1
    assert [p.vertex for p in b.sound.pings] == [3, 3, 17, 17]          # the point snapped to 17
    assert b.sound.sample_rate == FS and b.manifest["instruments"]["pinger"]["impulse_known"] is False
    m = fit_sound(b, fit_geometry(b.geometry))
    assert len(m.frequencies) == len(F)
    order = np.argsort(m.frequencies)
    f, d, A = m.frequencies[order].astype(float), m.decay_rates[order].astype(float), m.gains[order]
    assert np.all(np.abs(f / F - 1) < F_REL_TOL)
    assert np.all(np.abs(d / D - 1) < D_REL_TOL)
    ratio_db = 20 * np.log10(np.abs(A[:, 0] / A[:, 1]))
    assert np.all(np.abs(ratio_db - 20 * np.log10(GAINS[:, 0] / GAINS[:, 1])) < GAIN_RATIO_DB)


def test_known_impulse_scales_gains(session):
    tmp, taps, _ = session
    b1 = read_bundle(import_sound(tmp / "obj.ply", taps, tmp / "bg.wav", tmp / "a.bundle"))
    b2 = read_bundle(import_sound(tmp / "obj.ply", taps, tmp / "bg.wav", tmp / "b.bundle",
                                  impulse_n_s=2e-3, gain_pa_per_full_scale=10.0))
    g1 = fit_sound(b1, None).gains
    g2 = fit_sound(b2, None).gains
    assert np.allclose(g2, g1 * 10.0 / 2e-3, rtol=1e-3)


def test_missing_wav_is_named(session):
    tmp, taps, _ = session
    with pytest.raises(BundleError, match="nope.wav"):
        import_sound(tmp / "obj.ply", taps + [(tmp / "nope.wav", 0)], tmp / "bg.wav", tmp / "x.bundle")
    assert not (tmp / "x.bundle").exists()


def test_mismatched_sample_rate_raises(session):
    tmp, taps, _ = session
    _write_wav(tmp / "odd.wav", _tap(0, 0.05, np.random.default_rng(0), fs=44100), fs=44100)
    with pytest.raises(BundleError, match="sample_rate.*44100"):
        import_sound(tmp / "obj.ply", taps + [(tmp / "odd.wav", 0)], tmp / "bg.wav", tmp / "x.bundle")


def test_clipped_head_is_masked_out_of_the_fit_with_a_warning(session):
    tmp, taps, _ = session
    x = _tap(0, 0.05, np.random.default_rng(0), scale=3.0)    # the first ~16 ms clip
    _write_wav(tmp / "loud.wav", x)
    with pytest.warns(UserWarning, match="clipped"):
        out = import_sound(tmp / "obj.ply", [(tmp / "loud.wav", 3)] + taps[2:], tmp / "bg.wav", tmp / "x.bundle")
    b = read_bundle(out)
    assert b.manifest["plan"]["sound"]["clipped"][0]["wav"] == "loud.wav"
    m = fit_sound(b, None)
    assert any("clipped" in w for w in m.diagnostics["warnings"])
    f = np.sort(m.frequencies.astype(float))
    assert len(f) == len(F) and np.all(np.abs(f / F - 1) < F_REL_TOL)


def test_tap_clipped_to_the_end_raises(session):
    tmp, taps, _ = session
    x = _tap(0, 0.05, np.random.default_rng(0)) * 300
    _write_wav(tmp / "loud.wav", x[:6000])
    with pytest.raises(BundleError, match="clipped"):
        import_sound(tmp / "obj.ply", [(tmp / "loud.wav", 0)], tmp / "bg.wav", tmp / "x.bundle")


def test_vertex_out_of_range_raises(session):
    tmp, taps, sphere = session
    with pytest.raises(BundleError, match=f"0…{len(sphere.vertices) - 1}"):
        import_sound(tmp / "obj.ply", [(taps[0][0], len(sphere.vertices))], tmp / "bg.wav", tmp / "x.bundle")


def test_point_far_from_mesh_raises(session):
    tmp, taps, _ = session
    with pytest.raises(BundleError, match="metres"):
        import_sound(tmp / "obj.ply", [(taps[0][0], (60.0, 0.0, 0.0))], tmp / "bg.wav", tmp / "x.bundle")


def test_non_pcm_and_empty_inputs_raise(session):
    tmp, taps, _ = session
    (tmp / "junk.wav").write_bytes(b"not a wav")
    with pytest.raises(BundleError, match="junk.wav.*FLAC"):
        import_sound(tmp / "obj.ply", [(tmp / "junk.wav", 0)], tmp / "bg.wav", tmp / "x.bundle")
    _write_wav(tmp / "empty.wav", np.zeros(0))
    with pytest.raises(BundleError, match="non-empty"):
        import_sound(tmp / "obj.ply", [(tmp / "empty.wav", 0)], tmp / "bg.wav", tmp / "x.bundle")
    with pytest.raises(BundleError, match="at least one"):
        import_sound(tmp / "obj.ply", [], tmp / "bg.wav", tmp / "x.bundle")


# --- every common format, written by a second library (soundfile / scipy), precision kept ---
FORMATS = [  # (extension, soundfile format, subtype, bits in the manifest)
    ("wav", "WAV", "PCM_16", 16), ("wav", "WAV", "PCM_24", 24), ("wav", "WAV", "PCM_32", 32),
    ("wav", "WAV", "FLOAT", 32), ("wav", "WAV", "DOUBLE", 64), ("wav", "WAVEX", "PCM_24", 24),
    ("flac", "FLAC", "PCM_24", 24), ("ogg", "OGG", "VORBIS", 32)]


@pytest.mark.parametrize("ext,fmt,subtype,bits", FORMATS, ids=[f"{f[1]}-{f[2]}" for f in FORMATS])
def test_every_format_imports_with_its_precision(session, ext, fmt, subtype, bits):
    import soundfile as sf
    tmp, _, _ = session
    x = _tap(0, 0.01, np.random.default_rng(1), T=0.1)
    sf.write(tmp / f"tap.{ext}", x, FS, format=fmt, subtype=subtype)
    src, _ = sf.read(tmp / f"tap.{ext}", dtype="float64")
    b = read_bundle(import_sound(tmp / "obj.ply", [(tmp / f"tap.{ext}", 0)], None, tmp / "x.bundle", t0="start"))
    assert b.manifest["instruments"]["microphone"]["bits"] == bits
    assert np.array_equal(b.sound.pings[0].audio, src)           # bit for bit, through the bundle


@pytest.mark.parametrize("dtype", ["int32", "float32"])
def test_scipy_written_wav_imports_bit_for_bit(session, dtype):
    from scipy.io import wavfile
    tmp, _, _ = session
    x = _tap(0, 0.01, np.random.default_rng(2), T=0.1)
    data = (x * 2 ** 31).astype(np.int32) if dtype == "int32" else x.astype(np.float32)
    wavfile.write(tmp / "tap.wav", FS, data)
    b = read_bundle(import_sound(tmp / "obj.ply", [(tmp / "tap.wav", 0)], None, tmp / "x.bundle", t0="start"))
    want = data / 2.0 ** 31 if dtype == "int32" else data.astype(np.float64)
    assert np.array_equal(b.sound.pings[0].audio, want)


def test_wav_truncated_to_an_even_byte_count_is_refused(session):
    tmp, taps, _ = session
    raw = taps[0][0].read_bytes()
    (tmp / "cut.wav").write_bytes(raw[:len(raw) // 2 * 2 - 1000])
    with pytest.raises(BundleError, match="cut.wav.*truncated"):
        import_sound(tmp / "obj.ply", [(tmp / "cut.wav", 0)], tmp / "bg.wav", tmp / "x.bundle")


def test_float_beyond_full_scale_is_refused_with_a_hint(session):
    import soundfile as sf
    tmp, _, _ = session
    sf.write(tmp / "hot.wav", 4.0 * _tap(0, 0.01, np.random.default_rng(1), T=0.1), FS, subtype="FLOAT")
    with pytest.raises(BundleError, match="hot.wav.*normalise"):
        import_sound(tmp / "obj.ply", [(tmp / "hot.wav", 0)], None, tmp / "x.bundle")


def test_unknown_t0_raises(session):
    tmp, taps, _ = session
    with pytest.raises(BundleError, match="onset or start"):
        import_sound(tmp / "obj.ply", taps, None, tmp / "x.bundle", t0="trigger")


def test_without_background_taps_keep_their_lengths_and_fit(session):
    tmp, taps, _ = session
    b = read_bundle(import_sound(tmp / "obj.ply", taps, None, tmp / "x.bundle"))
    lengths = [len(p.audio) for p in b.sound.pings]
    assert len(set(lengths)) == len(lengths)                    # each tap at its own length
    assert b.manifest["plan"]["sound"]["background"] == "from the taps' pre-onset samples"
    m = fit_sound(b, None)
    f = np.sort(m.frequencies.astype(float))
    assert len(f) == len(F) and np.all(np.abs(f / F - 1) < F_REL_TOL)


def test_impulse_responses_from_t0_start_keep_gains_and_signs(session):
    tmp, _, _ = session
    rng = np.random.default_rng(3)
    taps = []
    for col in (0, 1):
        ir = _tap(col, 0.0, rng) / 0.4 * 1.7 * 0.4               # 0.4 full scale, starts at t = 0
        _write_wav(tmp / f"ir{col}.wav", ir)
        taps.append((tmp / f"ir{col}.wav", TAP_VERTICES[col]))
    b = read_bundle(import_sound(tmp / "obj.ply", taps, None, tmp / "x.bundle", t0="start"))
    assert b.manifest["instruments"]["pinger"]["trigger_sample"] == 0
    m = fit_sound(b, None)
    order = np.argsort(m.frequencies)
    assert len(order) == len(F)
    A = m.gains[order].astype(float) / 0.4                      # Eq. 3 gains in the file's units
    assert np.allclose(A, GAINS, rtol=GAIN_REL_TOL)             # signs included


def test_cli_import_without_background_fit_with_a_mode_budget(session):
    import json

    from typer.testing import CliRunner

    from physcan.cli import app
    tmp, _, _ = session
    rng = np.random.default_rng(5)
    _write_wav(tmp / "ir.wav", 1.7 * _tap(0, 0.0, rng))
    runner = CliRunner()
    r = runner.invoke(app, ["bundle", "import-sound", str(tmp / "obj.ply"), "--tap", f"{tmp / 'ir.wav'}=3",
                            "--t0", "start", "--out", str(tmp / "ir.bundle")])
    assert r.exit_code == 0, r.output
    r = runner.invoke(app, ["fit", str(tmp / "ir.bundle"), "--out", str(tmp / "ir.glb"), "--max-modes", "2", "--json"])
    assert r.exit_code == 0, r.output
    info = json.loads(runner.invoke(app, ["info", str(tmp / "ir.glb"), "--json"]).output)["sound"]
    assert info["modes"] == 2 and info["gains"].startswith("complex")
    assert sorted(round(m["f_hz"]) for m in info["mode_list"]) == [612, 1587]      # the two loudest
