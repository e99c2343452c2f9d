"""physcan/sound/budget.py: the closed-form Gram and the greedy mode budget."""
import numpy as np
import pytest

from physcan.sound.budget import broadband_decay_rate, mode_gram, select_for_resynthesis, select_modes

FS = 8000.0


def _poles(f, d):
    return -np.asarray(d, float) + 2j * np.pi * np.asarray(f, float)


def test_closed_form_gram_equals_the_explicit_one():
    s = _poles([300.0, 310.0, 1200.0], [5.0, 40.0, 12.0])
    t = 0.01 + np.arange(2000) / FS
    E = np.exp(np.outer(t, s))
    A = np.hstack([E.imag, E.real])
    assert np.allclose(mode_gram(s, t[0], FS, len(t)), A.T @ A, rtol=1e-9, atol=1e-9 * np.abs(A.T @ A).max())


def test_budget_keeps_the_modes_that_explain_the_signal_not_their_duplicates():
    rng = np.random.default_rng(0)
    f_true = np.array([200.0, 450.0, 900.0, 1500.0, 2500.0])
    d_true = np.array([6.0, 9.0, 14.0, 20.0, 30.0])
    amp = np.array([[1.0, 0.2], [0.5, 0.8], [0.3, 0.1], [0.05, 0.4], [0.2, 0.2]])   # (N, K)
    t = np.arange(4000) / FS
    Y = np.stack([np.sum(amp[:, k, None] * np.exp(-d_true[:, None] * t) * np.sin(2 * np.pi * f_true[:, None] * t),
                         axis=0) for k in range(2)]) + 1e-4 * rng.normal(size=(2, len(t)))
    # candidates: the truth, a near-copy of the strongest (same signal part), and empty poles
    cand = np.concatenate([_poles(f_true, d_true), _poles([200.05], [6.0]), _poles([700.0, 3300.0], [10.0, 10.0])])
    pick = select_modes(Y, t, cand, 5)
    assert sorted(pick.tolist()) == [0, 1, 2, 3, 4]
    assert pick[0] == 0                                   # the most energy first


def test_broadband_decay_rate_of_one_exponential():
    t = np.arange(8000) / FS
    y = np.exp(-7.0 * t) * np.sin(2 * np.pi * 440.0 * t)
    assert broadband_decay_rate(y[None], FS) == pytest.approx(7.0, rel=0.03)


def test_flattened_budget_keeps_a_weak_long_mode_plain_l2_drops():
    """Three loud short modes and one quiet long-ringing one (40 dB below the loudest at the
    onset, alone after 0.1 s): plain L2 spends a budget of 3 on the loud ones; the flattened
    error keeps the ring-out, which carries most of the frames a listener (and LSD) hears."""
    t = np.arange(8000) / FS
    f = np.array([300.0, 700.0, 1100.0, 1900.0])
    d = np.array([60.0, 80.0, 100.0, 2.0])
    a = np.array([1.0, 0.8, 0.6, 0.01])
    Y = np.sum(a[:, None] * np.exp(-d[:, None] * t) * np.sin(2 * np.pi * f[:, None] * t), axis=0)[None]
    cand = _poles(f, d)
    assert 3 not in select_modes(Y, t, cand, 3).tolist()
    assert 3 in select_for_resynthesis(Y, t, cand, 3).tolist()


def test_budget_of_zero_raises():
    with pytest.raises(ValueError, match="max_modes"):
        select_modes(np.zeros((1, 10)), np.arange(10) / FS, _poles([100.0, 200.0], [1.0, 1.0]), 0)
