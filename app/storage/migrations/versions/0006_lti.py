"""LTI 1.3 (issue 23): platform registrations, pylti1p3's launch cache, the contexts,
activities, people and submissions launches name, and the outbox of scores owed.

New tables only; nothing existing changes.

Revision ID: 0006
Revises: 0005
Create Date: 2026-12-25
"""

from __future__ import annotations

import sqlalchemy as sa
from alembic import op

revision = "0006"
down_revision = "0005"
branch_labels = None
depends_on = None

_WHEN = sa.DateTime(timezone=True)


def _platforms() -> None:
    op.create_table(
        "lti_platforms",
        sa.Column("id", sa.Integer, primary_key=True, autoincrement=True),
        sa.Column("issuer", sa.String(255), nullable=False),
        sa.Column("client_id", sa.String(255), nullable=False),
        sa.Column("auth_login_url", sa.String(1024), nullable=False),
        sa.Column("auth_token_url", sa.String(1024), nullable=False),
        sa.Column("key_set_url", sa.String(1024), nullable=False),
        sa.Column("auth_audience", sa.String(1024), nullable=True),
        sa.Column("created_at", _WHEN, nullable=False),
        sa.UniqueConstraint("issuer", "client_id", name="uq_lti_platforms_issuer_client"),
    )
    op.create_table(
        "lti_deployments",
        sa.Column("platform_id", sa.Integer, sa.ForeignKey("lti_platforms.id"), primary_key=True),
        sa.Column("deployment_id", sa.String(255), primary_key=True),
    )
    op.create_table(
        "lti_cache",
        sa.Column("key", sa.String(255), primary_key=True),
        sa.Column("value", sa.Text, nullable=False),
        sa.Column("expires_at", _WHEN, nullable=False),
    )
    op.create_index("ix_lti_cache_expires_at", "lti_cache", ["expires_at"])


def _people() -> None:
    op.create_table(
        "lti_contexts",
        sa.Column("id", sa.String(64), primary_key=True),
        sa.Column("platform_id", sa.Integer, sa.ForeignKey("lti_platforms.id"), nullable=False),
        sa.Column("deployment_id", sa.String(255), nullable=False),
        sa.Column("context_id", sa.String(255), nullable=False),
        sa.Column("title", sa.String(255), nullable=True),
        sa.Column("memberships_url", sa.String(1024), nullable=True),
    )
    op.create_table(
        "lti_resource_links",
        sa.Column("id", sa.String(64), primary_key=True),
        sa.Column("context_key", sa.String(64), sa.ForeignKey("lti_contexts.id"), nullable=False),
        sa.Column("resource_link_id", sa.String(255), nullable=False),
        sa.Column("title", sa.String(255), nullable=True),
        sa.Column("lineitems_url", sa.String(1024), nullable=True),
        sa.Column("lineitem_url", sa.String(1024), nullable=True),
        sa.Column("ags_scopes", sa.Text, nullable=True),
        sa.Column("score_policy", sa.String(8), nullable=False),
        sa.Column("created_at", _WHEN, nullable=False),
    )
    op.create_table(
        "lti_users",
        sa.Column("id", sa.String(64), primary_key=True),
        sa.Column("student_key", sa.Text, nullable=False),
        sa.Column("context_key", sa.String(64), sa.ForeignKey("lti_contexts.id"), nullable=False),
        sa.Column("sub", sa.String(255), nullable=False),
        sa.Column("name", sa.String(255), nullable=True),
        sa.Column("roles", sa.Text, nullable=False),
        sa.Column("seen_at", _WHEN, nullable=False),
    )
    op.create_index("ix_lti_users_context_key", "lti_users", ["context_key"])


def _work() -> None:
    op.create_table(
        "lti_launches",
        sa.Column("id", sa.String(64), primary_key=True),
        sa.Column("user_key", sa.String(64), sa.ForeignKey("lti_users.id"), nullable=False),
        sa.Column("link_key", sa.String(64), sa.ForeignKey("lti_resource_links.id"), nullable=False),
        sa.Column("expires_at", _WHEN, nullable=False),
    )
    op.create_index("ix_lti_launches_expires_at", "lti_launches", ["expires_at"])
    op.create_table(
        "lti_submissions",
        sa.Column("submission_id", sa.String(40), sa.ForeignKey("submissions.id"), primary_key=True),
        sa.Column("user_key", sa.String(64), sa.ForeignKey("lti_users.id"), nullable=False),
        sa.Column("link_key", sa.String(64), sa.ForeignKey("lti_resource_links.id"), nullable=False),
        sa.Column("student_key", sa.Text, nullable=False),
        sa.Column("scored", sa.Boolean, nullable=False),
        sa.Column("created_at", _WHEN, nullable=False),
    )
    op.create_index("ix_lti_submissions_link_user", "lti_submissions", ["link_key", "user_key"])
    op.create_table(
        "lti_scores",
        sa.Column("link_key", sa.String(64), sa.ForeignKey("lti_resource_links.id"), primary_key=True),
        sa.Column("user_key", sa.String(64), sa.ForeignKey("lti_users.id"), primary_key=True),
        sa.Column("submission_id", sa.String(40), nullable=False),
        sa.Column("score_given", sa.Float, nullable=False),
        sa.Column("score_maximum", sa.Float, nullable=False),
        sa.Column("comment", sa.Text, nullable=False),
        sa.Column("owed_at", _WHEN, nullable=False),
        sa.Column("state", sa.String(8), nullable=False),
        sa.Column("tries", sa.Integer, nullable=False),
        sa.Column("next_try_at", _WHEN, nullable=False),
        sa.Column("last_error", sa.Text, nullable=True),
        sa.Column("sent_at", _WHEN, nullable=True),
    )
    op.create_index("ix_lti_scores_state", "lti_scores", ["state"])


def upgrade() -> None:
    _platforms()
    _people()
    _work()


def downgrade() -> None:
    for table in ("lti_scores", "lti_submissions", "lti_launches", "lti_users", "lti_resource_links",
                  "lti_contexts", "lti_cache", "lti_deployments", "lti_platforms"):  # fmt: skip
        op.drop_table(table)
