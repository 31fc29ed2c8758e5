"""Fixtures of the scaled-out tests: PostgreSQL, a broker and real queue workers.

`client` and `make_client` are overridden here, so the API and batch tests imported
into `test_scaled_api.py` run unchanged against PostgreSQL + Celery over Redis, graded
by a `python -m app.worker` process.  Tests that need the servers are marked `services`
(`pytest -m services` selects them) and skip with their reason when one is unreachable.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
from apphelpers import settings_for
from fastapi.testclient import TestClient
from scalehelpers import (
    REDIS,
    SEED,
    QueueWorker,
    forget_queue,
    need_broker,
    need_postgres,
    postgres_database,
    queue_name,
    service_env,
)

from app.main import create_app

TIMEOUT_S = 4.0  # the module's grading limit, web and worker alike


@pytest.fixture(scope="module")
def scaled(tmp_path_factory: pytest.TempPathFactory) -> Iterator[dict[str, Any]]:
    """A PostgreSQL database, a Redis queue and one worker (2 grading processes) for a module."""
    need_postgres()
    broker = need_broker(REDIS)
    data_dir = tmp_path_factory.mktemp("scaled")
    with postgres_database("api") as database_url:
        queue = queue_name("api")
        env = service_env(database_url, broker, queue, data_dir, GRADER_TIMEOUT_S=str(TIMEOUT_S))
        worker = QueueWorker(env, data_dir / "worker.log", concurrency=2).start()
        try:
            worker.wait_ready()
            yield {"database_url": database_url, "broker_url": broker, "queue": queue, "worker": worker}
        finally:
            worker.stop()
            forget_queue(broker, queue)
            forget_queue(broker, f"{queue}-ratelimit")


@pytest.fixture(scope="module")
def make_client(
    scaled: dict[str, Any], tmp_path_factory: pytest.TempPathFactory
) -> Iterator[Callable[..., TestClient]]:
    clients: list[TestClient] = []

    def make(data_dir: Path | None = None, **overrides: Any) -> TestClient:
        folder = data_dir or tmp_path_factory.mktemp("web")
        values = {
            "DATABASE_URL": scaled["database_url"],  # the field reads only its environment names
            "broker_url": scaled["broker_url"],
            "queue_name": scaled["queue"],
            "hidden_seed": SEED,
            "timeout_s": TIMEOUT_S,
            **overrides,
        }
        client = TestClient(create_app(settings_for(folder, **values)))
        client.__enter__()
        clients.append(client)
        return client

    yield make
    for client in clients:
        client.__exit__(None, None, None)


@pytest.fixture(scope="module")
def client(make_client: Callable[..., TestClient]) -> TestClient:
    return make_client()
