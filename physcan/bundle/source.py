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

import os
import stat
import zipfile
import zlib
from pathlib import Path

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
    return bool(name) and not name.startswith("/") and "\\" not in name and ":" not in name \
        and ".." not in name.split("/")


def _list_directory(path: Path) -> tuple[dict, dict]:
    """The files under the bundle directory ``path`` in one walk: ``{name: Path}`` and
    ``{name: bytes on disk}``. The root is resolved once; only a file that is a symbolic
    link (known from the directory listing, no system call) is resolved, and refused when
    it leads outside the root; linked folders are not entered. Every other path is inside
    the root by construction (issue 13: resolving each of a tiger's 5,600 files one by one
    took 13 of a 60 s read under the profiler)."""
    root = path.resolve()
    files: dict = {}
    sizes: dict = {}
    stack = [(path, "")]                   # (folder, its bundle-relative prefix)
    while stack:
        folder, prefix = stack.pop()
        with os.scandir(folder) as it:
            for entry in it:
                name = prefix + entry.name
                if entry.is_dir(follow_symlinks=False):
                    stack.append((Path(entry.path), name + "/"))
                elif entry.is_file():
                    p = Path(entry.path)
                    if entry.is_symlink() and root not in (real := p.resolve()).parents:
                        raise BundleError(str(path), "(file)", name, "files inside the bundle directory",
                                          f"it is a symbolic link to {real}, outside the bundle")
                    files[name] = p
                    sizes[name] = entry.stat().st_size
    return files, sizes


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
            self._files, sizes = _list_directory(self.path)
            check_directory_files(self.path, sizes)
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
