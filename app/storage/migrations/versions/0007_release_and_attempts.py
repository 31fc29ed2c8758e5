"""The hidden sets' release time per batch, and students' attempts kept on the server (issue 22).

Two nullable columns on batches (a batch without them follows the installation's
default, so existing batches show what they showed) and two new tables.

Revision ID: 0007
Revises: 0006
Create Date: 2026-12-25
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0007"
down_revision = "0006"
branch_labels = None
depends_on = None


def upgrade() -> None:
    with op.batch_alter_table("batches") as table:
        table.add_column(sa.Column("release_at", sa.DateTime(timezone=True), nullable=True))
        table.add_column(sa.Column("release_zone", sa.String(64), nullable=True))
    op.create_table(
        "students",
        sa.Column("student_key", sa.String(512), primary_key=True),
        sa.Column("display_name", sa.String(255), nullable=False),
        sa.Column("claim_hash", sa.String(64), nullable=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("seen_at", sa.DateTime(timezone=True), nullable=False),
    )
    op.create_table(
        "attempts",
        sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
        sa.Column(
            "student_key",
            sa.String(512),
            sa.ForeignKey("students.student_key", ondelete="CASCADE"),
            nullable=False,
        ),
        sa.Column(
            "submission_id",
            sa.String(40),
            sa.ForeignKey("submissions.id", ondelete="CASCADE"),
            nullable=False,
            unique=True,
        ),
        sa.Column("origin", sa.String(16), nullable=False),
        sa.Column("claim_hash", sa.String(64), nullable=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
    )
    op.create_index("ix_attempts_student_created", "attempts", ["student_key", "created_at"])


def downgrade() -> None:
    op.drop_index("ix_attempts_student_created", table_name="attempts")
    op.drop_table("attempts")
    op.drop_table("students")
    with op.batch_alter_table("batches") as table:
        table.drop_column("release_zone")
        table.drop_column("release_at")
