"""The schema of the first release (batches and submissions), as `create_all` built it.

Installations from before migrations have exactly these tables and no `alembic_version`;
the app stamps them at this revision and upgrades from here.

Revision ID: 0001
Revises:
Create Date: 2026-11-01
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0001"
down_revision = None
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "batches",
        sa.Column("id", sa.String(40), primary_key=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("kind", sa.String(16), nullable=False),
        sa.Column("archive_name", sa.String(255), nullable=True),
        sa.Column("total", sa.Integer(), nullable=False),
        sa.Column("regrades", sa.Integer(), nullable=False),
    )
    op.create_table(
        "submissions",
        sa.Column("id", sa.String(40), primary_key=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("updated_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("filename", sa.String(512), nullable=False),
        sa.Column("sha256", sa.String(64), nullable=False),
        sa.Column("source", sa.LargeBinary(), nullable=False),
        sa.Column("student", sa.String(200), nullable=True),
        sa.Column("state", sa.String(16), nullable=False),
        sa.Column("priority", sa.Integer(), nullable=False),
        sa.Column("attempts", sa.Integer(), nullable=False),
        sa.Column("status", sa.String(32), nullable=True),
        sa.Column("passed", sa.Boolean(), nullable=True),
        sa.Column("score", sa.Float(), nullable=True),
        sa.Column("report", sa.Text(), nullable=True),
        sa.Column("config_key", sa.String(64), nullable=True),
        sa.Column("images_ready", sa.Boolean(), nullable=False),
        sa.Column("batch_id", sa.String(40), sa.ForeignKey("batches.id"), nullable=True),
        sa.Column("position", sa.Integer(), nullable=False),
        sa.Column("participant_id", sa.String(64), nullable=True),
        sa.Column("participant_name", sa.String(255), nullable=True),
    )
    op.create_index("ix_submissions_state_created", "submissions", ["state", "created_at"])
    op.create_index("ix_submissions_batch_position", "submissions", ["batch_id", "position"])


def downgrade() -> None:
    op.drop_index("ix_submissions_batch_position", "submissions")
    op.drop_index("ix_submissions_state_created", "submissions")
    op.drop_table("submissions")
    op.drop_table("batches")
