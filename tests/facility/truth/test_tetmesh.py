import numpy as np
import pytest
import trimesh

from physcan.facility.truth.tetmesh import (boundary_faces, points_inside, tet_volumes,
                                            tetrahedralize, tetrahedralize_with_quality)


def test_sphere_is_filled_and_conforms():
    s = trimesh.creation.icosphere(3, radius=0.05)
    nodes, tets, sn, q = tetrahedralize_with_quality(s.vertices, s.faces)
    np.testing.assert_array_equal(nodes[sn], s.vertices)
    assert tet_volumes(nodes, tets).min() > 0
    assert q.volume_ratio == pytest.approx(1.0, abs=0.02)
    assert q.boundary_match == 1.0 and q.extra_boundary == 0.0
    assert len(boundary_faces(tets)) == len(s.faces)


def test_thin_walled_pot_conforms():
    from physcan.facility.objects.pot_shape import pot_profile
    from physcan.facility.objects.revolve import revolve_profile
    r, z = pot_profile(0.006)
    v, f = revolve_profile(r, z, 0.006)
    _, _, _, q = tetrahedralize_with_quality(v, f)
    assert q.volume_ratio == pytest.approx(1.0, abs=0.02) and q.boundary_match >= 0.95


def test_points_inside_matches_sphere():
    s = trimesh.creation.icosphere(4, radius=1.0)
    p = np.random.default_rng(1).uniform(-1.2, 1.2, (4000, 3))
    r = np.linalg.norm(p, axis=1)
    keep = np.abs(r - 1) > 0.01
    np.testing.assert_array_equal(points_inside(s.vertices, s.faces, p[keep]), r[keep] < 1)


def test_rejects_inside_out_surface():
    s = trimesh.creation.icosphere(1)
    with pytest.raises(ValueError, match="flip"):
        tetrahedralize(s.vertices, s.faces[:, ::-1])
    with pytest.raises(ValueError, match="max_edge"):
        tetrahedralize(s.vertices, s.faces, max_edge=-1.0)
