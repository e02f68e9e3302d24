"""Chunk leases and worker heartbeats: who runs a chunk until when, when it was queued and
started, how long it took and how often its lease expired; one row per live worker node.

Revision ID: 0003
"""

import sqlalchemy as sa
from alembic import op

revision = "0003"
down_revision = "0002"
branch_labels = None
depends_on = None

CHUNK_COLUMNS = (
    ("lease_owner", sa.String(200)),
    ("lease_expires_at", sa.DateTime(timezone=True)),
    ("queued_at", sa.DateTime(timezone=True)),
    ("started_at", sa.DateTime(timezone=True)),
    ("duration_s", sa.Float),
)


def upgrade() -> None:
    for name, kind in CHUNK_COLUMNS:
        op.add_column("chunks", sa.Column(name, kind))
    op.add_column("chunks", sa.Column("lost", sa.Integer, nullable=False, server_default="0"))
    op.create_index("ix_chunks_status", "chunks", ["status"])
    op.create_table(
        "workers",
        sa.Column("id", sa.String(200), primary_key=True),
        sa.Column("kind", sa.String(20), nullable=False),
        sa.Column("processes", sa.Integer, nullable=False),
        sa.Column("started_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("heartbeat_at", sa.DateTime(timezone=True), nullable=False),
    )


def downgrade() -> None:
    op.drop_table("workers")
    op.drop_index("ix_chunks_status", "chunks")
    with op.batch_alter_table("chunks") as batch:
        for name in ("lost", *(name for name, _ in reversed(CHUNK_COLUMNS))):
            batch.drop_column(name)
