"""One test per silent failure of issue 11: each exact mistake becomes a finding."""
import dataclasses

import numpy as np
import pytest

from deformation_helpers import make_bundle
from physcan.bundle.records import DeformationRecords, FlowView
from physcan.deformation.preconditions import check_deformation
from physcan.errors import BundleError


def _with(scan, probes=None, fixed=None, level=None):
    plan, rec, ins, _ = scan
    rec = DeformationRecords(rec.level if level is None else level, rec.probe_level,
                             rec.fixed_vertices if fixed is None else fixed,
                             rec.probes if probes is None else probes)
    return make_bundle(plan, rec, ins)


def _codes(bundle, mesh):
    return {f.code: f.level for f in check_deformation(bundle, mesh)}


def _edit(scan, k, **changes):
    probes = list(scan[1].probes)
    probes[k] = dataclasses.replace(probes[k], **changes)
    return tuple(probes)


def test_clean_scan_has_no_errors(scan, mesh):
    assert "error" not in _codes(scan[3], mesh).values()


def test_probe_on_fixed_vertex(scan, mesh):
    b = _with(scan, _edit(scan, 0, vertex=int(scan[1].fixed_vertices[0])))
    assert _codes(b, mesh)["deformation.probe_on_fixed_vertex"] == "error"


def test_flow_in_millimetres(scan, mesh):
    p = scan[1].probes[5]
    flows = tuple(FlowView(f.view, f.start, f.displacement * 1000) for f in p.flows)
    assert _codes(_with(scan, _edit(scan, 5, flows=flows)), mesh)["deformation.flow_units"] == "error"


def _scaled_flows(probes, factor):
    return tuple(dataclasses.replace(p, flows=tuple(FlowView(f.view, f.start, f.displacement * factor)
                                                     for f in p.flows)) for p in probes)


def test_flow_in_centimetres_is_caught_beside_the_tip(scan, mesh):
    """×100: the median flow stays below the object's size, so only the near-tip rule sees it."""
    probes = _scaled_flows(scan[1].probes[:1], 100.0) + scan[1].probes[1:4]
    found = [f.field for f in check_deformation(_with(scan, probes), mesh) if f.code == "deformation.flow_units"]
    assert len(found) == 1 and f"probe_id {int(probes[0].probe_id)}" in found[0]


@pytest.fixture(scope="module")
def steel_scan():
    """A 4 mm steel block: its tip moves ~2e-5 m, its flow is the camera's 2e-4 m noise."""
    from physcan.facility.instruments.probe import acquire_probes
    from physcan.facility.objects.block import make_block, make_block_mesh
    from physcan.plan.probes import plan_probes
    size = (0.004, 0.004, 0.004)
    obj, mesh = make_block(size=size, divisions=(2, 2, 2), material="steel"), make_block_mesh((2, 2, 2), size)
    plan = plan_probes(mesh, seed=0, repeats=4, flow_density=8)
    rec, ins = acquire_probes(obj, mesh, plan, seed=1)
    return (plan, rec, ins, make_bundle(plan, rec, ins)), mesh


def test_small_stiff_block_in_metres_is_not_called_millimetres(steel_scan):
    scan, mesh = steel_scan
    assert "deformation.flow_units" not in _codes(scan[3], mesh)


def test_small_stiff_block_in_millimetres_is_caught(steel_scan):
    scan, mesh = steel_scan
    found = [f for f in check_deformation(_with(scan, _scaled_flows(scan[1].probes, 1000.0)), mesh)
             if f.code == "deformation.flow_units"]
    assert len(found) == len(scan[1].probes) and all(f.level == "error" for f in found)


def test_start_points_five_cm_off_the_surface(scan, mesh):
    p = scan[1].probes[0]
    flows = tuple(FlowView(f.view, f.start + np.float32(0.05), f.displacement) for f in p.flows)
    codes = _codes(_with(scan, _edit(scan, 0, flows=flows)), mesh)
    assert codes["deformation.flow_start_off_surface"] == "error"


def test_sparse_flow_leaves_vertices_unobserved(scan, mesh):
    thin = tuple(dataclasses.replace(p, flows=tuple(FlowView(f.view, f.start[::40], f.displacement[::40])
                                                     for f in p.flows)) for p in scan[1].probes)
    assert _codes(_with(scan, thin), mesh)["deformation.flow_density"] == "warning"


def _hold_only(p):
    keep = p.force_t >= 0.35                                  # the logger started at the hold
    return dataclasses.replace(p, force_t=p.force_t[keep] - p.force_t[keep][0], force_raw=p.force_raw[keep])


def test_one_hold_only_force_log_leaves_that_probe_out(scan, mesh):
    b = _with(scan, _edit(scan, 2, force_t=_hold_only(scan[1].probes[2]).force_t,
                          force_raw=_hold_only(scan[1].probes[2]).force_raw))
    codes = _codes(b, mesh)
    assert codes["deformation.probe_log_windows"] == "warning"
    assert "deformation.probe_logs_unusable" not in codes
    from physcan.deformation.fit import fit_deformation
    g = fit_deformation(b, mesh)                 # the fit goes on without it and says so
    hold = set(int(h) for h in scan[0]["holdout"])
    assert int(scan[1].probes[2].probe_id) not in hold
    assert g.diagnostics["probes_used"] == len(scan[1].probes) - len(hold) - 1
    assert any("left out of the fit" in w for w in g.diagnostics["warnings"])


def test_every_force_log_hold_only_is_an_error(scan, mesh):
    b = _with(scan, tuple(_hold_only(p) for p in scan[1].probes))
    assert _codes(b, mesh)["deformation.probe_logs_unusable"] == "error"


def test_support_vertices_of_the_model_level_not_listed(scan, mesh):
    fixed = scan[1].fixed_vertices
    coarse = fixed[fixed < mesh.level_vertex_counts[0]]       # only the probe level's listed
    probes = tuple(p for p in scan[1].probes if p.vertex not in set(fixed.tolist()))
    assert _codes(_with(scan, probes, fixed=coarse), mesh)["deformation.fixed_vertices_levels"] == "warning"


def test_too_few_probes_at_a_vertex(scan, mesh):
    j = scan[1].probes[0].vertex
    probes = tuple(p for p in scan[1].probes if p.vertex != j) + scan[1].probes[:2]
    assert _codes(_with(scan, probes), mesh)["deformation.too_few_probes"] == "error"


def test_level_out_of_range(scan, mesh):
    assert _codes(_with(scan, level=5), mesh)["deformation.level_range"] == "error"


def test_fit_raises_the_first_error(scan, mesh):
    from physcan.deformation.fit import fit_deformation
    b = _with(scan, _edit(scan, 0, vertex=int(scan[1].fixed_vertices[0])))
    with pytest.raises(BundleError, match="fixed"):
        fit_deformation(b, mesh)
