"""Write a ScanBundle to a directory or a ``.zip``, atomically and deterministically.

Every file is encoded in memory and read back through the reader's own checks first, so
``write_bundle`` never produces a bundle ``read_bundle`` rejects. The bundle is then
written into a temporary sibling (``.<name>.*.tmp``) and renamed into place. Replacing an
existing bundle directory takes two renames (old aside, new in); if the second fails the
old bundle is put back. A path ending in ``.zip`` is written as a temporary file and
``os.replace``-d over the target (one atomic step).
"""
from __future__ import annotations

import os
import shutil
import tempfile
import zipfile
from pathlib import Path

from physcan.atomic import atomic_path
from physcan.bundle import layout
from physcan.bundle.encode import encode_bundle
from physcan.bundle.read import decode_bundle
from physcan.bundle.records import ScanBundle
from physcan.bundle.source import BundleSource

#: Fixed member timestamp (the earliest a zip can store), so zips are byte-identical.
ZIP_DATE_TIME = (1980, 1, 1, 0, 0, 0)


def write_bundle(bundle: ScanBundle, path: str | Path) -> Path:
    """Write ``bundle`` to ``path`` (a directory, or a zip if it ends in ``.zip``).

    Parameters
    ----------
    bundle : ScanBundle
        Raw records and manifest; the manifest's file sections are generated (see
        ``encode.build_manifest``); ``extra`` maps relative paths to bytes written verbatim.
    path : str or Path
        Target. An existing target is replaced only if it is a bundle (a directory holding
        ``bundle.json``, or a file for a zip target).

    Returns
    -------
    Path
        The absolute path written.

    Raises
    ------
    BundleError
        The manifest violates the schema, or a record cannot be written or would not read
        back (non-finite samples, vertex ids out of range, audio beyond full scale or clipped).
    FileExistsError
        ``path`` exists and is not a bundle of the requested kind.
    """
    target = Path(path).absolute()
    files = encode_bundle(bundle)
    decode_bundle(BundleSource(target, files=files))
    target.parent.mkdir(parents=True, exist_ok=True)
    if target.suffix.lower() == ".zip":
        _commit_zip(files, target)
    else:
        _commit_dir(files, target)
    return target


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _write_file(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)


def _commit_dir(files: dict, target: Path) -> None:
    if target.exists() and not (target.is_dir() and (target / layout.MANIFEST).is_file()):
        raise FileExistsError(f"{target} exists and is not a bundle directory (no "
                              f"{layout.MANIFEST}); refusing to replace it")
    tmp = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".tmp", dir=target.parent))
    try:
        for name in sorted(files):
            _write_file(tmp.joinpath(*name.split("/")), files[name])
        os.chmod(tmp, 0o777 & ~_umask())
        if not target.exists():
            os.rename(tmp, target)
            return
        old = Path(tempfile.mkdtemp(prefix=f".{target.name}.", suffix=".old", dir=target.parent))
        os.rmdir(old)
        os.rename(target, old)
        try:
            os.rename(tmp, target)
        except BaseException:
            os.rename(old, target)
            raise
        shutil.rmtree(old, ignore_errors=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)  # a no-op once renamed


def _commit_zip(files: dict, target: Path) -> None:
    if target.exists() and not target.is_file():
        raise FileExistsError(f"{target} exists and is not a file; refusing to replace it")
    with atomic_path(target) as tmp, zipfile.ZipFile(tmp, "w") as zf:
        for name in sorted(files):
            info = zipfile.ZipInfo(name, date_time=ZIP_DATE_TIME)
            info.compress_type = zipfile.ZIP_DEFLATED
            info.create_system = 3
            info.external_attr = 0o644 << 16
            zf.writestr(info, files[name], compresslevel=6)
