"""A content-addressed blob store on disk: a file's name is its sha256.

``DIR/blobs/ab/cdef…`` holds the bytes whose SHA-256 is ``abcdef…``. A blob is written once
(the same bytes uploaded twice, or a model fitted twice from the same bundle, are stored
once), through a temporary file in ``DIR/blobs/tmp/`` that is fsynced and then renamed into
place, so a reader never sees half a file and a killed writer leaves only a temporary file
(removed by ``clean_temporary``). ``open_verified`` re-hashes a blob before handing it out: a
file damaged on disk is an error, never served.
"""
from __future__ import annotations

import hashlib
import os
import re
import shutil
import tempfile
from pathlib import Path
from typing import BinaryIO, Iterable

CHUNK = 1 << 20
_HEX64 = re.compile(r"[0-9a-f]{64}")


class BlobError(OSError):
    """A blob that is missing or whose bytes no longer match its sha256."""


class SizeLimitExceeded(ValueError):
    """More bytes than the limit given to ``put_stream``."""


class BlobStore:
    """Blobs under ``root`` (created if missing)."""

    def __init__(self, root):
        self.root = Path(root)
        self.tmp = self.root / "tmp"
        self.tmp.mkdir(parents=True, exist_ok=True)

    def path(self, sha256: str) -> Path:
        if not _HEX64.fullmatch(sha256 or ""):
            raise ValueError(f"blob id {sha256!r}; allowed: 64 lowercase hex digits (a sha256)")
        return self.root / sha256[:2] / sha256[2:]

    def exists(self, sha256: str) -> bool:
        return self.path(sha256).is_file()

    def writer(self, limit: int | None = None) -> "BlobWriter":
        """A writer for one new blob: ``write(chunk)`` …, then ``commit() -> (sha256, size)``
        or ``abort()``."""
        return BlobWriter(self, limit)

    def put_chunks(self, chunks: Iterable[bytes], limit: int | None = None) -> tuple[str, int]:
        """Store the bytes of ``chunks``; ``(sha256, size)``. Raises SizeLimitExceeded (and
        stores nothing) past ``limit`` bytes."""
        w = self.writer(limit)
        try:
            for chunk in chunks:
                w.write(chunk)
            return w.commit()
        finally:
            w.abort()

    def put_file(self, path) -> tuple[str, int]:
        """Store a copy of the file at ``path``; ``(sha256, size)``."""
        with open(path, "rb") as f:
            return self.put_chunks(iter(lambda: f.read(CHUNK), b""))

    def adopt(self, path, sha256: str | None = None, size: int | None = None) -> tuple[str, int]:
        """Move the finished file at ``path`` (on the store's file system, e.g. a resumable
        upload's part file) into the store, renamed into place; ``(sha256, size)``. With
        ``sha256`` and ``size`` (hashed by the caller while the bytes arrived, and already
        fsynced) the file is not read again; otherwise it is hashed and fsynced here."""
        if sha256 is None:
            digest, size = hashlib.sha256(), 0
            with open(path, "rb+") as f:
                for chunk in iter(lambda: f.read(CHUNK), b""):
                    digest.update(chunk)
                    size += len(chunk)
                os.fsync(f.fileno())
            sha256 = digest.hexdigest()
        self._place(path, sha256)
        return sha256, size

    def _place(self, tmp, sha256: str) -> None:
        """Put the finished file ``tmp`` in place as blob ``sha256`` (or drop it when the blob
        exists: then its time is renewed, which tells ``gc.collect_garbage`` that it was just
        referred to again, and if the collector took it meanwhile, ``tmp`` takes its place)."""
        target = self.path(sha256)
        try:
            os.utime(target)
            os.remove(tmp)
            return
        except FileNotFoundError:
            pass
        target.parent.mkdir(exist_ok=True)
        os.chmod(tmp, 0o644)
        os.replace(tmp, target)           # atomic: the blob appears whole or not at all

    def open_verified(self, sha256: str) -> BinaryIO:
        """The blob opened for reading, after checking that its bytes hash to ``sha256``.

        Raises
        ------
        BlobError
            If the blob is missing or damaged (its sha256 differs).
        """
        path = self.path(sha256)
        try:
            f = open(path, "rb")
        except FileNotFoundError:
            raise BlobError(f"blob {sha256}: missing from {self.root}") from None
        digest = hashlib.sha256()
        for chunk in iter(lambda: f.read(CHUNK), b""):
            digest.update(chunk)
        if digest.hexdigest() != sha256:
            f.close()
            raise BlobError(f"blob {sha256}: damaged on disk (its bytes hash to {digest.hexdigest()})")
        f.seek(0)
        return f

    def copy_verified(self, sha256: str, target) -> Path:
        """Copy the verified blob to ``target`` (e.g. a job's work directory)."""
        with self.open_verified(sha256) as src, open(target, "wb") as dst:
            shutil.copyfileobj(src, dst, CHUNK)
        return Path(target)

    def clean_temporary(self, older_than_s: float = 0.0) -> int:
        """Remove temporary files left by killed writers, those last written more than
        ``older_than_s`` s ago; how many. ``serve`` passes the GC grace, so a second server
        on the same data directory leaves another's upload in progress alone (a live writer
        keeps its file's mtime fresh); 0 removes every one (no writer may be running)."""
        import time
        before, removed = time.time() - older_than_s, 0
        for p in self.tmp.glob("*.part"):
            try:
                if older_than_s and p.stat().st_mtime > before:
                    continue
            except FileNotFoundError:
                continue
            p.unlink(missing_ok=True)
            removed += 1
        return removed


class BlobWriter:
    """One blob being written: a temporary file, hashed as it grows (``BlobStore.writer``)."""

    def __init__(self, store: BlobStore, limit: int | None):
        self.store, self.limit, self.size = store, limit, 0
        self._digest = hashlib.sha256()
        fd, self._tmp = tempfile.mkstemp(dir=store.tmp, suffix=".part")
        self._out = os.fdopen(fd, "wb")

    def write(self, chunk: bytes) -> None:
        self.size += len(chunk)
        if self.limit is not None and self.size > self.limit:
            raise SizeLimitExceeded(f"more than {self.limit} bytes")
        self._digest.update(chunk)
        self._out.write(chunk)

    def write_all(self, pieces: Iterable[bytes]) -> None:
        """``write`` each of ``pieces`` (one call for a batch, e.g. from a thread pool)."""
        for piece in pieces:
            self.write(piece)

    def commit(self) -> tuple[str, int]:
        """fsync, then rename into place (or drop it if the same bytes are stored already)."""
        self._out.flush()
        os.fsync(self._out.fileno())
        self._out.close()
        sha256 = self._digest.hexdigest()
        self.store._place(self._tmp, sha256)
        return sha256, self.size

    def abort(self) -> None:
        """Remove the temporary file (after a commit: nothing left to do)."""
        if not self._out.closed:
            self._out.close()
        if os.path.exists(self._tmp):
            os.remove(self._tmp)
