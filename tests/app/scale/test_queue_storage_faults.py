"""The queue backend through a PostgreSQL outage (issue 24, item 1), against a real
uvicorn and a real `python -m app.worker`, both reaching the database through a proxy
that cuts every connection and refuses new ones for 12 s while a batch grades.

It recovered before; now it also says so: /healthz 503 `degraded` with
`storage_unreachable` (not `workers_down`: the heartbeats live in the database), uploads
503 with Retry-After; afterwards every job graded once and right, none stored as "not
graded" (a storage fault is not one of the service's five failures on a job)."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest

from tests.utils.faults import CORRECT, check_batch_graded, outage_while_grading, wait_health
from tests.utils.outage import OutageProxy, proxied_database
from tests.utils.scaled import (
    REDIS,
    RUN,
    QueueWorker,
    forget_queue,
    need_broker,
    queue_name,
    rows,
    service_env,
)
from tests.utils.web import LiveServer, wait_batch

pytestmark = pytest.mark.services

OUTAGE_S = 12.0
COUNT = 16


@pytest.fixture()
def queue_service(tmp_path: Path) -> Iterator[tuple[LiveServer, OutageProxy, str]]:
    """A web process and one worker of two grading processes, over Redis, with the
    database behind the proxy; the web's URL, the proxy, the database's direct URL."""
    broker = need_broker(REDIS)
    queue = queue_name("outage")
    with proxied_database("qoutage") as (database_url, proxy):
        env = service_env(database_url, broker, queue, tmp_path / "web", GRADER_TIMEOUT_S="10")
        worker = QueueWorker(env, tmp_path / "worker.log", concurrency=2, name=f"outage-{RUN}@test")
        web_env = {**env, "GRADER_DATABASE_URL": env["DATABASE_URL"]}  # LiveServer drops DATABASE_URL
        server = LiveServer(tmp_path / "web", **web_env)
        try:
            worker.start().wait_ready()
            server.start()
            yield server, proxy, database_url
        finally:
            server.stop()
            worker.stop()
            forget_queue(broker, queue)


def test_the_queue_backend_grades_on_after_a_postgresql_outage(
    queue_service: tuple[LiveServer, OutageProxy, str],
) -> None:
    server, proxy, database_url = queue_service
    healthy = wait_health(server.url, 200, timeout=60)  # the worker's heartbeat is seen
    assert healthy["status"] == "ok" and healthy["workers"]["processes"] == 1
    with httpx.Client(base_url=server.url, timeout=60) as http:
        batch_id = outage_while_grading(http, proxy, server.url, COUNT, OUTAGE_S)

        assert wait_health(server.url, 200, timeout=90)["reasons"] == []
        wait_batch(http, batch_id, timeout=300)  # a hang bound
        check_batch_graded(http, batch_id, COUNT)
        after = http.post("/api/submissions?wait=true", files={"file": ("a.vert", CORRECT)})
        assert after.status_code == 201 and after.json()["passed"] is True
    # One worker, so every job was claimed by it; a claim lost to the outage is taken again
    # by the same worker once its lease is over, never a second grade stored.
    assert {r["state"] for r in rows(database_url, batch_id)} == {"done"}
