"""AR(p) covariance method, order selection, reflection form."""
import numpy as np
import pytest

from physcan.contact_texture.ar import (ar_spectrum, ar_to_reflection, fit_ar_covariance, is_stable,
                                        reflection_to_ar, select_order, stable_reflection)

TRUE_A = np.array([0.783, 0.116])   # paper Fig. 7
TRUE_SIGMA = 0.0148


def simulate(a, sigma, n, seed):
    rng = np.random.default_rng(seed)
    e = rng.standard_normal(n + 300) * sigma
    x = np.zeros(n + 300)
    for k in range(len(a), n + 300):
        x[k] = np.dot(a, x[k - len(a):k][::-1]) + e[k]
    return x[300:]


def test_covariance_method_recovers_coefficients_within_ci():
    hits = 0
    for seed in range(20):
        fit = fit_ar_covariance(simulate(TRUE_A, TRUE_SIGMA, 2000, seed), 2)
        hits += np.all((fit.ci[:, 0] <= TRUE_A) & (TRUE_A <= fit.ci[:, 1]))
        assert fit.sigma_ci[0] * 0.9 < TRUE_SIGMA < fit.sigma_ci[1] * 1.1
    assert hits >= 16   # 95 % intervals, both coefficients: expect ~18 of 20


def test_segments_are_not_joined():
    x = simulate(TRUE_A, TRUE_SIGMA, 400, 1)
    one = fit_ar_covariance([x[:200], x[200:]], 2)
    assert one.n_eq == 2 * (200 - 2)


def test_matches_statsmodels_autoreg():
    AutoReg = pytest.importorskip("statsmodels.tsa.ar_model").AutoReg
    x = simulate(TRUE_A, TRUE_SIGMA, 500, 3)
    ours = fit_ar_covariance(x, 2)
    ref = AutoReg(x, lags=2, trend="n").fit()
    np.testing.assert_allclose(ours.a, ref.params, rtol=1e-9, atol=1e-12)
    np.testing.assert_allclose(ours.rss, np.sum(ref.resid ** 2), rtol=1e-9)


def test_order_selection_picks_two_for_ar2():
    picks = [select_order(simulate(np.array([1.2, -0.6]), 0.01, 1500, s), 8, "bic")
             for s in range(10)]
    assert picks.count(2) >= 9


def test_reflection_round_trip_and_stability():
    rng = np.random.default_rng(0)
    for _ in range(50):
        k = rng.uniform(-0.99, 0.99, rng.integers(1, 7))
        a = reflection_to_ar(k)
        assert is_stable(a)
        np.testing.assert_allclose(ar_to_reflection(a), k, atol=1e-9)


def test_unstable_coefficients_raise_and_are_clamped():
    with pytest.raises(ValueError, match="unstable"):
        ar_to_reflection([2.5, -1.0, 0.1])
    k = stable_reflection([1.9, -1.05])
    assert np.all(np.abs(k) < 1) and is_stable(reflection_to_ar(k))


def test_spectrum_integrates_to_variance():
    f = np.linspace(0, 0.5, 20001)
    var = np.trapezoid(ar_spectrum(TRUE_A, TRUE_SIGMA, f), f)
    a1, a2 = TRUE_A
    theory = TRUE_SIGMA ** 2 * (1 - a2) / ((1 + a2) * ((1 - a2) ** 2 - a1 ** 2))
    assert abs(var / theory - 1) < 1e-3


@pytest.mark.parametrize("bad", [dict(p=0), dict(p=2, level=1.5)])
def test_bad_arguments(bad):
    with pytest.raises(ValueError):
        fit_ar_covariance(np.zeros(100), **bad)


def test_nan_data_and_short_data_rejected():
    with pytest.raises(ValueError, match="NaN"):
        fit_ar_covariance(np.array([0.1, np.nan] * 20), 2)
    with pytest.raises(ValueError, match="prediction equations"):
        fit_ar_covariance(np.zeros(5), 3)
