"""The outbox of scores owed to platforms, and the workspace's view of an activity.

A graded submission made through a launch owes its student's grade (by the activity's
policy: the latest graded attempt, or the best) to the platform's line item.  The grade
is written here first, one row per student and activity, and stays `pending` until the
platform accepts it; a newer grade replaces one not yet sent, and one that was sent is
owed again when a newer grade changes it.  Nothing is lost when the platform is down:
the sender (app.lti.outbox) tries again later with a growing wait.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from datetime import UTC, datetime, timedelta

from sqlalchemy import func, select, update
from sqlalchemy.orm import Session, sessionmaker

from app.storage.lti_people import Activity, activity_of, is_staff
from app.storage.lti_registry import aware
from app.storage.models import (
    STATE_DONE,
    LtiContext,
    LtiResourceLink,
    LtiScore,
    LtiSubmission,
    LtiUser,
    Submission,
)

# What a graded submission sends: (score given, maximum, one line of feedback), or None
# for a result that is no grade (the service's own failure).
Grading = Callable[[Submission], tuple[float, float, str] | None]
PENDING, SENT = "pending", "sent"
CLAIM_S = 120.0  # a sender's hold on a score it is posting (the post's own timeouts are far shorter)


@dataclass(frozen=True)
class StudentRow:
    user_key: str
    sub: str
    name: str | None
    attempts: int
    latest: float | None
    best: float | None
    latest_id: str | None
    sent: str | None  # None: nothing owed yet; "pending" or "sent"
    last_error: str | None


@dataclass(frozen=True)
class DueScore:
    link_key: str
    user_key: str
    submission_id: str
    sub: str
    score_given: float
    score_maximum: float
    comment: str
    owed_at: datetime
    tries: int
    activity: Activity


def _due(score: LtiScore, user: LtiUser, activity: Activity) -> DueScore:
    return DueScore(
        link_key=score.link_key,
        user_key=score.user_key,
        submission_id=score.submission_id,
        sub=user.sub,
        score_given=score.score_given,
        score_maximum=score.score_maximum,
        comment=score.comment,
        owed_at=aware(score.owed_at),
        tries=score.tries,
        activity=activity,
    )


def _attempts(session: Session, link_key: str, user_key: str) -> list[Submission]:
    """The student's graded attempts at the activity, oldest first."""
    return list(
        session.scalars(
            select(Submission)
            .join(LtiSubmission, LtiSubmission.submission_id == Submission.id)
            .where(
                LtiSubmission.link_key == link_key,
                LtiSubmission.user_key == user_key,
                Submission.state == STATE_DONE,
            )
            .order_by(Submission.created_at, Submission.id)
        ).all()
    )


def _chosen(
    attempts: list[Submission], policy: str, grading: Grading
) -> tuple[Submission, tuple[float, float, str]] | None:
    graded = [(row, result) for row in attempts if (result := grading(row)) is not None]
    if not graded:
        return None
    if policy == "best":  # the first of equal bests: a later equal attempt changes nothing
        return max(reversed(graded), key=lambda pair: pair[1][0])
    return graded[-1]


def _owe(session: Session, link: LtiResourceLink, user_key: str, grading: Grading) -> None:
    if not link.lineitem_url and not link.lineitems_url:  # the platform takes no grades here
        return
    chosen = _chosen(_attempts(session, link.id, user_key), link.score_policy, grading)
    if chosen is None:
        return
    row, (given, maximum, comment) = chosen
    owed = session.get(LtiScore, (link.id, user_key))
    if owed is not None and owed.submission_id == row.id and owed.score_given == given:
        return  # already owed or sent, unchanged
    if owed is None:
        owed = LtiScore(link_key=link.id, user_key=user_key)
        session.add(owed)
    owed.submission_id, owed.score_given, owed.score_maximum, owed.comment = row.id, given, maximum, comment
    # The score's AGS timestamp: a platform ignores a score older than the last it took,
    # so it is when the grade became owed (a policy change re-sends an older attempt).
    owed.owed_at = datetime.now(UTC)
    owed.state, owed.tries, owed.last_error = PENDING, 0, None
    owed.next_try_at = datetime.now(UTC)


class ScoreOutbox:
    def __init__(self, sessions: sessionmaker[Session]) -> None:
        self.sessions = sessions

    def owe_new_grades(self, grading: Grading) -> int:
        """Put the grades of newly graded launch submissions in the outbox; how many students."""
        with self.sessions.begin() as session:
            fresh = (
                session.execute(
                    select(LtiSubmission)
                    .join(Submission, Submission.id == LtiSubmission.submission_id)
                    .where(LtiSubmission.scored.is_(False), Submission.state == STATE_DONE)
                    .limit(500)
                )
                .scalars()
                .all()
            )
            owed = {(item.link_key, item.user_key) for item in fresh}
            for item in fresh:
                item.scored = True
            for link_key, user_key in owed:
                link = session.get(LtiResourceLink, link_key)
                if link is not None:
                    _owe(session, link, user_key, grading)
            return len(owed)

    def due(self, limit: int = 20, lease_s: float = CLAIM_S) -> list[DueScore]:
        """Scores due now, each claimed for `lease_s` (its next try moved on), so that
        another web process's sender does not post it at the same time; a sender that
        dies while posting leaves it to be tried again when the claim runs out."""
        now = datetime.now(UTC)
        with self.sessions.begin() as session:
            rows = session.execute(
                select(LtiScore, LtiUser, LtiResourceLink, LtiContext)
                .join(LtiUser, LtiUser.id == LtiScore.user_key)
                .join(LtiResourceLink, LtiResourceLink.id == LtiScore.link_key)
                .join(LtiContext, LtiContext.id == LtiResourceLink.context_key)
                .where(LtiScore.state == PENDING, LtiScore.next_try_at <= now)
                .order_by(LtiScore.next_try_at)
                .limit(limit)
            ).all()
            claimed = []
            for score, user, link, context in rows:
                taken = session.execute(
                    update(LtiScore)
                    .where(LtiScore.link_key == score.link_key, LtiScore.user_key == score.user_key,
                           LtiScore.state == PENDING, LtiScore.next_try_at <= now)
                    .values(next_try_at=now + timedelta(seconds=lease_s))
                    .execution_options(synchronize_session=False)
                )  # fmt: skip
                if getattr(taken, "rowcount", 0) == 1:
                    claimed.append(_due(score, user, activity_of(link, context)))
            return claimed

    def sent(self, due: DueScore) -> None:
        """The platform took it: sent, unless a newer grade replaced it meanwhile."""
        with self.sessions.begin() as session:
            owed = session.get(LtiScore, (due.link_key, due.user_key))
            if (
                owed is not None
                and owed.submission_id == due.submission_id
                and owed.score_given == due.score_given
            ):
                owed.state, owed.sent_at, owed.last_error = SENT, datetime.now(UTC), None
                owed.tries = due.tries + 1

    def failed(self, due: DueScore, error: str, wait_s: float) -> None:
        with self.sessions.begin() as session:
            owed = session.get(LtiScore, (due.link_key, due.user_key))
            if owed is not None and owed.state == PENDING and owed.submission_id == due.submission_id:
                owed.tries = due.tries + 1
                owed.last_error = error[:1000]
                owed.next_try_at = datetime.now(UTC) + timedelta(seconds=wait_s)

    def students(self, link_key: str, context_key: str) -> list[StudentRow]:
        """Every person known in the activity's context, with their attempts at it."""
        with self.sessions() as session:
            users = session.scalars(
                select(LtiUser).where(LtiUser.context_key == context_key).order_by(LtiUser.name, LtiUser.sub)
            ).all()
            out = []
            for user in users:
                attempts = _attempts(session, link_key, user.id)
                if not attempts and is_staff(json.loads(user.roles)):  # the course's teachers
                    continue
                scores = [
                    row.score for row in attempts if row.score is not None and row.status != "internal_error"
                ]
                owed = session.get(LtiScore, (link_key, user.id))
                out.append(
                    StudentRow(user.id, user.sub, user.name, len(attempts), scores[-1] if scores else None,
                               max(scores) if scores else None, attempts[-1].id if attempts else None,
                               owed.state if owed else None, owed.last_error if owed else None)
                )  # fmt: skip
            return out

    def activities(self) -> list[tuple[Activity, int, int]]:
        """Every activity launched so far, newest first, with its students who submitted
        and its grades not yet sent."""
        with self.sessions() as session:
            rows = session.execute(
                select(LtiResourceLink, LtiContext)
                .join(LtiContext, LtiContext.id == LtiResourceLink.context_key)
                .where(LtiResourceLink.resource_link_id.not_like("deep-linking:%"))
                .order_by(LtiResourceLink.created_at.desc())
            ).all()
            submitted = dict(
                session.execute(
                    select(
                        LtiSubmission.link_key, func.count(func.distinct(LtiSubmission.user_key))
                    ).group_by(LtiSubmission.link_key)
                )
                .tuples()
                .all()
            )
            pending = dict(
                session.execute(
                    select(LtiScore.link_key, func.count())
                    .where(LtiScore.state == PENDING)
                    .group_by(LtiScore.link_key)
                )
                .tuples()
                .all()
            )
            return [(activity_of(link, context), submitted.get(link.id, 0), pending.get(link.id, 0))
                    for link, context in rows]  # fmt: skip
