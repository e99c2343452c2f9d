import numpy as np
import pytest

from physcan.facility.objects.block import make_block, make_block_mesh
from physcan.facility.truth.elasticity import hat_load_matrix, true_greens_function

RECIPROCITY_TOL = 1e-9


@pytest.fixture(scope="module")
def setup():
    obj, mesh = make_block(divisions=(8, 6, 4), material="soft-toy"), make_block_mesh()
    return obj, mesh, true_greens_function(obj, mesh, 1)


def test_true_greens_function_is_reciprocal_and_positive_definite(setup):
    _, _, g = setup
    AU = np.repeat(g.vertex_areas.astype(np.float64), 3)[:, None] * g.U.astype(np.float64)
    assert g.diagnostics["max_asymmetry"] < RECIPROCITY_TOL          # Betti, in float64
    S = 0.5 * (AU + AU.T)
    assert np.abs(AU - AU.T).max() < 1e-6 * np.abs(AU).max()          # after the float32 cast
    assert np.linalg.eigvalsh(S).min() > 0


def test_fixed_vertices_are_the_support(setup):
    _, mesh, g = setup
    v = mesh.vertices[: mesh.level_vertex_counts[1]]
    assert np.all(v[g.fixed_ids, 2] <= 1e-6) and np.all(v[g.free_ids, 2] > 1e-6)
    assert g.U.shape == (3 * len(g.free_ids),) * 2 and g.U.dtype == np.float32


def test_hat_loads_sum_to_vertex_areas(setup):
    obj, mesh, _ = setup
    B = hat_load_matrix(obj, mesh, 1)
    np.testing.assert_allclose(np.asarray(B.sum(0)).ravel(), mesh.vertex_areas(1), rtol=1e-9)


def test_selected_columns_equal_the_full_matrix(setup):
    obj, mesh, g = setup
    ids = g.free_ids[[0, 7, 30]]
    part = true_greens_function(obj, mesh, 1, columns=ids)
    cols = (3 * np.array([0, 7, 30])[:, None] + np.arange(3)).ravel()
    np.testing.assert_allclose(part.U[:, cols], g.U[:, cols], rtol=1e-5, atol=1e-12)
    assert np.isnan(part.U[:, 3]).all() and part.measured[[0, 7, 30]].tolist() == [2, 2, 2]


def test_push_down_moves_down(setup):
    _, _, g = setup
    zz = [g.U[3 * i + 2, 3 * i + 2] for i in range(len(g.free_ids))]
    assert min(zz) > 0


def test_bad_columns_and_level_raise(setup):
    obj, mesh, g = setup
    with pytest.raises(ValueError, match="fixed"):
        true_greens_function(obj, mesh, 1, columns=[int(g.fixed_ids[0])])
    with pytest.raises(ValueError, match="level"):
        true_greens_function(obj, mesh, 5)


def test_true_poke_is_the_truth_column_times_the_traction(setup):
    from physcan.facility.truth.elasticity import true_poke_displacement
    obj, mesh, g = setup
    j = int(g.free_ids[len(g.free_ids) // 2])
    k = int(np.searchsorted(g.free_ids, j))
    force = np.array([0.2, -0.1, -1.0])
    u = true_poke_displacement(obj, mesh, 1, j, force)
    want = g.U[:, 3 * k:3 * k + 3].astype(np.float64) @ (force / float(g.vertex_areas[k]))
    assert u.shape == (len(g.free_ids), 3)
    np.testing.assert_allclose(u.ravel(), want, rtol=1e-5, atol=1e-6 * np.abs(want).max())
