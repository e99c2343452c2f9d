import numpy as np
import pytest

from physcan.deformation.tsvd import tsvd_solve


def test_tsvd_recovers_full_rank_block():
    rng = np.random.default_rng(0)
    X = rng.standard_normal((3, 20))
    P = rng.standard_normal((8, 3)) * 100
    Y = P @ X + 1e-3 * rng.standard_normal((8, 20))
    Xh, k = tsvd_solve(P, Y, traction_noise=0.01)
    assert k == 3 and np.allclose(Xh, X, atol=1e-3)


def test_tsvd_zeroes_unidentifiable_directions():
    rng = np.random.default_rng(1)
    X = rng.standard_normal((3, 20))
    P = rng.standard_normal((8, 3)) * 100
    P[:, 2] = 0.01 * rng.standard_normal(8)        # z never excited beyond the force noise
    Y = P @ X + 1e-3 * rng.standard_normal((8, 20))
    Xh, k = tsvd_solve(P, Y, traction_noise=0.01)
    assert k == 2
    assert np.abs(Xh[2]).max() < 1e-3 * np.abs(X[2]).max()      # zero, not amplified noise
    assert np.allclose(Xh[:2], X[:2], atol=1e-2)
    Xls = np.linalg.lstsq(P, Y, rcond=None)[0]
    assert np.abs(Xls[2]).max() > 10 * np.abs(Xh[2]).max()    # plain least squares blows up


def test_discrepancy_drops_a_direction_the_outputs_do_not_see():
    rng = np.random.default_rng(2)
    X = rng.standard_normal((3, 30))
    X[2] = 0.0
    P = rng.standard_normal((8, 3)) * 100
    P[:, 2] *= 1e-4                                   # weak but above the traction resolution
    Y = P @ X + 1e-2 * rng.standard_normal((8, 30))
    _, k = tsvd_solve(P, Y, traction_noise=1e-4)
    assert k == 2


def test_tsvd_rejects_bad_input():
    with pytest.raises(ValueError, match="shape|must be"):
        tsvd_solve(np.ones((4, 2)), np.ones((4, 3)), 0.1)
    with pytest.raises(ValueError, match="finite"):
        tsvd_solve(np.full((4, 3), np.nan), np.ones((4, 3)), 0.1)
    with pytest.raises(ValueError, match="traction_noise"):
        tsvd_solve(np.ones((4, 3)), np.ones((4, 3)), -1.0)
