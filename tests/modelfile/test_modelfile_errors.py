"""Each bad input gives one clear ModelFileError naming the file, field and what is allowed."""
from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from modelfile_fixtures import rewrite_json, write_unchecked

from physcan.errors import ModelFileError
from physcan.modelfile import read_model, write_model


def _bad(model, part, **changes):
    return dataclasses.replace(model, **{part: dataclasses.replace(getattr(model, part), **changes)})


# (name, model edit, field named in the error, text in "allowed")
BAD_MODELS = [
    ("gains float64", lambda m: _bad(m, "sound", gains=m.sound.gains.astype(np.float64)), "sound.gains", "float32"),
    ("ids int64", lambda m: _bad(m, "contact_texture", vertex_ids=m.contact_texture.vertex_ids.astype(np.int64)),
     "contact_texture.vertex_ids", "uint32"),
    ("vertices float64", lambda m: _bad(m, "mesh", vertices=m.mesh.vertices.astype(np.float64)), "mesh.vertices",
     "float32"),
    ("U not 3n x 3n", lambda m: _bad(m, "deformation", U=m.deformation.U[:-3, :-3].copy()), "deformation.U", "3n × 3n"),
    ("gains not N x K", lambda m: _bad(m, "sound", gains=m.sound.gains[:, :-1].copy()), "sound.gains", "N modes × K"),
    ("reflection at 1", lambda m: _bad(m, "contact_texture", reflection=_set(m.contact_texture.reflection, 1.0)),
     "contact_texture.reflection", "(−1, 1)"),
    ("negative decay", lambda m: _bad(m, "sound", decay_rates=_neg(m.sound.decay_rates)), "sound.decay_rates", "1/s"),
    ("sound vertex id too big", lambda m: _bad(m, "sound", vertex_ids=np.array([0, 4, 7, 18], np.uint32)),
     "sound.vertex_ids", "ids < 18"),
    ("free id beyond level", lambda m: _bad(m, "deformation", free_ids=np.array([0, 1, 2, 3, 6], np.uint32)),
     "deformation.free_ids", "level 0"),
    ("order above P", lambda m: _bad(m, "contact_texture", order=_big_order(m.contact_texture.order)),
     "contact_texture.order", "at most P"),
    ("measured flag 3", lambda m: _bad(m, "deformation", measured=np.full(5, 3, np.uint8)), "deformation.measured",
     "2 measured"),
    ("bad level", lambda m: _bad(m, "deformation", level=2), "deformation.level", "0 … 1"),
    ("colors above 1", lambda m: _bad(m, "mesh", vertex_colors=m.mesh.vertex_colors + np.float32(1)),
     "mesh.vertex_colors", "≤ 1"),
    ("texture not png", lambda m: _bad(m, "mesh", texture_png=b"GIF89a.."), "mesh.texture_png", "PNG"),
    ("bad source", lambda m: _bad(m, "mesh", source="scanned"), "mesh.source", "reconstructed"),
]


def _set(r, x):
    r = r.copy()
    r[0, 0] = x
    return r


def _neg(d):
    d = d.copy()
    d[2] = -d[2]
    return d


def _big_order(o):
    o = o.copy()
    o[0] = 7
    return o


@pytest.mark.parametrize("name,edit,field,allowed", BAD_MODELS, ids=[b[0] for b in BAD_MODELS])
def test_write_rejects_bad_model(model, tmp_path, name, edit, field, allowed):
    with pytest.raises(ModelFileError) as e:
        write_model(edit(model), tmp_path / "m.glb")
    assert e.value.field == field and allowed in e.value.allowed, str(e.value)
    assert str(tmp_path / "m.glb") in str(e.value)
    assert not list(tmp_path.iterdir())


CHECKED_ON_READ = [b for b in BAD_MODELS if "float64" not in b[0] and "int64" not in b[0]]


@pytest.mark.parametrize("name,edit,field,allowed", CHECKED_ON_READ, ids=[b[0] for b in CHECKED_ON_READ])
def test_read_rejects_bad_model_written_without_checks(model, tmp_path, name, edit, field, allowed):
    path = tmp_path / "m.glb"
    write_unchecked(edit(model), path)
    with pytest.raises(ModelFileError) as e:
        read_model(path)
    assert field in e.value.field and (allowed in e.value.allowed or "schema" in e.value.allowed), str(e.value)


def test_nan_in_diagnostics_is_rejected(model, tmp_path):
    with pytest.raises(ModelFileError, match="sound.diagnostics\\['x'\\]"):
        write_model(_bad(model, "sound", diagnostics={"x": float("nan")}), tmp_path / "m.glb")


def test_array_in_provenance_is_rejected_with_hint(model, tmp_path):
    with pytest.raises(ModelFileError, match="tolist"):
        write_model(dataclasses.replace(model, provenance={"a": np.zeros(3)}), tmp_path / "m.glb")


def test_not_a_glb(tmp_path):
    p = tmp_path / "x.glb"
    p.write_bytes(b"PK\x03\x04 not a model")
    with pytest.raises(ModelFileError) as e:
        read_model(p)
    assert e.value.field == "magic" and "glTF" in e.value.allowed


def test_text_gltf_gets_a_hint(tmp_path):
    p = tmp_path / "x.gltf"
    p.write_text(json.dumps({"asset": {"version": "2.0"}}))
    with pytest.raises(ModelFileError, match="text .gltf"):
        read_model(p)


def test_missing_file(tmp_path):
    with pytest.raises(ModelFileError, match="no such file"):
        read_model(tmp_path / "nope.glb")


def test_wrong_gltf_version(model, tmp_path):
    p = write_model(model, tmp_path / "m.glb")
    rewrite_json(p, lambda g: g["asset"].update(version="1.0"))
    with pytest.raises(ModelFileError) as e:
        read_model(p)
    assert e.value.field == "asset.version" and e.value.value == "1.0"


def test_plain_gltf_says_so(model, tmp_path):
    p = write_model(model, tmp_path / "m.glb")
    rewrite_json(p, lambda g: (g.pop("extensions"), g.pop("extensionsUsed")))
    with pytest.raises(ModelFileError, match="plain glTF file without the PHYSCAN_behavior extension"):
        read_model(p)


def test_unknown_extension_version(model, tmp_path):
    p = write_model(model, tmp_path / "m.glb")
    rewrite_json(p, lambda g: g["extensions"]["PHYSCAN_behavior"].update(version="2.0"))
    with pytest.raises(ModelFileError) as e:
        read_model(p)
    assert e.value.field.endswith(".version") and e.value.value == "2.0" and "1.0" in e.value.allowed


def test_schema_violation_names_the_path(model, tmp_path):
    p = write_model(model, tmp_path / "m.glb")
    rewrite_json(p, lambda g: g["extensions"]["PHYSCAN_behavior"]["sound"].pop("sample_rate"))
    with pytest.raises(ModelFileError) as e:
        read_model(p)
    assert e.value.field == "extensions.PHYSCAN_behavior.sound" and "sample_rate" in e.value.allowed


def test_accessor_index_out_of_range(model, tmp_path):
    p = write_model(model, tmp_path / "m.glb")
    rewrite_json(p, lambda g: g["extensions"]["PHYSCAN_behavior"]["sound"]["gains"].update(accessor=999))
    with pytest.raises(ModelFileError) as e:
        read_model(p)
    assert e.value.field == "sound.gains.accessor" and e.value.value == 999


def test_buffer_view_beyond_bin_chunk(model, tmp_path):
    p = write_model(model, tmp_path / "m.glb")

    def edit(g):
        acc = g["extensions"]["PHYSCAN_behavior"]["deformation"]["U"]["accessor"]
        g["bufferViews"][g["accessors"][acc]["bufferView"]]["byteOffset"] = 10**6

    rewrite_json(p, edit)
    with pytest.raises(ModelFileError, match="accessor out of range"):
        read_model(p)


@pytest.mark.parametrize("field, key, value, message", [
    ("frequencies", "byteOffset", 8, "accessor out of range"),     # the accessor runs past its view
    ("vertex_ids", "componentType", 5126, "uint32"),               # float32 where the field is uint32
])
def test_sound_accessor_must_agree_with_its_view_and_field(model, tmp_path, field, key, value, message):
    p = write_model(model, tmp_path / "m.glb")

    def edit(g):
        g["accessors"][g["extensions"]["PHYSCAN_behavior"]["sound"][field]["accessor"]][key] = value

    rewrite_json(p, edit)
    with pytest.raises(ModelFileError, match=message):
        read_model(p)


def test_recorded_shape_must_match_accessor(model, tmp_path):
    p = write_model(model, tmp_path / "m.glb")
    rewrite_json(p, lambda g: g["extensions"]["PHYSCAN_behavior"]["deformation"]["U"].update(shape=[15, 14]))
    with pytest.raises(ModelFileError) as e:
        read_model(p)
    assert e.value.field == "deformation.U.shape"


def test_level_vertex_count_must_match_faces(model, tmp_path):
    p = write_model(model, tmp_path / "m.glb")
    rewrite_json(p, lambda g: g["extensions"]["PHYSCAN_behavior"]["mesh"]["levels"][0].update(vertex_count=7))
    with pytest.raises(ModelFileError) as e:
        read_model(p)
    assert e.value.field == "mesh.levels[0].vertex_count"


def test_truncated_file(model, tmp_path):
    p = write_model(model, tmp_path / "m.glb")
    p.write_bytes(p.read_bytes()[:-100])
    with pytest.raises(ModelFileError, match="truncated"):
        read_model(p)


def test_write_rejects_non_model_and_missing_directory(model, tmp_path):
    with pytest.raises(ModelFileError, match="BehaviorModel"):
        write_model(model.mesh, tmp_path / "m.glb")
    with pytest.raises(ModelFileError, match="existing directory"):
        write_model(model, tmp_path / "no" / "m.glb")
