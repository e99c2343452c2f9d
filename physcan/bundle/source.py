"""Read-only access to the files of a bundle stored as a directory or a ``.zip``.

A zip may hold the bundle at its root or inside one top-level folder. Names are
bundle-relative POSIX paths. Nothing here writes to disk.
"""
from __future__ import annotations

import zipfile
from pathlib import Path, PurePosixPath

from physcan.errors import BundleError
from physcan.bundle import layout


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
        elif self.path.is_file() and zipfile.is_zipfile(self.path):
            self.kind = "zip"
            self._zip = zipfile.ZipFile(self.path)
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
            return self._zip.read(entry)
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
