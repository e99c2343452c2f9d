"""Readers check sizes and structure before trusting them: deep or huge JSON in bundle.json
and in a model's JSON chunk end in exit 2 naming the limit, never a RecursionError."""
from __future__ import annotations

import io
import struct

from faults_helpers import assert_clean_exit_2, listing, run_physcan

DEEP = b"[" * 100_000 + b"]" * 100_000


def _bundle_with_manifest(tmp_path, text: bytes):
    b = tmp_path / "b.bundle"
    b.mkdir()
    (b / "bundle.json").write_bytes(text)
    return b


def test_bundle_json_nested_100k_deep_exits_2_naming_the_depth_limit(tmp_path):
    b = _bundle_with_manifest(tmp_path, b'{"schema": ' + DEEP + b"}")
    for command in (["bundle", "validate", b], ["fit", b, "--out", tmp_path / "out" / "m.glb"]):
        run = run_physcan(*command)
        assert_clean_exit_2(run, "bundle.json", "(json depth)", "levels of nesting", "PHYSCAN_JSON_MAX_DEPTH")
    assert listing(tmp_path) == ["b.bundle", "b.bundle/bundle.json"]


def test_bundle_json_nested_past_the_limit_but_parseable_is_refused_too(tmp_path):
    b = _bundle_with_manifest(tmp_path, b'{"schema": ' + b"[" * 80 + b"]" * 80 + b"}")
    assert_clean_exit_2(run_physcan("bundle", "validate", b), "(json depth)", "81 levels", "≤ 64")


def test_bundle_json_over_the_size_limit_exits_2(tmp_path, monkeypatch):
    monkeypatch.setenv("PHYSCAN_JSON_MAX_BYTES", "1000")
    b = _bundle_with_manifest(tmp_path, b'{"pad": "' + b"x" * 2000 + b'"}')
    assert_clean_exit_2(run_physcan("bundle", "validate", b), "(json size)", "2011 bytes", "≤ 1000 bytes")


def test_a_bad_limit_setting_is_named(tmp_path, monkeypatch):
    monkeypatch.setenv("PHYSCAN_JSON_MAX_DEPTH", "deep")
    b = _bundle_with_manifest(tmp_path, b"{}")
    assert_clean_exit_2(run_physcan("bundle", "validate", b), "PHYSCAN_JSON_MAX_DEPTH='deep'", "a positive integer")


def test_a_model_whose_json_chunk_nests_100k_deep_exits_2(tmp_path):
    text = b'{"asset": ' + DEEP + b"}"
    text += b" " * (-len(text) % 4)
    glb = struct.pack("<4sII", b"glTF", 2, 12 + 8 + len(text)) + struct.pack("<II", len(text), 0x4E4F534A) + text
    (tmp_path / "deep.glb").write_bytes(glb)
    assert_clean_exit_2(run_physcan("info", tmp_path / "deep.glb"), "deep.glb", "JSON chunk depth", "levels of nesting")
