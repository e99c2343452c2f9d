"""bundle.json: parse, encode and check against the versioned JSON Schema
(``schema/bundle-<version>.schema.json``, draft 2020-12)."""
from __future__ import annotations

import json
from functools import lru_cache
from importlib import resources

import jsonschema
import numpy as np

from physcan.errors import BundleError
from physcan.bundle import layout
from physcan.limits import JSONLimitError, loads_json_limited

_UNIT_HINTS = {
    "mm": "lengths are in metres: divide millimetres by 1000",
    "cm": "lengths are in metres: divide centimetres by 100",
    "in": "lengths are in metres: 1 in = 0.0254 m",
    "lbf": "forces are in newtons: 1 lbf = 4.4482216 N",
    "kgf": "forces are in newtons: 1 kgf = 9.80665 N",
    "gf": "forces are in newtons: 1 gf = 0.00980665 N",
    "mN": "forces are in newtons: divide mN by 1000",
    "N*mm": "torques are in N*m: divide N*mm by 1000",
    "Nmm": "torques are in N*m: divide N*mm by 1000",
    "Nm": "write the torque unit as exactly 'N*m'",
    "N.m": "write the torque unit as exactly 'N*m'",
    "ms": "times are in seconds: divide ms by 1000",
    "kHz": "frequencies are in Hz: multiply kHz by 1000",
    "kPa": "pressures are in Pa: multiply kPa by 1000",
    "g": "masses are in kg: divide grams by 1000",
    "deg": "angles are in radians: multiply degrees by pi/180",
}


@lru_cache(maxsize=None)
def load_schema(version: str = layout.SCHEMA_VERSION) -> dict:
    """The JSON Schema of bundle.json for ``version`` (one file, ``layout.SCHEMA_FILE``, for 1.x)."""
    if version not in layout.SCHEMA_VERSIONS:
        raise ValueError(f"schema version {version!r}; allowed: {', '.join(layout.SCHEMA_VERSIONS)}")
    text = resources.files("physcan.bundle.schema").joinpath(layout.SCHEMA_FILE).read_text("utf-8")
    return json.loads(text)


def _reject_constant(token: str):
    raise ValueError(f"{token} is not allowed in bundle.json (JSON has no NaN/Infinity)")


def parse_manifest(data: bytes, name: str = layout.MANIFEST) -> dict:
    """bundle.json bytes → dict; BundleError on invalid UTF-8/JSON, NaN/Infinity, or a
    document over the size or nesting limit (``physcan.limits``)."""
    try:
        manifest = loads_json_limited(data, parse_constant=_reject_constant)
    except JSONLimitError as exc:
        raise BundleError(name, f"(json {exc.field})", exc.value, exc.allowed) from None
    except (UnicodeDecodeError, ValueError) as exc:
        raise BundleError(name, "(json)", str(exc), "a UTF-8 JSON object") from None
    if not isinstance(manifest, dict):
        raise BundleError(name, "$", type(manifest).__name__, "a JSON object")
    return manifest


def _plain(x):
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.generic):
        return x.item()
    raise TypeError(f"{type(x).__name__} is not JSON serializable")


#: bundle.json keeps its first two object levels one key per line (``head`` and ``grep``
#: show each section and instrument), everything deeper on that key's line without spaces:
#: the pot's 409 KB of pretty-printed plan paths took 542 KB in all, now 267 KB.
MANIFEST_OPEN_LEVELS = 2


def _compact_json(value, depth: int) -> str:
    if isinstance(value, dict) and value and depth < MANIFEST_OPEN_LEVELS:
        pad = " " * (depth + 1)
        items = [f"{pad}{json.dumps(str(k))}: {_compact_json(value[k], depth + 1)}" for k in sorted(value)]
        return "{\n" + ",\n".join(items) + "\n" + " " * depth + "}"
    return json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=False, default=_plain)


def encode_manifest(manifest: dict) -> bytes:
    """dict → deterministic bundle.json bytes: sorted keys, the top two object levels one
    key per line (``MANIFEST_OPEN_LEVELS``), deeper values compact, a final newline.
    Any JSON reader reads it; the same manifest always gives the same bytes."""
    try:
        text = _compact_json(manifest, 0)
    except (TypeError, ValueError) as exc:
        raise BundleError(layout.MANIFEST, "(json)", str(exc),
                          "JSON values: finite numbers, strings, lists, dicts") from None
    return (text + "\n").encode("utf-8")


def manifest_to_plain(manifest: dict) -> dict:
    """A deep copy of ``manifest`` with numpy values turned into JSON types."""
    return json.loads(encode_manifest(manifest))


def check_manifest(manifest: dict, name: str = layout.MANIFEST) -> None:
    """Raise BundleError for an unknown schema or version, a non-SI unit (with a
    conversion hint) or any schema violation (field = its JSON path, e.g. ``$.units.length``)."""
    if manifest.get("schema") != layout.SCHEMA_NAME:
        raise BundleError(name, "$.schema", manifest.get("schema"), repr(layout.SCHEMA_NAME))
    version = manifest.get("schema_version")
    if version not in layout.SCHEMA_VERSIONS:
        hint = ("the version is a JSON string: write it in quotes" if not isinstance(version, str)
                else "this physcan reads only the versions listed; upgrade physcan or "
                     "write the bundle with a listed version")
        raise BundleError(name, "$.schema_version", version,
                          ", ".join(f'"{v}" (a string)' for v in layout.SCHEMA_VERSIONS), hint)
    units = manifest.get("units")
    if isinstance(units, dict):
        for key, unit in units.items():
            si = layout.SI_UNITS.get(key)
            if si is not None and unit != si:
                raise BundleError(name, f"$.units.{key}", unit, repr(si),
                                  _UNIT_HINTS.get(str(unit), f"physcan reads SI only: convert "
                                                  f"{key} values to {si} before writing"))
    validator = jsonschema.Draft202012Validator(load_schema(version))
    errors = sorted(validator.iter_errors(manifest),
                    key=lambda e: (len(list(e.absolute_path)), list(map(str, e.absolute_path))))
    if errors:
        err = jsonschema.exceptions.best_match(errors)
        value = err.instance
        if isinstance(value, dict) or len(repr(value)) > 200:
            value = f"<{'object' if isinstance(value, dict) else type(value).__name__}>"
        raise BundleError(name, err.json_path, value, f"schema bundle-{version}: {err.message}",
            f"{len(errors)} schema violation(s) in all" if len(errors) > 1 else "")
