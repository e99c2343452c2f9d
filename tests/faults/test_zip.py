"""Zip bundles: sizes, ratio and member kinds checked on the central directory before any
member is read (physcan/bundle/source.py, limits in physcan/limits.py)."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile

import pytest
from faults_helpers import REPO, assert_clean_exit_2, run_physcan

from physcan.bundle.source import BundleSource
from physcan.errors import BundleError

MANIFEST = json.dumps({"schema": "physcan-bundle", "schema_version": "1.0"}).encode()


def _zeros_zip(path, name: str, size: int, chunk: int = 1 << 22):
    """A zip with bundle.json and ``name`` holding ``size`` zero bytes, written in chunks."""
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("bundle.json", MANIFEST)
        info = zipfile.ZipInfo(name)
        info.compress_type = zipfile.ZIP_DEFLATED
        with zf.open(info, "w", force_zip64=size > 2**31) as f:
            zero = bytes(chunk)
            for start in range(0, size, chunk):
                f.write(zero[:min(chunk, size - start)])
    return path


def test_a_zip_bomb_is_refused_before_extraction_with_bounded_memory(tmp_path):
    """256 MiB of zeros in a ~250 kB zip: refused on its ratio; the process's peak memory
    stays far below the member's size (nothing was decompressed)."""
    bomb = _zeros_zip(tmp_path / "bomb.zip", "sound/ping_0.wav", 256 << 20)
    assert bomb.stat().st_size < 2 << 20
    code = ("import resource, sys\nfrom physcan.bundle.source import BundleSource\n"
            "before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss\n"
            "try:\n    BundleSource(sys.argv[1])\nexcept ValueError as e:\n    print('refused:', e)\n"
            "print('grew_kB', resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - before)\n")
    proc = subprocess.run([sys.executable, "-c", code, str(bomb)], capture_output=True, text=True,
                          timeout=120, cwd=REPO)
    assert "refused:" in proc.stdout and "compression ratio" in proc.stdout, proc.stdout + proc.stderr
    grew_kb = int(proc.stdout.split("grew_kB")[1])
    assert grew_kb < 32 * 1024, f"peak memory grew {grew_kb} kB while refusing a 256 MiB member"


def test_a_member_over_the_entry_limit_exits_2_naming_member_and_limit(tmp_path, monkeypatch):
    monkeypatch.setenv("PHYSCAN_ZIP_MAX_ENTRY_BYTES", str(1 << 20))
    z = tmp_path / "big.zip"
    with zipfile.ZipFile(z, "w", zipfile.ZIP_STORED) as zf:
        zf.writestr("bundle.json", MANIFEST)
        zf.writestr("geometry/scan_0.ply", os.urandom(2 << 20))
    for command in (["bundle", "validate", z], ["fit", z, "--out", tmp_path / "m.glb"]):
        assert_clean_exit_2(run_physcan(*command), "big.zip", "(member geometry/scan_0.ply) uncompressed size",
                            "2097152 bytes", "≤ 1048576 bytes (PHYSCAN_ZIP_MAX_ENTRY_BYTES)")
    assert not (tmp_path / "m.glb").exists()


def test_the_total_uncompressed_size_is_limited(tmp_path, monkeypatch):
    monkeypatch.setenv("PHYSCAN_ZIP_MAX_TOTAL_BYTES", str(3 << 20))
    z = tmp_path / "many.zip"
    with zipfile.ZipFile(z, "w", zipfile.ZIP_STORED) as zf:
        zf.writestr("bundle.json", MANIFEST)
        for i in range(4):
            zf.writestr(f"sound/ping_{i}.wav", os.urandom(1 << 20))
    with pytest.raises(BundleError, match=r"total uncompressed size.*≤ 3145728 bytes"):
        BundleSource(z)


def test_too_many_members_are_refused(tmp_path, monkeypatch):
    monkeypatch.setenv("PHYSCAN_ZIP_MAX_ENTRIES", "10")
    z = tmp_path / "many.zip"
    with zipfile.ZipFile(z, "w") as zf:
        for i in range(11):
            zf.writestr(f"f{i}.txt", b"x")
    with pytest.raises(BundleError, match=r"≤ 10 members \(PHYSCAN_ZIP_MAX_ENTRIES\)"):
        BundleSource(z)


def test_a_symlink_member_is_refused(tmp_path):
    z = tmp_path / "link.zip"
    with zipfile.ZipFile(z, "w") as zf:
        zf.writestr("bundle.json", MANIFEST)
        link = zipfile.ZipInfo("geometry/scan_0.ply")
        link.create_system = 3
        link.external_attr = (0o120777) << 16          # S_IFLNK: the data is the link target
        zf.writestr(link, "/etc/passwd")
    assert_clean_exit_2(run_physcan("bundle", "validate", z), "link.zip", "geometry/scan_0.ply",
                        "symbolic links are refused")


def _declare_size(z, size: int) -> None:
    """Make the last member of the zip ``z`` declare ``size`` uncompressed bytes."""
    data = bytearray(z.read_bytes())
    for sig, offset in ((b"PK\x03\x04", 22), (b"PK\x01\x02", 24)):
        at = data.rfind(sig)                        # the member's headers (it comes last)
        data[at + offset:at + offset + 4] = size.to_bytes(4, "little")
    z.write_bytes(bytes(data))


def test_a_member_declaring_2_gib_is_refused_under_the_default_limits(tmp_path):
    z = _zeros_zip(tmp_path / "huge.zip", "sound/ping_0.wav", 1 << 20)
    _declare_size(z, 2**31)
    assert_clean_exit_2(run_physcan("bundle", "validate", z), "(member sound/ping_0.wav) uncompressed size",
                        "2147483648 bytes", "≤ 1073741824 bytes")


def test_a_member_that_lies_about_its_size_is_refused_when_read(tmp_path):
    """Declared 1,000 bytes, 4 MiB of data: zipfile stops at the declared size and the CRC fails."""
    z = _zeros_zip(tmp_path / "liar.zip", "sound/ping_0.wav", 4 << 20)
    _declare_size(z, 1000)
    with BundleSource(z) as src:
        with pytest.raises(BundleError, match=r"member sound/ping_0.wav.*declared size and CRC"):
            src.read("sound/ping_0.wav")


def test_a_corrupt_zip_is_a_bundle_error(tmp_path):
    z = _zeros_zip(tmp_path / "cut.zip", "a.bin", 1000)
    data = z.read_bytes()
    z.write_bytes(data[:40] + data[-22:])           # a central directory pointing nowhere
    run = run_physcan("bundle", "validate", z)
    assert run.exception is None and run.returncode == 2, run.output


def test_a_symlink_out_of_a_bundle_directory_is_refused(tmp_path):
    b = tmp_path / "b.bundle"
    b.mkdir()
    (b / "bundle.json").write_bytes(MANIFEST)
    (tmp_path / "secret.txt").write_text("password")
    os.symlink(tmp_path / "secret.txt", b / "notes.txt")
    with pytest.raises(BundleError, match="symbolic link to .*secret.txt, outside the bundle"):
        BundleSource(b)


def test_a_directory_bundle_s_sizes_are_checked_before_bundle_json_is_read(tmp_path, monkeypatch):
    """The directory form gets the zip's size limits too, on the sizes on disk, before any
    file is opened: a 2 MiB bundle.json over a 1 MiB limit is refused unread."""
    d = tmp_path / "big.bundle"
    d.mkdir()
    (d / "bundle.json").write_bytes(b" " * (2 << 20))
    monkeypatch.setenv("PHYSCAN_ZIP_MAX_ENTRY_BYTES", str(1 << 20))
    opened = []
    real = type(d).read_bytes
    monkeypatch.setattr(type(d), "read_bytes", lambda self: opened.append(self.name) or real(self))
    with pytest.raises(BundleError, match=r"\(file bundle.json\) size.*PHYSCAN_ZIP_MAX_ENTRY_BYTES"):
        BundleSource(d)
    assert opened == []
    monkeypatch.setenv("PHYSCAN_ZIP_MAX_ENTRY_BYTES", str(4 << 20))
    monkeypatch.setenv("PHYSCAN_ZIP_MAX_TOTAL_BYTES", str(1 << 20))
    with pytest.raises(BundleError, match=r"total size.*PHYSCAN_ZIP_MAX_TOTAL_BYTES"):
        BundleSource(d)
