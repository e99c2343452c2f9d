"""Read-only access to the files of a bundle stored as a directory or a ``.zip``.

A zip may hold the bundle at its root or inside one top-level folder. Names are
bundle-relative POSIX paths. Nothing here writes to disk.

A zip's central directory is checked before any member is read (``check_zip_members``):
member count, each member's uncompressed size, the total, the compression ratio
(``physcan.limits.ZipLimits``, configurable through ``PHYSCAN_ZIP_*``), and no symbolic
links. A member whose data does not match its declared size or CRC is a BundleError, never
more than the declared size in memory. In a bundle directory, a file that resolves (through
a symbolic link) outside the directory is refused, and the files' sizes on disk are checked
against the same limits before any file — bundle.json first among them — is read.
"""
from __future__ import annotations

import stat
import zipfile
import zlib
from pathlib import Path, PurePosixPath

from physcan.errors import BundleError
from physcan.bundle import layout
from physcan.limits import ZipLimits, zip_limits


def check_zip_members(path, infos, limits: ZipLimits | None = None) -> int:
    """Check a zip's members (``zipfile.ZipInfo`` list) against ``limits``; their total
    uncompressed size in bytes.

    Raises
    ------
    BundleError
        Naming the zip, the member and the limit (with its environment variable) for too
        many members, a member or a total over the size limit, a member over the ratio
        limit (a zip bomb), or a symbolic-link member.
    """
    limits = limits or zip_limits()
    file = str(path)
    if len(infos) > limits.max_entries:
        raise BundleError(file, "(zip members)", len(infos),
                          f"≤ {limits.max_entries} members (PHYSCAN_ZIP_MAX_ENTRIES)")
    total = 0
    for info in infos:
        if info.create_system == 3 and stat.S_ISLNK(info.external_attr >> 16):
            raise BundleError(file, "(member)", info.filename, "regular files and folders",
                              "symbolic links are refused: zip the files themselves (no zip -y)")
        size = info.file_size
        if size > limits.max_entry_bytes:
            raise BundleError(file, f"(member {info.filename}) uncompressed size", f"{size} bytes",
                              f"≤ {limits.max_entry_bytes} bytes (PHYSCAN_ZIP_MAX_ENTRY_BYTES)")
        ratio = size / max(info.compress_size, 1)
        if size > limits.ratio_floor_bytes and ratio > limits.max_ratio:
            raise BundleError(file, f"(member {info.filename}) compression ratio", f"{ratio:.0f}",
                              f"≤ {limits.max_ratio:g} for members over {limits.ratio_floor_bytes} bytes "
                              "(PHYSCAN_ZIP_MAX_RATIO)", "a zip bomb, or data that is almost all zeros")
        total += size
    if total > limits.max_total_bytes:
        raise BundleError(file, "(zip) total uncompressed size", f"{total} bytes",
                          f"≤ {limits.max_total_bytes} bytes (PHYSCAN_ZIP_MAX_TOTAL_BYTES)")
    return total


def check_directory_files(path, sizes: dict, limits: ZipLimits | None = None) -> int:
    """Check a bundle directory's files ``{name: bytes on disk}`` against the zip limits
    (count, each file's size, the total) before any is read; their total size in bytes.

    Raises
    ------
    BundleError
        Naming the directory, the file and the limit (with its environment variable).
    """
    limits = limits or zip_limits()
    if len(sizes) > limits.max_entries:
        raise BundleError(str(path), "(files)", len(sizes), f"≤ {limits.max_entries} files (PHYSCAN_ZIP_MAX_ENTRIES)")
    for name, size in sizes.items():
        if size > limits.max_entry_bytes:
            raise BundleError(str(path), f"(file {name}) size", f"{size} bytes",
                              f"≤ {limits.max_entry_bytes} bytes (PHYSCAN_ZIP_MAX_ENTRY_BYTES)")
    total = sum(sizes.values())
    if total > limits.max_total_bytes:
        raise BundleError(str(path), "(directory) total size", f"{total} bytes",
                          f"≤ {limits.max_total_bytes} bytes (PHYSCAN_ZIP_MAX_TOTAL_BYTES)")
    return total


def _safe(name: str) -> bool:
    p = PurePosixPath(name)
    return bool(name) and not p.is_absolute() and ".." not in p.parts and "\\" not in name \
        and ":" not in name


class BundleSource:
    """The files of one bundle. ``names`` (sorted tuple of str); ``read(name) -> bytes``."""

    def __init__(self, path, files: dict | None = None):
        self.path = Path(path)
        self._zip = None
        if files is not None:  # an in-memory bundle {name: bytes}, used to check a write
            self.kind = "memory"
            self._files = dict(files)
        elif self.path.is_dir():
            self.kind = "directory"
            self._files = {p.relative_to(self.path).as_posix(): p
                           for p in self.path.rglob("*") if p.is_file()}
            self._zip = None
            root = self.path.resolve()
            for name, p in self._files.items():
                if root not in p.resolve().parents:
                    raise BundleError(str(self.path), "(file)", name, "files inside the bundle directory",
                                      f"it is a symbolic link to {p.resolve()}, outside the bundle")
            check_directory_files(self.path, {name: p.stat().st_size for name, p in self._files.items()})
        elif self.path.is_file() and zipfile.is_zipfile(self.path):
            self.kind = "zip"
            try:
                self._zip = zipfile.ZipFile(self.path)
            except (zipfile.BadZipFile, OSError, ValueError) as exc:
                raise BundleError(str(self.path), "(zip)", str(exc), "a readable zip archive") from None
            check_zip_members(self.path, self._zip.infolist())
            members = {i.filename: i for i in self._zip.infolist() if not i.is_dir()}
            prefix = self._zip_prefix(members)
            self._files = {n[len(prefix):]: i for n, i in members.items() if n.startswith(prefix)}
        elif self.path.exists():
            raise BundleError(str(self.path), "(path)", self.path.name,
                              "a bundle directory or a .zip of one",
                              "the file is neither a directory nor a zip archive")
        else:
            raise BundleError(str(self.path), "(path)", str(self.path),
                              "an existing bundle directory or .zip", "the path does not exist")
        for name in self._files:
            if not _safe(name):
                raise BundleError(str(self.path), "(member)", name,
                                  "relative POSIX paths inside the bundle (no '..')")
        self.names = tuple(sorted(self._files))

    def _zip_prefix(self, members: dict) -> str:
        if layout.MANIFEST in members:
            return ""
        tops = {n.split("/", 1)[0] for n in members}
        if len(tops) == 1:
            top = next(iter(tops))
            if f"{top}/{layout.MANIFEST}" in members:
                return top + "/"
        return ""

    def exists(self, name: str) -> bool:
        return name in self._files

    def read(self, name: str, referenced_by: str = "") -> bytes:
        """The bytes of ``name``; a BundleError naming the file (and, if given, the
        ``"file: field"`` that references it) if it is missing."""
        if name not in self._files:
            raise BundleError(name, f"(file) referenced by {referenced_by or '?'}", name,
                              "a file present in the bundle",
                              f"the bundle at {self.path} has no such file")
        entry = self._files[name]
        if self.kind == "memory":
            return entry
        if self._zip is not None:
            try:    # zipfile stops at the declared size, then checks the CRC
                return self._zip.read(entry)
            except (zipfile.BadZipFile, zlib.error, NotImplementedError, RuntimeError, EOFError) as exc:
                raise BundleError(str(self.path), f"(member {entry.filename})", str(exc),
                                  "a member whose data matches its declared size and CRC") from None
        return entry.read_bytes()

    def size(self, name: str) -> int:
        entry = self._files[name]
        if self.kind == "memory":
            return len(entry)
        return entry.file_size if self._zip is not None else entry.stat().st_size

    def close(self) -> None:
        if self._zip is not None:
            self._zip.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
