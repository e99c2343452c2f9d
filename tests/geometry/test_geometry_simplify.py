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
