import numpy as np
import pytest
import trimesh

from physcan.facility.objects.materials import Material, get_material
from physcan.facility.objects.registry import get_object
from physcan.facility.objects.user_mesh import load_user_object


@pytest.mark.parametrize("suffix", [".ply", ".stl", ".obj", ".off", ".glb"])
def test_user_mesh_round_trip(tmp_path, suffix):
    s = trimesh.creation.icosphere(2, radius=0.03)
    s.apply_translation((0.01, 0.0, 0.05))
    path = tmp_path / f"ball{suffix}"
    s.export(path)
    o = load_user_object(path, material="steel", truth_vertices=800)   # 162 vertices: kept
    assert o.material == "steel" and o.surface_vertices[:, 2].min() == 0.0
    assert len(o.surface_vertices) == len(s.vertices)
    vol = trimesh.Trimesh(o.surface_vertices, o.surface_faces, process=False).volume
    assert vol == pytest.approx(s.volume, rel=1e-6)
    assert o.young.min() == 200e9 and o.fixed_nodes.sum() >= 1
    assert np.all(o.maps.mu(o.surface_vertices) == 0.5)
    assert o.preparation["repair"]["method"] == "none" and o.preparation["metres_per_unit"] == 1.0


def test_user_mesh_accepts_explicit_parameters(tmp_path):
    path = tmp_path / "b.ply"
    trimesh.creation.icosphere(1, radius=0.02).export(path)
    o = load_user_object(path, material={"young": 1e6, "poisson": 0.3, "density": 900.0},
                         truth_vertices=200)
    assert o.material == "custom" and o.young[0] == 1e6
    o = load_user_object(path, material="steel", young=1e9, truth_vertices=200)
    assert o.young[0] == 1e9 and o.density[0] == get_material("steel").density


def _holey_sphere(path):
    """A 3 cm icosphere with one face removed (a 3-edge hole), written to ``path``."""
    s = trimesh.creation.icosphere(2, radius=0.03)
    s.update_faces(np.arange(len(s.faces)) != 0)
    s.export(path)
    return s


def test_holey_mesh_is_repaired_and_recorded(tmp_path):
    path = tmp_path / "holey.stl"
    s = _holey_sphere(path)
    o = load_user_object(path, truth_vertices=600)
    rep = o.preparation["repair"]
    assert rep["holes_filled"] == 1 and rep["method"] == "patched"
    assert "holes filled" in o.preparation["repair_summary"]
    assert len(o.surface_faces) == len(s.faces) + 3        # a 3-edge hole: a 3-face fan


def test_watertight_mesh_with_sliver_faces_is_not_opened(tmp_path):
    # a zero-area sliver (a vertex on the middle of an edge) in a closed mesh: dropping
    # "degenerate" faces by area would open it
    s = trimesh.creation.box((0.05, 0.05, 0.05))
    v, f = np.array(s.vertices), np.array(s.faces)
    a, b, c = f[0]
    m = len(v)
    v = np.vstack([v, (v[a] + v[b]) / 2])
    other = [i for i in range(1, len(f)) if {a, b} <= set(f[i])][0]
    o_c = [x for x in f[other] if x not in (a, b)][0]
    f = np.vstack([np.delete(f, [0, other], axis=0), [[a, m, c], [m, b, c]],
                   [[b, m, o_c], [m, a, o_c]] if list(f[other]).index(b) == (list(f[other]).index(a) + 2) % 3
                   else [[a, m, o_c], [m, b, o_c]]])
    t = trimesh.Trimesh(v, f, process=False)
    assert t.is_watertight
    path = tmp_path / "sliver.ply"
    t.export(path)
    o = load_user_object(path, truth_vertices=300, fem_nodes=1000)
    assert o.preparation["repair"]["method"] in ("none", "patched")
    assert o.preparation["repair"]["holes_filled"] == 0


def test_point_cloud_is_named_as_such(tmp_path):
    path = tmp_path / "cloud.ply"
    trimesh.PointCloud(np.random.default_rng(0).normal(size=(100, 3)) * 0.05).export(path)
    with pytest.raises(ValueError, match="cloud.ply: a point cloud.*no faces"):
        load_user_object(path)


def test_open_sheet_is_refused(tmp_path):
    g = trimesh.creation.box((0.1, 0.1, 0.0))
    path = tmp_path / "sheet.ply"
    trimesh.Trimesh(g.vertices, g.faces[g.face_normals[:, 2] > 0.5]).export(path)
    with pytest.raises(ValueError, match="sheet.ply.*encloses no volume"):
        load_user_object(path)


def test_millimetre_mesh_stops_naming_extent_and_options(tmp_path):
    s = trimesh.creation.icosphere(2, radius=75.0)        # a 15 cm ball in mm
    path = tmp_path / "mm.stl"
    s.export(path)
    with pytest.raises(ValueError, match=r"longest side 150.*too large.*--units.*--size"):
        load_user_object(path)
    o = load_user_object(path, units="mm", truth_vertices=600)
    assert np.ptp(o.surface_vertices, axis=0).max() == pytest.approx(0.15, rel=1e-6)
    o = load_user_object(path, size="10cm", truth_vertices=600)
    assert np.ptp(o.surface_vertices, axis=0).max() == pytest.approx(0.10, rel=1e-6)


def test_low_poly_input_is_remeshed_to_the_truth_resolution(tmp_path):
    path = tmp_path / "box.stl"
    trimesh.creation.box((0.05, 0.08, 0.03)).export(path)
    o = load_user_object(path, truth_vertices=1200, fem_nodes=3000)
    assert 250 < len(o.surface_vertices) < 1200 and len(o.tet_nodes) > 500
    vol = trimesh.Trimesh(o.surface_vertices, o.surface_faces, process=False).volume
    assert vol == pytest.approx(0.05 * 0.08 * 0.03, rel=0.03)


def test_big_input_is_decimated_to_the_truth_resolution(tmp_path):
    s = trimesh.creation.icosphere(5, radius=0.05)         # 10k vertices
    path = tmp_path / "fine.ply"
    s.export(path)
    o = load_user_object(path, truth_vertices=800, fem_nodes=2000)
    assert len(o.surface_vertices) <= 800 * 1.1
    assert len(o.tet_nodes) < 2000 * 1.5
    assert o.preparation["truth_hausdorff_m"] < 0.01 * 0.1 * np.sqrt(3)


def test_bad_suffix_and_missing_file(tmp_path):
    with pytest.raises(ValueError, match="allowed"):
        load_user_object(tmp_path / "x.txt")
    with pytest.raises(ValueError, match="no such file"):
        load_user_object(tmp_path / "x.ply")


def test_registry_names_and_errors(tmp_path):
    assert get_object("block").name == "block"
    assert get_object("block", material="steel").material == "steel"
    with pytest.raises(ValueError, match="tiger, pot, block"):
        get_object("teapot")
    with pytest.raises(ValueError, match="cannot be set"):
        get_object("pot", material="steel")


def test_material_lookup_lists_known_names():
    assert get_material("clay").young == pytest.approx(20e9)
    with pytest.raises(ValueError, match="clay.*soft-toy|soft-toy"):
        get_material("glass")
    with pytest.raises(ValueError, match="poisson"):
        Material("x", 1e6, 0.5, 1000.0, (0.0, 0.0), 0.5)
    soft, clay = get_material("soft-toy"), get_material("clay")
    assert soft.young < 1e5 and clay.young > 1e10
    # clay rings: decay at 1 kHz gives T60 between 0.5 and 5 s; the toy is dull
    w = 2 * np.pi * 1000
    d = clay.rayleigh[0] / 2 + clay.rayleigh[1] * w ** 2 / 2
    assert 0.5 < 6.91 / d < 5
    assert soft.rayleigh[0] / 2 + soft.rayleigh[1] * (2 * np.pi * 100) ** 2 / 2 > 100


def test_preparation_reaches_the_bundle_and_the_model_provenance(tmp_path):
    from physcan.scan import acquire_bundle, fit_bundle
    path = tmp_path / "ball.ply"
    _holey_sphere(path)
    o = load_user_object(path, truth_vertices=600)
    bundle = acquire_bundle(o, modalities=(), levels=1, base_vertices=40)
    prep = bundle.manifest["object"]["preparation"]
    assert prep["repair"]["holes_filled"] == 1 and prep["source"] == "ball.ply"
    assert fit_bundle(bundle).provenance["preparation"] == prep


def test_a_mesh_on_a_rounded_side_is_held_by_a_patch_not_a_point(tmp_path):
    from physcan.facility.objects.user_mesh import fixture_height
    from scipy.spatial import ConvexHull
    s = trimesh.creation.icosphere(3, radius=0.05)           # a ball touches at a small cap
    v = np.asarray(s.vertices) - (0, 0, np.asarray(s.vertices)[:, 2].min())
    h = fixture_height(v)
    assert 1e-3 < h <= 0.02
    assert ConvexHull(v[v[:, 2] <= h, :2]).volume >= 0.05 * 0.1 * 0.1
    box = trimesh.creation.box((0.1, 0.1, 0.05))              # a flat base: 1 mm suffices
    assert fixture_height(np.asarray(box.vertices) + 0.025) == 1e-3


def test_stiff_materials_leave_deformation_out_by_default():
    from physcan.facility.objects.user_mesh import measurable_modalities
    assert "deformation" not in measurable_modalities(get_material("plastic"), 0.15)
    assert "deformation" not in measurable_modalities(get_material("clay"), 1.0)
    assert measurable_modalities(get_material("soft-toy"), 0.15)[0] == "deformation"


def test_a_surface_node_in_no_tet_is_held_and_leaves_the_modes_unchanged():
    import dataclasses

    from physcan.facility.objects.block import make_block
    from physcan.facility.objects.user_mesh import hold_orphan_nodes
    from physcan.facility.truth.modal import modal_analysis
    block = make_block(size=(0.08, 0.05, 0.04), divisions=(3, 2, 2), material="steel")
    nodes = np.vstack([[[0.04, 0.025, 0.041]], block.tet_nodes])      # node 0: no tet touches it
    orphaned = dataclasses.replace(block, tet_nodes=nodes, tets=np.asarray(block.tets) + 1,
                                   surface_node=np.asarray(block.surface_node) + 1,
                                   fixed_nodes=np.append(False, block.fixed_nodes))
    with pytest.raises(RuntimeError, match="singular"):
        modal_analysis(orphaned, f_max=np.inf, max_modes=4)
    held, n = hold_orphan_nodes(orphaned)
    assert n == 1 and held.fixed_nodes[0] and held.fixed_nodes[1:].sum() == block.fixed_nodes.sum()
    want, _ = modal_analysis(block, f_max=np.inf, max_modes=4)
    got, _ = modal_analysis(held, f_max=np.inf, max_modes=4)
    np.testing.assert_allclose(got, want, rtol=1e-9)
