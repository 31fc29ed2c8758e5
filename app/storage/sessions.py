"""The instructor sessions that are open: one row each, named by the hash of the id the
signed cookie carries.  Logging out deletes the row, so the cookie (copied, replayed)
stops working at once, in every web process that shares the database."""

from __future__ import annotations

import hashlib
import secrets
from datetime import UTC, datetime, timedelta

from sqlalchemy import delete
from sqlalchemy.orm import Session, sessionmaker

from app.storage.models import InstructorSession


def _row_id(session_id: str) -> str:
    # Only a hash is stored: the database alone cannot be turned into a cookie.
    return hashlib.sha256(session_id.encode("utf-8")).hexdigest()


def _aware(moment: datetime) -> datetime:
    return moment if moment.tzinfo else moment.replace(tzinfo=UTC)  # SQLite drops the zone


class SessionBook:
    def __init__(self, sessions: sessionmaker[Session], max_age_s: int) -> None:
        self.sessions = sessions
        self.max_age_s = max_age_s

    def open(self) -> str:
        """A new session's id (256 random bits); ended ones past their age are swept."""
        session_id = secrets.token_urlsafe(32)
        now = datetime.now(UTC)
        with self.sessions.begin() as session:
            session.execute(delete(InstructorSession).where(InstructorSession.expires_at < now))
            session.add(
                InstructorSession(
                    id=_row_id(session_id), created_at=now, expires_at=now + timedelta(seconds=self.max_age_s)
                )
            )
        return session_id

    def alive(self, session_id: str) -> bool:
        with self.sessions() as session:
            row = session.get(InstructorSession, _row_id(session_id))
            return row is not None and _aware(row.expires_at) > datetime.now(UTC)

    def end(self, session_id: str) -> None:
        with self.sessions.begin() as session:
            session.execute(delete(InstructorSession).where(InstructorSession.id == _row_id(session_id)))
