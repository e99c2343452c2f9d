"""write_model → read_model is bit-exact for every array and field (docs/format.md)."""
from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from modelfile_fixtures import assert_models_equal, make_model

from physcan.modelfile import read_model, write_model


def test_full_model_round_trip_is_bit_exact(model, tmp_path):
    back = read_model(write_model(model, tmp_path / "m.glb"))
    assert_models_equal(model, back)


@pytest.mark.parametrize("absent", ["deformation", "contact_texture", "sound"])
def test_each_behavior_absent_round_trips_as_none(tmp_path, absent):
    m = make_model(**{"contact" if absent == "contact_texture" else absent: False})
    back = read_model(write_model(m, tmp_path / "m.glb"))
    assert getattr(back, absent) is None
    assert_models_equal(m, back)


def test_geometry_only_model_round_trips(tmp_path):
    m = make_model(texture=False, deformation=False, contact=False, sound=False)
    m = dataclasses.replace(m, mesh=dataclasses.replace(m.mesh, vertex_colors=None), provenance={})
    assert_models_equal(m, read_model(write_model(m, tmp_path / "m.glb")))


def test_uv_without_texture_and_texture_without_uv_round_trip(tmp_path, model):
    for mesh in (dataclasses.replace(model.mesh, texture_png=None), dataclasses.replace(model.mesh, uv=None)):
        m = dataclasses.replace(model, mesh=mesh)
        assert_models_equal(m, read_model(write_model(m, tmp_path / "m.glb")))


def test_empty_arrays_round_trip(tmp_path, model):
    g = dataclasses.replace(model.deformation, fixed_ids=np.zeros(0, np.uint32))
    s = dataclasses.replace(model.sound, gains=np.zeros((9, 0), np.float32), vertex_ids=np.zeros(0, np.uint32))
    c = model.contact_texture
    c = dataclasses.replace(c, reflection=np.zeros((len(c.mu), 0), np.float32), order=np.zeros(len(c.mu), np.uint8))
    m = dataclasses.replace(model, deformation=g, sound=s, contact_texture=c)
    assert_models_equal(m, read_model(write_model(m, tmp_path / "m.glb")))


def test_non_contiguous_arrays_round_trip(tmp_path, model):
    g = dataclasses.replace(model.deformation, U=np.asfortranarray(model.deformation.U.T))
    s = dataclasses.replace(model.sound, frequencies=np.repeat(model.sound.frequencies, 2)[::2])
    m = dataclasses.replace(model, deformation=g, sound=s)
    assert not g.U.flags.c_contiguous
    assert_models_equal(m, read_model(write_model(m, tmp_path / "m.glb")))


def test_single_column_and_wide_arrays_keep_their_shape(tmp_path, model):
    s = model.sound
    for k in (1, 3, 4, 7):
        ids = np.arange(k, dtype=np.uint32)
        gains = s.gains[:, :1].repeat(k, 1).copy()
        m = dataclasses.replace(model, sound=dataclasses.replace(s, gains=gains, vertex_ids=ids))
        back = read_model(write_model(m, tmp_path / "m.glb"))
        assert back.sound.gains.shape == (9, k)
        assert_models_equal(m, back)


def test_numpy_scalars_in_metadata_become_equal_python_numbers(tmp_path, model):
    s = dataclasses.replace(model.sound, diagnostics={"snr": np.float32(40.5), "n": np.int64(3)})
    back = read_model(write_model(dataclasses.replace(model, sound=s), tmp_path / "m.glb"))
    assert back.sound.diagnostics == {"snr": 40.5, "n": 3}


def test_same_model_gives_identical_bytes(tmp_path):
    a = write_model(make_model(7), tmp_path / "a.glb").read_bytes()
    b = write_model(make_model(7), tmp_path / "b.glb").read_bytes()
    assert a == b and len(a) % 4 == 0


def test_generator_and_extension_declared_not_required(tmp_path, model):
    import pygltflib

    g = pygltflib.GLTF2().load(str(write_model(model, tmp_path / "m.glb")))
    assert g.asset.generator.startswith("physcan ") and g.asset.version == "2.0"
    assert g.nodes[0].rotation == pytest.approx([-0.5**0.5, 0, 0, 0.5**0.5])  # z up -> y up
    assert g.extensionsUsed == ["PHYSCAN_behavior"] and not g.extensionsRequired
    prim = g.meshes[0].primitives[0]
    assert prim.attributes.POSITION is not None and prim.attributes.NORMAL is not None
    assert prim.attributes.COLOR_0 is not None and prim.attributes.TEXCOORD_0 is not None
    assert g.materials[0].pbrMetallicRoughness.baseColorTexture.index == 0
    assert g.accessors[prim.indices].count == 3 * len(model.mesh.level_faces[-1])
    for view in g.bufferViews:
        assert view.byteOffset % 4 == 0
