"""The optional display surface in the model file (extension 1.4): bit-exact round trip,
glTF-Validator clean, drawn as the scene's primitive; files without one keep version 1.3."""
from __future__ import annotations

import dataclasses
import io
import json
import shutil

import numpy as np
import pytest
import trimesh
from modelfile_fixtures import make_model, rewrite_json

from physcan.errors import ModelFileError
from physcan.geometry.display import bind_display_surface
from physcan.modelfile import read_model, write_model


def _png() -> bytes:
    from PIL import Image
    buf = io.BytesIO()
    Image.fromarray(np.random.default_rng(3).integers(0, 256, (16, 16, 3), dtype=np.uint8)).save(buf, "PNG")
    return buf.getvalue()


def with_display(model, appearance: str):
    """``model`` with a 642-vertex sphere (radius 0.05 m, around the octahedron) as display."""
    s = trimesh.creation.icosphere(subdivisions=3, radius=0.05)
    v, f = np.asarray(s.vertices), np.asarray(s.faces)
    kw = {}
    if appearance == "colors":
        kw["vertex_colors"] = 0.5 + 0.5 * v / 0.05 * [1, -1, 1]
    elif appearance == "texture":
        kw["uv"] = np.stack([np.arctan2(v[:, 1], v[:, 0]) / (2 * np.pi) + 0.5, 0.5 - v[:, 2] / 0.1], axis=1)
        kw["texture_png"] = _png()
    return dataclasses.replace(model, display=bind_display_surface(v, f, model.mesh, **kw))


def _gltf(path):
    data = path.read_bytes()
    n = int.from_bytes(data[12:16], "little")
    return json.loads(data[20:20 + n])


@pytest.mark.parametrize("appearance", ["none", "colors", "texture"])
def test_display_round_trips_bit_exact_and_is_the_drawn_primitive(tmp_path, appearance):
    m = with_display(make_model(), appearance)
    back = read_model(write_model(m, tmp_path / "m.glb"))
    for name in ("vertices", "faces", "normals", "face", "bary", "vertex_colors", "uv"):
        a, b = getattr(m.display, name), getattr(back.display, name)
        assert (a is None) == (b is None), name
        if a is not None:
            assert a.dtype == b.dtype and a.shape == b.shape and a.tobytes() == b.tobytes(), name
    assert back.display.texture_png == m.display.texture_png
    assert back.mesh.texture_png == m.mesh.texture_png           # the level atlas is kept beside it
    g = _gltf(tmp_path / "m.glb")
    ext = g["extensions"]["PHYSCAN_behavior"]
    assert ext["version"] == "1.4" and ext["display"]["version"] == "1.0"
    prim = g["meshes"][0]["primitives"][0]
    assert g["accessors"][prim["attributes"]["POSITION"]]["count"] == len(m.display.vertices)
    assert g["accessors"][prim["indices"]]["count"] == m.display.faces.size
    assert ("TEXCOORD_0" in prim["attributes"]) == (appearance == "texture")
    assert ("COLOR_0" in prim["attributes"]) == (appearance == "colors")


def test_binding_interpolates_the_finest_level_linearly(model):
    """Closest-point weights reproduce a linear field of the finest level at the display
    vertices' projections (the weights and faces mean what the format says)."""
    m = with_display(model, "none")
    v, _ = m.mesh.level(-1)
    field = v.astype(np.float64) @ np.array([1.0, -2.0, 0.5])
    got = m.display.interpolate(m.mesh, field)
    ids = m.display.corner_ids(m.mesh)
    proj = np.einsum("dk,dkc->dc", m.display.bary.astype(np.float64), v[ids].astype(np.float64))
    np.testing.assert_allclose(got, proj @ np.array([1.0, -2.0, 0.5]), atol=1e-7)
    # each projection is the closest point of the octahedron: no vertex of it is nearer
    d_proj = np.linalg.norm(proj - m.display.vertices, axis=1)
    d_vert = np.linalg.norm(m.display.vertices[:, None] - v[None], axis=2).min(axis=1)
    assert np.all(d_proj <= d_vert + 1e-7)


def test_file_without_display_stays_version_1_3(tmp_path, model):
    path = write_model(model, tmp_path / "m.glb")
    assert _gltf(path)["extensions"]["PHYSCAN_behavior"]["version"] == "1.3"
    assert read_model(path).display is None


def test_bad_weights_are_refused_naming_the_field(tmp_path, model):
    m = with_display(model, "none")
    bad = m.display.bary.copy()
    bad[5] = [0.5, 0.5, 0.5]
    with pytest.raises(ModelFileError, match=r"display\.bary.*row 5"):
        write_model(dataclasses.replace(m, display=dataclasses.replace(m.display, bary=bad)), tmp_path / "m.glb")


def test_unknown_display_version_is_refused(tmp_path, model):
    path = write_model(with_display(model, "none"), tmp_path / "m.glb")
    rewrite_json(path, lambda g: g["extensions"]["PHYSCAN_behavior"]["display"].update(version="9.9"))
    with pytest.raises(ModelFileError, match="display.version"):
        read_model(path)


@pytest.mark.skipif(shutil.which("node") is None, reason="Node.js is not installed")
@pytest.mark.parametrize("appearance", ["colors", "texture"])
def test_display_model_is_gltf_validator_clean(tmp_path, model, appearance):
    from physcan.modelfile.gltf_validator import run_gltf_validator
    issues = run_gltf_validator(write_model(with_display(model, appearance), tmp_path / "m.glb"))["issues"]
    bad = [m for m in issues["messages"] if m["severity"] <= 1]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, bad


def test_info_names_the_display_surface(tmp_path, model):
    from physcan.modelfile import format_summary, summarize_model
    s = summarize_model(read_model(write_model(with_display(model, "texture"), tmp_path / "m.glb")))
    assert s["display"] == {"vertices": 642, "triangles": 1280, "appearance": "texture"}
    assert "display    1,280 triangles" in format_summary(s)
    assert summarize_model(model)["display"] is None
