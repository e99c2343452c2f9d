"""Alembic environment of the foundry: runs on the connection ``physcan.foundry.migrate``
passes in ``config.attributes["connection"]`` (no alembic.ini, no URL in a file)."""
from alembic import context

from physcan.foundry.db import Base

connection = context.config.attributes["connection"]
context.configure(connection=connection, target_metadata=Base.metadata,
                  render_as_batch=connection.dialect.name == "sqlite")
with context.begin_transaction():
    context.run_migrations()
