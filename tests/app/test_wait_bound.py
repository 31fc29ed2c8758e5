"""`?wait=true` past its bound (GRADER_WAIT_TIMEOUT_S) is 202, or 503 with fail_on_error,
with Retry-After, on both runners (issue 24, item 3): the local runner answered 201
`queued` (422 with fail_on_error), so `curl -f` passed an ungraded shader."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import httpx
import pytest

from tests.utils.scaled import (
    REDIS,
    forget_queue,
    need_broker,
    need_postgres,
    postgres_database,
    queue_name,
    service_env,
)
from tests.utils.web import LiveServer, runaway_source

BOUND_S = "1"


def check_past_the_bound(base_url: str) -> None:
    """A shader that is not graded within the bound: never a 201 or a 422 (a verdict)."""
    with httpx.Client(base_url=base_url, timeout=60) as http:
        for query, status in (("wait=true", 202), ("wait=true&fail_on_error=true", 503)):
            answer = http.post(f"/api/submissions?{query}", files={"file": ("r.vert", runaway_source())})
            assert answer.status_code == status, (query, answer.status_code, answer.text)
            assert int(answer.headers["Retry-After"]) > 0
            body = answer.json()
            assert body["state"] in ("queued", "running") and "passed" not in body
            later = http.get(f"/api/submissions/{body['id']}").json()
            assert later["state"] != "done"  # the bound passed, not the job


def test_the_local_runner_answers_202_past_the_bound(live_server_factory: Callable[..., LiveServer]) -> None:
    server = live_server_factory(GRADER_WAIT_TIMEOUT_S=BOUND_S, GRADER_TIMEOUT_S="30", GRADER_WORKERS="1")
    check_past_the_bound(server.url)


@pytest.fixture()
def queue_server(tmp_path: Path) -> Iterator[LiveServer]:
    """The queue backend's web process with no worker: nothing is graded."""
    need_postgres()
    broker = need_broker(REDIS)
    queue = queue_name("bound")
    with postgres_database("bound") as database_url:
        env = service_env(database_url, broker, queue, tmp_path / "web")
        env["GRADER_DATABASE_URL"] = env.pop("DATABASE_URL")  # LiveServer drops DATABASE_URL
        env["GRADER_WAIT_TIMEOUT_S"] = BOUND_S
        server = LiveServer(tmp_path / "web", **env).start()
        try:
            yield server
        finally:
            server.stop()
            forget_queue(broker, queue)


@pytest.mark.services
def test_the_queue_runner_answers_202_past_the_bound(queue_server: LiveServer) -> None:
    check_past_the_bound(queue_server.url)
