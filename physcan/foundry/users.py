"""Users, API tokens, quotas and the audit log.

A token is ``pcf_`` + 43 URL-safe characters from ``secrets`` (256 random bits). Only its
SHA-256 is stored (``users.token_sha256``): a database dump or backup gives no token. A fast
hash is the right one here: a slow password hash (bcrypt, scrypt) protects *low-entropy*
secrets from guessing, and 2^256 guesses are out of reach at any speed; the fast hash also
lets a request find its user with one indexed lookup. Tokens are shown once, by
``add_user``, and never logged (they travel in the ``Authorization`` header or an HttpOnly
cookie, never in a URL).
"""
from __future__ import annotations

import hashlib
import secrets
import time

from sqlalchemy import func, select
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session

from ..errors import PhyscanError
from .db import Audit, Model, Upload, UploadSession, User, write_session

TOKEN_PREFIX = "pcf_"


def hash_token(token: str) -> str:
    return hashlib.sha256(token.encode("utf-8")).hexdigest()


def add_user(engine, name: str, *, admin: bool = False, quota_bytes: int) -> tuple[User, str]:
    """Create user ``name``; ``(user, token)`` — the token in clear, the only time it exists.

    Raises
    ------
    PhyscanError
        If ``name`` is empty, longer than 200 characters, or taken.
    """
    name = (name or "").strip()
    if not name or len(name) > 200 or any(ord(c) < 32 for c in name):
        raise PhyscanError(f"user name {name!r}; allowed: 1-200 printable characters")
    token = TOKEN_PREFIX + secrets.token_urlsafe(32)
    try:
        with write_session(engine) as s:
            user = User(name=name, token_sha256=hash_token(token), is_admin=admin, quota_bytes=quota_bytes)
            s.add(user)
            s.flush()
            s.add(Audit(user_id=user.id, action="user.add", target=user.id,
                        detail=f"name={name} admin={admin}"))
    except IntegrityError:
        raise PhyscanError(f"user name {name!r} is taken; allowed: a name no other user has") from None
    return user, token


def user_for_token(session: Session, token: str | None) -> User | None:
    """The user whose token is ``token``, or None (also for a revoked token)."""
    if not token or not token.startswith(TOKEN_PREFIX) or len(token) > 100:
        return None
    return session.scalar(select(User).where(User.token_sha256 == hash_token(token), User.revoked_at.is_(None)))


def revoke_token(engine, name: str, *, new_token: bool = False, by: str | None = None) -> tuple[User, str | None]:
    """Revoke user ``name``'s token: from then on it authenticates nothing (a server that
    saw it in the last 5 s may still accept it that long: ``api.UserCache``). With
    ``new_token`` the user gets a fresh one instead, returned in clear (the only time);
    their jobs, uploads and models stay theirs. ``(user, token or None)``.

    Raises
    ------
    PhyscanError
        If there is no user ``name``.
    """
    token = TOKEN_PREFIX + secrets.token_urlsafe(32) if new_token else None
    with write_session(engine) as s:
        user = s.scalar(select(User).where(User.name == name).with_for_update())
        if user is None:
            raise PhyscanError(f"no foundry user {name!r}; allowed: a name given to `physcan foundry user add`")
        if token:
            user.token_sha256, user.revoked_at = hash_token(token), None
        else:
            user.revoked_at = time.time()
        audit(s, by or user.id, "user.new_token" if token else "user.revoke", user.id, f"name={name}")
    return user, token


def used_bytes(session: Session, user_id: str) -> int:
    """What counts against a user's quota: the sizes of their uploads and models, and the
    declared sizes of their resumable uploads in progress (reserved when opened)."""
    total = 0
    for table, column in ((Upload, Upload.size), (Model, Model.size), (UploadSession, UploadSession.size)):
        total += int(session.scalar(select(func.coalesce(func.sum(column), 0)).where(table.owner_id == user_id)))
    return total


def audit(session: Session, user_id: str | None, action: str, target: str = "", detail: str = "") -> None:
    """Record that ``user_id`` did ``action`` on ``target`` (in ``session``'s transaction)."""
    session.add(Audit(user_id=user_id, action=action, target=target, detail=detail[:2000]))
