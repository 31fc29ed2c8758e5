"""A batch's release time of the hidden sets (columns of `batches`, migration 0007)."""

from __future__ import annotations

from datetime import UTC, datetime

from sqlalchemy import update
from sqlalchemy.orm import Session, sessionmaker

from app.storage.models import Batch


def set_release(
    sessions: sessionmaker[Session], batch_id: str, at: datetime | None, zone: str | None
) -> bool:
    """Set (or, with None, clear: the installation's default applies) a batch's release;
    False when there is no such batch.  Stored in UTC, with the zone it was given in."""
    moment = None if at is None else at.astimezone(UTC)
    with sessions.begin() as session:
        result = session.execute(
            update(Batch)
            .where(Batch.id == batch_id)
            .values(release_at=moment, release_zone=None if at is None else (zone or "UTC")[:64])
        )
        return result.rowcount == 1  # type: ignore[attr-defined]
