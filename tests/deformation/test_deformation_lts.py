import numpy as np
import pytest

from deformation_helpers import TOL
from physcan.deformation.lts import lts_subset


def _probes(rng, M=8, N=60, spoiled=(1, 5), noise=1e-3):
    X = rng.standard_normal((3, N))
    d = rng.standard_normal((M, 3))
    d[:, 2] = np.abs(d[:, 2]) + 2.0                # mostly-normal probes, as on a real object
    Y = d @ X + noise * rng.standard_normal((M, N))
    for k in spoiled:                              # slip: the surface got a different load
        Y[k] = (d[k] * rng.uniform(-1.5, 1.5, 3)) @ X + noise * rng.standard_normal(N)
    return d, Y, X


def _err(P, Y, X, keep):
    Xh = np.linalg.lstsq(P[keep], Y[keep], rcond=None)[0]
    return np.linalg.norm(Xh - X) / np.linalg.norm(X)


@pytest.mark.parametrize("seed", range(5))
def test_lts_ignores_spoiled_probes(seed):
    rng = np.random.default_rng(seed)
    M = 8
    spoiled = tuple(rng.choice(M, (M - 4) // 2, replace=False))
    P, Y, X = _probes(rng, M=M, spoiled=spoiled)
    keep = lts_subset(P, Y)
    assert not keep[list(spoiled)].any()
    assert keep.sum() == M - len(spoiled)                 # reweighting readmits every good probe
    oracle = np.ones(M, dtype=bool)
    oracle[list(spoiled)] = False
    assert _err(P, Y, X, keep) <= TOL["lts_vs_oracle"] * _err(P, Y, X, oracle)
    assert _err(P, Y, X, np.ones(M, dtype=bool)) > 10 * _err(P, Y, X, oracle)   # plain LS fails


def test_lts_random_starts_for_many_probes():
    rng = np.random.default_rng(7)
    P, Y, X = _probes(rng, M=30, spoiled=tuple(range(0, 12)))
    keep = lts_subset(P, Y, n_starts=200, seed=3)
    assert not keep[:12].any() and keep[12:].all()


def test_lts_keeps_every_clean_probe():
    rng = np.random.default_rng(1)
    P, Y, _ = _probes(rng, spoiled=())
    assert lts_subset(P, Y).all()


def test_lts_rejects_bad_input():
    P, Y = np.ones((3, 3)), np.ones((3, 4))
    with pytest.raises(ValueError, match="at least 4"):
        lts_subset(P, Y)
    P, Y = np.ones((6, 3)), np.full((6, 4), np.nan)
    with pytest.raises(ValueError, match="finite"):
        lts_subset(P, Y)
