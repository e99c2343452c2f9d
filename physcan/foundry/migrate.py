"""Bring a foundry database to the newest schema with Alembic (run by ``serve`` on start).

The migration scripts are ``physcan/foundry/migrations/versions/``; no alembic.ini is
needed (the script location and the connection are given here). On PostgreSQL the upgrade
holds an advisory lock, so two servers starting together do not migrate twice.
"""
from __future__ import annotations

from pathlib import Path

from alembic import command
from alembic.config import Config
from sqlalchemy import text
from sqlalchemy.engine import Engine

MIGRATIONS = Path(__file__).resolve().parent / "migrations"
_LOCK_KEY = 0x70687973    # 'phys'


def upgrade_database(engine: Engine) -> None:
    """Run every migration not yet applied to ``engine``'s database (idempotent)."""
    cfg = Config()
    cfg.set_main_option("script_location", str(MIGRATIONS))
    with engine.begin() as conn:
        if conn.dialect.name == "postgresql":
            conn.execute(text("SELECT pg_advisory_xact_lock(:k)"), {"k": _LOCK_KEY})
        cfg.attributes["connection"] = conn
        command.upgrade(cfg, "head")
