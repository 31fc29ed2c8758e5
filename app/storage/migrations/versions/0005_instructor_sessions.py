"""Instructor sessions kept server-side, so that logout revokes one (issue 24, item 5).

A new table; nothing existing changes. Cookies issued before it name no session and
stop working: instructors log in once more.

Revision ID: 0005
Revises: 0004
Create Date: 2026-12-24
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0005"
down_revision = "0004"
branch_labels = None
depends_on = None


def upgrade() -> None:
    op.create_table(
        "instructor_sessions",
        sa.Column("id", sa.String(64), primary_key=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("expires_at", sa.DateTime(timezone=True), nullable=False),
    )
    op.create_index("ix_instructor_sessions_expires_at", "instructor_sessions", ["expires_at"])


def downgrade() -> None:
    op.drop_index("ix_instructor_sessions_expires_at", table_name="instructor_sessions")
    op.drop_table("instructor_sessions")
