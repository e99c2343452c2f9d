"""The rubbing probe: plan format, determinism, and the force model f = f_n (n − μ_e u_m)."""
import json

import numpy as np
import pytest

from physcan.bundle.calibration import calibrate_force
from physcan.facility.instruments.rubber import acquire_rubs
from physcan.plan.rubs import plan_rubs, plan_rubs_at
from physcan.facility.objects.block import make_block
from physcan.geometry.model import MultiresMesh


@pytest.fixture(scope="module")
def setup():
    obj = make_block(divisions=(8, 5, 4))
    mesh = MultiresMesh(vertices=obj.surface_vertices.astype(np.float32),
                        level_faces=(obj.surface_faces.astype(np.uint32),), source="simplified-truth")
    return obj, mesh


def test_plan_is_json_with_holdout(setup):
    _, mesh = setup
    plan = plan_rubs(mesh, seed=1, holdout_fraction=0.2)
    json.dumps(plan)
    assert len(plan["vertices"]) == len(mesh.vertices)
    assert len(plan["holdout"]) == round(0.2 * len(mesh.vertices))
    p = np.asarray(plan["paths"])
    np.testing.assert_allclose(np.linalg.norm(p[:, -1] - p[:, 0], axis=1), 0.01, rtol=1e-9)


def test_same_seed_bit_identical(setup):
    obj, mesh = setup
    top = np.flatnonzero(obj.surface_vertices[:, 2] > 0.039)[:3]
    plan = plan_rubs_at(mesh, top, seed=0)
    a, inst = acquire_rubs(obj, mesh, plan, seed=5)
    b, _ = acquire_rubs(obj, mesh, plan, seed=5)
    c, _ = acquire_rubs(obj, mesh, plan, seed=6)
    assert all(np.array_equal(x.force_raw, y.force_raw) for x, y in zip(a.rubs, b.rubs))
    assert not np.array_equal(a.rubs[0].force_raw, c.rubs[0].force_raw)
    assert "force_sensor" in inst


def test_force_follows_coulomb_model_on_flat_top(setup):
    obj, mesh = setup
    v = int(np.flatnonzero((obj.surface_vertices[:, 2] > 0.039) & (np.abs(obj.surface_vertices[:, 0]) < 0.011)
                           & (np.abs(obj.surface_vertices[:, 1]) < 0.011))[0])
    plan = plan_rubs_at(mesh, [v, v], seed=3, normal_force=0.8)
    recs, inst = acquire_rubs(obj, mesh, plan, seed=1)
    r = recs.rubs[0]
    f = -calibrate_force(r.force_raw, {"instruments": inst})[:, :3]  # reaction on the probe (bundle records the force on the object)
    assert abs(np.median(f[:, 2]) - 0.8) < 0.03          # normal force held near nominal
    d = r.path[-1] - r.path[0]
    d /= np.linalg.norm(d)
    fwd = r.stroke == 1
    assert np.median(f[fwd] @ d) < 0 < np.median(f[~fwd] @ d)   # friction opposes motion
    assert abs(-np.median(f[fwd] @ d) / 0.8 - obj.maps.mu(r.path[:1])[0]) < 0.05
    assert np.all(np.diff(r.t) > 0) and r.position.shape == (len(r.t), 3)


def test_bad_plan_arguments(setup):
    _, mesh = setup
    with pytest.raises(ValueError, match="speed"):
        plan_rubs_at(mesh, [0], speed=0.0)
    with pytest.raises(ValueError, match="outside"):
        plan_rubs_at(mesh, [10 ** 6])
    with pytest.raises(ValueError, match="holdout_fraction"):
        plan_rubs(mesh, holdout_fraction=1.5)


def test_true_roughness_follows_the_surface_under_each_cell():
    """A path across a region boundary: each side gets its own region's σ (time-varying AR)."""
    import dataclasses

    from physcan.facility.objects.virtual_object import SurfaceMaps
    from physcan.facility.truth.texture import true_mu_e

    def region(p):
        return (np.asarray(p, float).reshape(-1, 3)[:, 0] >= 0).astype(np.int64)

    maps = SurfaceMaps(mu=lambda p: np.where(region(p) == 1, 0.5, 0.1),
                       roughness=lambda p: np.where(region(p)[:, None] == 1, [[0.0, 0.0, 0.02, 0.0]],
                                                    [[0.0, 0.0, 0.0005, 0.0]]),
                       albedo=lambda p: np.ones((len(region(p)), 3)), region=region,
                       region_names=("a", "b"))
    obj = dataclasses.replace(make_block(divisions=(8, 5, 4)), maps=maps)
    x = np.linspace(-0.01, 0.01, 4001)
    pts = np.column_stack([x, np.zeros_like(x), np.zeros_like(x)])
    mu = true_mu_e(obj, pts, x + 0.01, seed=3)
    left, right = mu[x < -0.001] - 0.1, mu[x > 0.001] - 0.5
    assert np.std(left) < 0.002 and 0.01 < np.std(right) < 0.03


def test_a_rub_whose_surface_faces_away_from_the_pressing_axis_is_not_delivered(setup):
    """The commanded axis is the planned mesh normal; on a mesh whose normals point the wrong
    way (as on a thin horn of a scanned mesh, where the reconstructed normal misses the surface
    the tip finds) the probe cannot hold the force along it: no record, the reason reported."""
    obj, mesh = setup
    flipped = MultiresMesh(vertices=mesh.vertices, level_faces=(mesh.level_faces[0][:, ::-1].copy(),),
                           source="simplified-truth")
    top = np.flatnonzero(obj.surface_vertices[:, 2] > 0.039)[:3]
    good, inst_good = acquire_rubs(obj, mesh, plan_rubs_at(mesh, top, seed=0), seed=5)
    assert len(good.rubs) == 3 and "not_delivered" not in inst_good["rubber"]
    lost, inst = acquire_rubs(obj, flipped, plan_rubs_at(flipped, top, seed=0), seed=5)
    assert lost.rubs == ()
    nd = inst["rubber"]["not_delivered"]
    assert [d["vertex"] for d in nd] == [int(v) for v in top]
    assert all("contact lost" in d["reason"] for d in nd)
    json.dumps(inst)
