"""physcan/sound/wavetable.py and render.render_wavetable_scrape: FoleyAutomatic wave-tables."""
import numpy as np
import pytest

from physcan.sound.render import render_wavetable_scrape
from physcan.sound.wavetable import (clear_wavetable, init_wavetable, make_wavetable, read_wavetable,
                                     wavetable_block)
from physcan.sound.wav import write_rendered_wav

FS = 44100.0
TABLE_HZ = 441.0           # the table holds exactly 100 periods of a 441 Hz tone at 44.1 kHz
PITCH_REL_TOL = 2e-3       # measured output frequency vs TABLE_HZ · v / v_ref
INTERP_ABS_TOL = 1e-6      # linear interpolation of a ramp is exact (float32 table)


def _tone_table(periods=100, rate=FS, v_ref=0.1):
    n = int(round(periods * rate / TABLE_HZ))
    return make_wavetable(np.sin(2 * np.pi * TABLE_HZ * np.arange(n) / rate), rate, reference_speed_m_s=v_ref,
                          reference_normal_force_n=1.0, reference_friction=0.5)


def _peak_hz(y, fs=FS):
    n = 1 << 20
    spec = np.abs(np.fft.rfft(y * np.hanning(len(y)), n))
    k = int(np.argmax(spec))
    a, b, c = np.log(spec[k - 1:k + 2])
    return (k + 0.5 * (a - c) / (a - 2 * b + c)) * fs / n


@pytest.mark.parametrize("block", [1, 37, 256, 4096])
def test_wavetable_block_equals_one_shot(block):
    tab = _tone_table()
    T = 9000
    speed = 0.1 * (1 + 0.8 * np.sin(np.linspace(0, 7, T)))
    one = init_wavetable(tab, FS, max_block=T)
    y1 = np.zeros(T, np.float32)
    wavetable_block(one, speed, y1, normal_force=1.5, friction=0.4)
    st = init_wavetable(tab, FS, max_block=block)
    y2 = np.zeros(T, np.float32)
    for s in range(0, T, block):
        wavetable_block(st, speed[s:s + block], y2[s:s + block], normal_force=1.5, friction=0.4)
    assert np.array_equal(y1, y2)
    assert st.live.position == one.live.position


@pytest.mark.parametrize("v", [0.05, 0.1, 0.23])
def test_pitch_follows_contact_speed(v):
    tab = _tone_table(v_ref=0.1)
    st = init_wavetable(tab, FS, max_block=512)
    y = np.zeros(int(0.5 * FS), np.float32)
    wavetable_block(st, np.full(len(y), v), y)
    assert abs(_peak_hz(y.astype(np.float64)) / (TABLE_HZ * v / 0.1) - 1) < PITCH_REL_TOL


def test_table_rate_is_respected():
    """A 48 kHz table played at 44.1 kHz at the reference speed keeps its pitch."""
    tab = _tone_table(rate=48000.0)
    st = init_wavetable(tab, FS)
    y = np.zeros(int(0.5 * FS), np.float32)
    wavetable_block(st, np.full(len(y), 0.1), y)
    assert abs(_peak_hz(y.astype(np.float64)) / TABLE_HZ - 1) < PITCH_REL_TOL


def test_volume_is_proportional_to_frictional_power():
    tab = _tone_table()
    ys = []
    for v, F, mu in [(0.1, 1.0, 0.5), (0.2, 1.0, 0.5), (0.1, 3.0, 0.5), (0.1, 1.0, 0.25)]:
        st = init_wavetable(tab, FS)
        y = np.zeros(44100, np.float32)
        wavetable_block(st, np.full(len(y), v), y, normal_force=F, friction=mu)
        ys.append(np.sqrt(np.mean(y.astype(np.float64) ** 2)))
    ref = ys[0]
    assert np.isclose(ref, np.sqrt(0.5), rtol=1e-3)        # at the reference: the table itself
    assert np.allclose(np.array(ys[1:]) / ref, [2.0, 3.0, 0.5], rtol=1e-3)


def test_linear_interpolation_between_table_samples():
    tab = make_wavetable(np.arange(8.0), 8000.0, reference_speed_m_s=1.0, reference_normal_force_n=1.0,
                         reference_friction=1.0)
    st = init_wavetable(tab, 8000.0)
    y = np.zeros(6, np.float32)
    wavetable_block(st, np.full(6, 0.25), y, normal_force=4.0, friction=1.0)   # ¼ sample per step, P = 1
    assert np.allclose(y, 0.25 * np.arange(1, 7), atol=INTERP_ABS_TOL)


def test_wavetable_loops_and_rest_is_silent():
    tab = _tone_table()
    st = init_wavetable(tab, FS)
    y = np.zeros(len(tab.samples) * 3, np.float32)
    wavetable_block(st, np.full(len(y), 0.1), y)
    L = len(tab.samples)
    assert np.allclose(y[L - 1:2 * L - 1], tab.samples * 0.5 / 0.5, atol=1e-6)
    z = np.ones(100, np.float32)
    wavetable_block(st, np.zeros(100), z)
    assert not np.any(z)
    clear_wavetable(st)
    assert st.live.position == 0.0


def test_block_never_raises_on_bad_speeds():
    st = init_wavetable(_tone_table(), FS)
    y = np.zeros(5, np.float32)
    wavetable_block(st, np.array([np.nan, -1.0, np.inf, 0.1, 0.1]), y)
    assert np.all(np.isfinite(y)) and y[0] == 0 and y[1] == 0


@pytest.mark.parametrize("samples, rate, msg", [
    ([], 44100.0, "shape"), ([1.0], 44100.0, "shape"), (np.zeros((4, 2)), 44100.0, "shape"),
    ([0.0, np.nan, 1.0], 44100.0, "NaN"), ([0.0, 1.0], 0.0, "sample_rate"),
    ([0.0, 1.0], 44.1, "sample_rate"), ([0.0, 1.0], float("nan"), "sample_rate")])
def test_bad_wavetable_is_an_error(samples, rate, msg):
    with pytest.raises(ValueError, match=msg):
        make_wavetable(samples, rate)


def test_bad_reference_and_rate_are_errors():
    with pytest.raises(ValueError, match="reference_speed_m_s"):
        make_wavetable([0.0, 1.0], FS, reference_speed_m_s=0.0)
    with pytest.raises(ValueError, match="fs"):
        init_wavetable(_tone_table(), 0.0)


def test_read_wavetable_from_wav(tmp_path):
    x = np.sin(np.linspace(0, 20, 1000))
    write_rendered_wav(tmp_path / "t.wav", x, 48000, fmt="float32", pa_per_full_scale=2.0)
    tab = read_wavetable(tmp_path / "t.wav", reference_speed_m_s=0.2)
    assert tab.sample_rate == 48000.0 and tab.reference_speed_m_s == 0.2
    assert np.allclose(tab.samples, x, atol=1e-6)


def test_wavetable_scrape_writes_a_finite_wav(tmp_path):
    from test_sound_render import _edge_path, _model
    m = _model()
    tab = _tone_table()
    y = render_wavetable_scrape(m, _edge_path(m.mesh), tmp_path / "w.wav", tab, tail_s=0.2)
    assert y.dtype == np.float32 and np.all(np.isfinite(y)) and np.abs(y).max() > 0
    assert (tmp_path / "w.wav").exists()
    with pytest.raises(ValueError, match="WaveTable"):
        render_wavetable_scrape(m, _edge_path(m.mesh), tmp_path / "x.wav", np.zeros(10))
    with pytest.raises(ValueError, match="normal_force"):
        render_wavetable_scrape(m, _edge_path(m.mesh), tmp_path / "x.wav", tab, normal_force=-1.0)


def test_wavetable_block_does_not_allocate_arrays():
    """Peak traced memory during blocks stays far below one block of float64 scratch."""
    import tracemalloc
    B = 4096
    st = init_wavetable(_tone_table(), FS, max_block=B)
    speed, y = np.full(B, 0.1), np.zeros(B, np.float32)
    wavetable_block(st, speed, y, normal_force=1.0, friction=0.3)          # warm up
    tracemalloc.start()
    wavetable_block(st, speed, y, normal_force=1.0, friction=0.3)
    cur, _ = tracemalloc.get_traced_memory()
    tracemalloc.reset_peak()
    for _ in range(10):
        wavetable_block(st, speed, y, normal_force=1.0, friction=0.3)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak - cur < B                # bytes; a temporary array would be ≥ 4·B
