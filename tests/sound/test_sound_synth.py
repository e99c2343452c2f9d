"""The resonator bank: exactness, block == one-shot, denormal gating, bad inputs."""
import numpy as np
import pytest
from sound_fixtures import BLOCK_REL

from physcan.sound.model import ModalModel
from physcan.sound.pulse import pulse_response
from physcan.sound.synth import init_synth, render_impact, set_gains, synth_block

FS = 44100.0


def model(N=30, K=3, seed=0, d_lo=2.0, d_hi=60.0):
    rng = np.random.default_rng(seed)
    f = np.sort(rng.uniform(60, 18000, N))
    return ModalModel(f.astype(np.float32), rng.uniform(d_lo, d_hi, N).astype(np.float32),
                      (100 * rng.normal(size=(N, K))).astype(np.float32),
                      np.array([4, 9, 11], np.uint32)[:K], FS)


def test_impulse_render_matches_eq3():
    m = model()
    y = render_impact(m, 9, duration_s=0.3, impulse_n_s=1e-3)
    t = np.arange(len(y)) / FS
    s = -m.decay_rates.astype(float) + 2j * np.pi * m.frequencies.astype(float)
    ref = pulse_response(s, m.gains[:, 1].astype(float), t, None, 1e-3)
    assert y.dtype == np.float32
    assert np.abs(y - ref).max() < 1e-5 * np.abs(ref).max()


@pytest.mark.parametrize("B", [1, 7, 64, 100, 512, 1500])
def test_block_synthesis_equals_one_shot(B):
    m = model()
    rng = np.random.default_rng(1)
    T = 6000
    x = (1e-4 * rng.normal(size=T)).astype(np.float32)     # a scraping-like excitation
    one = np.zeros(T, np.float32)
    st = init_synth(m, FS, max_block=T)
    set_gains(st, m.gains[:, 0])
    synth_block(st, x, one)
    st = init_synth(m, FS, max_block=256)
    set_gains(st, m.gains[:, 0])
    out = np.zeros(T, np.float32)
    for s in range(0, T, B):
        synth_block(st, x[s:s + B], out[s:s + B])
    assert np.abs(out - one).max() <= BLOCK_REL * np.abs(one).max()


def test_silent_modes_are_gated_to_exact_zero():
    m = model(d_lo=500.0, d_hi=3000.0)
    st = init_synth(m, FS, max_block=256)
    out = np.zeros(256, np.float32)
    x = np.zeros(256, np.float32)
    x[0] = 1e-3
    synth_block(st, x, out, gains=m.gains[:, 0])
    x[0] = 0
    for _ in range(200):
        synth_block(st, x, out)
    tiny = np.finfo(np.float32).tiny
    assert np.all(st.live.z == 0)
    assert not np.any((np.abs(out) > 0) & (np.abs(out) < tiny))


def test_moving_contact_interpolates_barycentrically():
    m = model()
    y0 = render_impact(m, 4, duration_s=0.05)
    y1 = render_impact(m, 9, duration_s=0.05)
    ym = render_impact(m, ([4, 9, 11], [0.5, 0.5, 0.0]), duration_s=0.05)
    assert np.abs(ym - 0.5 * (y0 + y1)).max() < 1e-5 * np.abs(ym).max()


def test_negative_decay_is_an_error():
    m = model()
    bad = ModalModel(m.frequencies, -m.decay_rates, m.gains, m.vertex_ids, FS)
    with pytest.raises(ValueError, match="decay"):
        init_synth(bad, FS)


def test_sample_rate_below_twice_fmax_is_an_error():
    with pytest.raises(ValueError, match="f_max"):
        init_synth(model(), 30000.0)


def test_unknown_vertex_is_an_error():
    with pytest.raises(ValueError, match="no measured gains"):
        render_impact(model(), 123)


def test_bad_barycentric_weights_are_an_error():
    with pytest.raises(ValueError, match="barycentric"):
        render_impact(model(), ([4, 9, 11], [0.5, 0.7, 0.0]))
