"""One accessor for the manifest keys an estimator reads, each declared in the JSON Schema.

``manifest_key(manifest, "instruments.force_sensor.noise_std")`` walks the schema
(``schema/bundle-<version>.schema.json``) along the dotted path before it reads the
manifest, so a key the schema does not declare cannot be read by mistake: it raises
``KeyError`` (a programming error, caught by the tests). A key absent from the manifest
gives the schema's ``default`` (or the caller's). Each declared key carries its
``description`` (meaning), ``unit`` and ``default`` in the schema; docs/bundle.md lists
them (tests/bundle/test_bundle_keys.py checks both).
"""
from __future__ import annotations

from physcan.bundle import layout
from physcan.bundle.manifest import load_schema

_NO_DEFAULT = object()


def _resolve(node: dict, schema: dict) -> dict:
    while "$ref" in node and node["$ref"].startswith("#/$defs/"):
        node = {**schema["$defs"][node["$ref"].split("/")[-1]],
                **{k: v for k, v in node.items() if k != "$ref"}}
    return node


def key_schema(path: str, version: str = layout.SCHEMA_VERSION) -> dict:
    """The schema node declaring the dotted manifest key ``path`` (e.g. ``plan.sound.holdout``).

    Raises
    ------
    KeyError
        If the schema does not declare every step of ``path``.
    """
    schema = load_schema(version)
    node = schema
    for i, part in enumerate(path.split(".")):
        props = _resolve(node, schema).get("properties", {})
        if part not in props:
            raise KeyError(f"manifest key {path!r} is not declared in bundle-{version}.schema.json "
                           f"(no {part!r} under {'.'.join(path.split('.')[:i]) or 'the top level'})")
        node = _resolve(props[part], schema)
    return node


def manifest_key(manifest: dict, path: str, default: object = _NO_DEFAULT) -> object:
    """The value of the declared dotted key ``path`` in ``manifest``.

    A missing key (or a missing parent object) gives ``default`` when given, else the
    schema's ``default`` (None if it has none).
    """
    node = key_schema(path, manifest.get("schema_version", layout.SCHEMA_VERSION)
                      if manifest.get("schema_version") in layout.SCHEMA_VERSIONS else layout.SCHEMA_VERSION)
    value = manifest
    for part in path.split("."):
        if not isinstance(value, dict) or part not in value:
            return node.get("default") if default is _NO_DEFAULT else default
        value = value[part]
    return value


def probe_position_noise_m(manifest: dict) -> float:
    """σ of a recorded tip position coordinate, m: ``instruments.probe_position.noise_std_m``,
    else the deprecated ``instruments.rubber.position_noise_m``, else 0."""
    sigma = manifest_key(manifest, "instruments.probe_position.noise_std_m", None)
    if sigma is None:
        sigma = manifest_key(manifest, "instruments.rubber.position_noise_m")
    return float(sigma)


def pinger_trigger_sample(manifest: dict, sample_rate_hz: float) -> int:
    """Index of the strike's start in every ping WAV: ``instruments.pinger.trigger_sample``,
    else ``round(instruments.pinger.trigger_s · sample_rate_hz)`` (``trigger_s`` defaults to 0)."""
    trig = manifest_key(manifest, "instruments.pinger.trigger_sample")
    if trig is None:
        trig = round(float(manifest_key(manifest, "instruments.pinger.trigger_s")) * float(sample_rate_hz))
    return int(trig)
