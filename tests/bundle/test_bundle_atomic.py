"""A failed write leaves an existing bundle untouched and no temporary files; reading
never writes."""
from __future__ import annotations

import copy
import os
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import physcan.bundle.write as write_module
from physcan.bundle import bundle_hash, read_bundle, validate_bundle, write_bundle
from physcan.errors import BundleError


def snapshot(root: Path) -> dict:
    """Every path under ``root`` with its size and mtime (ns)."""
    return {p.relative_to(root).as_posix(): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in sorted(root.rglob("*"))}


def bad_units(bundle):
    m = copy.deepcopy(bundle.manifest)
    m["units"]["length"] = "mm"
    return replace(bundle, manifest=m)


def test_invalid_manifest_leaves_the_existing_bundle_unchanged(bundle, bundle_dir):
    before, digest = snapshot(bundle_dir.parent), bundle_hash(bundle_dir)
    with pytest.raises(BundleError) as info:
        write_bundle(bad_units(bundle), bundle_dir)
    assert (info.value.file, info.value.field) == ("bundle.json", "$.units.length")
    assert snapshot(bundle_dir.parent) == before and bundle_hash(bundle_dir) == digest


def test_unreadable_record_is_refused_before_touching_disk(bundle, tmp_path):
    p = bundle.deformation.probes[0]
    force = p.force_raw.copy()
    force[2, 0] = np.nan
    probes = (replace(p, force_raw=force),) + bundle.deformation.probes[1:]
    bad = replace(bundle, deformation=replace(bundle.deformation, probes=probes))
    with pytest.raises(BundleError) as info:
        write_bundle(bad, tmp_path / "b")
    assert (info.value.file, info.value.field) == ("deformation/probe_0000_force.npy",
                                                   "row 2, column 1 (Fx)")
    assert list(tmp_path.iterdir()) == []


def test_exception_mid_write_leaves_existing_bundle_and_no_temp_dirs(bundle, bundle_dir, monkeypatch):
    other = replace(bundle, manifest={**bundle.manifest, "object": {"name": "other"}})
    before, digest = snapshot(bundle_dir.parent), bundle_hash(bundle_dir)
    calls = []
    real = write_module._write_file

    def failing(path, data):
        calls.append(path)
        if len(calls) == 5:
            raise OSError("disk full (injected)")
        real(path, data)

    monkeypatch.setattr(write_module, "_write_file", failing)
    with pytest.raises(OSError, match="injected"):
        write_bundle(other, bundle_dir)
    assert len(calls) == 5
    assert snapshot(bundle_dir.parent) == before and bundle_hash(bundle_dir) == digest


def test_failed_swap_puts_the_old_bundle_back(bundle, bundle_dir, monkeypatch):
    other = replace(bundle, manifest={**bundle.manifest, "object": {"name": "other"}})
    before, digest = sorted(os.listdir(bundle_dir.parent)), bundle_hash(bundle_dir)
    real = os.rename

    def failing(src, dst):
        if Path(src).name.endswith(".tmp"):
            raise OSError("rename failed (injected)")
        real(src, dst)

    monkeypatch.setattr(write_module.os, "rename", failing)
    with pytest.raises(OSError, match="injected"):
        write_bundle(other, bundle_dir)
    monkeypatch.undo()
    assert sorted(os.listdir(bundle_dir.parent)) == before and bundle_hash(bundle_dir) == digest


def test_exception_mid_zip_write_leaves_existing_zip(bundle, tmp_path, monkeypatch):
    target = write_bundle(bundle, tmp_path / "b.zip")
    data = target.read_bytes()
    other = replace(bundle, manifest={**bundle.manifest, "object": {"name": "other"}})

    def failing(*args, **kwargs):
        raise OSError("zip failed (injected)")

    monkeypatch.setattr(write_module.zipfile.ZipFile, "writestr", failing)
    with pytest.raises(OSError, match="injected"):
        write_bundle(other, target)
    assert target.read_bytes() == data and os.listdir(tmp_path) == ["b.zip"]


def test_replacing_a_bundle_swaps_in_the_new_one(bundle, bundle_dir):
    other = replace(bundle, manifest={**bundle.manifest, "object": {"name": "other"}})
    write_bundle(other, bundle_dir)
    assert read_bundle(bundle_dir).name == "other"
    assert os.listdir(bundle_dir.parent) == [bundle_dir.name]


def test_refuses_to_replace_a_directory_that_is_not_a_bundle(bundle, tmp_path):
    (tmp_path / "precious").mkdir()
    (tmp_path / "precious" / "thesis.tex").write_text("x")
    with pytest.raises(FileExistsError):
        write_bundle(bundle, tmp_path / "precious")
    assert os.listdir(tmp_path / "precious") == ["thesis.tex"]
    assert os.listdir(tmp_path) == ["precious"]


def test_reading_and_validating_never_write(bundle, bundle_dir, tmp_path):
    z = write_bundle(bundle, tmp_path / "b.zip")
    before = snapshot(tmp_path)
    read_bundle(bundle_dir), read_bundle(z), validate_bundle(bundle_dir), bundle_hash(z)
    assert snapshot(tmp_path) == before
