"""The scan pipeline end to end on a small virtual object: plan → acquire → bundle → fit → .glb."""
import hashlib
from pathlib import Path

import pytest

from physcan.bundle import read_bundle
from physcan.facility.objects.block import make_block
from physcan.modelfile import read_model
from physcan.scan import scan_object

#: small plans so the whole pipeline runs in seconds
SMALL = {"deformation": {"repeats": 6}, "contact_texture": {"budget": 30}, "sound": {"repeats": 2}}


def _scan(tmp_path: Path, seed: int, name: str):
    obj = make_block(material="rubber")
    return scan_object(obj, tmp_path / name, seed=seed, levels=1, base_vertices=40, plan_options=SMALL)


def _digest_tree(root: Path) -> dict:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def two_scans(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("scan")
    return _scan(tmp, 7, "a"), _scan(tmp, 7, "b"), tmp


def test_scan_writes_a_model_with_every_behavior(two_scans):
    result, _, _ = two_scans
    model = read_model(result.model_path)
    assert model.deformation is not None and model.contact_texture is not None and model.sound is not None
    assert model.mesh.source == "simplified-truth"
    bundle = read_bundle(result.bundle_path)
    assert bundle.geometry.level_vertices.shape[0] == model.mesh.level_vertex_counts[-1]
    assert model.provenance["bundle"]["sha256"]


def test_same_seed_gives_bit_identical_bundle_and_model(two_scans):
    a, b, _ = two_scans
    assert _digest_tree(a.bundle_path) == _digest_tree(b.bundle_path)
    assert a.model_path.read_bytes() == b.model_path.read_bytes()


def test_different_seed_gives_different_measurements(two_scans, tmp_path):
    a, _, _ = two_scans
    c = _scan(tmp_path, 8, "c")
    da, dc = _digest_tree(a.bundle_path), _digest_tree(c.bundle_path)
    # active exploration may choose a different number of rubs, so compare shared files
    changed = [k for k in da.keys() & dc.keys() if da[k] != dc[k]]
    assert any(k.startswith("sound/") for k in changed)
    assert any(k.startswith("deformation/") for k in changed)


def test_scanned_model_passes_the_khronos_gltf_validator(two_scans):
    from physcan.modelfile.gltf_validator import run_gltf_validator
    report = run_gltf_validator(two_scans[0].model_path)
    issues = report["issues"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"]


def test_reconstructed_geometry_stores_scans_and_images_and_colours_the_model(tmp_path):
    obj = make_block(material="rubber")
    result = scan_object(obj, tmp_path, seed=3, modalities=("contact_texture",), levels=1,
                         base_vertices=40, geometry="reconstructed",
                         plan_options={"contact_texture": {"budget": 10}})
    bundle = read_bundle(result.bundle_path)
    assert bundle.manifest["geometry"]["range_scans"] and bundle.manifest["geometry"]["images"]
    model = read_model(result.model_path)
    assert model.mesh.source == "reconstructed"
    assert model.mesh.vertex_colors is not None
    assert model.mesh.corner_uv is not None and model.mesh.texture_png.startswith(b"\x89PNG")
    # the report's Fig. 3 leads with the raw scan mesh rebuilt from the bundle's range scans:
    # raw, base, finest, textured = four 4-inch panels; without the bundle, three
    from PIL import Image

    from physcan.report import write_report
    write_report(model, bundle, tmp_path / "with")
    write_report(model, None, tmp_path / "without")
    w_with = Image.open(tmp_path / "with" / "geometry.png").size[0]
    w_without = Image.open(tmp_path / "without" / "geometry.png").size[0]
    assert w_with == round(w_without * 4 / 3)


def test_validate_and_report_commands_on_the_scan(two_scans, tmp_path):
    from typer.testing import CliRunner

    from physcan.cli import app
    result, _, _ = two_scans
    runner = CliRunner()
    out = runner.invoke(app, ["validate", str(result.model_path), str(result.bundle_path)])
    assert out.exit_code == 0, out.output
    for name in ("deformation:", "contact_texture:", "sound:"):
        assert name in out.output
    assert "status: validated" in out.output
    out = runner.invoke(app, ["report", str(result.model_path), str(result.bundle_path), "--out", str(tmp_path / "r")])
    assert out.exit_code == 0, out.output
    page = (tmp_path / "r" / "index.html").read_text()
    for png in ("geometry.png", "deformation.png", "contact_texture.png", "sound.png"):
        assert png in page and (tmp_path / "r" / png).stat().st_size > 10_000


def test_a_virtual_scan_records_the_truth_it_was_made_of():
    from physcan.facility.objects.registry import get_object, truth_from_manifest
    from physcan.scan import acquire_bundle
    obj = get_object("block", material="rubber", divisions=(4, 3, 2))
    bundle = acquire_bundle(obj, modalities=(), levels=1, base_vertices=40)
    assert bundle.manifest["object"]["truth_recipe"] == obj.recipe
    assert truth_from_manifest(bundle.manifest).tets.shape == obj.tets.shape


def test_demo_objects_default_to_reconstructed_geometry_and_a_user_mesh_to_itself():
    from physcan.facility.objects.registry import get_object
    from physcan.scan import default_geometry
    assert default_geometry(get_object("tiger")) == "reconstructed"
    assert default_geometry(get_object("pot")) == "reconstructed"
    assert default_geometry(make_block(material="rubber")) == "simplified-truth"
