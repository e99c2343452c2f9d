import json

import numpy as np
import pytest

from physcan.bundle.calibration import calibrate_force
from physcan.facility.instruments.probe import acquire_probes
from physcan.plan.probes import plan_probes
from physcan.facility.objects.block import make_block, make_block_mesh


@pytest.fixture(scope="module")
def setup():
    obj, mesh = make_block(divisions=(8, 6, 4), material="soft-toy"), make_block_mesh()
    plan = plan_probes(mesh, seed=0, repeats=6, depth=2e-3, flow_density=2)
    return obj, mesh, plan


def test_plan_is_json_and_directions_span_3_space(setup):
    _, mesh, plan = setup
    json.dumps(plan)
    normals = mesh.vertex_normals(1)
    by_vertex = {}
    for p in plan["probes"]:
        if not p["holdout"]:
            by_vertex.setdefault(p["vertex"], []).append(p["direction"])
    assert all(len(d) == 6 for d in by_vertex.values())
    for j, d in by_vertex.items():
        d = np.array(d)
        assert np.linalg.svd(d, compute_uv=False).min() > 0.3          # spans 3-space
        assert np.all(d @ normals[j] < -0.5)                           # pushes inward
    assert set(by_vertex) == set(range(54)) - set(plan["fixed_vertices"])
    hold = [p for p in plan["probes"] if p["holdout"]]
    assert [p["id"] for p in hold] == plan["holdout"] and any(p["vertex"] >= 54 for p in hold)


def test_acquire_is_bit_identical_per_seed(setup):
    obj, mesh, plan = setup
    small = dict(plan, probes=plan["probes"][:12])
    a, _ = acquire_probes(obj, mesh, small, seed=3)
    b, _ = acquire_probes(obj, mesh, small, seed=3)
    c, _ = acquire_probes(obj, mesh, small, seed=4)
    assert all(np.array_equal(x.force_raw, y.force_raw) and np.array_equal(x.position, y.position)
               and np.array_equal(x.flows[0].displacement, y.flows[0].displacement)
               for x, y in zip(a.probes, b.probes))
    assert not np.array_equal(a.probes[0].force_raw, c.probes[0].force_raw)


def test_probe_series_ramp_hold_and_reach_the_depth(setup):
    obj, mesh, plan = setup
    small = dict(plan, probes=plan["probes"][:6], spoil_rate=0.0)
    rec, ins = acquire_probes(obj, mesh, small, seed=1)
    p = rec.probes[0]
    assert np.diff(p.force_t).mean() == pytest.approx(1e-3) and np.diff(p.position_t).mean() == pytest.approx(1e-2)
    F = calibrate_force(p.force_raw, {"instruments": ins})
    hold = p.force_t >= ins["probe"]["rest_s"] + ins["probe"]["ramp_s"]
    f = F[hold, :3].mean(0)
    d = np.array(small["probes"][0]["direction"])
    assert np.linalg.norm(np.cross(f / np.linalg.norm(f), d)) < 0.02     # force along the direction
    assert np.abs(F[p.force_t < 0.1, :3].mean(0)).max() < 0.01          # no force at rest
    tip = p.position[p.position_t >= 0.3].mean(0) - p.position[0]
    assert np.linalg.norm(tip) == pytest.approx(2e-3, rel=0.1)
    assert set(ins) == {"force_sensor", "probe", "range_flow"}


def test_spoiled_probes_are_logged_at_the_planned_rate(setup):
    obj, mesh, plan = setup
    log = {}
    acquire_probes(obj, mesh, dict(plan, spoil_rate=0.3), seed=2, truth_log=log)
    n = len(plan["probes"]) - len(plan["holdout"])
    assert 0.2 * n < len(log["spoiled"]) < 0.4 * n
    assert not set(log["spoiled"]) & set(plan["holdout"])


def test_plan_rejects_bad_arguments():
    mesh = make_block_mesh()
    with pytest.raises(ValueError, match="repeats"):
        plan_probes(mesh, repeats=3)
    with pytest.raises(ValueError, match="probe_level"):
        plan_probes(mesh, level=0, probe_level=1)
    with pytest.raises(ValueError, match="level"):
        plan_probes(mesh, level=4)
    with pytest.raises(ValueError, match="spoil_rate"):
        plan_probes(mesh, spoil_rate=1.5)
