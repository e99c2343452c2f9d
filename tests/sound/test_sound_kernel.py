"""The compiled modal kernel: agrees with the numpy reference, block == one-shot, no drift,
denormal gating, fallbacks."""
import numpy as np
import pytest
from sound_fixtures import BLOCK_REL

from physcan.sound import kernel as kernel_mod
from physcan.sound.model import ModalModel
from physcan.sound.synth import init_synth, set_gains, synth_block

FS = 44100.0
KERNEL_REL = 2e-5   # C vs numpy, relative to the peak: the float32 pole's drift within one
                    # 256-sample chunk (≤ 256 × 6e-8) before it is cancelled
DRIFT_REL = 2e-5    # C vs exact Eq. 3 after 3 s (without the correction: 1.9e-4; numpy: 1e-6)

pytestmark = pytest.mark.skipif(kernel_mod.load_kernel() is None, reason="no C compiler")


def model(N=30, seed=0, d_lo=2.0, d_hi=60.0, f_lo=60.0, f_hi=18000.0):
    rng = np.random.default_rng(seed)
    f = np.sort(rng.uniform(f_lo, f_hi, N))
    return ModalModel(f.astype(np.float32), rng.uniform(d_lo, d_hi, N).astype(np.float32),
                      (100 * rng.normal(size=(N, 2))).astype(np.float32),
                      np.array([4, 9], np.uint32), FS)


def run(m, x, B, backend, max_block=256, col=0):
    st = init_synth(m, FS, max_block=max_block, backend=backend)
    set_gains(st, m.gains[:, col])
    out = np.zeros(len(x), np.float32)
    for s in range(0, len(x), B):
        synth_block(st, x[s:s + B], out[s:s + B])
    return out, st


def noise(T, seed=1):
    return (1e-4 * np.random.default_rng(seed).normal(size=T)).astype(np.float32)


@pytest.mark.parametrize("N", [1, 7, 64, 65, 300])
@pytest.mark.parametrize("B", [1, 33, 256, 1000])
def test_kernel_matches_numpy(N, B):
    m, x = model(N, seed=N), noise(3000)
    ref, _ = run(m, x, 3000, "numpy", max_block=3000)
    out, st = run(m, x, B, "c")
    assert st.model.backend == "c"
    assert np.abs(out - ref).max() <= KERNEL_REL * np.abs(ref).max()


@pytest.mark.parametrize("B", [1, 7, 64, 100, 512, 1500])
def test_kernel_block_synthesis_equals_one_shot(B):
    m, x = model(), noise(6000)
    one, _ = run(m, x, 6000, "c", max_block=6000)
    out, _ = run(m, x, B, "c")
    assert np.abs(out - one).max() <= BLOCK_REL * np.abs(one).max()
    assert np.array_equal(out, one)     # the kernel's chunks follow the bank's own clock


def test_kernel_does_not_drift_over_seconds():
    m = model(6, f_lo=40.0, f_hi=20000.0, d_lo=0.5, d_hi=1.0)
    T = int(3 * FS)
    x = np.zeros(T, np.float32)
    x[0] = 1e-3
    out, _ = run(m, x, 512, "c")
    t = np.arange(T) / FS
    f, d, a = (np.asarray(v, np.float64) for v in (m.frequencies, m.decay_rates, m.gains[:, 0]))
    ref = 1e-3 * (a[:, None] * np.exp(-d[:, None] * t) * np.sin(2 * np.pi * f[:, None] * t)).sum(0)
    assert np.abs(out - ref).max() <= DRIFT_REL * np.abs(ref).max()


def test_kernel_gates_silent_modes_to_exact_zero():
    m = model(100, d_lo=500.0, d_hi=3000.0)
    st = init_synth(m, FS, max_block=256, backend="c")
    out = np.zeros(256, np.float32)
    x = np.zeros(256, np.float32)
    x[0] = 1e-3
    synth_block(st, x, out, gains=m.gains[:, 0])
    for _ in range(100):
        synth_block(st, None, out)
    tiny = np.finfo(np.float32).tiny
    assert np.all(st.live.z == 0)
    assert np.all(out == 0)
    assert not np.any((np.abs(out) > 0) & (np.abs(out) < tiny))


def test_kernel_no_input_equals_zero_input_and_odd_arrays_work():
    m, x = model(70), noise(2000)
    x[1000:] = 0
    ref, _ = run(m, x, 2000, "c")
    st = init_synth(m, FS, max_block=128, backend="c")
    set_gains(st, m.gains[:, 0])
    out64 = np.zeros((2000, 2))[:, 0]                      # float64, strided
    synth_block(st, x[:1000].astype(np.float64), out64[:1000])
    synth_block(st, None, out64[1000:])
    assert np.array_equal(out64, ref.astype(np.float64))


def test_kernel_state_is_the_numpy_state():
    """The kernel advances state.live.z itself: a bank can be read or cleared like the numpy one."""
    m, x = model(40), noise(512)
    _, sc = run(m, x, 512, "c")
    _, sn = run(m, x, 512, "numpy")
    assert np.abs(sc.live.z - sn.live.z).max() <= KERNEL_REL * np.abs(sn.live.z).max()


def test_unknown_backend_is_an_error():
    with pytest.raises(ValueError, match="backend"):
        init_synth(model(), FS, backend="cuda")


def test_disabled_kernel_falls_back_to_numpy(monkeypatch):
    monkeypatch.setattr(kernel_mod, "_cache", {})
    monkeypatch.setenv("PHYSCAN_NO_KERNEL", "1")
    assert init_synth(model(), FS).model.backend == "numpy"
    with pytest.raises(ValueError, match="unavailable"):
        init_synth(model(), FS, backend="c")


def test_missing_compiler_warns_once_and_falls_back(monkeypatch, tmp_path):
    monkeypatch.setattr(kernel_mod, "_cache", {})
    monkeypatch.setenv("PHYSCAN_CACHE", str(tmp_path))
    monkeypatch.setattr(kernel_mod.shutil, "which", lambda name: None)
    with pytest.warns(RuntimeWarning, match="no C compiler"):
        assert init_synth(model(), FS).model.backend == "numpy"
    assert init_synth(model(), FS).model.backend == "numpy"          # no second warning needed
    assert not list(tmp_path.iterdir())
