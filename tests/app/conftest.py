"""Fixtures of the web tests: one warm worker pool for the whole session, apps over it.

Every app gets its own data dir (a real SQLite file under tmp_path) and its own
runner; they share the pool, so workers start once.  `live_server` starts a real
uvicorn process for the tests that go over the network.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
from apphelpers import EXAMPLES, live_server_factory, settings_for
from fastapi.testclient import TestClient

from app.main import create_app
from grader import GradeConfig, PoolConfig, WorkerPool


@pytest.fixture(scope="session")
def pool() -> Iterator[WorkerPool]:
    with WorkerPool(PoolConfig(workers=2, warm_up=GradeConfig())) as worker_pool:
        yield worker_pool


@pytest.fixture(scope="session")
def make_client(
    pool: WorkerPool, tmp_path_factory: pytest.TempPathFactory
) -> Iterator[Callable[..., TestClient]]:
    """Start an app over the shared pool; closed at the end of the session."""
    clients: list[TestClient] = []

    def make(data_dir: Path | None = None, **overrides: Any) -> TestClient:
        folder = data_dir or tmp_path_factory.mktemp("data")
        client = TestClient(create_app(settings_for(folder, **overrides), pool=pool))
        client.__enter__()
        clients.append(client)
        return client

    yield make
    for client in clients:
        client.__exit__(None, None, None)


@pytest.fixture(scope="session")
def client(make_client: Callable[..., TestClient]) -> TestClient:
    """The app most API tests share."""
    return make_client()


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
