import time

import numpy as np
import pytest
import trimesh

from physcan.geometry.pierce import pierce_surface

RADIUS_RTOL = 1e-6  # pierced points on a sphere's vertices/facets: exact up to rounding
BRUTE_ATOL = 1e-12  # m, agreement with a brute-force ray/triangle test (unit-size meshes)
SPEED_S = 3.0  # 8k lines on a 20k-triangle surface


def _unit(x):
    return x / np.linalg.norm(x, axis=1, keepdims=True)


def _brute_force(o, u, v, f, reach):
    """Nearest signed hit along each line by intersecting every triangle's plane."""
    tri = v[f]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    out = np.full(len(o), np.nan)
    for i in range(len(o)):
        den = n @ u[i]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = np.einsum("ij,ij->i", n, tri[:, 0] - o[i]) / den
        p = o[i] + t[:, None] * u[i]
        # inside test by same-side signs of the three edge cross products
        s = [np.einsum("ij,ij->i", np.cross(tri[:, (k + 1) % 3] - tri[:, k], p - tri[:, k]), n) for k in range(3)]
        inside = (s[0] >= -1e-14) & (s[1] >= -1e-14) & (s[2] >= -1e-14) & (np.abs(t) <= reach)
        if inside.any():
            out[i] = t[inside][np.argmin(np.abs(t[inside]))]
    return out


def test_rays_through_sphere_vertices_land_on_the_sphere():
    s = trimesh.creation.icosphere(3)
    u = _unit(s.vertices)
    for r0 in (0.9, 1.1):
        p, hit = pierce_surface(r0 * u, u, s.vertices, s.faces, max_distance=0.5)
        assert hit.all()
        assert np.max(np.abs(np.linalg.norm(p, axis=1) - 1.0)) < RADIUS_RTOL


def test_matches_brute_force_intersection():
    s = trimesh.creation.icosphere(2)
    rng = np.random.default_rng(0)
    u = _unit(rng.normal(size=(200, 3)))
    o = u * rng.uniform(0.8, 1.2, size=(200, 1))
    d = _unit(u + 0.3 * rng.normal(size=(200, 3)))  # oblique lines
    p, hit = pierce_surface(o, d, s.vertices, s.faces, max_distance=0.6)
    t = _brute_force(o, d, s.vertices, s.faces, 0.6)
    assert np.array_equal(hit, np.isfinite(t))
    assert np.max(np.abs(p[hit] - (o[hit] + t[hit, None] * d[hit]))) < BRUTE_ATOL


def test_nearest_of_two_sheets_either_side():
    s = trimesh.creation.icosphere(3)
    v = np.vstack([s.vertices, 1.2 * s.vertices])
    f = np.vstack([s.faces, s.faces + len(s.vertices)])
    u = _unit(np.random.default_rng(1).normal(size=(100, 3)))
    p_in, _ = pierce_surface(1.05 * u, u, v, f, max_distance=1.0)  # 0.05 to inner, 0.15 to outer
    p_out, _ = pierce_surface(1.15 * u, -u, v, f, max_distance=1.0)  # direction sign is irrelevant
    r_in, r_out = np.linalg.norm(p_in, axis=1), np.linalg.norm(p_out, axis=1)
    assert np.all(r_in < 1.0 + 1e-9) and np.all(r_out > 1.19)


def test_miss_and_zero_direction_fall_back_to_closest_point():
    s = trimesh.creation.icosphere(3)
    o = np.array([[0.0, 0.0, 1.3], [0.0, 0.0, 1.3], [0.0, 0.0, 1.3]])
    d = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]])  # tangent, too short, zero
    p, hit = pierce_surface(o, d, s.vertices, s.faces, max_distance=0.2)
    assert not hit.any()
    closest, _, _ = trimesh.proximity.closest_point(s, o)
    assert np.allclose(p, closest, atol=1e-12)


def test_fast_for_8k_lines():
    s = trimesh.creation.icosphere(5)
    u = _unit(np.random.default_rng(2).normal(size=(8000, 3)))
    t0 = time.perf_counter()
    _, hit = pierce_surface(0.97 * u, u, s.vertices, s.faces, max_distance=0.1)
    assert time.perf_counter() - t0 < SPEED_S
    assert hit.all()


def test_rejects_bad_input():
    s = trimesh.creation.icosphere(1)
    o = np.zeros((2, 3))
    with pytest.raises(ValueError, match="directions must match"):
        pierce_surface(o, np.ones((3, 3)), s.vertices, s.faces)
    with pytest.raises(ValueError, match="max_distance must be > 0"):
        pierce_surface(o, np.ones((2, 3)), s.vertices, s.faces, max_distance=0.0)
    with pytest.raises(ValueError, match="ref_faces index"):
        pierce_surface(o, np.ones((2, 3)), s.vertices[:5], s.faces)
    with pytest.raises(ValueError, match="points must have shape"):
        pierce_surface(np.zeros(3), np.ones(3), s.vertices, s.faces)
