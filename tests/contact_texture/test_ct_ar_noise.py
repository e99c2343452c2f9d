"""Noise-compensated AR (ar_noise) and the bin unmixing of μ_e (roughness.unmix_bins)."""
import numpy as np
import pytest
from scipy.signal import lfilter

from physcan.contact_texture.ar import fit_ar_covariance
from physcan.contact_texture.ar_noise import fit_ar_noisy
from physcan.contact_texture.roughness import unmix_bins

A_TRUE = np.array([0.783, 0.116])    # paper Fig. 7
SIGMA_TRUE = 0.0148
SEGMENTS, LENGTH = 27, 100            # a rough band of 10 mm rubs on Δ = 0.1 mm
MIN_COVERAGE = 0.85                   # 95 % intervals over REPEATS scans
REPEATS = 40


def _scan(a, sigma, noise_sd, rng):
    segs, var = [], []
    for _ in range(SEGMENTS):
        x = lfilter([1.0], np.r_[1.0, -np.asarray(a)], rng.standard_normal(LENGTH + 300) * sigma)[300:]
        v = noise_sd ** 2 * rng.uniform(0.7, 1.3, LENGTH)
        segs.append(x + rng.standard_normal(LENGTH) * np.sqrt(v))
        var.append(v)
    m = np.mean(np.concatenate(segs))     # one pooled mean, as the region fit does
    return [s - m for s in segs], var


@pytest.mark.parametrize("a, sigma", [(A_TRUE, SIGMA_TRUE), ((0.4, 0.0), 0.002)])
def test_noise_compensated_intervals_cover_the_truth(a, sigma):
    """Sensor noise of 0.003 (the pot's level): the compensated intervals hold the truth at
    about their nominal rate; the plain covariance method's σ interval does not."""
    hits, plain = np.zeros(3), np.zeros(3)
    for rep in range(REPEATS):
        segs, var = _scan(a, sigma, 0.003, np.random.default_rng(rep))
        for fit, acc in ((fit_ar_noisy(segs, var, 2), hits), (fit_ar_covariance(segs, 2), plain)):
            acc += [fit.ci[0, 0] <= a[0] <= fit.ci[0, 1], fit.ci[1, 0] <= a[1] <= fit.ci[1, 1],
                    fit.sigma_ci[0] <= sigma <= fit.sigma_ci[1]]
    assert np.all(hits / REPEATS >= MIN_COVERAGE), hits / REPEATS
    assert plain[2] / REPEATS < 0.5, plain / REPEATS


def test_zero_noise_equals_the_covariance_method():
    segs, _ = _scan(A_TRUE, SIGMA_TRUE, 0.0, np.random.default_rng(3))
    a = fit_ar_noisy(segs, [np.zeros(len(s)) for s in segs], 2)
    b = fit_ar_covariance(segs, 2)
    assert np.allclose(a.a, b.a) and np.isclose(a.sigma, b.sigma) and np.allclose(a.ci, b.ci)
    assert not a.noise_limited


def test_roughness_far_below_the_noise_stays_stable():
    rng = np.random.default_rng(4)
    segs = [rng.standard_normal(100) * 0.003 for _ in range(5)]   # pure noise, known variance
    fit = fit_ar_noisy(segs, 0.003 ** 2, 2)
    assert np.all(np.isfinite(fit.a)) and fit.sigma >= 0
    assert np.all(np.abs(np.roots(np.r_[1.0, -fit.a])) < 1)


def test_bad_noise_variance_raises():
    x = [np.zeros(50), np.zeros(40)]
    with pytest.raises(ValueError, match="noise_var must match"):
        fit_ar_noisy(x, [np.zeros(50)], 2)
    with pytest.raises(ValueError, match="≥ 0"):
        fit_ar_noisy(x, [np.full(50, -1.0), np.zeros(40)], 2)


def test_unmix_bins_inverts_the_neighbour_leak():
    rng = np.random.default_rng(5)
    step, s_std = 1e-4, 3.3e-6
    eps = s_std / (np.sqrt(2 * np.pi) * step)
    x = rng.standard_normal(60)
    s = (np.arange(60) + 0.5) * step
    s[30:] += 5 * step                              # a gap: two runs, unmixed separately
    mixed = x.copy()
    for a, b in ((0, 30), (30, 60)):
        y = x[a:b]
        m = (1 - 2 * eps) * y
        m[1:] += eps * y[:-1]
        m[:-1] += eps * y[1:]
        m[[0, -1]] += eps * y[[0, -1]]
        mixed[a:b] = m
    assert np.allclose(unmix_bins(mixed, s, step, s_std), x, atol=1e-12)
    assert np.array_equal(unmix_bins(mixed, s, step, 0.0), mixed)
