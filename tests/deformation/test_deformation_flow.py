import numpy as np

from physcan.deformation.flow import build_flow_map, flow_to_vertices


def _plane(k=8):
    g = np.linspace(0, 1, k)
    x, y = np.meshgrid(g, g)
    v = np.stack([x.ravel(), y.ravel(), np.zeros(k * k)], 1)
    f = []
    for i in range(k - 1):
        for j in range(k - 1):
            a = i * k + j
            f += [[a, a + 1, a + k + 1], [a, a + k + 1, a + k]]
    return v, np.array(f)


def test_flow_to_vertices_reproduces_a_smooth_field():
    v, f = _plane()
    rng = np.random.default_rng(0)
    s = np.concatenate([rng.random((4000, 2)), np.zeros((4000, 1))], 1)
    field = lambda p: np.stack([0.01 * p[:, 0], -0.02 * p[:, 1], 0.005 + 0 * p[:, 0]], 1)
    fmap = build_flow_map(v, f, s)
    u = flow_to_vertices(fmap, field(s))
    inner = (v[:, 0] > 0) & (v[:, 0] < 1) & (v[:, 1] > 0) & (v[:, 1] < 1)
    # hat-weighted random samples of a linear field: unbiased up to sampling imbalance
    np.testing.assert_allclose(u[inner], field(v)[inner], rtol=0.05, atol=1e-4)


def test_median_filter_rejects_a_minority_of_wrong_vectors():
    v, f = _plane()
    rng = np.random.default_rng(1)
    s = np.concatenate([rng.random((4000, 2)), np.zeros((4000, 1))], 1)
    d = np.tile([0.0, 0.0, 1e-3], (len(s), 1)) + 1e-5 * rng.standard_normal((len(s), 3))
    bad = rng.random(len(s)) < 0.2
    d[bad] = [5e-3, 0.0, 0.0]
    u = flow_to_vertices(build_flow_map(v, f, s), d)
    assert np.nanmax(np.abs(u - [0, 0, 1e-3])) < 1e-4


def test_vertices_without_vectors_are_unobserved():
    v, f = _plane()
    s = np.array([[0.5, 0.5, 0.0]])
    u = flow_to_vertices(build_flow_map(v, f, s), np.array([[1e-3, 0, 0]]))
    assert np.all(np.isnan(u))
    far = np.array([[0.5, 0.5, 5.0]])                          # not on the surface at all
    fmap = build_flow_map(v, f, far)
    assert np.all(fmap.idx < 0)
