"""LTI on the queue backend, end to end: a student launched from the loopback
lti1p3platform uploads to a web process (`python -m app`) whose job a queue worker
(`python -m app.worker`, over Redis) grades, state in PostgreSQL; the web process's
outbox sees the grade the worker stored and posts it to the platform's line item."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
from sqlalchemy import create_engine, text

from tests.utils.lti_flow import launch, lti_browser, scores_of, ticket_of, upload_launched
from tests.utils.lti_platform import LEARNER, Person, PlatformState, RunningPlatform
from tests.utils.scaled import (
    REDIS,
    RUN,
    QueueWorker,
    forget_queue,
    need_broker,
    need_postgres,
    postgres_database,
    queue_name,
    service_env,
    stop_all,
)
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, EXAMPLES, HTTP, LiveServer

pytestmark = pytest.mark.services

CORRECT = (EXAMPLES / "ggsample10.vert").read_bytes()
LINK = "activity-queued"


@pytest.fixture()
def database() -> Iterator[str]:
    need_postgres()
    with postgres_database("lti") as url:
        yield url


def _outbox(database: str) -> list[tuple[str, str | None]]:
    engine = create_engine(database)
    try:
        with engine.connect() as connection:
            return [
                (str(r[0]), r[1])
                for r in connection.execute(text("SELECT state, last_error FROM lti_scores"))
            ]
    finally:
        engine.dispose()


def _graded_by(database: str, submission_id: str) -> str | None:
    engine = create_engine(database)
    try:
        with engine.connect() as connection:
            return connection.execute(
                text("SELECT claimed_by FROM submissions WHERE id = :i"), {"i": submission_id}
            ).scalar_one()
    finally:
        engine.dispose()


def test_a_launched_upload_graded_by_a_queue_worker_reaches_the_platform(
    database: str, tmp_path: Path
) -> None:
    broker = need_broker(REDIS)
    queue = queue_name("lti")
    env = service_env(database, broker, queue, tmp_path, GRADER_TIMEOUT_S="8")
    worker = QueueWorker(env, tmp_path / "worker.log", name=f"wlti-{RUN}-{tmp_path.name}@test").start()
    web: LiveServer | None = None
    platform: RunningPlatform | None = None
    try:
        worker.wait_ready()
        web_env = {k: v for k, v in env.items() if k != "DATABASE_URL"}
        web_env["GRADER_DATABASE_URL"] = database  # LiveServer drops DATABASE_URL from its environment
        web_env.update(GRADER_LTI_POLL_S="0.2", GRADER_LTI_RETRY_FIRST_S="0.2", GRADER_LTI_RETRY_MAX_S="1")
        web = LiveServer(tmp_path / "web", **web_env).start()
        state = PlatformState(tool_url=web.url)
        state.people["ken"] = Person("ken", "Ken Ono", [LEARNER])
        platform = RunningPlatform(state).start()
        registered = HTTP.post(f"{web.url}/api/lti/platforms", json=state.registration_body(), headers=AUTH)
        assert registered.status_code == 201, registered.text

        with lti_browser() as browser:
            page = launch(browser, platform, "ken", LINK)
        assert page.status_code == 200 and "Ken Ono" in page.text
        body = upload_launched(web, ticket_of(page), CORRECT)
        assert body["student"] == "Ken Ono"
        assert _graded_by(database, body["id"]) == worker.name  # the worker graded it, not the web process
        score = wait_until(lambda: scores_of(state, LINK, "ken"), what="the score at the line item")[-1]
        assert (
            score["scoreGiven"] == pytest.approx(body["score"]) and score["gradingProgress"] == "FullyGraded"
        )
        wait_until(lambda: _outbox(database) == [("sent", None)], what="sent in PostgreSQL's outbox")
    finally:
        if platform is not None:
            platform.stop()
        if web is not None:
            web.stop()
        stop_all([worker])
        forget_queue(broker, queue)
