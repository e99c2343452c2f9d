"""physcan/sound/taps.py: several taps at one vertex fitted jointly (round trips)."""
import numpy as np
import pytest

from physcan.sound.fit import fit_recordings
from physcan.sound.gains import fit_amplitudes
from physcan.sound.taps import fit_tap_amplitudes

FS = 8000.0
POLES = -np.array([8.0, 15.0, 30.0, 4.0]) + 2j * np.pi * np.array([310.0, 720.0, 1450.0, 2600.0])
C_TRUE = np.array([[1.0 + 0.5j, -0.4 + 0.2j, 0.3j, 0.2],           # (K=2, N=4) residues
                   [0.3 - 0.1j, 0.8, -0.2 - 0.2j, 0.05j]])


def _tap(c, strength, T, rng, sigma):
    t = np.arange(T) / FS
    return strength * np.sum(np.imag(c[None, :] * np.exp(np.outer(t, POLES))), axis=1) + sigma * rng.normal(size=T)


def _rel_err(c, ref):
    return float(np.linalg.norm(c - ref) / np.linalg.norm(ref))


def test_unequal_taps_fitted_jointly_beat_their_average():
    """Vertex 0: a hard 1.0 s tap and a soft (0.3×) 0.1 s one; vertex 1: one tap. Jointly:
    residues = the truth times the mean strength, strengths right to 2 %; over 10 noise
    draws the error is lower than that of the repeat-average cut to the shortest tap (what
    fit_sound did before; measured ≈ 0.82× — the strong tap weighs more, its tail counts)."""
    sigma, ref0 = 0.02, C_TRUE[0] * 0.65                     # strengths normalised to mean 1
    joint, averaged = [], []
    for seed in range(10):
        rng = np.random.default_rng(seed)
        taps = [_tap(C_TRUE[0], 1.0, 8000, rng, sigma), _tap(C_TRUE[0], 0.3, 800, rng, sigma),
                _tap(C_TRUE[1], 1.0, 5000, rng, sigma)]
        C, alpha = fit_tap_amplitudes(taps, [0, 0, 1], 2, 0.0, FS, POLES)
        assert alpha[:2] == pytest.approx([1 / 0.65, 0.3 / 0.65], rel=0.02)
        assert alpha[2] == 1.0
        assert _rel_err(C[1], C_TRUE[1]) < 0.01
        c_avg, _ = fit_amplitudes(0.5 * (taps[0][:800] + taps[1])[None], np.arange(800) / FS, POLES)
        joint.append(_rel_err(C[0], ref0))
        averaged.append(_rel_err(c_avg[0], ref0))
    assert np.median(joint) < 0.01
    assert np.median(joint) < 0.9 * np.median(averaged)


def test_calibrated_taps_hold_equal_strengths():
    rng = np.random.default_rng(4)
    taps = [_tap(C_TRUE[0], 1.0, 6000, rng, 0.01), _tap(C_TRUE[0], 1.0, 1500, rng, 0.01)]
    C, alpha = fit_tap_amplitudes(taps, [0, 0], 1, 0.0, FS, POLES, free_strength=False)
    assert np.all(alpha == 1.0)
    assert _rel_err(C[0], C_TRUE[0]) < 0.01


def test_fit_recordings_uses_the_taps_for_the_gains():
    rng = np.random.default_rng(5)
    taps = [_tap(C_TRUE[0], 1.0, 6000, rng, 1e-4), _tap(C_TRUE[0], 0.5, 3000, rng, 1e-4)]
    Y = 0.5 * (taps[0][:3000] + taps[1])[None]
    r = fit_recordings(Y, FS, taps=taps, tap_rows=[0, 0], f_range=(100.0, 3500.0))
    assert r["diagnostics"]["gains_from"] == "taps fitted jointly"
    assert r["diagnostics"]["tap_strengths"] == pytest.approx([1 / 0.75, 0.5 / 0.75], rel=1e-3)
    order = np.argsort(r["frequencies"])
    assert r["frequencies"][order] == pytest.approx(POLES.imag / (2 * np.pi), rel=1e-6)
    q = (r["gains"][:, 0] * np.exp(1j * r["phases"][:, 0]))[order]
    assert _rel_err(q, 0.75 * C_TRUE[0]) < 1e-3


def test_a_vertex_without_a_tap_is_refused():
    with pytest.raises(ValueError, match="no tap"):
        fit_tap_amplitudes([np.zeros(100)], [0], 2, 0.0, FS, POLES)
