"""All reads and writes of the service's state, one short transaction each.

Synchronous on purpose: routes call it through a thread, workers call it from theirs.
Only portable SQL (no SQLite-only statements), so PostgreSQL runs the same code.
"""

from __future__ import annotations

import hashlib
import json
import secrets
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import datetime, timedelta
from typing import Any

from sqlalchemy import case, delete, func, or_, select, update
from sqlalchemy.orm import Session, defer, sessionmaker

from app.storage.counts import BatchCounts
from app.storage.models import (
    PENDING_STATES,
    STATE_DONE,
    STATE_QUEUED,
    STATE_RUNNING,
    Batch,
    InstructorSet,
    Submission,
    WorkerBeat,
    utcnow,
)
from grader import GradeReport

SetRows = tuple[tuple[float, float, float], ...]
LAPSED = "lapsed"  # job_states: a running job whose worker stopped renewing its lease


def is_grade(report: GradeReport) -> bool:
    """Whether a report grades the shader: an internal error says nothing about it."""
    return report.status != "internal_error"


def stored_json(report: GradeReport) -> str:
    """A report as the database keeps it: the engine's schema, as JSON."""
    return json.dumps(report.to_dict(), ensure_ascii=False)


def new_id() -> str:
    """Unguessable: 128 random bits."""
    return secrets.token_urlsafe(16)


@dataclass(frozen=True)
class NewItem:
    filename: str
    source: bytes
    student: str | None = None
    participant_id: str | None = None
    participant_name: str | None = None


@dataclass(frozen=True)
class JobProgress:
    """A submission's place in its grading: its state, the stage its worker said, and
    whether its pictures are stored."""

    state: str
    stage: str | None
    images_ready: bool


class Repository:
    def __init__(self, sessions: sessionmaker[Session]) -> None:
        self.sessions = sessions

    @staticmethod
    def _submission(
        item: NewItem, priority: int, batch_id: str | None = None, position: int = 0
    ) -> Submission:
        return Submission(
            id=new_id(),
            filename=item.filename[:512],
            sha256=hashlib.sha256(item.source).hexdigest(),
            source=item.source,
            student=(item.student or None) and item.student[:200],
            state=STATE_QUEUED,
            priority=priority,
            attempts=0,
            images_ready=False,
            batch_id=batch_id,
            position=position,
            participant_id=item.participant_id,
            participant_name=item.participant_name,
            created_at=utcnow(),
            updated_at=utcnow(),
        )

    def create_submission(self, item: NewItem) -> Submission:
        row = self._submission(item, priority=0)
        with self.sessions.begin() as session:
            session.add(row)
        return row

    def create_batch(
        self, kind: str, archive_name: str | None, items: Sequence[NewItem]
    ) -> tuple[Batch, list[str]]:
        batch = Batch(
            id=new_id(),
            kind=kind,
            archive_name=archive_name,
            total=len(items),
            regrades=0,
            created_at=utcnow(),
        )
        rows = [self._submission(item, 1, batch.id, k) for k, item in enumerate(items)]
        with self.sessions.begin() as session:
            session.add(batch)
            session.flush()
            session.add_all(rows)
        return batch, [r.id for r in rows]

    def get_submission(self, submission_id: str) -> Submission | None:
        with self.sessions() as session:
            return session.get(Submission, submission_id)

    def get_batch(self, batch_id: str) -> Batch | None:
        with self.sessions() as session:
            return session.get(Batch, batch_id)

    def claim(self, submission_id: str) -> Submission | None:
        """Mark a queued (or interrupted) job running; None when it is done or gone."""
        with self.sessions.begin() as session:
            result = session.execute(
                update(Submission)
                .where(Submission.id == submission_id, Submission.state.in_(PENDING_STATES))
                .values(
                    state=STATE_RUNNING, attempts=Submission.attempts + 1, stage=None, updated_at=utcnow()
                )
                .execution_options(synchronize_session=False)  # a fresh session: nothing to update
            )
            if result.rowcount != 1:  # type: ignore[attr-defined]
                return None
            return session.get(Submission, submission_id)  # read from the database, not the session

    def claim_leased(
        self, submission_id: str, worker: str, lease_s: float, own: bool = False
    ) -> tuple[Submission | None, float]:
        """The queue backend's claim: a job another worker holds is left to it while its lease runs.

        Returns (row, 0) when claimed; (None, seconds) when another worker's lease still
        runs (ask again then: if that worker died, the job is ours after its lease); (None,
        0) when the job is done or gone, so a redelivered or duplicate message is harmless.
        `own`: `worker`'s own claim is taken again too (its grade was lost to a storage fault).
        """
        now = utcnow()
        lapsed = or_(Submission.lease_until.is_(None), Submission.lease_until < now)
        if own:
            lapsed = or_(lapsed, Submission.claimed_by == worker[:200])
        with self.sessions.begin() as session:
            result = session.execute(
                update(Submission)
                .where(
                    Submission.id == submission_id,
                    or_(Submission.state == STATE_QUEUED, (Submission.state == STATE_RUNNING) & lapsed),
                )
                .values(
                    state=STATE_RUNNING,
                    attempts=Submission.attempts + 1,
                    claimed_by=worker[:200],
                    lease_until=now + timedelta(seconds=lease_s),
                    stage=None,
                    updated_at=now,
                )
            )
            if result.rowcount == 1:  # type: ignore[attr-defined]
                return session.get(Submission, submission_id), 0.0
            row = session.execute(
                select(Submission.state, Submission.lease_until).where(Submission.id == submission_id)
            ).one_or_none()
        if row is None or row[0] != STATE_RUNNING or row[1] is None:
            return None, 0.0
        return None, max(0.5, (_aware(row[1]) - now).total_seconds() + 0.5)

    def renew_lease(self, submission_id: str, worker: str, lease_s: float) -> bool:
        """Extend the lease of a job this worker still grades (its heartbeat, so a job that
        runs longer than one lease is not taken over); False when it is no longer its job."""
        with self.sessions.begin() as session:
            result = session.execute(
                update(Submission)
                .where(
                    Submission.id == submission_id,
                    Submission.state == STATE_RUNNING,
                    Submission.claimed_by == worker[:200],
                )
                .values(lease_until=utcnow() + timedelta(seconds=lease_s))
            )
            return result.rowcount == 1  # type: ignore[attr-defined]

    def job_states(self, ids: Sequence[str], grace_s: float = 0.0) -> dict[str, str]:
        """Each stored job's state: queued, running, done, or `lapsed` (running, its lease
        over for more than `grace_s`: its worker stopped renewing it, so it died).  Jobs not
        stored are absent."""
        if not ids:
            return {}
        before = utcnow() - timedelta(seconds=grace_s)
        with self.sessions() as session:
            rows = session.execute(
                select(Submission.id, Submission.state, Submission.lease_until).where(
                    Submission.id.in_(list(ids))
                )
            ).all()
        lapsed = {r[0] for r in rows if r[1] == STATE_RUNNING and r[2] is not None and _aware(r[2]) < before}
        return {r[0]: LAPSED if r[0] in lapsed else r[1] for r in rows}

    def progress_among(self, ids: Sequence[str]) -> dict[str, JobProgress]:
        """Where each of these submissions is (one query for every request that waits on
        the queue backend); ids not stored are absent."""
        if not ids:
            return {}
        with self.sessions() as session:
            rows = session.execute(
                select(Submission.id, Submission.state, Submission.stage, Submission.images_ready).where(
                    Submission.id.in_(list(ids))
                )
            ).all()
        return {r[0]: JobProgress(r[1], r[2], bool(r[3])) for r in rows}

    def store_result(
        self,
        submission_id: str,
        report: GradeReport,
        config_key: str,
        images_ready: bool,
        attempt: int | None = None,
    ) -> bool:
        """Write a grade; True when written.  With `attempt` (the claim's `attempts`, its
        token) only while that claim still holds the row: a claim taken over since (a
        stalled worker's lease lapsed, a process killed and its job claimed again, a
        regrade) makes the stale store a no-op, so one grade is stored per claim."""
        with self.sessions.begin() as session:
            result = session.execute(
                update(Submission)
                .where(Submission.id == submission_id, *_held_by(attempt))
                .values(
                    state=STATE_DONE,
                    status=report.status,
                    # An internal error is not a grade: neither passed nor failed, no score.
                    passed=report.passed if is_grade(report) else None,
                    score=report.score if is_grade(report) else None,
                    report=stored_json(report),
                    config_key=config_key,
                    images_ready=images_ready,
                    updated_at=utcnow(),
                )
                .execution_options(synchronize_session=False)  # a fresh session: nothing to update
            )
            return result.rowcount == 1  # type: ignore[attr-defined]

    def retry_later(self, submission_id: str, report: GradeReport, attempt: int | None = None) -> None:
        """The service failed on a job: back to the queue, not graded, with the failure kept
        (the page says "not graded, will be retried") until a retry stores a grade.  With
        `attempt`, only while that claim holds the row (as `store_result`)."""
        with self.sessions.begin() as session:
            session.execute(
                update(Submission)
                .where(Submission.id == submission_id, Submission.state != STATE_DONE, *_held_by(attempt))
                .values(
                    state=STATE_QUEUED,
                    status=report.status,
                    passed=None,
                    score=None,
                    report=stored_json(report),
                    lease_until=None,
                    updated_at=utcnow(),
                )
            )

    def set_stage(self, submission_id: str, stage: str) -> None:
        """The stage a running job entered; a row no longer running keeps none."""
        with self.sessions.begin() as session:
            session.execute(
                update(Submission)
                .where(Submission.id == submission_id, Submission.state == STATE_RUNNING)
                .values(stage=stage[:16])
            )

    def set_images_ready(self, submission_id: str, config_key: str) -> None:
        with self.sessions.begin() as session:
            session.execute(
                update(Submission)
                .where(Submission.id == submission_id, Submission.config_key == config_key)
                .values(images_ready=True)
            )

    def pending(self) -> list[tuple[str, int]]:
        """Jobs a previous process left queued or running, oldest first."""
        with self.sessions() as session:
            rows = session.execute(
                select(Submission.id, Submission.priority)
                .where(Submission.state.in_(PENDING_STATES))
                .order_by(Submission.created_at, Submission.position)
            ).all()
            return [(r[0], r[1]) for r in rows]

    def stale_pending(self, older_than_s: float) -> list[str]:
        """Pending jobs untouched for long (their message may be lost); marked as looked at."""
        before = utcnow() - timedelta(seconds=older_than_s)
        with self.sessions.begin() as session:
            ids = list(
                session.scalars(
                    select(Submission.id)
                    .where(Submission.state.in_(PENDING_STATES), Submission.updated_at < before)
                    .order_by(Submission.created_at, Submission.position)
                    .limit(5000)
                )
            )
            if ids:
                session.execute(update(Submission).where(Submission.id.in_(ids)).values(updated_at=utcnow()))
            return ids

    def release(self, submission_id: str) -> None:
        """Give a claimed job back (its worker failed), so the next delivery may take it at once."""
        with self.sessions.begin() as session:
            session.execute(
                update(Submission)
                .where(Submission.id == submission_id, Submission.state == STATE_RUNNING)
                .values(state=STATE_QUEUED, lease_until=None, updated_at=utcnow())
            )

    def batch_counts(self, batch_id: str) -> BatchCounts:
        with self.sessions() as session:
            row = session.execute(
                select(
                    func.count(),
                    func.sum(case((Submission.state == STATE_QUEUED, 1), else_=0)),
                    func.sum(case((Submission.state == STATE_RUNNING, 1), else_=0)),
                    func.sum(case((Submission.state == STATE_DONE, 1), else_=0)),
                    func.sum(
                        case(((Submission.state == STATE_DONE) & Submission.passed.is_(True), 1), else_=0)
                    ),
                    func.sum(
                        case(((Submission.state == STATE_DONE) & Submission.passed.is_(False), 1), else_=0)
                    ),
                ).where(Submission.batch_id == batch_id)
            ).one()
        total, queued, running, done, passed, failed = (int(v or 0) for v in row)
        return BatchCounts.counted(total, queued, running, done, passed, failed, done - passed - failed)

    def batch_items(self, batch_id: str) -> list[Submission]:
        with self.sessions() as session:
            return list(
                session.scalars(
                    select(Submission)
                    .options(defer(Submission.source))
                    .where(Submission.batch_id == batch_id)
                    .order_by(Submission.position)
                )
            )

    def requeue_batch(self, batch_id: str) -> list[str]:
        """Regrade: every item back to queued (its old result stays until the new one lands)."""
        with self.sessions.begin() as session:
            session.execute(
                update(Submission)
                .where(Submission.batch_id == batch_id)
                .values(state=STATE_QUEUED, lease_until=None, updated_at=utcnow())
            )
            batch = session.get(Batch, batch_id)
            if batch is not None:
                batch.regrades += 1
            ids = session.scalars(
                select(Submission.id).where(Submission.batch_id == batch_id).order_by(Submission.position)
            )
            return list(ids)

    # -- the instructor's views -------------------------------------------------------
    def list_batches(self, limit: int = 1000) -> list[tuple[Batch, BatchCounts]]:
        """Every batch, newest first, with its counts (one grouped query)."""
        counts = (
            select(
                Submission.batch_id.label("batch_id"),
                func.count().label("total"),
                func.sum(case((Submission.state == STATE_QUEUED, 1), else_=0)).label("queued"),
                func.sum(case((Submission.state == STATE_RUNNING, 1), else_=0)).label("running"),
                func.sum(case((Submission.state == STATE_DONE, 1), else_=0)).label("done"),
                func.sum(
                    case(((Submission.state == STATE_DONE) & Submission.passed.is_(True), 1), else_=0)
                ).label("passed"),
            )
            .where(Submission.batch_id.is_not(None))
            .group_by(Submission.batch_id)
            .subquery()
        )
        with self.sessions() as session:
            rows = session.execute(
                select(Batch, counts.c.total, counts.c.queued, counts.c.running, counts.c.done,
                       counts.c.passed)
                .outerjoin(counts, counts.c.batch_id == Batch.id)
                .order_by(Batch.created_at.desc(), Batch.id)
                .limit(limit)
            ).all()  # fmt: skip
        out = []
        for batch, *values in rows:
            total, queued, running, done, passed = (int(v or 0) for v in values)
            out.append((batch, BatchCounts.counted(total, queued, running, done, passed, done - passed)))
        return out

    def batch_sources(self, batch_id: str) -> list[Submission]:
        """A batch's items with their sources (for comparing them with each other)."""
        with self.sessions() as session:
            return list(
                session.scalars(
                    select(Submission).where(Submission.batch_id == batch_id).order_by(Submission.position)
                )
            )

    def job_counts(self) -> dict[str, int]:
        """How many submissions are in each state (what /metrics reports as jobs)."""
        with self.sessions() as session:
            rows = session.execute(select(Submission.state, func.count()).group_by(Submission.state)).all()
        return {str(state): int(count) for state, count in rows}

    # -- the queue workers' heartbeats ------------------------------------------------
    def beat(self, worker: str, facts: dict[str, Any]) -> None:
        """Record that a queue worker is alive, with what /healthz shows of it."""
        values = {k: facts[k] for k in _BEAT_FIELDS if k in facts}
        with self.sessions.begin() as session:
            row = session.get(WorkerBeat, worker[:200])
            if row is None:
                session.add(WorkerBeat(id=worker[:200], started_at=utcnow(), seen_at=utcnow(), **values))
            else:
                for key, value in values.items():
                    setattr(row, key, value)
                row.seen_at = utcnow()
            # Workers that were killed never said goodbye: forget them after a day.
            session.execute(delete(WorkerBeat).where(WorkerBeat.seen_at < utcnow() - timedelta(days=1)))

    def forget_worker(self, worker: str) -> None:
        with self.sessions.begin() as session:
            session.execute(delete(WorkerBeat).where(WorkerBeat.id == worker[:200]))

    def workers_seen(self, within_s: float) -> list[WorkerBeat]:
        """Workers whose last heartbeat is at most `within_s` seconds old."""
        since = utcnow() - timedelta(seconds=within_s)
        with self.sessions() as session:
            return list(session.scalars(select(WorkerBeat).where(WorkerBeat.seen_at >= since)))

    # -- instructor coefficient sets ------------------------------------------------
    def instructor_sets(self) -> tuple[tuple[str, SetRows], ...]:
        """Every instructor set, oldest first, as GradeConfig.extra_sets wants them."""
        with self.sessions() as session:
            rows = session.scalars(
                select(InstructorSet).order_by(InstructorSet.created_at, InstructorSet.name)
            )
            return tuple(
                (row.name, tuple((float(r), float(g), float(b)) for r, g, b in json.loads(row.coefficients)))
                for row in rows
            )

    def add_instructor_sets(self, sets: Sequence[tuple[str, SetRows]]) -> None:
        """Add or replace sets by name, all in one transaction."""
        with self.sessions.begin() as session:
            for name, rows in sets:
                session.merge(InstructorSet(name=name, coefficients=json.dumps([list(r) for r in rows])))

    def delete_instructor_set(self, name: str) -> bool:
        with self.sessions.begin() as session:
            found = session.get(InstructorSet, name)
            if found is None:
                return False
            session.delete(found)
            return True

    def ping(self) -> bool:
        with self.sessions() as session:
            return session.execute(select(1)).scalar() == 1


def _held_by(attempt: int | None) -> tuple[Any, ...]:
    """The conditions of a write made under a claim: the row is still running that attempt."""
    if attempt is None:
        return ()
    return (Submission.state == STATE_RUNNING, Submission.attempts == attempt)


_BEAT_FIELDS = ("pid", "gl_renderer", "gl_version", "config_key", "size", "busy", "completed", "restarts")


def _aware(moment: datetime) -> datetime:
    """SQLite hands back naive datetimes; they were written in UTC."""
    return moment if moment.tzinfo is not None else moment.replace(tzinfo=utcnow().tzinfo)
