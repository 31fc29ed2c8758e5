"""Alembic migrations: they build exactly the models' schema, and an upgrade keeps the data.

On SQLite always; on PostgreSQL too where the server runs (marked `services`).
"""

from __future__ import annotations

import json
from collections.abc import Iterator
from datetime import UTC, datetime
from pathlib import Path

import pytest
from alembic.autogenerate import compare_metadata
from alembic.migration import MigrationContext
from sqlalchemy import Engine, inspect, text
from sqlalchemy.orm import sessionmaker

from app.storage.database import current_revision, init_database, make_engine, migrate, upgrade
from app.storage.models import Base
from app.storage.repository import Repository
from grader import GradeReport
from tests.utils.scaled import need_postgres, postgres_database

BACKENDS = ["sqlite", pytest.param("postgresql", marks=pytest.mark.services)]
REPORT = {"status": "graded", "passed": True, "score": 100.0, "frames": [], "diagnoses": []}


@pytest.fixture(params=BACKENDS)
def url(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[str]:
    if request.param == "sqlite":
        yield f"sqlite:///{tmp_path / 'grader.db'}"
        return
    need_postgres()
    with postgres_database("migrations") as database_url:
        yield database_url


def old_rows(engine: Engine) -> None:
    """What the first release stored: a batch with a graded item and a queued one, and an upload."""
    created = datetime(2026, 6, 10, 9, 0, tzinfo=UTC)
    with engine.begin() as connection:
        connection.execute(
            text(
                "INSERT INTO batches (id, created_at, kind, archive_name, total, regrades) "
                "VALUES ('b1', :t, 'moodle', 'submissions.zip', 2, 1)"
            ),
            {"t": created},
        )
        insert = text(
            "INSERT INTO submissions (id, created_at, updated_at, filename, sha256, source, student, "
            "state, priority, attempts, status, passed, score, report, config_key, images_ready, batch_id, "
            "position, participant_id, participant_name) VALUES (:id, :t, :t, :f, :sha, :src, :student, "
            ":state, :prio, :att, :status, :passed, :score, :report, :key, :img, :batch, :pos, :pid, :pname)"
        )
        base = {"t": created, "sha": "0" * 64, "student": None, "key": None, "img": False, "status": None,
                "passed": None, "score": None, "report": None, "att": 0}  # fmt: skip
        connection.execute(
            insert,
            [
                {**base, "id": "s1", "f": "ggsample10.vert", "src": b"void main(){}", "state": "done",
                 "prio": 1, "att": 1, "status": "graded", "passed": True, "score": 100.0,
                 "report": json.dumps(REPORT), "key": "k" * 32, "img": True, "batch": "b1", "pos": 0,
                 "pid": "101", "pname": "山田 花子"},
                {**base, "id": "s2", "f": "other.vert", "src": b"\x00\xff", "state": "queued", "prio": 1,
                 "batch": "b1", "pos": 1, "pid": "102", "pname": "Ben Carter"},
                {**base, "id": "s3", "f": "mine.vert", "src": b"x", "state": "running", "prio": 0,
                 "student": "s1234", "batch": None, "pos": 0, "pid": None, "pname": None},
            ],
        )  # fmt: skip


def check_kept(engine: Engine) -> None:
    repository = Repository(sessionmaker(engine, expire_on_commit=False))
    graded = repository.get_submission("s1")
    assert graded is not None
    assert (graded.state, graded.passed, graded.score, graded.participant_name) == (
        "done",
        True,
        100.0,
        "山田 花子",
    )
    assert json.loads(graded.report or "{}") == REPORT and graded.images_ready is True
    assert graded.claimed_by is None and graded.lease_until is None  # the new columns start empty
    queued = repository.get_submission("s2")
    assert queued is not None and queued.source == b"\x00\xff"
    batch = repository.get_batch("b1")
    assert batch is not None and batch.regrades == 1 and batch.archive_name == "submissions.zip"
    counts = repository.batch_counts("b1")
    assert (counts.total, counts.done, counts.queued, counts.passed) == (2, 1, 1, 1)
    assert sorted(repository.pending()) == [("s2", 1), ("s3", 0)]
    # and the new code works on the old rows: the queued job can be claimed and stored
    row, wait = repository.claim_leased("s2", "worker@test", 30.0)
    assert row is not None and wait == 0.0 and row.attempts == 1
    repository.store_result("s2", GradeReport.from_dict({**REPORT, "file": "other.vert"}), "k" * 32, False)
    assert repository.batch_counts("b1").done == 2


HEAD = "0007"  # the newest migration: every start upgrades to it


def test_the_migrations_build_exactly_the_models_schema(url: str) -> None:
    engine, _sessions = init_database(url)
    with engine.connect() as connection:
        assert current_revision(connection) == HEAD
        differences = compare_metadata(MigrationContext.configure(connection, opts={"compare_type": True}),
                                       Base.metadata)  # fmt: skip
    engine.dispose()
    assert differences == []


def test_an_upgrade_from_the_first_revision_keeps_the_data(url: str) -> None:
    engine = make_engine(url)
    with engine.begin() as connection:
        upgrade(connection, "0001")
    assert not inspect(engine).has_table("blobs")
    old_rows(engine)
    migrate(engine)
    with engine.connect() as connection:
        assert current_revision(connection) == HEAD
    assert inspect(engine).has_table("coefficient_sets")
    check_kept(engine)
    migrate(engine)  # starting again changes nothing
    engine.dispose()


def test_an_installation_from_before_migrations_is_stamped_then_upgraded(tmp_path: Path) -> None:
    """The first release built its tables with create_all and kept no alembic_version."""
    url = f"sqlite:///{tmp_path / 'grader.db'}"
    engine = make_engine(url)
    with engine.begin() as connection:
        upgrade(connection, "0001")
        connection.execute(text("DROP TABLE alembic_version"))
    old_rows(engine)
    engine.dispose()
    engine, _sessions = init_database(url)  # what the app does at start
    with engine.connect() as connection:
        assert current_revision(connection) == HEAD
    check_kept(engine)
    engine.dispose()
