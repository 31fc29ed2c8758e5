"""Fixtures of the web tests: `client` and `make_client` on each grading backend.

`backend` is `local` (the web process grades in one warm worker pool shared by the
session, state in a real SQLite file per app) or `queue` (state in a PostgreSQL
database, jobs over Redis to a real `python -m app.worker` process; marked `services`,
skipped with its reason where those servers are not running).  Every test that takes
`client` or `make_client` runs on both; `make_local_client` and `make_queue_client`
are there for tests about one backend.  `live_server_factory` starts a real uvicorn.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from grader import GradeConfig, PoolConfig, WorkerPool
from tests.utils.scaled import (
    QUEUE_TIMEOUT_S,
    REDIS,
    SEED,
    MakeClient,
    QueueWorker,
    Scaled,
    forget_queue,
    need_broker,
    need_postgres,
    postgres_database,
    queue_name,
    service_env,
)
from tests.utils.web import EXAMPLES, live_server_factory, settings_for

BACKENDS = ["local", pytest.param("queue", marks=pytest.mark.services)]


@pytest.fixture(scope="session")
def pool() -> Iterator[WorkerPool]:
    with WorkerPool(PoolConfig(workers=2, warm_up=GradeConfig())) as worker_pool:
        yield worker_pool


@pytest.fixture(scope="session")
def scaled(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Scaled]:
    """A PostgreSQL database, a Redis queue and one worker (2 grading processes)."""
    need_postgres()
    broker = need_broker(REDIS)
    data_dir = tmp_path_factory.mktemp("scaled")
    with postgres_database("api") as database_url:
        queue = queue_name("api")
        env = service_env(database_url, broker, queue, data_dir, GRADER_TIMEOUT_S=str(QUEUE_TIMEOUT_S))
        worker = QueueWorker(env, data_dir / "worker.log", concurrency=2).start()
        try:
            worker.wait_ready()
            yield Scaled(database_url, broker, queue, worker)
        finally:
            worker.stop()
            forget_queue(broker, queue)
            forget_queue(broker, f"{queue}-ratelimit")


def _client_maker(
    build: Callable[[Path, dict[str, Any]], TestClient], folders: pytest.TempPathFactory
) -> Iterator[MakeClient]:
    """`make(data_dir=None, **settings)`: a started app; every one is closed at the end."""
    clients: list[TestClient] = []

    def make(data_dir: Path | None = None, **overrides: Any) -> TestClient:
        client = build(data_dir or folders.mktemp("data"), overrides)
        client.__enter__()
        clients.append(client)
        return client

    yield make
    for client in clients:
        client.__exit__(None, None, None)


@pytest.fixture(scope="session")
def make_local_client(pool: WorkerPool, tmp_path_factory: pytest.TempPathFactory) -> Iterator[MakeClient]:
    """Apps that grade in this process's shared pool, each with its own SQLite file."""
    yield from _client_maker(
        lambda folder, overrides: TestClient(create_app(settings_for(folder, **overrides), pool=pool)),
        tmp_path_factory,
    )


@pytest.fixture(scope="session")
def make_queue_client(scaled: Scaled, tmp_path_factory: pytest.TempPathFactory) -> Iterator[MakeClient]:
    """Web processes of the queue backend: they publish, the session's worker grades.
    They share one database, so what one app stores every other sees."""

    def build(folder: Path, overrides: dict[str, Any]) -> TestClient:
        values = {
            "DATABASE_URL": scaled.database_url,
            "broker_url": scaled.broker_url,
            "queue_name": scaled.queue,
            "hidden_seed": SEED,
            "timeout_s": QUEUE_TIMEOUT_S,
            **overrides,
        }
        return TestClient(create_app(settings_for(folder, **values)))

    yield from _client_maker(build, tmp_path_factory)


@pytest.fixture(scope="session", params=BACKENDS)
def backend(request: pytest.FixtureRequest) -> str:
    name: str = request.param
    return name


@pytest.fixture(scope="session")
def make_client(backend: str, request: pytest.FixtureRequest) -> MakeClient:
    """Start an app on this test's backend; closed at the end of the session."""
    maker: MakeClient = request.getfixturevalue(f"make_{backend}_client")
    return maker


@pytest.fixture(scope="session")
def client(make_client: MakeClient) -> TestClient:
    """The app most API tests share (one per backend)."""
    return make_client()


@pytest.fixture(scope="session")
def queue_client(make_queue_client: MakeClient) -> TestClient:
    return make_queue_client()


@pytest.fixture(scope="session")
def correct_source() -> bytes:
    return (EXAMPLES / "ggsample10.vert").read_bytes()


@pytest.fixture(scope="session")
def xor_source() -> bytes:
    return (EXAMPLES / "wrong-xor.vert").read_bytes()


@pytest.fixture(scope="session")
def cosine_source() -> bytes:
    return (EXAMPLES / "wrong-cosine.vert").read_bytes()


__all__ = ["live_server_factory"]
