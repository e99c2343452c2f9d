"""The extension's JSON Schema is valid, accepts what the writer writes, rejects the rest."""
from __future__ import annotations

import json
import struct

import jsonschema
import pytest

from physcan.errors import ModelFileError
from physcan.modelfile.read import SCHEMA_PATH, validate_extension


def _extension(path):
    data = path.read_bytes()
    n = struct.unpack_from("<I", data, 12)[0]
    return json.loads(data[20:20 + n])["extensions"]["PHYSCAN_behavior"]


def test_schema_is_a_valid_json_schema():
    schema = json.loads(SCHEMA_PATH.read_text())
    jsonschema.validators.validator_for(schema).check_schema(schema)


def test_written_extension_validates(model, tmp_path):
    from physcan.modelfile import write_model

    validate_extension(_extension(write_model(model, tmp_path / "m.glb")), "m.glb")


@pytest.mark.parametrize("edit,where", [
    (lambda e: e.update(colour="red"), "extensions.PHYSCAN_behavior"),
    (lambda e: e["sound"].update(sample_rate=-1), "extensions.PHYSCAN_behavior.sound.sample_rate"),
    (lambda e: e["deformation"]["U"].update(shape=[15]), "extensions.PHYSCAN_behavior.deformation.U.shape"),
    (lambda e: e["mesh"].update(levels=[]), "extensions.PHYSCAN_behavior.mesh.levels"),
])
def test_schema_rejects_bad_extension(model, tmp_path, edit, where):
    from physcan.modelfile import write_model

    ext = _extension(write_model(model, tmp_path / "m.glb"))
    edit(ext)
    with pytest.raises(ModelFileError) as e:
        validate_extension(ext, "m.glb")
    assert e.value.field == where, str(e.value)
