"""LTI storage (app.storage.lti_scores, lti_registry) on a real SQLite file, and on PostgreSQL
where the server runs (marked `services`): what is owed under each policy, a newer grade
replacing one not yet sent, the wait after a failure, one sender's claim keeping another
web process's sender off the same score, and a nonce taken only once."""

from __future__ import annotations

import json
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import pytest
from sqlalchemy import Engine, update

from app.lti.outbox import grade_of
from app.storage.database import init_database
from app.storage.lti_people import LaunchFacts, LtiPeople
from app.storage.lti_registry import LaunchCache, NewPlatform, PlatformRegistry
from app.storage.lti_scores import ScoreOutbox
from app.storage.models import STATE_DONE, Submission
from app.storage.repository import NewItem, Repository
from tests.utils.scaled import need_postgres, postgres_database


@pytest.fixture(params=["sqlite", pytest.param("postgresql", marks=pytest.mark.services)])
def url(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[str]:
    if request.param == "sqlite":
        yield f"sqlite:///{tmp_path / 'grader.db'}"
        return
    need_postgres()
    with postgres_database("lti") as database_url:
        yield database_url


def _world(url: str) -> tuple[Repository, LtiPeople, ScoreOutbox, LaunchFacts]:
    engine, sessions = init_database(url)
    _ENGINES.append(engine)
    platform = PlatformRegistry(sessions).register(
        NewPlatform(
            "https://moodle.example", "c1", "https://m/auth", "https://m/token", "https://m/jwks", ("d1",)
        )
    )
    facts = LaunchFacts(
        platform_id=platform.id, issuer="https://moodle.example", client_id="c1", deployment_id="d1",
        message_type="LtiResourceLinkRequest", sub="s1", name="Student One", roles=("Learner",),
        context_id="course", context_title="CG", resource_link_id="link", resource_link_title="SH",
        ags={"lineitems": "https://m/lineitems", "scope": ["https://purl.imsglobal.org/spec/lti-ags/scope/score"]},
        memberships_url=None, deep_linking=None,
    )  # fmt: skip
    people = LtiPeople(sessions)
    people.remember(facts)
    return Repository(sessions), people, ScoreOutbox(sessions), facts


_ENGINES: list[Engine] = []
REPORT = {"file": "a.vert", "status": "graded", "passed": False, "score": 50.0, "frames": [], "diagnoses": []}


@pytest.fixture(autouse=True)
def _closed() -> Iterator[None]:
    """Each test's database connections closed, so PostgreSQL can drop its database."""
    yield
    while _ENGINES:
        _ENGINES.pop().dispose()


def _graded(repository: Repository, people: LtiPeople, ticket: str, score: float) -> str:
    holder = people.holder(ticket)
    assert holder is not None
    row = repository.create_submission(NewItem("a.vert", f"// {score}".encode(), student="Student One"))
    people.attach(row.id, holder)
    with repository.sessions.begin() as session:  # what a worker's stored grade leaves
        session.execute(
            update(Submission).where(Submission.id == row.id).values(state=STATE_DONE, score=score)
        )
    return row.id


def _grading(row: Submission) -> tuple[float, float, str]:
    return float(row.score or 0.0), 100.0, f"scored {row.score:g}"


def test_the_owed_grade_follows_the_policy_and_one_sender_claims_it(url: str) -> None:
    repository, people, outbox, facts = _world(url)
    ticket = people.open_ticket(facts, 3600)
    first = _graded(repository, people, ticket, 90.0)
    assert outbox.owe_new_grades(_grading) == 1
    second = _graded(repository, people, ticket, 40.0)
    outbox.owe_new_grades(_grading)  # before the first was sent: replaced, one row still
    (due,) = outbox.due()
    assert (due.submission_id, due.score_given, due.comment) == (second, 40.0, "scored 40")
    assert outbox.due() == []  # claimed: another process's sender gets nothing now
    outbox.failed(due, "HTTP 503: down", wait_s=0.0)
    (again,) = outbox.due()
    assert again.tries == 1
    outbox.sent(again)
    assert outbox.due() == [] and outbox.owe_new_grades(_grading) == 0
    (row,) = outbox.students(facts.link_key, facts.context_key)
    assert (row.attempts, row.latest, row.best, row.sent) == (2, 40.0, 90.0, "sent")

    people.set_policy(facts.link_key, "best")
    outbox.owe_new_grades(_grading)
    (best,) = outbox.due()
    assert (best.submission_id, best.score_given, best.tries) == (first, 90.0, 0)


def test_a_failed_score_waits_before_it_is_tried_again(url: str) -> None:
    repository, people, outbox, facts = _world(url)
    _graded(repository, people, people.open_ticket(facts, 3600), 100.0)
    outbox.owe_new_grades(_grading)
    (due,) = outbox.due()
    outbox.failed(due, "ConnectionError: refused", wait_s=3600.0)
    assert outbox.due() == []
    (row,) = outbox.students(facts.link_key, facts.context_key)
    assert row.sent == "pending" and row.last_error == "ConnectionError: refused"


def test_an_activity_without_a_grade_service_owes_nothing(url: str) -> None:
    repository, people, outbox, facts = _world(url)
    without = replace(facts, resource_link_id="link-without-ags", ags=None)
    people.remember(without)
    _graded(repository, people, people.open_ticket(without, 3600), 100.0)
    outbox.owe_new_grades(_grading)
    assert outbox.due() == []


def test_a_nonce_is_taken_once_and_an_expired_one_not_at_all(url: str) -> None:
    engine, sessions = init_database(url)
    _ENGINES.append(engine)
    cache = LaunchCache(sessions)
    cache.set("lti1p3-nonce-abc", True, 600)
    cache.set("lti1p3-nonce-old", True, -1)
    assert cache.get("lti1p3-nonce-abc") is True and cache.get("lti1p3-nonce-old") is None
    assert cache.take("lti1p3-nonce-abc") is True
    assert cache.take("lti1p3-nonce-abc") is False  # a replay finds nothing
    assert cache.take("lti1p3-nonce-old") is False


def test_a_report_that_does_not_read_owes_nothing_and_does_not_stop_the_others(url: str) -> None:
    repository, people, outbox, facts = _world(url)
    ticket = people.open_ticket(facts, 3600)
    broken = _graded(repository, people, ticket, 100.0)
    with repository.sessions.begin() as session:
        session.execute(update(Submission).where(Submission.id == broken).values(report="{not json"))
    outbox.owe_new_grades(grade_of)  # the sender's own grading: no exception, nothing owed
    assert outbox.due() == []
    other = replace(facts, sub="s2", name="Student Two")
    people.remember(other)
    fine = _graded(repository, people, people.open_ticket(other, 3600), 50.0)
    with repository.sessions.begin() as session:
        session.execute(update(Submission).where(Submission.id == fine).values(report=json.dumps(REPORT)))
    outbox.owe_new_grades(grade_of)
    (due,) = outbox.due()
    assert due.sub == "s2" and due.score_given == 50.0
