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
    assert rest - 0.02 <= r <= rest + 0.2 * ramp
    assert rest + 0.8 * ramp <= h <= rest + ramp + 0.01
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


def test_weak_push_found_at_the_coarser_smoothing():
    """Regression: a soft spot pushed to a set depth needs little force (the demo tiger: 0.012 N
    against 0.006 N per-sample noise); 2 % smoothing did not see it, 10 % does. Its windows are
    coarse (measured over 20 draws: rest ends 0.14–0.23 s, hold starts 0.22–0.27 s, for a ramp
    from 0.1 to 0.3 s): the rest overlaps the ramp's start and the hold its end."""
    for seed in range(20):
        t, F = _log(f=0.012, noise=0.006 / np.sqrt(3), seed=seed)   # |F| noise ≈ 0.006 N
        r, h = probe_windows(t, F)
        assert 0.08 <= r < h and 0.2 <= h <= 0.31, (seed, r, h)
