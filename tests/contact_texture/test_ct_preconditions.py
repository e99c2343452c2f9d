"""check_contact_texture: one test per bundle mistake, each fed exactly that mistake; the fit
acts on the same findings (errors raise, warnings land in the diagnostics)."""
import copy
import dataclasses

import numpy as np
import pytest

from ct_fixtures import surface_mesh, top_vertices
from physcan.bundle.records import ContactTextureRecords, ScanBundle
from physcan.contact_texture.fit import fit_contact_texture
from physcan.contact_texture.preconditions import check_contact_texture
from physcan.contact_texture.strokes import polyline_project, split_rub
from physcan.errors import BundleError
from physcan.facility.instruments.rubber import acquire_rubs

try:                               # the planner is moving out of the facility
    from physcan.plan.rubs import plan_rubs_at
except ImportError:
    from physcan.plan.rubs import plan_rubs_at


@pytest.fixture(scope="module")
def good(block):
    mesh = surface_mesh(block)
    top = top_vertices(block)[::6][:4]
    plan = plan_rubs_at(mesh, top, seed=0)
    recs, inst = acquire_rubs(block, mesh, plan, seed=1)
    inst = copy.deepcopy(inst)
    assert inst["probe_position"]["noise_std_m"] > 0       # the facility writes the documented key
    man = {"instruments": inst, "plan": {"contact_texture": {"holdout": []}}, "object": {"name": "block"}}
    return mesh, ScanBundle(manifest=man, geometry=None, contact_texture=recs)


def with_rubs(bundle, edit, which=(0,)):
    rubs = tuple(edit(r) if i in which else r for i, r in enumerate(bundle.contact_texture.rubs))
    return dataclasses.replace(bundle, contact_texture=ContactTextureRecords(rubs=rubs))


def with_manifest(bundle, edit):
    man = copy.deepcopy(bundle.manifest)
    edit(man)
    return dataclasses.replace(bundle, manifest=man)


def codes(bundle, mesh, level=None):
    return [f.code for f in check_contact_texture(bundle, mesh) if level in (None, f.level)]


def test_a_facility_bundle_has_no_finding(good):
    mesh, bundle = good
    assert check_contact_texture(bundle, mesh) == []


def test_reaction_force_on_the_probe_is_an_error_and_fit_refuses_it(good):
    mesh, bundle = good
    bias = np.asarray(bundle.manifest["instruments"]["force_sensor"]["bias"])
    flipped = with_rubs(bundle, lambda r: dataclasses.replace(r, force_raw=2 * bias - r.force_raw))
    assert codes(flipped, mesh, "error") == ["contact_texture.force_sign"]
    with pytest.raises(BundleError, match="not the reaction on the probe"):
        fit_contact_texture(flipped, mesh)


def test_forces_in_millinewtons_are_an_error(good):
    mesh, bundle = good
    bias = np.asarray(bundle.manifest["instruments"]["force_sensor"]["bias"])
    mn = with_rubs(bundle, lambda r: dataclasses.replace(r, force_raw=(r.force_raw - bias) * 1000 + bias))
    assert codes(mn, mesh, "error") == ["contact_texture.force_magnitude"]


def test_positions_in_millimetres_are_an_error(good):
    mesh, bundle = good
    mm = with_rubs(bundle, lambda r: dataclasses.replace(r, position=r.position * 1000))
    assert "contact_texture.off_path" in codes(mm, mesh, "error")


def test_tip_a_few_mm_off_a_coarse_plan_is_not_a_unit_error(good):
    """Regression: a plan drawn on a 60-vertex base mesh lay 5.6 mm off the surface the tip
    followed (the demo tiger); that is registration, not millimetres for metres."""
    mesh, bundle = good
    off = with_rubs(bundle, lambda r: dataclasses.replace(r, position=r.position + np.array([0.0, 0.0, 0.006])))
    assert "contact_texture.off_path" not in codes(off, mesh, "error")


def test_path_far_from_its_vertex_is_a_warning(good, block):
    mesh, bundle = good
    top = top_vertices(block)
    v0 = mesh.vertices[bundle.contact_texture.rubs[0].vertex]
    far = int(top[np.argmax(np.linalg.norm(mesh.vertices[top] - v0, axis=1))])
    moved = with_rubs(bundle, lambda r: dataclasses.replace(r, vertex=far))
    assert codes(moved, mesh) == ["contact_texture.path_far_from_vertex"]


def test_fewer_than_one_sample_per_bin_per_stroke_is_an_error(good):
    mesh, bundle = good
    keep = lambda r: np.arange(len(r.t))[::15]          # 10 µm per sample → 150 µm
    sparse = with_rubs(bundle, lambda r: dataclasses.replace(
        r, t=r.t[keep(r)], position=r.position[keep(r)], force_raw=r.force_raw[keep(r)],
        stroke=r.stroke[keep(r)]))
    assert set(codes(sparse, mesh, "error")) == {"contact_texture.sparse_bins"}


def test_time_in_milliseconds_is_a_warning(good):
    mesh, bundle = good
    ms = with_rubs(bundle, lambda r: dataclasses.replace(r, t=r.t * 1000))
    assert codes(ms, mesh) == ["contact_texture.speed_mismatch", "contact_texture.rate_mismatch"]


def test_missing_reverse_stroke_warns_and_with_no_rub_left_is_an_error(good):
    mesh, bundle = good
    one_way = lambda r: dataclasses.replace(r, stroke=np.ones_like(r.stroke))
    assert codes(with_rubs(bundle, one_way), mesh) == ["contact_texture.missing_stroke"]
    every = with_rubs(bundle, one_way, which=range(4))
    assert codes(every, mesh, "error") == ["contact_texture.no_usable_rub"]


def test_missing_force_noise_is_a_warning_the_fit_records(good):
    mesh, bundle = good
    quiet = with_manifest(bundle, lambda m: m["instruments"]["force_sensor"].pop("noise_std"))
    assert codes(quiet, mesh) == ["contact_texture.no_force_noise"]
    model = fit_contact_texture(quiet, mesh)
    assert [w["code"] for w in model.diagnostics["warnings"]] == ["contact_texture.no_force_noise"]


def test_documented_position_noise_is_read_and_the_old_key_warns(good):
    mesh, bundle = good
    rub = bundle.contact_texture.rubs[0]
    assert split_rub(rub, bundle.manifest, 1e-4).s_std > 0
    old = with_manifest(bundle, lambda m: m["instruments"].__setitem__(
        "rubber", {"position_noise_m": m["instruments"].pop("probe_position")["noise_std_m"]}))
    assert codes(old, mesh) == ["contact_texture.deprecated_key"]
    assert split_rub(rub, old.manifest, 1e-4).s_std == split_rub(rub, bundle.manifest, 1e-4).s_std
    none = with_manifest(old, lambda m: m["instruments"].pop("rubber"))
    assert codes(none, mesh) == ["contact_texture.no_position_noise"]
    assert split_rub(rub, none.manifest, 1e-4).s_std == 0


def test_holdout_of_unknown_ids_warns_and_of_every_rub_is_an_error(good):
    mesh, bundle = good
    ids = [int(r.rub_id) for r in bundle.contact_texture.rubs]
    stray = with_manifest(bundle, lambda m: m["plan"]["contact_texture"].__setitem__("holdout", [999]))
    assert codes(stray, mesh) == ["contact_texture.unknown_holdout"]
    every = with_manifest(bundle, lambda m: m["plan"]["contact_texture"].__setitem__("holdout", ids))
    assert codes(every, mesh) == ["contact_texture.all_held_out"]
    with pytest.raises(BundleError, match="holdout"):
        fit_contact_texture(every, mesh)


def test_messages_hold_plain_numbers(good):
    mesh, bundle = good
    ms = with_rubs(bundle, lambda r: dataclasses.replace(r, t=r.t * 1000, position=r.position * 1000))
    found = check_contact_texture(ms, mesh)
    assert found and all("np." not in f.message() for f in found)


def test_a_curved_path_is_followed_not_reduced_to_its_chord():
    theta = np.linspace(0, np.pi / 2, 50)
    r = 0.01
    arc = np.column_stack([r * np.cos(theta), r * np.sin(theta), np.zeros_like(theta)])
    s, dist = polyline_project(arc, arc[[0, 25, 49]] * 1.001)
    assert s == pytest.approx(r * theta[[0, 25, 49]], abs=2e-6)   # the chord would give 0.0071 at the end
    assert np.all(dist < 2e-5)
    s_out, _ = polyline_project(arc[[0, -1]], np.array([[0.02, -0.01, 0.0]]))
    assert s_out[0] < 0  # before the start, the first segment is extended
