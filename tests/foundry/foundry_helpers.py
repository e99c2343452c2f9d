"""Helpers of the foundry tests (importable: ``tests/foundry`` is on sys.path)."""
from __future__ import annotations

import io
import zipfile


def add_user(engine, name, quota_bytes=3_000_000, **kw):
    """``(user, token)`` of a new user."""
    from physcan.foundry.users import add_user as add
    return add(engine, name, quota_bytes=quota_bytes, **kw)


def bearer(token: str) -> dict:
    return {"Authorization": f"Bearer {token}"}


def zip_bytes(members: dict) -> bytes:
    """A zip of ``{name: bytes}``, names written as given (even hostile ones)."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w") as z:
        for name, data in members.items():
            z.writestr(zipfile.ZipInfo(name), data)
    return buf.getvalue()
