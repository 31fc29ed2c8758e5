"""Students and their attempts (tables `students`, `attempts`): what each named student
sent, read with the grade its submission has now.

A browser that names a student nobody has claimed gets the claim (a random id, kept in
a signed cookie by app.auth.student_cookie; only its hash is stored): that browser reads
back the attempts it sent under that claim.  A browser naming a student another browser
claimed still has its attempts kept (the instructor sees them all) but reads back only
what it keeps itself, so typing a classmate's name never shows their files, and a
classmate who typed a name first never sees the real student's.
"""

from __future__ import annotations

import hashlib
import secrets
from collections.abc import Sequence
from dataclasses import dataclass

from sqlalchemy import select
from sqlalchemy.exc import IntegrityError
from sqlalchemy.orm import Session, defer, sessionmaker

from app.storage.models import Attempt, Batch, Student, Submission, utcnow

ORIGIN_UPLOAD, ORIGIN_BATCH, ORIGIN_LTI = "upload", "batch", "lti"


def claim_hash(claim: str) -> str:
    return hashlib.sha256(claim.encode("utf-8")).hexdigest()


@dataclass(frozen=True)
class Kept:
    """An attempt with its submission (source left out) and that submission's batch."""

    attempt: Attempt
    submission: Submission
    batch: Batch | None


@dataclass(frozen=True)
class StudentAttempts:
    student: Student
    attempts: list[Kept]  # oldest first


class AttemptBook:
    def __init__(self, sessions: sessionmaker[Session]) -> None:
        self.sessions = sessions

    def record(
        self, key: str, display_name: str, submission_id: str, origin: str, claim: str | None = None
    ) -> str | None:
        """Keep one attempt.  `claim`: the claim this browser holds for `key` (from its
        cookie), or None.  Returns the claim the browser should hold now: its own, a new
        one when nobody had claimed the student, else None."""
        for tries in (1, 2):
            try:
                with self.sessions.begin() as session:
                    return _record(session, key, display_name, submission_id, origin, claim)
            except IntegrityError:  # another request made the same new student at once
                if tries == 2:
                    raise
        return None

    def record_batch(self, entries: Sequence[tuple[str, str, str]]) -> None:
        """A batch's participants' submissions, (key, full name, submission id) each, in
        one transaction."""
        if not entries:
            return
        with self.sessions.begin() as session:
            for key, name, submission_id in entries:
                _record(session, key, name, submission_id, ORIGIN_BATCH, None)

    def holds(self, key: str, claim: str) -> bool:
        with self.sessions() as session:
            student = session.get(Student, key)
            return student is not None and student.claim_hash == claim_hash(claim)

    def attempts_of(self, key: str, claim: str | None = None) -> StudentAttempts | None:
        """A student's attempts; with `claim`, only those sent by the browser holding it."""
        with self.sessions() as session:
            student = session.get(Student, key)
            if student is None:
                return None
            kept = _kept(session, [key]).get(key, [])
        if claim is not None:
            kept = [k for k in kept if k.attempt.claim_hash == claim_hash(claim)]
        return StudentAttempts(student, kept)

    def every_student(self) -> list[StudentAttempts]:
        """Every student with their attempts, by name."""
        with self.sessions() as session:
            students = list(
                session.scalars(select(Student).order_by(Student.display_name, Student.student_key))
            )
            kept = _kept(session, None)
        return [StudentAttempts(s, kept.get(s.student_key, [])) for s in students]


def _record(
    session: Session, key: str, display_name: str, submission_id: str, origin: str, claim: str | None
) -> str | None:
    now = utcnow()
    student = session.get(Student, key)
    if student is None:
        student = Student(student_key=key, display_name=display_name[:255], created_at=now, seen_at=now)
        session.add(student)
    student.seen_at = now
    if origin == ORIGIN_BATCH:  # Moodle's full name is the one to show
        student.display_name = display_name[:255] or student.display_name
    held = None
    if claim is not None and student.claim_hash == claim_hash(claim):
        held = claim
    elif origin != ORIGIN_BATCH and student.claim_hash is None:
        held = secrets.token_urlsafe(24)
        student.claim_hash = claim_hash(held)
    session.flush()
    by = claim_hash(held) if held is not None else None
    session.add(
        Attempt(student_key=key, submission_id=submission_id, origin=origin, claim_hash=by, created_at=now)
    )
    return held


def _kept(session: Session, keys: list[str] | None) -> dict[str, list[Kept]]:
    query = (
        select(Attempt, Submission, Batch)
        .join(Submission, Submission.id == Attempt.submission_id)
        .outerjoin(Batch, Batch.id == Submission.batch_id)
        .options(defer(Submission.source))
        .order_by(Attempt.created_at, Attempt.id)
    )
    if keys is not None:
        query = query.where(Attempt.student_key.in_(keys))
    out: dict[str, list[Kept]] = {}
    for attempt, submission, batch in session.execute(query).all():
        out.setdefault(attempt.student_key, []).append(Kept(attempt, submission, batch))
    return out
