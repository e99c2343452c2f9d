"""physcan/sound/refine.py: variable-projection refinement and splitting of near-degenerate pairs."""
import numpy as np
import pytest

from physcan.sound.fit import fit_recordings
from physcan.sound.pulse import pulse_response
from physcan.sound.refine import refine_poles, split_poles

FS = 44100.0
REFINED_FD_REL = 1e-10      # clean Eq. 3 after refinement: the target is 1e-8
REFINED_GAIN_REL = 1e-8     # clean gains relative to the largest (target 1e-5)
PAIR_SPLIT_HZ = 0.05        # near-degenerate pair: each split pole within this of the truth


def eq3(f, d, G, T):
    t = np.arange(T) / FS
    return pulse_response(-np.asarray(d) + 2j * np.pi * np.asarray(f), np.asarray(G, float), t, None, 1.0), t


def test_refinement_reaches_clean_target_from_perturbed_poles():
    rng = np.random.default_rng(7)
    f = np.array([500.0, 2300.0, 2340.0, 9100.0])
    d = np.array([6.0, 15.0, 16.0, 40.0])
    Y, t = eq3(f, d, rng.normal(size=(4, 3)), int(0.2 * FS))
    s_true = -d + 2j * np.pi * f
    start = s_true + 0.05 * d * (rng.uniform(-1, 1, 4) + 1j * rng.uniform(-1, 1, 4))
    s, info = refine_poles(Y, t, start)
    assert info["refine_reverted"] == 0
    assert np.max(np.abs(s.imag / s_true.imag - 1)) < REFINED_FD_REL
    assert np.max(np.abs(s.real / s_true.real - 1)) < REFINED_FD_REL
    assert info["refine_rel_cost_after"] < 1e-20


def test_default_fit_meets_clean_targets():
    rng = np.random.default_rng(3)
    N, K = 8, 3
    f = np.sort(rng.uniform(300, 15000, N))
    d = rng.uniform(5, 60, N)
    G = rng.normal(size=(N, K))
    Y, _ = eq3(f, d, G, int(0.25 * FS))
    r = fit_recordings(Y, FS)
    assert len(r["frequencies"]) == N
    assert np.max(np.abs(r["frequencies"] / f - 1)) < REFINED_FD_REL
    assert np.max(np.abs(r["decay_rates"] / d - 1)) < REFINED_FD_REL
    assert np.max(np.abs(r["gains"] - G)) / np.abs(G).max() < REFINED_GAIN_REL
    assert np.all(r["decay_rates"] > 0)


def test_refinement_keeps_poles_stable_and_reverts_wild_moves():
    """A starting pole with no mode under it must not wander off into an unstable pole."""
    f, d = np.array([1000.0]), np.array([10.0])
    Y, t = eq3(f, d, np.ones((1, 2)), 4000)
    start = np.array([-10 + 2j * np.pi * 1000.0, -5 + 2j * np.pi * 4000.0])   # second: nothing there
    s, info = refine_poles(Y, t, start)
    assert np.all(s.real < 0)
    assert abs(s[0] - (-10 + 2j * np.pi * 1000.0)) < 1e-6


def _degenerate_pair(sigma_rel, seed=0):
    """Two modes 0.05 linewidths apart with orthogonal shapes over 12 vertices (a sin/cos pair)."""
    d = 40.0
    f = np.array([7000.0, 7000.0 + 0.05 * d / np.pi, 3000.0])
    th = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    G = np.stack([np.cos(2 * th), np.sin(2 * th), 0.5 * np.ones(12)])
    Y, t = eq3(f, [d, d, 20.0], G, int(0.2 * FS))
    sigma = sigma_rel * float(np.sqrt(np.mean(Y ** 2)))
    rng = np.random.default_rng(seed)
    return f, G, Y + rng.normal(scale=sigma, size=Y.shape), t, sigma


def test_split_resolves_near_degenerate_pair():
    f, G, Y, t, sigma = _degenerate_pair(1e-3)
    merged = np.array([-40 + 2j * np.pi * np.mean(f[:2]), -20 + 2j * np.pi * f[2]])
    s0, _ = refine_poles(Y, t, merged)
    s, info = split_poles(Y, t, s0, lambda fr: np.full(np.shape(fr), sigma ** 2))
    assert len(info["split_kept_hz"]) == 1 and len(s) == 3
    got = np.sort(s.imag / (2 * np.pi))
    assert np.max(np.abs(got[1:] - f[:2])) < PAIR_SPLIT_HZ


def test_no_split_of_a_single_mode_in_noise():
    f, d = np.array([5000.0]), np.array([30.0])
    Y, t = eq3(f, d, np.linspace(0.2, 1.0, 8)[None, :], int(0.2 * FS))
    sigma = 1e-3 * float(np.sqrt(np.mean(Y ** 2)))
    Y = Y + np.random.default_rng(1).normal(scale=sigma, size=Y.shape)
    s0, _ = refine_poles(Y, t, np.array([-30 + 2j * np.pi * 5000.0]))
    s, info = split_poles(Y, t, s0, lambda fr: np.full(np.shape(fr), sigma ** 2))
    assert len(s) == 1 and not info["split_kept_hz"]


@pytest.mark.parametrize("refine", [True, False])
def test_refine_option_is_selectable(refine):
    Y, _ = eq3([1500.0], [12.0], np.ones((1, 1)), 6000)
    r = fit_recordings(Y, FS, refine=refine)
    assert ("refine_iterations" in r["diagnostics"]) == refine


def test_refinement_is_skipped_above_the_mode_cap(monkeypatch):
    import physcan.sound.fit as fit_mod
    monkeypatch.setattr(fit_mod, "REFINE_MAX_MODES", 1)
    Y, _ = eq3([1500.0, 4000.0], [12.0, 20.0], np.ones((2, 1)), 6000)
    r = fit_recordings(Y, FS)
    assert "refine_skipped" in r["diagnostics"] and len(r["frequencies"]) == 2
