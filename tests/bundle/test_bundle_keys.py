"""One declaration per key: every manifest key physcan's source reads is declared in the
JSON Schema (with its meaning, and unit/default where it has them), read keys are listed
in docs/bundle.md's key table, and the one accessor refuses undeclared keys."""
from pathlib import Path

import pytest

from manifest_reads import direct_reads, direct_reads_in, manifest_reads, reads_in
from physcan.bundle.keys import key_schema, manifest_key, probe_position_noise_m

ROOT = Path(__file__).resolve().parents[2]
READS = manifest_reads(ROOT / "physcan")


def leaf_keys():
    """Read keys that hold values (not objects with declared members)."""
    return sorted(k for k in READS if "properties" not in key_schema(k))


def test_the_scanner_sees_reads_through_chains_variables_and_the_accessor():
    src = ('def f(bundle, manifest):\n'
           '    fs = manifest["instruments"]["force_sensor"]\n'
           '    x = fs["gain"], bundle.manifest.get("plan", {}).get("sound", {}).get("holdout")\n'
           '    manifest["geometry"] = 1\n'
           '    return manifest_key(manifest, "a.b")\n')
    assert reads_in(src) == {"instruments", "instruments.force_sensor", "instruments.force_sensor.gain",
                             "plan", "plan.sound", "plan.sound.holdout", "a.b"}


def test_the_scanner_tells_a_direct_read_from_one_through_the_accessor():
    src = ('def f(bundle):\n'
           '    m = bundle.manifest\n'
           '    pinger = manifest_key(m, "instruments.pinger")\n'
           '    a = manifest_key(m, "plan.sound.holdout")\n'
           '    return a, pinger.get("trigger_s"), m["plan"]["geometry"]\n')
    assert direct_reads_in(src) == {("instruments.pinger.trigger_s", 5), ("plan", 5), ("plan.geometry", 5)}
    assert {"plan.sound.holdout", "instruments.pinger.trigger_s", "plan.geometry"} <= reads_in(src)


def test_outside_the_bundle_reader_the_manifest_is_read_only_through_the_accessor():
    """A new ``manifest.get(...)`` / ``manifest["…"]`` anywhere in physcan but physcan/bundle/
    fails here: read it with ``physcan.bundle.keys.manifest_key`` and declare the key."""
    direct = direct_reads(ROOT / "physcan")
    assert not direct, f"read these through physcan.bundle.keys.manifest_key: {direct}"


def test_every_key_the_code_reads_is_declared_in_the_schema():
    undeclared = {}
    for key, where in READS.items():
        try:
            key_schema(key)
        except KeyError:
            undeclared[key] = sorted(where)
    assert not undeclared, f"declare these in bundle-1.0.schema.json: {undeclared}"


def test_every_read_key_has_a_meaning():
    missing = [k for k in leaf_keys() if not key_schema(k).get("description")]
    assert not missing, f"add a description to: {missing}"


def test_the_docs_key_table_lists_every_read_key_with_its_unit_and_default():
    rows = {line.split("|")[1].strip().strip("`"): line
            for line in (ROOT / "docs" / "bundle.md").read_text("utf-8").splitlines()
            if line.startswith("| `") and line.count("|") >= 5}
    missing = [k for k in leaf_keys() if k not in rows]
    assert not missing, f"docs/bundle.md's key table misses: {missing}"
    for k in leaf_keys():
        node, cells = key_schema(k), [c.strip() for c in rows[k].split("|")[2:4]]
        assert cells[0] == node.get("unit", "—"), (k, cells)
        assert cells[1] == (repr(node["default"]) if "default" in node else "—"), (k, cells)


def test_the_accessor_refuses_an_undeclared_key_and_gives_the_schema_default():
    with pytest.raises(KeyError, match="instruments.rubber.noise"):
        manifest_key({}, "instruments.rubber.noise")
    assert manifest_key({}, "plan.contact_texture.holdout") == []
    assert manifest_key({"plan": {"contact_texture": {"holdout": [3]}}}, "plan.contact_texture.holdout") == [3]
    assert manifest_key({}, "instruments.force_sensor.noise_std") is None
    assert probe_position_noise_m({"instruments": {"probe_position": {"noise_std_m": 2e-5},
                                                   "rubber": {"position_noise_m": 1e-5}}}) == 2e-5
