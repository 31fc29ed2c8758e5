"""Scale-out: claims with a lease, images in the database, queue workers' heartbeats.

Existing rows keep everything; the two new columns start empty (no claim held).

Revision ID: 0002
Revises: 0001
Create Date: 2026-11-01
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0002"
down_revision = "0001"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("submissions") as table:
        table.add_column(sa.Column("claimed_by", sa.String(200), nullable=True))
        table.add_column(sa.Column("lease_until", sa.DateTime(timezone=True), nullable=True))
    op.create_table(
        "blobs",
        sa.Column("submission_id", sa.String(40), primary_key=True),
        sa.Column("config_key", sa.String(64), primary_key=True),
        sa.Column("name", sa.String(80), primary_key=True),
        sa.Column("data", sa.LargeBinary(), nullable=False),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
    )
    op.create_table(
        "workers",
        sa.Column("id", sa.String(200), primary_key=True),
        sa.Column("started_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("seen_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("pid", sa.Integer(), nullable=False),
        sa.Column("gl_renderer", sa.String(200), nullable=True),
        sa.Column("gl_version", sa.String(200), nullable=True),
        sa.Column("config_key", sa.String(64), nullable=True),
        sa.Column("size", sa.Integer(), nullable=False),
        sa.Column("busy", sa.Integer(), nullable=False),
        sa.Column("completed", sa.Integer(), nullable=False),
        sa.Column("restarts", sa.Integer(), nullable=False),
    )


def downgrade() -> None:
    op.drop_table("workers")
    op.drop_table("blobs")
    with op.batch_alter_table("submissions") as table:
        table.drop_column("lease_until")
        table.drop_column("claimed_by")
