"""The support plane measured from samples: recovered when tilted and offset, ignored when absent."""
import numpy as np
import pytest

from physcan.geometry.support import DECLARED, estimate_support_plane, leveling_transform

TILT_DEG, OFFSET_M, NOISE_M = 2.0, 0.003, 0.0015
TILT_TOL_DEG, OFFSET_TOL_M = 0.05, 2e-4


def _points(rng, with_support=True):
    a = np.radians(TILT_DEG)
    n = np.array([np.sin(a), 0.0, np.cos(a)])
    xy = rng.uniform(-0.2, 0.2, (30000, 2))
    u, w = np.array([np.cos(a), 0, -np.sin(a)]), np.array([0.0, 1.0, 0.0])
    plane = OFFSET_M * n + xy[:, :1] * u + xy[:, 1:] * w + NOISE_M * rng.standard_normal((30000, 1)) * n
    d = rng.standard_normal((20000, 3))  # the object: a sphere's surface, its bottom 1 cm up
    blob = [0, 0, 0.06] + 0.05 * d / np.linalg.norm(d, axis=1, keepdims=True) + NOISE_M * rng.standard_normal((20000, 3))
    return (np.vstack([plane, blob]) if with_support else blob), n


def test_tilted_offset_plane_is_recovered_and_levelled():
    rng = np.random.default_rng(3)
    pts, n = _points(rng)
    plane = estimate_support_plane(pts)
    assert plane.measured
    assert np.degrees(np.arccos(np.clip(np.dot(plane.normal, n), -1, 1))) < TILT_TOL_DEG
    assert plane.offset_m == pytest.approx(OFFSET_M, abs=OFFSET_TOL_M)
    assert plane.rms_m == pytest.approx(NOISE_M, rel=0.2)
    T = leveling_transform(plane)
    assert np.allclose(T[:3, :3].T @ T[:3, :3], np.eye(3)) and np.linalg.det(T[:3, :3]) > 0
    on = OFFSET_M * n + np.array([[0.1, 0.05, 0.0], [-0.1, 0.1, 0.0]]) @ np.eye(3)  # not on the plane yet
    on = on - np.outer(on @ n - OFFSET_M, n)                                       # projected onto it
    assert np.allclose((on @ T[:3, :3].T + T[:3, 3])[:, 2], 0.0, atol=OFFSET_TOL_M)


def test_without_a_support_in_view_the_declared_plane_is_used():
    rng = np.random.default_rng(4)
    pts, _ = _points(rng, with_support=False)
    assert estimate_support_plane(pts) == DECLARED
    assert np.allclose(leveling_transform(DECLARED), np.eye(4))
