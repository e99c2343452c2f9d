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


def test_validate_runs_the_fits_own_preconditions(bundle_dir):
    """The octa's rubs are random numbers: validate reports exactly what the fit's
    ``check_contact_texture`` finds (the same function), errors first in the text."""
    from physcan.bundle import read_bundle
    from physcan.bundle.validate import format_validation
    from physcan.contact_texture.preconditions import check_contact_texture
    s = validate_bundle(bundle_dir)
    ct = [f.to_json() for f in check_contact_texture(read_bundle(bundle_dir))]
    assert [f for f in s["findings"] if f["code"].startswith("contact_texture.")] == ct
    assert s["errors"] == sum(f["level"] == "error" for f in s["findings"]) > 0
    assert s["checked"]["contact_texture"] == "checked"
    text = format_validation(s)
    assert "NOT fit-ready" in text and "[contact_texture.off_path]" in text and "np." not in text


def test_validate_tolerates_a_part_without_preconditions(bundle_dir, monkeypatch):
    import importlib
    real = importlib.import_module

    def fake(name, *args):
        if name == "physcan.sound.preconditions":
            raise ModuleNotFoundError(name=name)
        return real(name, *args)
    monkeypatch.setattr(importlib, "import_module", fake)
    assert validate_bundle(bundle_dir)["checked"]["sound"] == "no checks"


def test_cli_validate_exits_2_on_an_error_finding_and_0_without(bundle, tmp_path):
    from dataclasses import replace
    from typer.testing import CliRunner
    from physcan.cli import app
    bad = write_bundle(bundle, tmp_path / "bad")
    res = CliRunner().invoke(app, ["bundle", "validate", str(bad), "--json"])
    assert res.exit_code == 2 and json.loads(res.stdout)["errors"] > 0
    clean = write_bundle(replace(bundle, contact_texture=None, deformation=None, sound=None),
                         tmp_path / "clean")
    res = CliRunner().invoke(app, ["bundle", "validate", str(clean)])
    assert res.exit_code == 0 and ": valid: 0 error(s)" in res.stdout, res.stdout
    assert validate_bundle(clean)["checked"]["contact_texture"] == "absent"
