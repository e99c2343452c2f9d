import numpy as np
import pytest
import trimesh

from physcan.geometry.simplify import is_closed_manifold, simplify_surface

COUNT_RTOL = 0.05  # vertex count within 5 % of the target


@pytest.mark.parametrize("name", ["icosphere", "torus", "bumpy"])
def test_closed_manifold_near_target_same_genus(name, request):
    v, f = request.getfixturevalue(name)
    sv, sf = simplify_surface(v, f, target_vertices=150)
    assert is_closed_manifold(sv, sf)
    assert abs(len(sv) - 150) <= COUNT_RTOL * 150
    m, m0 = trimesh.Trimesh(sv, sf, process=False), trimesh.Trimesh(v, f, process=False)
    assert m.euler_number == m0.euler_number
    assert m.volume > 0  # outward orientation


def test_messy_scan_gives_closed_manifold(messy):
    v, f = messy
    sv, sf = simplify_surface(v, f, target_vertices=120)
    assert is_closed_manifold(sv, sf)
    assert np.linalg.norm(sv, axis=1).max() < 0.13  # stray polygons near 0.16·(1,1,1)·√3 dropped


def test_small_input_is_returned_cleaned():
    s = trimesh.creation.icosphere(1)
    sv, sf = simplify_surface(s.vertices, s.faces, target_vertices=150)
    assert len(sv) == len(s.vertices) and is_closed_manifold(sv, sf)


def test_open_surface_is_rejected_clearly():
    s = trimesh.creation.icosphere(3)
    keep = s.triangles_center[:, 2] > 0  # a hemisphere: one large hole
    with pytest.raises(ValueError, match="not a closed manifold"):
        simplify_surface(s.vertices, s.faces[keep])


def test_rejects_bad_arguments(icosphere):
    v, f = icosphere
    with pytest.raises(ValueError, match="target_vertices"):
        simplify_surface(v, f, target_vertices=4)
    with pytest.raises(ValueError, match="faces index"):
        simplify_surface(v[:20], f)


@pytest.mark.parametrize("failure", ["pinched", "stalled"])
def test_where_fast_simplification_fails_qslim_keeps_the_manifold_and_genus(torus, monkeypatch, failure):
    # fast-simplification checks no link condition: on a thin part (CGAL's `man` statue) every
    # result was pinched; on CGAL's armadillo its only valid result stalled at 478 vertices
    # for 150. Make every one of its results fail so and the link-condition-keeping QSlim
    # must still give the torus at its genus, near the target count and near its shape.
    import fast_simplification
    from physcan.geometry.measure import surface_distance
    real = fast_simplification.simplify

    def broken(points, triangles, target_count, **kwargs):
        if failure == "stalled":
            return real(points, triangles, target_count=4 * target_count, **kwargs)
        sv, sf = real(points, triangles, target_count=target_count, **kwargs)
        return sv, np.vstack([sf, sf[:1, ::-1]])
    monkeypatch.setattr(fast_simplification, "simplify", broken)
    v, f = torus
    sv, sf = simplify_surface(v, f, target_vertices=150)
    assert is_closed_manifold(sv, sf)
    assert trimesh.Trimesh(sv, sf, process=False).euler_number == 0         # genus 1 kept
    assert abs(len(sv) - 150) <= COUNT_RTOL * 150
    diag = np.linalg.norm(np.ptp(v, axis=0))
    assert surface_distance(sv, sf, v, f, samples=2000)["hausdorff_m"] < 0.03 * diag


def test_keeping_topology_decimation_keeps_thin_limbs_attached():
    import manifold3d
    from physcan.geometry.simplify import decimate_keeping_topology
    body = manifold3d.Manifold.sphere(0.05, 48)
    for a in (0, 60, 120):            # three thin arms through the body: still genus 0
        body = body + manifold3d.Manifold.cylinder(0.12, 0.003, 0.003, 12).rotate((0, 90, a))
    mesh = body.to_mesh()
    v = np.asarray(mesh.vert_properties)[:, :3].astype(np.float64)
    f = np.asarray(mesh.tri_verts).astype(np.int64)
    for target in (40, 120):
        sv, sf = decimate_keeping_topology(v, f, 2 * target - 4)
        assert is_closed_manifold(sv, sf)
        assert trimesh.Trimesh(sv, sf, process=False).euler_number == 2
        assert np.ptp(sv, axis=0).max() > 0.9 * np.ptp(v, axis=0).max()      # arms not eaten
