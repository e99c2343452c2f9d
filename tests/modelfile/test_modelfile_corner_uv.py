"""A per-corner texture atlas in the .glb: split render vertices, nested levels kept, bit-exact."""
from __future__ import annotations

import dataclasses
import json
import shutil

import numpy as np
import pytest
from modelfile_fixtures import assert_models_equal, make_model, rewrite_json

from physcan.errors import ModelFileError
from physcan.modelfile import read_model, write_model


def corner_model(seed=3, with_uv=False):
    m = make_model(seed)
    rng = np.random.default_rng(seed)
    f = m.mesh.level_faces[-1]
    cuv = rng.uniform(0, 1, (len(f), 3, 2)).astype(np.float32)
    cuv[0] = cuv[1]  # some corners share a uv: those vertices are not split
    mesh = dataclasses.replace(m.mesh, corner_uv=cuv, uv=m.mesh.uv if with_uv else None)
    return dataclasses.replace(m, mesh=mesh)


@pytest.mark.parametrize("with_uv", [False, True])
def test_corner_uv_round_trips_bit_exactly(tmp_path, with_uv):
    m = corner_model(with_uv=with_uv)
    back = read_model(write_model(m, tmp_path / "m.glb"))
    assert_models_equal(m, back)
    assert back.mesh.corner_uv.dtype == np.float32 and np.array_equal(back.mesh.corner_uv, m.mesh.corner_uv)


def _gltf(path):
    import struct
    data = path.read_bytes()
    n = struct.unpack_from("<I", data, 12)[0]
    return json.loads(data[20:20 + n])


def test_render_primitive_keeps_mesh_ids_first(tmp_path):
    m = corner_model()
    g = _gltf(write_model(m, tmp_path / "m.glb"))
    prim = g["meshes"][0]["primitives"][0]
    V = len(m.mesh.vertices)
    n_render = g["accessors"][prim["attributes"]["POSITION"]]["count"]
    assert n_render > V and "TEXCOORD_0" in prim["attributes"]
    assert "COLOR_0" not in prim["attributes"]  # it would tint the texture
    r = g["extensions"]["PHYSCAN_behavior"]["mesh"]["render"]
    assert r["to_mesh_vertex"]["shape"] == [n_render] and r["faces"]["accessor"] == prim["indices"]


def test_corner_uv_of_wrong_shape_is_rejected(tmp_path):
    m = corner_model()
    bad = dataclasses.replace(m, mesh=dataclasses.replace(m.mesh, corner_uv=m.mesh.corner_uv[:-1]))
    with pytest.raises(ModelFileError, match="mesh.corner_uv"):
        write_model(bad, tmp_path / "m.glb")


def test_corner_uv_must_be_float32(tmp_path):
    m = corner_model()
    bad = dataclasses.replace(m, mesh=dataclasses.replace(m.mesh, corner_uv=m.mesh.corner_uv.astype(np.float64)))
    with pytest.raises(ModelFileError, match="float32"):
        write_model(bad, tmp_path / "m.glb")


def test_inconsistent_render_map_is_rejected(tmp_path):
    m = corner_model()
    path = write_model(m, tmp_path / "m.glb")

    def edit(g):
        r = g["extensions"]["PHYSCAN_behavior"]["mesh"]["render"]
        r["faces"] = g["extensions"]["PHYSCAN_behavior"]["mesh"]["levels"][0]["faces"]
    rewrite_json(path, edit)
    with pytest.raises(ModelFileError, match="render"):
        read_model(path)


@pytest.mark.skipif(shutil.which("node") is None, reason="Node.js is not installed")
def test_corner_textured_model_passes_the_khronos_validator(tmp_path):
    from physcan.modelfile.gltf_validator import run_gltf_validator
    issues = run_gltf_validator(write_model(corner_model(), tmp_path / "m.glb"))["issues"]
    bad = [x for x in issues["messages"] if x["severity"] <= 1]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, bad
