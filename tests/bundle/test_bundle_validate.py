"""validate_bundle's summary counts what the bundle holds; bundle_hash is content-based."""
from __future__ import annotations

import json

import pytest

from physcan.bundle import bundle_hash, validate_bundle, write_bundle
from physcan.errors import BundleError


def test_summary_counts_every_modality(bundle_dir):
    s = validate_bundle(bundle_dir)
    json.dumps(s)  # JSON-ready for `physcan bundle validate --json`
    assert s["format"] == "directory" and s["object"] == "octa" and s["schema_version"] == "1.0"
    assert s["geometry"]["vertices"] == [6, 18] and s["geometry"]["faces"] == [8, 32]
    assert s["deformation"]["probes"] == 2 and s["deformation"]["flow_views"] == [0, 1]
    assert s["deformation"]["fixed_vertices"] == 2
    assert s["contact_texture"] == {"rubs": 2, "rubbed_vertices": 2, "samples": 80}
    assert s["sound"]["pings"] == 3 and s["sound"]["pinged_vertices"] == 2
    assert s["sound"]["background_s"] == pytest.approx(0.1)
    assert "force_sensor" in s["instruments"] and "microphone" in s["instruments"]
    assert s["files"] == 24 and s["size_bytes"] > 0
    assert s["extra_files"] == ["geometry/image_0.png", "geometry/scan_0.ply"]
    assert s["hash"] == bundle_hash(bundle_dir)


def test_validate_raises_on_a_bad_bundle(bundle_dir):
    (bundle_dir / "sound" / "background.wav").unlink()
    with pytest.raises(BundleError) as info:
        validate_bundle(bundle_dir)
    assert info.value.file == "sound/background.wav"


def test_hash_changes_with_one_byte_and_is_64_hex(bundle_dir):
    h = bundle_hash(bundle_dir)
    assert len(h) == 64 and int(h, 16) >= 0
    csv = bundle_dir / "sound" / "pings.csv"
    csv.write_bytes(csv.read_bytes().replace(b"0.001", b"0.002", 1))
    assert bundle_hash(bundle_dir) != h


def test_extra_must_be_bytes_at_a_safe_path(bundle, tmp_path):
    from dataclasses import replace
    for extra in ({"../escape.txt": b"x"}, {"notes.txt": "text, not bytes"},
                  {"sound/pings.csv": b"collides with a record file"}):
        with pytest.raises(BundleError):
            write_bundle(replace(bundle, extra=extra), tmp_path / "b")
    assert list(tmp_path.iterdir()) == []
