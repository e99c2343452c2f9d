"""Atomic file writes: a temporary sibling, then ``os.replace`` over the target.

A failed or interrupted write leaves the target as it was (or absent) and no temporary
file behind. The new file gets the target's permissions when it replaces one, else the
usual ``0o666 & ~umask``, so reports and models stay readable by a web server.
"""
from __future__ import annotations

import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator


def _default_mode() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


@contextmanager
def atomic_path(target, *, fsync: bool = True) -> Iterator[Path]:
    """Yield a temporary path beside ``target``; on success it replaces ``target``.

    Write the whole file to the yielded path (by name: matplotlib's ``savefig``, a zip
    writer, ``Path.write_bytes``). Raises whatever the writer raised, after removing the
    temporary file.
    """
    target = Path(target)
    directory = target.parent if str(target.parent) else Path(".")
    mode = (target.stat().st_mode & 0o777) if target.is_file() else _default_mode()
    fd, tmp = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
    os.close(fd)
    try:
        yield Path(tmp)
        if fsync:
            with open(tmp, "rb") as fh:
                os.fsync(fh.fileno())
        os.chmod(tmp, mode)
        os.replace(tmp, target)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def write_bytes_atomic(target, data: bytes) -> Path:
    """Write ``data`` to ``target`` atomically; returns ``Path(target)``."""
    with atomic_path(target) as tmp:
        tmp.write_bytes(data)
    return Path(target)
