"""Token revocation, model thumbnails, expiry of abandoned resumable uploads.

- ``users.revoked_at``: when the user's token was revoked (``physcan foundry user revoke``);
  a revoked token authenticates nothing;
- ``models.thumbnail_sha256``: the blob of the model's PNG picture (null until rendered);
- ``upload_sessions.updated_at``: the time of the last chunk, so an upload abandoned for
  longer than ``FoundryConfig.upload_expiry_s`` can be collected (``gc``).

Revision ID: 0003
Revises: 0002
"""
import sqlalchemy as sa
from alembic import op

revision = "0003"
down_revision = "0002"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("users") as t:
        t.add_column(sa.Column("revoked_at", sa.Float, nullable=True))
    with op.batch_alter_table("models") as t:
        t.add_column(sa.Column("thumbnail_sha256", sa.String(64), nullable=True))
    with op.batch_alter_table("upload_sessions") as t:
        t.add_column(sa.Column("updated_at", sa.Float, nullable=True))


def downgrade() -> None:
    with op.batch_alter_table("upload_sessions") as t:
        t.drop_column("updated_at")
    with op.batch_alter_table("models") as t:
        t.drop_column("thumbnail_sha256")
    with op.batch_alter_table("users") as t:
        t.drop_column("revoked_at")
