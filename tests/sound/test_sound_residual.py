"""physcan/sound/residual.py: the residual (noise) model beside the modes — fit, render, model file.

The truths are made by another generator than the renderer's (numpy Gaussian noise through
scipy Butterworth band-passes, not the random-phase table), with a background noise floor.
"""
import dataclasses
import sys
import tracemalloc
from pathlib import Path

import numpy as np
import pytest
from scipy.signal import butter, sosfilt, sosfiltfilt, sosfreqz

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "modelfile"))
from modelfile_fixtures import assert_models_equal, make_model, rewrite_json  # noqa: E402

from physcan.errors import ModelFileError  # noqa: E402
from physcan.modelfile import read_model, write_model  # noqa: E402
from physcan.sound.model import ModalModel  # noqa: E402
from physcan.sound.residual import (RATES, clear_residual, fit_residual, init_residual, residual_bands,  # noqa: E402
                                    residual_block, set_residual)
from physcan.sound.synth import render_impact  # noqa: E402

FS = 44100.0
T = int(0.6 * FS)
#: band-RMS envelope recovered within this many dB (where the truth is ≥ 20 dB above the floor):
#: a frame's band level is a median of ~20 noisy bins (±2 dB), the rates an octave apart (≤ 1.7 dB);
#: measured worst 4.6 dB (the 150 1/s component between two rates, 30 ms) on this seed
LEVEL_DB = 5.0
#: (lo Hz, hi Hz, RMS at t = 0 Pa, decay 1/s) of the truth's noise components
NOISE = [(1000.0, 2000.0, 0.02, 40.0), (5000.0, 8000.0, 0.05, 150.0)]
FLOOR = 1e-5             # background noise RMS, Pa (white)
RENDER_DB = 1.0


def _band_noise(rng, lo, hi, n):
    x = sosfilt(butter(6, [lo, hi], "bandpass", fs=FS, output="sos"), rng.normal(size=n + 4096))[4096:]
    return x / np.sqrt(np.mean(x ** 2))


def _truth(seed=0, modal_error=0.0):
    """(recording, modal rendering handed to the fit, modes-only truth) (T,) Pa, background."""
    rng = np.random.default_rng(seed)
    t = np.arange(T) / FS
    modes = (0.3 * np.exp(-6 * t) * np.sin(2 * np.pi * 440 * t) + 0.1 * np.exp(-15 * t) * np.sin(2 * np.pi * 3100 * t + 0.4))
    noise = sum(a * np.exp(-d * t) * _band_noise(rng, lo, hi, T) for lo, hi, a, d in NOISE)
    rec = modes + noise + FLOOR * rng.normal(size=T)
    return rec, modes * (1 + modal_error), FLOOR * rng.normal(size=T)


def _band_rms(x, lo, hi, t0, t1):
    y = sosfiltfilt(butter(4, [lo, hi], "bandpass", fs=FS, output="sos"), x)
    return float(np.sqrt(np.mean(y[int(t0 * FS):int(t1 * FS)] ** 2)))


def _model_with(res, k=1):
    return ModalModel(np.array([440.0], np.float32), np.array([6.0], np.float32), np.zeros((1, k), np.float32),
                      np.arange(k, dtype=np.uint32), FS, **res)


def _rendered(res, J=1.0):
    st = init_residual(_model_with(res), FS)
    set_residual(st, res["residual_envelopes"][:, :, 0].astype(np.float64) * J)
    x = np.zeros(T, np.float32)
    x[0] = 1.0
    return residual_block(st, x, np.zeros(T, np.float32)).astype(np.float64)


def _truth_band_rms(lo, hi, a, d, e0, e1, t):
    """RMS (Pa) at times t of the truth's component (lo, hi, a, d) within model band [e0, e1)."""
    f = np.linspace(1, FS / 2, 200001)
    _, h = sosfreqz(butter(6, [lo, hi], "bandpass", fs=FS, output="sos"), worN=f, fs=FS)
    p = np.abs(h) ** 2
    return a * np.sqrt(p[(f >= e0) & (f < e1)].sum() / p.sum()) * np.exp(-d * np.asarray(t))


@pytest.mark.parametrize("modal_error", [0.0, 0.05])
def test_fitted_envelopes_follow_the_noise_they_were_fitted_to(modal_error):
    """Noise of another generator → fit_residual: every band inside a noise component follows
    its band RMS within LEVEL_DB at 30, 60 and 100 ms (where ≥ 10× the floor; the first
    ~12 ms rest on one analysis frame, whose band level has a ±3 dB spread from ~7 bins); a
    5 % modal misfit does not leak into the residual (the band median)."""
    rec, modal, bg = _truth(modal_error=modal_error)
    res = fit_residual(rec[None], modal[None], FS, bg)
    edges, rates = res["residual_edges_hz"].astype(float), res["residual_rates"].astype(float)
    env = res["residual_envelopes"][:, :, 0].astype(float)
    t = np.array([0.03, 0.06, 0.1])
    checked = 0
    for lo, hi, a, d in NOISE:
        for b in np.flatnonzero((edges[:-1] >= lo) & (edges[1:] <= hi)):
            want = _truth_band_rms(lo, hi, a, d, edges[b], edges[b + 1], t)
            got = np.exp(-np.outer(t, rates)) @ env[b]
            ok = want > 10 * FLOOR
            assert np.all(np.abs(20 * np.log10(got[ok] / want[ok])) < LEVEL_DB), (b, got, want)
            checked += int(ok.sum())
    assert checked >= 6
    y = _rendered(res)
    # the 440 Hz band (a partial, no noise): the residual stays ≥ 26 dB below the partial (the
    # 5 % misfit itself, −26 dB, does not pass whole into the noise model)
    assert _band_rms(y, 400, 480, 0.05, 0.1) < 0.05 * _band_rms(modal, 400, 480, 0.05, 0.1)


def test_rendered_band_noise_has_the_stored_band_rms():
    """The renderer's calibration: the noise in band b has RMS Σ_j c_bj e^{−λ_j t} (measured
    over 0.1–0.5 s through the same brick-wall band, within RENDER_DB)."""
    edges = residual_bands(FS)
    env = np.zeros((len(edges) - 1, len(RATES), 1))
    b = int(np.searchsorted(edges, 3000.0)) - 1
    env[b, 0, 0] = 0.01                                       # 4 1/s: slowly decaying
    y = _rendered({"residual_edges_hz": edges, "residual_rates": np.array(RATES), "residual_envelopes": env})
    seg = y[int(0.1 * FS):int(0.5 * FS)]
    spec = np.fft.rfft(seg)
    f = np.fft.rfftfreq(len(seg), 1 / FS)
    inside = (f >= edges[b]) & (f < edges[b + 1])
    rms = np.sqrt(np.mean(np.fft.irfft(np.where(inside, spec, 0), len(seg)) ** 2))
    t = np.arange(int(0.1 * FS), int(0.5 * FS)) / FS
    want = 0.01 * np.sqrt(np.mean(np.exp(-2 * RATES[0] * t)))
    assert abs(20 * np.log10(rms / want)) < RENDER_DB
    assert np.sum(np.abs(spec[~inside]) ** 2) < 0.02 * np.sum(np.abs(spec[inside]) ** 2)   # a segment's leakage only


def test_pure_modes_over_a_noise_floor_leave_no_residual():
    """A second truth: modes + white background only — the floor is subtracted and nothing
    rises above it, so no band is kept (the model is of the object, not of the room)."""
    rng = np.random.default_rng(3)
    t = np.arange(T) / FS
    modes = 0.3 * np.exp(-6 * t) * np.sin(2 * np.pi * 440 * t)
    res = fit_residual((modes + FLOOR * rng.normal(size=T))[None], modes[None], FS, FLOOR * rng.normal(size=T))
    assert not np.any(res["residual_envelopes"])     # fit_sound then attaches no residual at all


def test_block_output_equals_one_shot_and_clear_repeats():
    rec, modal, bg = _truth()
    res = fit_residual(rec[None], modal[None], FS, bg)
    st = init_residual(_model_with(res), FS, max_block=256)
    c = res["residual_envelopes"][:, :, 0]
    rng = np.random.default_rng(1)
    x = np.zeros(20000, np.float32)
    x[[0, 7000, 7003]] = (1.0, -0.5, 0.25)                      # strikes add (linear in x)
    set_residual(st, c)
    one = residual_block(st, x, np.zeros(len(x), np.float32)).copy()
    clear_residual(st)
    set_residual(st, c)
    out, i = np.zeros(len(x), np.float32), 0
    while i < len(x):
        b = int(rng.integers(1, 700))
        residual_block(st, x[i:i + b], out[i:i + b])
        i += b
    assert np.max(np.abs(out - one)) <= 1e-6 * np.max(np.abs(one))
    assert np.any(one[7000:7200] != 0)


def test_residual_block_does_not_allocate_arrays():
    rec, modal, bg = _truth()
    res = fit_residual(rec[None], modal[None], FS, bg)
    B = 4096
    st = init_residual(_model_with(res), FS, max_block=B)
    set_residual(st, res["residual_envelopes"][:, :, 0])
    x, y = np.zeros(B, np.float32), np.zeros(B, np.float32)
    x[0] = 1
    residual_block(st, x, y)
    tracemalloc.start()
    cur, _ = tracemalloc.get_traced_memory()
    tracemalloc.reset_peak()
    for _ in range(5):
        residual_block(st, x, y)
        residual_block(st, None, y)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak - cur < B                # bytes; a temporary array would be ≥ 4·B


def _with_residual(m):
    s = m.sound
    K = len(s.vertex_ids)
    edges = residual_bands(FS).astype(np.float32)
    env = np.random.default_rng(0).uniform(0, 1e-3, (len(edges) - 1, len(RATES), K)).astype(np.float32)
    return dataclasses.replace(m, sound=dataclasses.replace(
        s, residual_edges_hz=edges, residual_rates=np.array(RATES, np.float32),
        residual_envelopes=env))


def test_residual_round_trips_bit_exact_as_version_1_5_and_old_files_read_without(tmp_path):
    m = _with_residual(make_model())
    p = write_model(m, tmp_path / "m.glb")
    back = read_model(p)
    assert_models_equal(m, back)
    for a in ("residual_edges_hz", "residual_rates", "residual_envelopes"):
        assert np.array_equal(getattr(m.sound, a), getattr(back.sound, a))
    import json
    import struct
    raw = p.read_bytes()
    n = struct.unpack("<I", raw[12:16])[0]
    assert json.loads(raw[20:20 + n])["extensions"]["PHYSCAN_behavior"]["version"] == "1.5"
    q = write_model(make_model(), tmp_path / "old.glb")
    rewrite_json(q, lambda g: g["extensions"]["PHYSCAN_behavior"].update(version="1.3"))
    assert read_model(q).sound.residual_envelopes is None
    y = render_impact(back.sound, int(back.sound.vertex_ids[0]), duration_s=0.05, fs=FS, backend="numpy")
    y0 = render_impact(back.sound, int(back.sound.vertex_ids[0]), duration_s=0.05, fs=FS, backend="numpy",
                       residual=False)
    assert np.any(y != y0)


def test_a_partial_or_negative_residual_is_refused(tmp_path):
    m = _with_residual(make_model())
    part = dataclasses.replace(m, sound=dataclasses.replace(m.sound, residual_rates=None))
    with pytest.raises(ModelFileError, match="residual"):
        write_model(part, tmp_path / "a.glb")
    neg = dataclasses.replace(m, sound=dataclasses.replace(m.sound, residual_envelopes=-m.sound.residual_envelopes))
    with pytest.raises(ModelFileError, match="residual_envelopes"):
        write_model(neg, tmp_path / "b.glb")


def test_render_command_plays_the_residual_unless_told_not_to(tmp_path):
    """`physcan render --impact` plays the stored residual with the modes; --no-residual plays
    the modes alone (what the browser viewer plays today), the same WAV as the Python API's
    render_impact_wav(..., residual=False)."""
    from typer.testing import CliRunner
    from physcan.cli import app
    from physcan.sound.render import render_impact_wav
    m = _with_residual(make_model())
    p = write_model(m, tmp_path / "m.glb")
    vid = str(int(m.sound.vertex_ids[0]))
    runner = CliRunner()
    for name, extra in (("with.wav", []), ("modes.wav", ["--no-residual"])):
        r = runner.invoke(app, ["render", str(p), "--impact", vid, "--duration", "0.05",
                                "--out", str(tmp_path / name), *extra])
        assert r.exit_code == 0, r.output
    render_impact_wav(read_model(p), int(vid), tmp_path / "api.wav", duration_s=0.05, residual=False)
    assert (tmp_path / "modes.wav").read_bytes() == (tmp_path / "api.wav").read_bytes()
    assert (tmp_path / "with.wav").read_bytes() != (tmp_path / "modes.wav").read_bytes()
