"""column.py on synthetic local responses: a strong self block, a weak near field and
hundreds of far-field outputs at the noise level (the foam pad's situation)."""
import numpy as np
import pytest

from physcan.deformation.column import distance_rings, fit_column, select_probes, traction_rank
from physcan.deformation.lts import lts_subset
from physcan.deformation.tsvd import tsvd_solve

N_FAR, SIG_TIP, SIG_FLOW = 150, 1e-5, 1e-4


def _local(rng, M=8, spoiled=()):
    """P (M, 3) Pa, Y (M, N) m, X (3, N) m/Pa, σ_y (N,) (NaN for flow), spoiled rows."""
    d = rng.standard_normal((M, 3))
    d[:, 2] = np.abs(d[:, 2]) + 2.0
    P = 400.0 * d / np.linalg.norm(d, axis=1, keepdims=True)
    X = np.zeros((3, 3 + 6 + 3 * N_FAR))
    X[:, :3] = 5e-6 * (np.eye(3) + 0.2 * rng.standard_normal((3, 3)))     # self: 2 mm at 400 Pa
    X[:, 3:9] = 5e-7 * rng.standard_normal((3, 6))                          # near field: ~0.2 mm
    X[:, 9:] = 2e-8 * rng.standard_normal((3, 3 * N_FAR))                   # far: below the noise
    applied = P.copy()
    for k in spoiled:
        applied[k] *= rng.uniform(0.15, 0.5)
    Y = applied @ X
    Y[:, :3] += SIG_TIP * rng.standard_normal((M, 3))
    Y[:, 3:] += SIG_FLOW * rng.standard_normal((M, Y.shape[1] - 3))
    sig = np.full(Y.shape[1], np.nan)
    sig[:3] = SIG_TIP
    return P, Y, X, sig


def _rel(a, b):
    return np.linalg.norm(a - b) / np.linalg.norm(b)


def test_rank_comes_from_the_tractions_not_the_far_field():
    rng = np.random.default_rng(0)
    P, Y, X, sig = _local(rng)
    assert traction_rank(P, 0.01) == 3
    col = fit_column(P, Y, 0.01, sig)
    ls = np.linalg.lstsq(P, Y[:, :3], rcond=None)[0]
    assert col["rank"] == 3
    assert _rel(col["X"][:, :3], X[:, :3]) <= 1.2 * _rel(ls, X[:, :3])
    _, pooled_rank = tsvd_solve(P, Y, 0.01)                    # the old pooled discrepancy test
    assert pooled_rank < 3


def test_shrinkage_zeroes_noise_only_outputs_and_keeps_the_self_block():
    rng = np.random.default_rng(1)
    P, Y, X, sig = _local(rng)
    js = fit_column(P, Y, 0.01, sig, shrink="js")["X"]
    none = fit_column(P, Y, 0.01, sig, shrink="none")["X"]
    np.testing.assert_allclose(js[:, :3], none[:, :3], rtol=1e-3)
    far = slice(9, None)
    assert np.linalg.norm(js[:, far] - X[:, far]) < 0.5 * np.linalg.norm(none[:, far] - X[:, far])
    assert _rel(js, X) < _rel(none, X)


@pytest.mark.parametrize("seed", range(4))
def test_probe_selection_finds_spoiled_probes_when_the_response_is_local(seed):
    rng = np.random.default_rng(seed)
    spoiled = tuple(rng.choice(8, 2, replace=False))
    P, Y, X, sig = _local(rng, spoiled=spoiled)
    sigma = np.where(np.isfinite(sig), sig, SIG_FLOW)
    keep = select_probes(P, Y, sigma, seed=seed)
    assert not keep[list(spoiled)].any() and keep.sum() == 6
    col = fit_column(P, Y, 0.01, sig, seed=seed)
    assert not col["keep"][list(spoiled)].any()


@pytest.mark.parametrize("seed", range(4))
def test_probe_selection_survives_three_of_eight_spoiled(seed):
    rng = np.random.default_rng(50 + seed)
    spoiled = list(rng.choice(8, 3, replace=False))
    P, Y, X, sig = _local(rng, spoiled=spoiled)
    keep = fit_column(P, Y, 0.01, sig, seed=seed)["keep"]
    assert not keep[spoiled].any() and keep.sum() == 5


def test_unweighted_lts_does_not_find_them():
    """The regression the weighting fixes: all outputs counted alike, the far-field noise
    decides, and over four seeds at least two spoiled probes are kept."""
    misses = 0
    for seed in range(4):
        rng = np.random.default_rng(seed)
        spoiled = list(rng.choice(8, 2, replace=False))
        P, Y, X, sig = _local(rng, spoiled=spoiled)
        misses += int(lts_subset(P, Y / SIG_FLOW)[spoiled].sum())
    assert misses >= 2


def test_probe_selection_leaves_clean_data_alone():
    trimmed = 0
    for seed in range(10):
        P, Y, X, sig = _local(np.random.default_rng(100 + seed))
        trimmed += int((~fit_column(P, Y, 0.01, sig, seed=seed)["keep"]).sum())
    assert trimmed <= 1                                         # ≤ 2 % of 80 good probes


def test_fit_column_rejects_unknown_shrink():
    P, Y, X, sig = _local(np.random.default_rng(2))
    with pytest.raises(ValueError, match="shrink"):
        fit_column(P, Y, 0.01, sig, shrink="ridge")


def test_ring_groups_zero_a_far_field_below_the_noise():
    """Shrinking a ring of outputs as one group (``distance_rings``) takes a far field whose
    whole signal is below its noise to near zero — within James–Stein's risk at zero,
    ≈ √(2/d) of the noise, of "zero beyond" (measured 1.9×; 9.7× before the ν/(ν − 2)
    correction of 1/σ̂²) — where per-vertex groups each keep a little noise (measured 23×);
    the self block is untouched."""
    rng = np.random.default_rng(2)
    P, Y, X, sig = _local(rng)
    Y[:, 9:] += 3 * SIG_FLOW * rng.standard_normal((len(P), Y.shape[1] - 9))   # flow noise ×4
    ring = np.repeat(np.concatenate([[0], [1, 1], np.full(N_FAR, 2)]), 3)
    vertex = fit_column(P, Y, 0.01, sig)["X"]
    rings = fit_column(P, Y, 0.01, sig, groups=ring)["X"]
    far = slice(9, None)
    zero_beyond = np.linalg.norm(X[:, far])
    assert np.linalg.norm(rings[:, far] - X[:, far]) <= 2.5 * zero_beyond
    assert np.linalg.norm(vertex[:, far] - X[:, far]) > 5 * zero_beyond
    np.testing.assert_allclose(rings[:, :3], vertex[:, :3], rtol=1e-3)


def test_distance_rings_are_one_edge_wide_then_widen():
    d = np.array([0.0, 0.4, 1.0, 2.2, 3.0, 4.0, 6.0, 8.0, 16.0]) * 5e-3
    assert distance_rings(d, 5e-3).tolist() == [0, 0, 1, 2, 3, 4, 5, 6, 8]


def test_a_flow_patch_over_the_near_field_is_not_a_spoiled_probe():
    """Every good probe gets a 2 mm patch over its near field at low flow noise (the case
    that trimmed 2 % of the foam pad's good probes at noise ×0.5): the traction test calls a
    probe spoiled only when a traction error explains its outputs — every spoiled probe is
    found, no good one trimmed."""
    found = good_trimmed = 0
    for seed in range(12):
        rng = np.random.default_rng(200 + seed)
        spoiled = list(rng.choice(8, 2, replace=False))
        P, Y, X, sig = _local(rng, spoiled=spoiled)
        good = np.setdiff1d(np.arange(8), spoiled)
        Y[np.ix_(good, np.arange(3, 9))] += 2e-3 * rng.choice([-1.0, 1.0], (len(good), 6))
        sigma = np.where(np.isfinite(sig), sig, SIG_FLOW)
        keep = select_probes(P, Y, sigma, seed=seed, sigma_p=0.01, tip=np.isfinite(sig))
        found += int((~keep[spoiled]).sum())
        good_trimmed += int((~keep[good]).sum())
    assert found == 24 and good_trimmed == 0


def test_traction_test_false_alarms_at_its_rate():
    """Clean probes, 200 of them: the χ²₃ test at α = 10⁻³ trims (almost) none — the rate is
    the test's, not a threshold fitted to an object."""
    trimmed = 0
    for seed in range(25):
        P, Y, X, sig = _local(np.random.default_rng(300 + seed))
        trimmed += int((~fit_column(P, Y, 0.01, sig, seed=seed)["keep"]).sum())
    assert trimmed <= 2
