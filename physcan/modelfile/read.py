"""Read a behavior-model file (.glb) back into a BehaviorModel, bit-exactly.

Order of checks: the GLB container, the glTF version, the presence and version of
the ``PHYSCAN_behavior`` extension, its JSON Schema
(``schema/PHYSCAN_behavior-1.0.schema.json``), every accessor's range, dtype and
shape, and finally the model's own consistency (:mod:`physcan.modelfile.check`).
Each failure is a :class:`~physcan.errors.ModelFileError` naming the file, the field,
the value and what is allowed.
"""
from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

import jsonschema

from ..errors import ModelFileError
from .behavior import BehaviorModel
from .check import check_model
from .decode import BinReader, decode_model
from .fields import EXTENSION, SUPPORTED_VERSIONS
from .glb import read_glb

SCHEMA_PATH = Path(__file__).with_name("schema") / "PHYSCAN_behavior-1.0.schema.json"


@lru_cache(maxsize=1)
def _validator() -> jsonschema.protocols.Validator:
    schema = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    cls = jsonschema.validators.validator_for(schema)
    cls.check_schema(schema)
    return cls(schema)


def _short(value) -> str:
    text = json.dumps(value, ensure_ascii=False) if not isinstance(value, str) else value
    return text if len(text) <= 80 else text[:77] + "..."


def validate_extension(ext, file: str) -> None:
    """Validate the extension object against its JSON Schema; raise ModelFileError."""
    error = jsonschema.exceptions.best_match(_validator().iter_errors(ext))
    if error is not None:
        where = ".".join(str(p) for p in error.absolute_path)
        field = f"extensions.{EXTENSION}" + (f".{where}" if where else "")
        raise ModelFileError(file, field, _short(error.instance),
                             f"{error.message} (schema {SCHEMA_PATH.name})")


def _extension(gltf: dict, file: str) -> dict:
    asset = gltf.get("asset")
    version = asset.get("version") if isinstance(asset, dict) else None
    if version != "2.0":
        raise ModelFileError(file, "asset.version", version, "'2.0' (glTF 2.0)")
    exts = gltf.get("extensions")
    if not isinstance(exts, dict) or EXTENSION not in exts:
        raise ModelFileError(file, f"extensions.{EXTENSION}", "absent",
                             f"a physcan behavior model; this is a plain glTF file without the {EXTENSION} "
                             "extension (it has geometry only)")
    ext = exts[EXTENSION]
    ext_version = ext.get("version") if isinstance(ext, dict) else None
    if ext_version not in SUPPORTED_VERSIONS:
        raise ModelFileError(file, f"extensions.{EXTENSION}.version", ext_version,
                             f"one of {', '.join(SUPPORTED_VERSIONS)} (a newer physcan may read this file)")
    validate_extension(ext, file)
    return ext


def read_model(path) -> BehaviorModel:
    """Read a .glb written by :func:`~physcan.modelfile.write_model`.

    Parameters
    ----------
    path : str or os.PathLike

    Returns
    -------
    BehaviorModel, with every array bit-identical to the one written (float32,
    uint32, uint8) and every scalar and JSON field equal (tuples come back as lists).

    Raises
    ------
    ModelFileError
        Not a GLB, not glTF 2.0, no ``PHYSCAN_behavior`` extension (a plain glTF), an
        unknown extension version, a schema violation, an accessor out of range or of
        the wrong type, or inconsistent arrays (e.g. U not 3n × 3n, gains not N × K,
        reflection coefficients outside (−1, 1), decay rates ≤ 0, vertex ids ≥ the
        vertex count).
    """
    path = Path(path)
    file = str(path)
    if not path.is_file():
        raise ModelFileError(file, "path", "no such file", "an existing .glb file")
    with open(path, "rb") as f:
        gltf, bin_offset, bin_length = read_glb(f, file)
        ext = _extension(gltf, file)
        model = decode_model(ext, BinReader(f, gltf, bin_offset, bin_length, file))
    check_model(file, model)
    return model
