"""Output targets: checked before any work, one writer at a time, nothing left behind.

``claim_output(target, ...)`` is entered before a command does its work (a fit, a scan, a
report, a render) and:

1. creates the directory the target lives in (and its missing parents) or raises
   ``OutputError`` saying why it cannot — before a 30 s fit, not after it;
2. takes an exclusive lock on the target (``fcntl.flock`` on a hidden lock file beside it:
   ``.NAME.lock`` for a file, ``DIR/.physcan.lock`` for a directory); a second writer gets
   ``OutputError("... in use by PID 1234 ...")`` at once. Creating the lock file is also the
   writability check (it works for root, whom permission bits do not stop);
3. removes what killed runs left for this target: ``atomic_path``'s ``.NAME.xxxxxxxx.tmp``
   files and ``write_bundle``'s ``.NAME.xxxxxxxx.tmp``/``.old`` folders. Safe because the
   lock says no live writer owns them;
4. on leaving, unlinks the lock file; after a failure it also removes the directories it
   created if they are empty, so a failed run leaves no empty ``--out`` behind.

A SIGKILL releases the flock with the process; the lock file it leaves is reused and
unlinked by the next run.
"""
from __future__ import annotations

import errno
import fcntl
import os
import re
import shutil
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterator

from .errors import PhyscanError

DIR_LOCK = ".physcan.lock"


class OutputError(PhyscanError):
    """An output target that cannot be written: names the path, the reason and what is allowed."""

    def __init__(self, path, problem: str, allowed: str):
        self.path, self.problem, self.allowed = str(path), problem, allowed
        super().__init__(f"output {self.path}: {problem}; allowed: {allowed}")


@dataclass
class OutputClaim:
    """What ``claim_output`` did: the directory it writes in, the lock file, the directories
    it created (outermost first) and the leftovers of killed runs it removed."""

    directory: Path
    lock_path: Path
    created: list = field(default_factory=list)
    removed: list = field(default_factory=list)


def _reason(err: OSError) -> str:
    return err.strerror or type(err).__name__


def _make_directory(directory: Path, target) -> list:
    """Create ``directory`` and its missing parents; the created ones, outermost first."""
    missing, d = [], directory
    while not d.exists():
        if d.is_symlink():          # a dangling symlink: mkdir would fail with EEXIST
            raise OutputError(target, f"{d} is a broken symbolic link", "a directory or a path to create")
        missing.append(d)
        d = d.parent
    if not d.is_dir():
        raise OutputError(target, f"{d} is not a directory", "a path whose parents are directories")
    created = []
    for d in reversed(missing):
        try:
            d.mkdir()
        except FileExistsError:     # made meanwhile by another process: fine if a directory
            if not d.is_dir():
                raise OutputError(target, f"{d} exists and is not a directory", "a directory") from None
            continue
        except OSError as err:
            _remove_empty(created)
            raise OutputError(target, f"cannot create the directory {d} ({_reason(err)})",
                              "a path in a directory you can write") from None
        created.append(d)
    return created


def _remove_empty(created: list) -> None:
    for d in reversed(created):
        try:
            d.rmdir()
        except OSError:
            break


def _holder(lock_path: Path) -> str:
    try:
        pid = lock_path.read_text().strip()
    except OSError:
        pid = ""
    return f"PID {pid}" if pid.isdigit() else "another process"


def _lock(lock_path: Path, target) -> int:
    """An fd holding an exclusive flock on ``lock_path`` (the file, not a stale unlinked one)."""
    while True:
        try:
            fd = os.open(lock_path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
        except OSError as err:
            raise OutputError(target, f"cannot write in {lock_path.parent} ({_reason(err)})",
                              "a path in a directory you can write") from None
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as err:
            os.close(fd)
            if err.errno in (errno.EWOULDBLOCK, errno.EAGAIN):
                raise OutputError(target, f"in use by {_holder(lock_path)} (lock {lock_path})",
                                  "one writer per output at a time: wait for it to finish, "
                                  "or choose another --out") from None
            raise OutputError(target, f"cannot lock {lock_path} ({_reason(err)})",
                              "a local directory that supports file locks") from None
        try:
            same = os.fstat(fd).st_ino == os.stat(lock_path).st_ino
        except FileNotFoundError:   # the previous holder unlinked it as we opened it
            same = False
        if same:
            os.ftruncate(fd, 0)
            os.write(fd, f"{os.getpid()}\n".encode())
            return fd
        os.close(fd)


def _unlock(fd: int, lock_path: Path) -> None:
    try:
        os.unlink(lock_path)        # while still holding it: a waiter re-checks the inode
    except OSError:
        pass
    os.close(fd)


def leftover_pattern(name: str) -> re.Pattern:
    """The names ``tempfile.mkstemp``/``mkdtemp`` give physcan's temporaries of ``name``:
    ``.NAME.`` + 8 random characters + ``.tmp`` (or ``.old`` for a replaced bundle folder)."""
    return re.compile(rf"^\.{re.escape(name)}\.[A-Za-z0-9_]{{8}}\.(tmp|old)$")


def remove_leftovers(directory, names) -> list:
    """Remove killed runs' temporaries of ``names`` in ``directory``; the paths removed.

    Only call this holding the target's lock (``claim_output`` does)."""
    directory = Path(directory)
    patterns = [leftover_pattern(n) for n in names]
    removed = []
    try:
        entries = list(os.scandir(directory))
    except OSError:
        return removed
    for entry in entries:
        if not any(p.match(entry.name) for p in patterns):
            continue
        path = Path(entry.path)
        if entry.is_dir(follow_symlinks=False):
            shutil.rmtree(path, ignore_errors=True)
        else:
            path.unlink(missing_ok=True)
        removed.append(path)
    return removed


@contextmanager
def claim_output(target, *, is_dir: bool = False, names=None, whole: bool = False) -> Iterator[OutputClaim]:
    """Check, lock and clean the output ``target`` for the duration of the block.

    Parameters
    ----------
    target : str or os.PathLike, the file a command writes (``is_dir=False``, e.g. a .glb
        or .wav) or the directory it writes into (``is_dir=True``, e.g. ``scan --out``)
    is_dir : bool, whether ``target`` is a directory
    names : iterable of str, for a directory the names of the entries the command writes
        in it (their leftovers are removed); for a file, its own name (the default)
    whole : bool, ``target`` is written whole and renamed into place (a scan bundle folder
        or its .zip, ``write_bundle``): it may be an existing directory, locked and
        cleaned like a file

    Yields
    ------
    OutputClaim

    Raises
    ------
    OutputError
        Before the block runs: the directory cannot be created or written, the target is a
        directory where a file is wanted (or the reverse), or another process holds the
        lock ("in use by PID …").
    """
    target = Path(target)
    if is_dir:
        if target.exists() and not target.is_dir():
            raise OutputError(target, "exists and is not a directory", "a directory (or a path to create)")
        directory, lock_path = target, target / DIR_LOCK
        names = list(names or ())
    else:
        if target.is_dir() and not whole:
            raise OutputError(target, "is a directory", "a file path (its directory is created if missing)")
        directory = target.parent if str(target.parent) else Path(".")
        lock_path = directory / f".{target.name}.lock"
        names = list(names or (target.name,))
    created = _make_directory(directory, target)
    try:
        fd = _lock(lock_path, target)
    except BaseException:
        _remove_empty(created)
        raise
    claim = OutputClaim(directory=directory, lock_path=lock_path, created=created)
    try:
        claim.removed = remove_leftovers(directory, names)
        yield claim
    except BaseException:
        _unlock(fd, lock_path)
        _remove_empty(created)
        raise
    else:
        _unlock(fd, lock_path)
