"""JSON metadata (diagnostics, provenance) made safe for the glTF JSON chunk.

glTF JSON is strict JSON: no NaN or infinity, string keys only. numpy scalars are
converted to the equal Python number (lossless); anything else that JSON cannot hold
exactly — arrays, NaN, objects — is an error naming where it sits, so the round trip
stays exact (tuples come back as lists).
"""
from __future__ import annotations

import math

import numpy as np

from ..errors import ModelFileError


def to_json(value, file: str, field: str):
    """Return ``value`` as plain JSON types, or raise ModelFileError naming ``field``."""
    if isinstance(value, np.generic) and not isinstance(value, np.ndarray):
        value = value.item()
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, int):
        return int(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise ModelFileError(file, field, value, "finite numbers (JSON has no NaN/inf; use null)")
        return float(value)
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            if not isinstance(k, str):
                raise ModelFileError(file, f"{field}[{k!r}]", f"key of type {type(k).__name__}", "string keys")
            out[k] = to_json(v, file, f"{field}[{k!r}]")
        return out
    if isinstance(value, (list, tuple)):
        return [to_json(v, file, f"{field}[{i}]") for i, v in enumerate(value)]
    hint = "; convert arrays with .tolist()" if isinstance(value, np.ndarray) else ""
    raise ModelFileError(file, field, f"object of type {type(value).__name__}",
                         "JSON values: dict, list, str, int, finite float, bool, None" + hint)
