import numpy as np
import pytest

from physcan.deformation.windows import probe_windows


def _log(rest=0.1, ramp=0.2, hold=0.3, rate=1000.0, f=1.0, noise=0.01, seed=0):
    t = np.arange(0.0, rest + ramp + hold, 1.0 / rate)
    s = np.clip((t - rest) / ramp, 0, 1) if ramp > 0 else (t >= rest).astype(float)
    F = np.zeros((len(t), 6))
    F[:, 2] = -f * s * s * (3 - 2 * s)
    F[:, :3] += noise * np.random.default_rng(seed).standard_normal((len(t), 3))
    return t, F


@pytest.mark.parametrize("rest,ramp", [(0.1, 0.2), (0.1, 0.3), (0.05, 0.05), (0.2, 0.1)])
def test_windows_follow_the_series_not_a_fixed_timing(rest, ramp):
    t, F = _log(rest=rest, ramp=ramp)
    r, h = probe_windows(t, F)
    assert rest - 0.1 * ramp - 0.01 <= r <= rest + 0.01
    assert rest + ramp - 0.01 <= h <= rest + 1.1 * ramp + 0.01   # margin: 1/4 of the fitted ramp
    assert abs(F[t >= h, 2].mean() + 1.0) < 0.005         # the plateau, not 0.905× of it


def test_hold_only_log_is_refused():
    t, F = _log(rest=0.0, ramp=0.0)
    with pytest.raises(ValueError, match="hold only"):
        probe_windows(t, F)


def test_log_starting_mid_ramp_is_refused():
    t, F = _log(rest=0.1, ramp=0.2)
    t, F = t[150:] - t[150], F[150:]                       # the logger started half-way up
    with pytest.raises(ValueError, match="starts loaded"):
        probe_windows(t, F)


def test_log_without_a_push_is_refused():
    t, F = _log(f=0.0)
    with pytest.raises(ValueError, match="no push"):
        probe_windows(t, F)


def test_log_that_never_settles_is_refused():
    t, F = _log(rest=0.1, ramp=0.5)
    t, F = t[t < 0.4], F[t < 0.4]                           # the logger stopped mid-ramp
    with pytest.raises(ValueError, match="never settles"):
        probe_windows(t, F)


def test_too_short_log_is_refused():
    with pytest.raises(ValueError, match="≥ 8"):
        probe_windows(np.arange(5.0), np.zeros((5, 6)))


def test_weak_push_windows_are_the_true_ones():
    """Regression: a soft spot pushed to a set depth needs little force (the demo tiger: 0.012 N
    against 0.006 N per-sample noise). Thresholds at 5 smoothed σ cut the rest and hold into
    the ramp (rest ended 0.14–0.23 s, hold started 0.22–0.27 s for a ramp from 0.1 to 0.3 s);
    the least-squares ramp fit places them at the ramp's ends (measured over 20 draws: rest
    0.07–0.12 s, hold 0.28–0.34 s), so the hold's mean force and the rest's are unbiased."""
    noise = 0.006 / np.sqrt(3)
    for seed in range(20):
        t, F = _log(f=0.012, noise=noise, seed=seed)   # |F| noise ≈ 0.006 N
        r, h = probe_windows(t, F)
        assert 0.06 <= r <= 0.12 and 0.28 <= h <= 0.35, (seed, r, h)
        rest, hold = F[t < r, 2], F[t >= h, 2]
        assert abs(hold.mean() + 0.012) < 4 * noise / np.sqrt(len(hold)), (seed, hold.mean())
        assert abs(rest.mean()) < 4 * noise / np.sqrt(len(rest)), (seed, rest.mean())


@pytest.mark.parametrize("shape", [lambda s: s, lambda s: s ** 1.5, lambda s: np.sqrt(s)])
def test_ramp_of_another_shape_keeps_its_windows_outside_the_ramp(shape):
    """A constant-rate ramp, a Hertzian push (F ∝ δ^1.5) and a concave one: the windows
    keep off the ramp (the concave one's rest keeps 0.02 of its 0.1 s: its fitted start is
    0.03 s early)."""
    t = np.arange(0.0, 0.6, 1e-3)
    F = np.zeros((len(t), 6))
    F[:, 2] = -shape(np.clip((t - 0.1) / 0.2, 0, 1))
    F[:, :3] += 1e-3 * np.random.default_rng(0).standard_normal((len(t), 3))
    r, h = probe_windows(t, F)
    assert 0.01 <= r <= 0.1 and 0.3 <= h <= 0.36, (r, h)
