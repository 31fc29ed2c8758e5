"""Submissions as stored, read straight from the service's database in one query: one
snapshot, where a submission-by-submission walk over the API lets jobs move between reads."""

from __future__ import annotations

from pathlib import Path


def database_of(data_dir: Path) -> str:
    """The URL of a local server's SQLite database (its default place in the data dir)."""
    return f"sqlite:///{data_dir / 'grader.db'}"


def states_at_once(database_url: str, ids: list[str]) -> list[str]:
    """The state of each of `ids` (in that order), all read in one query."""
    from sqlalchemy import bindparam, create_engine, text

    engine = create_engine(database_url)
    query = text("SELECT id, state FROM submissions WHERE id IN :ids").bindparams(
        bindparam("ids", expanding=True)
    )
    try:
        with engine.connect() as connection:
            found: dict[str, str] = dict(connection.execute(query, {"ids": ids}).tuples().all())
    finally:
        engine.dispose()
    return [found[i] for i in ids]


def others_when_started(database_url: str, job: str, others: list[str]) -> list[str] | None:
    """The states of `others` in a snapshot where `job` has left the queue (None while it
    waits): read after it started, so it is an upper bound of how far they had got."""
    states = states_at_once(database_url, [job, *others])
    return None if states[0] == "queued" else states[1:]


def one_grading(database_url: str, ids: list[str]) -> list[str] | None:
    """The states of `ids` once one of them grades (None before)."""
    seen = states_at_once(database_url, ids)
    return seen if "running" in seen else None
