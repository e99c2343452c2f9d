import numpy as np
import pytest

from physcan.deformation.multires import infer_odd_columns
from physcan.deformation.topology import odd_vertex_parents


def _infer(truth, mesh, method):
    U = truth.U.astype(np.float64)
    free = truth.free_ids.astype(np.int64)
    have = free < mesh.level_vertex_counts[0]
    W = U.copy()
    W[:, np.repeat(~have, 3)] = np.nan
    inferred = infer_odd_columns(W, free, have, mesh, 1, method)
    return U, W, np.flatnonzero(inferred)


def _self_err(U, W, cols):
    return np.array([np.linalg.norm(W[3 * i:3 * i + 3, 3 * i:3 * i + 3] - U[3 * i:3 * i + 3, 3 * i:3 * i + 3])
                     / np.linalg.norm(U[3 * i:3 * i + 3, 3 * i:3 * i + 3]) for i in cols])


def test_multires_inference_beats_plain_interpolation_on_self_blocks(truth, mesh):
    U, Ws, cols = _infer(truth, mesh, "shifted")
    _, Wp, cols_p = _infer(truth, mesh, "plain")
    assert np.array_equal(cols, cols_p) and len(cols) == np.sum(truth.free_ids >= 54)
    es, ep = _self_err(U, Ws, cols), _self_err(U, Wp, cols)
    assert np.median(es) < 0.7 * np.median(ep)
    # plain interpolation underestimates the self-compliance (the cusp)
    tr = lambda M, i: np.trace(M[3 * i:3 * i + 3, 3 * i:3 * i + 3])
    assert np.median([tr(U, i) / tr(Wp, i) for i in cols]) > 1.2
    assert 0.8 < np.median([tr(U, i) / tr(Ws, i) for i in cols]) < 1.2


def test_far_field_is_the_same_for_both_methods(truth, mesh):
    _, Ws, cols = _infer(truth, mesh, "shifted")
    _, Wp, _ = _infer(truth, mesh, "plain")
    i = cols[0]
    diff = np.flatnonzero(np.any(Ws[:, 3 * i:3 * i + 3] != Wp[:, 3 * i:3 * i + 3], axis=1)) // 3
    assert 0 < len(np.unique(diff)) <= 9                 # only the vertex and its one-ring


def test_odd_vertex_parents_are_the_subdivided_edges(mesh):
    from physcan.geometry.subdivide import unique_edges
    par = odd_vertex_parents(mesh, 1)
    np.testing.assert_array_equal(np.sort(par, 1), unique_edges(mesh.level_faces[0])[0])
    with pytest.raises(ValueError, match="level"):
        odd_vertex_parents(mesh, 0)


def test_infer_rejects_unknown_method(truth, mesh):
    with pytest.raises(ValueError, match="method"):
        infer_odd_columns(truth.U.copy(), truth.free_ids, np.ones(len(truth.free_ids), bool), mesh, 1, "cubic")
