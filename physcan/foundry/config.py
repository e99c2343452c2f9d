"""The foundry's settings: where its data lives and the limits it enforces.

Sizes are bytes, times seconds. ``FoundryConfig.from_dir`` is what ``serve``, the workers and
``user add`` use, so they agree on the database and the blob store of one data directory.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path

from ..errors import PhyscanError

MIB = 2 ** 20


@dataclass(frozen=True)
class FoundryConfig:
    """Settings of one foundry.

    data_dir : Path, holds ``blobs/``, ``work/`` and (by default) ``foundry.db``
    database_url : str, ``sqlite:///…`` or ``postgresql://…`` (psycopg 3)
    max_upload_bytes : int, the largest upload accepted (413 above it)
    default_quota_bytes : int, a new user's quota: uploads + models they own
    lease_s : float, a running job's lease; a worker renews it every ``lease_s / 4``; a job
        whose lease lapsed (its worker died) is queued again
    max_attempts : int, runs of a job before it fails for good (crashes and lost leases;
        a bad input fails at once)
    rate_per_s, rate_burst : float, each token's request rate limit (token bucket; 429 above)
    upload_expiry_s : float, a resumable upload with no chunk for this long is abandoned:
        ``gc`` removes it and frees the quota it held
    gc_grace_s : float, ``gc`` leaves a blob or file younger than this alone (it may be
        about to be referred to: an upload being recorded, a model being stored)
    gc_interval_s : float, how often ``serve`` collects garbage
    """

    data_dir: Path
    database_url: str
    max_upload_bytes: int = 1024 * MIB
    default_quota_bytes: int = 10 * 1024 * MIB
    lease_s: float = 30.0
    max_attempts: int = 3
    rate_per_s: float = 100.0
    rate_burst: float = 400.0
    upload_expiry_s: float = 24 * 3600.0
    gc_grace_s: float = 3600.0
    gc_interval_s: float = 3600.0

    @classmethod
    def from_dir(cls, data_dir, database_url: str | None = None, **limits) -> "FoundryConfig":
        """The config of ``data_dir`` (created if missing); ``database_url`` defaults to
        ``sqlite:///DATA/foundry.db``; ``limits`` override the other fields.

        Raises
        ------
        PhyscanError
            If ``database_url`` is neither ``sqlite:`` nor ``postgresql:``, or a limit is not
            positive.
        """
        data = Path(data_dir).resolve()
        data.mkdir(parents=True, exist_ok=True)
        url = database_url or f"sqlite:///{data / 'foundry.db'}"
        if not url.startswith(("sqlite:", "postgresql:", "postgresql+psycopg:")):
            raise PhyscanError(f"--database {url!r}: allowed: sqlite:///PATH or postgresql://USER@HOST/DB")
        cfg = cls(data_dir=data, database_url=url, **limits)
        for f in dataclasses.fields(cls):
            value = getattr(cfg, f.name)
            if isinstance(value, (int, float)) and value <= 0:
                raise PhyscanError(f"foundry setting {f.name}={value!r}; allowed: > 0")
        return cfg

    @property
    def blob_dir(self) -> Path:
        return self.data_dir / "blobs"

    @property
    def work_dir(self) -> Path:
        return self.data_dir / "work"
