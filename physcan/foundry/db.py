"""The foundry's tables (SQLAlchemy 2 declarative) and its database engine.

One schema serves SQLite and PostgreSQL: ids are random 32-hex-digit strings (uuid4; ids
cannot be guessed or counted), times are Unix seconds (float, UTC), JSON is stored as text.
The schema itself is created by the Alembic migrations in ``migrations/`` (``migrate``),
never by ``create_all``, so a database made by an older physcan is upgraded in place.

SQLite: WAL journal (readers never wait for the writer), ``busy_timeout`` 30 s, foreign
keys on, and a write transaction starts with ``BEGIN IMMEDIATE`` (``write_session``) so two
writers queue on the lock instead of failing when one upgrades a read snapshot.
PostgreSQL: psycopg 3 (``postgresql://`` is read as ``postgresql+psycopg://``).
"""
from __future__ import annotations

import json
import time
import uuid
from contextlib import contextmanager
from typing import Iterator, Optional

from sqlalchemy import (BigInteger, Boolean, Float, ForeignKey, Integer, String, Text, create_engine,
                        event)
from sqlalchemy.engine import Engine
from sqlalchemy.orm import DeclarativeBase, Mapped, Session, mapped_column

JOB_STATES = ("queued", "running", "succeeded", "failed", "cancelled")
FINAL_STATES = ("succeeded", "failed", "cancelled")
JOB_KINDS = ("fit", "scan", "virtual")
UPLOAD_KINDS = ("bundle", "mesh")


def new_id() -> str:
    return uuid.uuid4().hex


def now() -> float:
    return time.time()


class Base(DeclarativeBase):
    pass


class User(Base):
    __tablename__ = "users"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    name: Mapped[str] = mapped_column(String(200), unique=True)
    token_sha256: Mapped[str] = mapped_column(String(64), unique=True)
    is_admin: Mapped[bool] = mapped_column(Boolean, default=False)
    quota_bytes: Mapped[int] = mapped_column(BigInteger)
    created_at: Mapped[float] = mapped_column(Float, default=now)
    revoked_at: Mapped[Optional[float]] = mapped_column(Float, nullable=True)


class Upload(Base):
    """A bundle (zip) or mesh a user uploaded; its bytes are the blob ``sha256``."""
    __tablename__ = "uploads"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    owner_id: Mapped[str] = mapped_column(ForeignKey("users.id"), index=True)
    kind: Mapped[str] = mapped_column(String(16))
    filename: Mapped[str] = mapped_column(String(255))
    sha256: Mapped[str] = mapped_column(String(64))
    size: Mapped[int] = mapped_column(BigInteger)
    created_at: Mapped[float] = mapped_column(Float, default=now)


class UploadSession(Base):
    """A resumable upload in progress: ``received`` bytes of ``size`` are in its part file."""
    __tablename__ = "upload_sessions"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    owner_id: Mapped[str] = mapped_column(ForeignKey("users.id"), index=True)
    kind: Mapped[str] = mapped_column(String(16))
    filename: Mapped[str] = mapped_column(String(255))
    size: Mapped[int] = mapped_column(BigInteger)
    received: Mapped[int] = mapped_column(BigInteger, default=0)
    created_at: Mapped[float] = mapped_column(Float, default=now)
    updated_at: Mapped[Optional[float]] = mapped_column(Float, nullable=True)


class Job(Base):
    """One unit of work. ``lease_token`` fences a claim: only the worker holding the current
    token may renew the lease or finish the job."""
    __tablename__ = "jobs"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    owner_id: Mapped[str] = mapped_column(ForeignKey("users.id"), index=True)
    kind: Mapped[str] = mapped_column(String(16))
    upload_id: Mapped[Optional[str]] = mapped_column(ForeignKey("uploads.id"), nullable=True)
    options: Mapped[str] = mapped_column(Text, default="{}")
    state: Mapped[str] = mapped_column(String(16), default="queued", index=True)
    attempts: Mapped[int] = mapped_column(Integer, default=0)
    max_attempts: Mapped[int] = mapped_column(Integer, default=3)
    cancel_requested: Mapped[bool] = mapped_column(Boolean, default=False)
    worker: Mapped[Optional[str]] = mapped_column(String(200), nullable=True)
    lease_token: Mapped[Optional[str]] = mapped_column(String(32), nullable=True)
    lease_until: Mapped[Optional[float]] = mapped_column(Float, nullable=True)
    progress: Mapped[float] = mapped_column(Float, default=0.0)
    stage: Mapped[str] = mapped_column(String(500), default="")
    error: Mapped[Optional[str]] = mapped_column(Text, nullable=True)
    result: Mapped[Optional[str]] = mapped_column(Text, nullable=True)
    created_at: Mapped[float] = mapped_column(Float, default=now, index=True)
    started_at: Mapped[Optional[float]] = mapped_column(Float, nullable=True)
    finished_at: Mapped[Optional[float]] = mapped_column(Float, nullable=True)


class Model(Base):
    """A behavior model (.glb blob) made by one job: ``job_id`` is unique, so a job that ran
    twice (its first worker killed) still has one model."""
    __tablename__ = "models"
    id: Mapped[str] = mapped_column(String(32), primary_key=True, default=new_id)
    owner_id: Mapped[str] = mapped_column(ForeignKey("users.id"), index=True)
    job_id: Mapped[str] = mapped_column(ForeignKey("jobs.id"), unique=True)
    name: Mapped[str] = mapped_column(String(255))
    sha256: Mapped[str] = mapped_column(String(64))
    size: Mapped[int] = mapped_column(BigInteger)
    summary: Mapped[str] = mapped_column(Text, default="{}")
    created_at: Mapped[float] = mapped_column(Float, default=now)
    thumbnail_sha256: Mapped[Optional[str]] = mapped_column(String(64), nullable=True)


class Audit(Base):
    """Who did what: ``action`` e.g. ``upload.create``, ``target`` the id acted on."""
    __tablename__ = "audit"
    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    at: Mapped[float] = mapped_column(Float, default=now, index=True)
    user_id: Mapped[Optional[str]] = mapped_column(String(32), nullable=True, index=True)
    action: Mapped[str] = mapped_column(String(64))
    target: Mapped[str] = mapped_column(String(64), default="")
    detail: Mapped[str] = mapped_column(Text, default="")


def sqlalchemy_url(url: str) -> str:
    """``url`` with the psycopg 3 driver named for PostgreSQL."""
    if url.startswith("postgresql://"):
        return "postgresql+psycopg://" + url[len("postgresql://"):]
    return url


def make_engine(url: str) -> Engine:
    """An Engine for ``url`` (``sqlite:///PATH`` or ``postgresql://…``), set up as above."""
    url = sqlalchemy_url(url)
    if not url.startswith("sqlite"):
        return create_engine(url, pool_pre_ping=True, pool_size=10, max_overflow=20)
    engine = create_engine(url, connect_args={"timeout": 30, "check_same_thread": False})

    @event.listens_for(engine, "connect")
    def _sqlite_pragmas(dbapi_conn, _record):
        dbapi_conn.isolation_level = None      # we issue BEGIN ourselves (below)
        cur = dbapi_conn.cursor()
        for pragma in ("journal_mode=WAL", "busy_timeout=30000", "foreign_keys=ON", "synchronous=NORMAL"):
            cur.execute(f"PRAGMA {pragma}")
        cur.close()

    @event.listens_for(engine, "begin")
    def _sqlite_begin(conn):
        conn.exec_driver_sql("BEGIN IMMEDIATE" if conn.get_execution_options().get("write") else "BEGIN")
    return engine


@contextmanager
def read_session(engine: Engine) -> Iterator[Session]:
    """A session for reading (SQLite: a deferred transaction, a WAL snapshot)."""
    with Session(engine, expire_on_commit=False) as session:
        yield session


@contextmanager
def write_session(engine: Engine) -> Iterator[Session]:
    """A session whose transaction commits on success and rolls back on error (SQLite:
    ``BEGIN IMMEDIATE``, the write lock taken up front)."""
    with Session(engine.execution_options(write=True), expire_on_commit=False) as session:
        with session.begin():
            yield session


def loads(text: Optional[str]):
    return json.loads(text) if text else None
