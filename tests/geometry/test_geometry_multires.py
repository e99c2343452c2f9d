import numpy as np
import pytest
import trimesh

from physcan.geometry.measure import surface_distance
from physcan.geometry.multires import build_multires
from physcan.geometry.simplify import is_closed_manifold
from physcan.geometry.subdivide import unique_edges

# Distances are relative to the reference's bounding-box diagonal (the shapes are ~0.2 m).
RMS_FINEST_REL = 2.5e-3  # rms distance of level 2 to the reference
SAMPLES = 3000


@pytest.fixture(scope="module")
def built(icosphere, torus, bumpy):
    return {
        name: (ref, build_multires(*ref, base_vertices=150, levels=2))
        for name, ref in (("icosphere", icosphere), ("torus", torus), ("bumpy", bumpy))
    }


@pytest.mark.parametrize("name", ["icosphere", "torus", "bumpy"])
def test_every_level_closed_manifold_and_nested(built, name):
    _, m = built[name]
    assert m.vertices.dtype == np.float32 and all(f.dtype == np.uint32 for f in m.level_faces)
    for l in range(m.levels):
        v, f = m.level(l)
        assert is_closed_manifold(v, f), f"level {l}"
        assert len(np.unique(f)) == len(v)  # level l uses exactly the first V_l vertices
    euler = trimesh.Trimesh(*m.level(0), process=False).euler_number
    for l in range(m.levels - 1):
        edges, _ = unique_edges(m.level_faces[l])
        assert m.level_vertex_counts[l + 1] == m.level_vertex_counts[l] + len(edges)
        assert len(m.level_faces[l + 1]) == 4 * len(m.level_faces[l])
        assert trimesh.Trimesh(*m.level(l + 1), process=False).euler_number == euler
    if euler == 2:
        assert m.level_vertex_counts == (150, 594, 2370)


@pytest.mark.parametrize("name", ["icosphere", "torus", "bumpy"])
def test_distance_small_and_decreasing(built, name):
    (rv, rf), m = built[name]
    diag = np.linalg.norm(np.ptp(rv, axis=0))
    d = [surface_distance(*m.level(l), rv, rf, samples=SAMPLES) for l in range(m.levels)]
    rms = [x["rms_m"] for x in d]
    assert rms[0] > rms[1] > rms[2], rms
    assert rms[2] < RMS_FINEST_REL * diag, rms
    assert d[2]["hausdorff_m"] <= d[0]["hausdorff_m"]


@pytest.mark.parametrize("name", ["icosphere", "torus", "bumpy"])
def test_no_folded_triangles(built, name):
    """Each finest-level face points the same way as the reference surface under it."""
    (rv, rf), m = built[name]
    v, f = m.level(-1)
    v = v.astype(np.float64)
    tri = v[f]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    assert np.all(np.linalg.norm(n, axis=1) > 0)
    ref = trimesh.Trimesh(rv, rf, process=False)
    _, _, tid = trimesh.proximity.closest_point(ref, tri.mean(axis=1))
    cos = np.einsum("ij,ij->i", n / np.linalg.norm(n, axis=1, keepdims=True), ref.face_normals[tid])
    assert np.all(cos > 0), np.sort(cos)[:5]


def test_three_levels_and_colours(bumpy):
    diagnostics = []
    m = build_multires(*bumpy, levels=3, vertex_color_fn=lambda p: 0.5 + 5 * p, diagnostics=diagnostics)
    assert m.level_vertex_counts == (150, 594, 2370, 9474)
    assert is_closed_manifold(*m.level(3))
    assert m.vertex_colors.shape == m.vertices.shape and m.vertex_colors.dtype == np.float32
    assert m.vertex_colors.min() >= 0 and m.vertex_colors.max() <= 1
    assert [d["level"] for d in diagnostics] == [1, 2, 3]
    assert diagnostics[-1]["pierced"] > 0.95 * (9474 - 2370)


def test_messy_reference(messy, bumpy):
    rv, rf = messy
    m = build_multires(rv, rf, levels=2, source="reconstructed")
    assert m.source == "reconstructed"
    for l in range(m.levels):
        assert is_closed_manifold(*m.level(l))
    # stray polygons and holes do not pull the surface away from the true one
    d = surface_distance(*m.level(-1), *bumpy, samples=SAMPLES)
    assert d["rms_m"] < RMS_FINEST_REL * np.linalg.norm(np.ptp(bumpy[0], axis=0))


def test_deterministic(icosphere):
    a = build_multires(*icosphere, levels=1)
    b = build_multires(*icosphere, levels=1)
    assert np.array_equal(a.vertices, b.vertices)
    assert all(np.array_equal(x, y) for x, y in zip(a.level_faces, b.level_faces))


def test_rejects_bad_arguments(icosphere):
    with pytest.raises(ValueError, match="levels"):
        build_multires(*icosphere, levels=-1)
    with pytest.raises(ValueError, match="source"):
        build_multires(*icosphere, source="scanned")
    with pytest.raises(ValueError, match="vertex_color_fn"):
        build_multires(*icosphere, levels=0, vertex_color_fn=lambda p: p[:, :2])
