"""Unrubbed vertices (interpolate), rub directions across a boundary, the probe's facing side."""
import numpy as np
import scipy.sparse as sp

from physcan.contact_texture.interpolate import profile_fill, region_aware_fill
from physcan.plan.rubs import plan_rubs_at
from physcan.facility.objects.block import make_block, make_block_mesh
from physcan.facility.truth.texture import true_surface_frame

UP, DOWN = np.array([0.0, 0.0, 1.0]), np.array([0.0, 0.0, -1.0])


def test_profile_fill_takes_the_nearest_stretch_on_the_same_side():
    # two sheets 4 mm apart (a thin wall): top μ 0.1 (normal up), bottom μ 0.5 (normal down)
    pts = np.array([[0.0, 0, 0.004], [0.01, 0, 0.004], [0.0, 0, 0.0]])
    mu = np.array([0.1, 0.3, 0.5])
    nrm = np.array([UP, UP, DOWN])
    X = np.array([[0.001, 0, 0.001], [0.009, 0, 0.004], [0.001, 0, 0.001], [0.5, 0, 0]])
    Xn = np.array([UP, UP, DOWN, UP])
    val, found, dist = profile_fill(pts, mu, nrm, X, Xn, radius=0.02)
    assert np.allclose(val[:3], [0.1, 0.3, 0.5])     # vertex 0 is nearer the bottom, but faces up
    assert found[:3].all() and not found[3] and np.isinf(dist[3])


def test_region_aware_fill_does_not_average_across_a_boundary():
    # a path graph 0 - 1 - 2 - 3 - 4, rubbed at 0 (μ 0.1) and 4 (μ 0.5)
    L = sp.diags([np.ones(4)], [1], shape=(5, 5)).tocsr()
    vals = np.array([[0.2, 0.9], [0.8, -0.5]])        # (σ, reflection) per rubbed vertex
    target = np.array([0.1, 0.1, 0.1, 0.5, 0.5])      # the μ the profile gave each vertex
    out = region_aware_fill(L, [0, 4], vals, [0.1, 0.5], target, k=2, tol=0.02)
    assert np.allclose(out[:3], vals[0]) and np.allclose(out[3:], vals[1])
    mixed = region_aware_fill(L, [0, 4], vals, [0.1, 0.5], np.full(5, 0.3), k=2, tol=0.02)
    assert np.all(np.abs(mixed[:, 1]) < 1) and np.all(mixed[:, 0] >= 0.2)   # convex when no match


def test_planned_rubs_follow_the_requested_direction():
    mesh = make_block_mesh()
    v = np.array([10, 11])
    want = np.array([[1.0, 1.0, 0.0], [0.0, 0.0, 0.0]])
    plan = plan_rubs_at(mesh, v, seed=0, directions=want)
    n = mesh.vertex_normals(-1)[v]
    d = np.asarray(plan["paths"])[:, -1] - np.asarray(plan["paths"])[:, 0]
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    t = want[0] - (want[0] @ n[0]) * n[0]
    assert np.isclose(abs(d[0] @ t / np.linalg.norm(t)), 1.0)
    assert np.allclose(d @ n.T * np.eye(2), 0, atol=1e-9)          # both in the tangent plane
    assert np.allclose(plan_rubs_at(mesh, v, seed=0)["paths"][1], plan["paths"][1])   # zero row: default


def test_true_frame_facing_picks_the_side_the_probe_comes_from():
    plate = make_block(size=(0.02, 0.02, 0.003), divisions=(2, 2, 1))
    top = plate.surface_vertices[:, 2].max()
    p = np.array([[0.001, 0.002, top - 0.001]])       # inside the plate, nearer the top face
    c0, n0 = true_surface_frame(plate, p)
    c1, n1 = true_surface_frame(plate, p, facing=DOWN)
    assert n0[0] @ UP > 0.99 and np.isclose(c0[0, 2], top)
    assert n1[0] @ DOWN > 0.99 and np.isclose(c1[0, 2], top - 0.003)
    c2, _ = true_surface_frame(plate, p, facing=UP)
    assert np.allclose(c2, c0)
