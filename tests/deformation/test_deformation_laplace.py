import numpy as np

from deformation_helpers import TOL
from physcan.deformation.laplace import laplace_fill
from physcan.deformation.topology import adjacency


def _columns(truth, mesh, every=5):
    v, f = mesh.level(1)
    free = truth.free_ids.astype(np.int64)
    U = truth.U.astype(np.float64)
    for j in range(0, len(free), every):
        col = np.zeros((len(v), 3))
        col[free] = U[:, 3 * j + 2].reshape(-1, 3)     # response to a z traction at free[j]
        yield free[j], col


def test_laplace_fill_accuracy_30_percent_unobserved(truth, mesh):
    v, f = mesh.level(1)
    A = adjacency(f, len(v))
    rng = np.random.default_rng(0)
    errs = []
    for vid, col in _columns(truth, mesh):
        miss = rng.random(len(v)) < 0.3
        miss[truth.fixed_ids.astype(np.int64)] = False
        miss[vid] = False
        miss[A.indices[A.indptr[vid]:A.indptr[vid + 1]]] = False   # the probe sees its own ring
        x = col.copy()
        x[miss] = np.nan
        y = laplace_fill(x, f, truth.fixed_ids)
        assert np.array_equal(y[~miss], col[~miss])                  # boundary values kept
        errs.append(np.linalg.norm(y[miss] - col[miss]) / np.linalg.norm(col[miss]))
    assert np.median(errs) < TOL["laplace_30"]


def test_laplace_fill_is_harmonic_and_zero_at_fixture(mesh):
    v, f = mesh.level(1)
    fixed = np.flatnonzero(v[:, 2] <= 1e-9)
    x = np.full((len(v), 1), np.nan)
    top = v[:, 2] >= v[:, 2].max() - 1e-9
    x[top, 0] = 1.0
    y = laplace_fill(x, f, fixed)
    assert np.all(y[fixed] == 0) and np.all(y[top] == 1.0)
    assert np.all((y > -1e-12) & (y < 1 + 1e-12))                    # maximum principle
    A = adjacency(f, len(v))
    inner = ~top & ~np.isin(np.arange(len(v)), fixed)
    mean_nb = (A @ y)[:, 0] / np.asarray(A.sum(1)).ravel()
    np.testing.assert_allclose(y[inner, 0], mean_nb[inner], atol=1e-9)
