import numpy as np
import pytest
import trimesh

from physcan.geometry.subdivide import subdivide_midpoint, unique_edges


def test_counts_follow_euler(icosphere, torus):
    for v, f in (icosphere, torus):
        edges, _ = unique_edges(f)
        v2, f2 = subdivide_midpoint(v, f)
        assert len(v2) == len(v) + len(edges)
        assert len(f2) == 4 * len(f)
    v, f = icosphere
    v2, _ = subdivide_midpoint(v, f)
    assert len(v2) == 4 * len(v) - 6  # closed genus 0


def test_old_vertices_first_and_new_at_edge_midpoints(icosphere):
    v, f = icosphere
    v2, f2 = subdivide_midpoint(v, f)
    assert np.array_equal(v2[: len(v)], v)
    edges, _ = unique_edges(f)
    assert np.allclose(v2[len(v):], 0.5 * (v[edges[:, 0]] + v[edges[:, 1]]), rtol=0, atol=1e-15)


def test_order_invariant_under_face_order(torus):
    """The new vertices' order depends only on the edge set, not on face order or corner rotation."""
    v, f = torus
    rng = np.random.default_rng(0)
    g = np.roll(f[rng.permutation(len(f))], 1, axis=1)
    va, fa = subdivide_midpoint(v, f)
    vb, fb = subdivide_midpoint(v, g)
    assert np.array_equal(va, vb)
    canon = lambda faces: {tuple(np.roll(t, -int(np.argmin(t)))) for t in faces}
    assert canon(fa) == canon(fb)


def test_stays_watertight_and_oriented(torus):
    v, f = torus
    v2, f2 = subdivide_midpoint(v, f)
    m0 = trimesh.Trimesh(v, f, process=False)
    m = trimesh.Trimesh(v2, f2, process=False)
    assert m.is_watertight and m.is_winding_consistent
    assert m.euler_number == m0.euler_number
    assert np.isclose(m.volume, m0.volume, rtol=1e-12)  # midpoints on flat faces: same solid


def test_rejects_bad_input(icosphere):
    v, f = icosphere
    with pytest.raises(ValueError, match="vertices must have shape"):
        subdivide_midpoint(v[:, :2], f)
    with pytest.raises(ValueError, match="faces must have shape"):
        subdivide_midpoint(v, f[:, :2])
    with pytest.raises(ValueError, match="allowed"):
        subdivide_midpoint(v[:10], f)
