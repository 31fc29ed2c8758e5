"""Helpers of the scaled-out tests: the real local servers, databases made per test, and
real queue workers (`python -m app.worker`) started as processes."""

from __future__ import annotations

import os
import secrets
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

import pytest
from fastapi.testclient import TestClient

from tests.utils.web import EXAMPLES, ROOT, TOKEN, ChildProcess

# The servers this kind of machine (and CI) runs; override to point elsewhere.
POSTGRES = os.environ.get("GRADER_TEST_POSTGRES", "postgresql+psycopg://postgres@127.0.0.1:5432/postgres")
REDIS = os.environ.get("GRADER_TEST_REDIS", "redis://127.0.0.1:6379/0")
AMQP = os.environ.get("GRADER_TEST_AMQP", "amqp://guest:guest@127.0.0.1:5672//")

QUEUE_TIMEOUT_S = 10.0  # the grading limit of the queue backend's web process and its worker
SEED = (1 << 128) + 7_340_029  # one for the web process and its workers (GRADER_HIDDEN_SEED), 128 bits
RUN = secrets.token_hex(4)  # this test run's names: parallel runs never share a queue or a database


def reachable(url: str, default_port: int) -> bool:
    parts = urlsplit(url)
    try:
        with socket.create_connection(
            (parts.hostname or "127.0.0.1", parts.port or default_port), timeout=1.0
        ):
            return True
    except OSError:
        return False


def need(url: str, port: int, what: str) -> str:
    if not reachable(url, port):
        pytest.skip(f"{what} is not reachable at {urlsplit(url).netloc}: the scaled-out tests need it")
    return url


def need_postgres() -> str:
    need(POSTGRES, 5432, "PostgreSQL")
    try:
        import psycopg  # noqa: F401
    except ImportError:
        pytest.skip("psycopg is not installed (pip install -e '.[scale]')")
    return POSTGRES


def need_broker(url: str) -> str:
    try:
        import celery  # noqa: F401
    except ImportError:
        pytest.skip("celery is not installed (pip install -e '.[scale]')")
    return need(url, 6379 if url.startswith("redis") else 5672, "the broker")


@contextmanager
def postgres_database(label: str) -> Iterator[str]:
    """A fresh PostgreSQL database for one test (or module), dropped afterwards."""
    from sqlalchemy import create_engine, text
    from sqlalchemy.engine import make_url

    name = f"shgrader_test_{RUN}_{label}_{secrets.token_hex(2)}"
    admin = create_engine(POSTGRES, isolation_level="AUTOCOMMIT")
    with admin.connect() as connection:
        connection.execute(text(f'CREATE DATABASE "{name}"'))
    try:
        yield make_url(POSTGRES).set(database=name).render_as_string(hide_password=False)
    finally:
        with admin.connect() as connection:
            connection.execute(text(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)'))
        admin.dispose()


def queue_name(label: str) -> str:
    return f"shgrader-test-{RUN}-{label}-{secrets.token_hex(2)}"


def forget_queue(broker_url: str, queue: str) -> None:
    """Remove what a test's queue left on the broker (RabbitMQ's durable queue, Redis's keys)."""
    if broker_url.startswith("redis"):
        import redis

        client = redis.Redis.from_url(broker_url)
        try:
            keys = list(client.scan_iter(match=f"*{queue}*", count=1000))
            if keys:
                client.delete(*keys)
        finally:
            client.close()
        return
    from kombu import Connection

    with Connection(broker_url, connect_timeout=5) as connection:
        channel = connection.channel()
        try:
            channel.queue_delete(queue)
            channel.exchange_delete(queue)
        finally:
            channel.close()


def service_env(
    database_url: str, broker_url: str, queue: str, data_dir: Path, **extra: str
) -> dict[str, str]:
    """The environment a web process and its workers share."""
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
        "DATABASE_URL": database_url,
        "GRADER_BROKER_URL": broker_url,
        "GRADER_QUEUE_NAME": queue,
        "GRADER_DATA_DIR": str(data_dir),
        "GRADER_INSTRUCTOR_TOKEN": TOKEN,
        "GRADER_RATE_LIMIT_PER_MINUTE": "100000",
        "GRADER_RATE_LIMIT_BURST": "100000",
        "GRADER_HIDDEN_SEED": str(SEED),
        **extra,
    }
    return env


class QueueWorker(ChildProcess):
    """One `python -m app.worker` process: SIGTERM is Celery's warm shutdown."""

    stop_signal = signal.SIGTERM
    stop_wait_s = 20.0

    def __init__(
        self,
        env: dict[str, str],
        log: Path,
        concurrency: int = 2,
        name: str | None = None,
        options: tuple[str, ...] = (),
    ) -> None:
        self.env = env
        self.options = options  # more of `python -m app.worker`'s options
        self.log = log
        self.concurrency = concurrency
        self.name = name or f"w{secrets.token_hex(3)}@test"
        self.process: subprocess.Popen[bytes] | None = None

    def start(self) -> QueueWorker:
        self.log.parent.mkdir(parents=True, exist_ok=True)
        with self.log.open("ab") as log:
            self.process = subprocess.Popen(
                [
                    sys.executable,
                    "-m",
                    "app.worker",
                    f"--concurrency={self.concurrency}",
                    f"--hostname={self.name}",
                    *self.options,
                ],
                cwd=ROOT,
                env=self.env,
                stdout=log,
                stderr=subprocess.STDOUT,
            )
        return self

    def wait_ready(self, timeout: float = 90.0) -> QueueWorker:
        assert self.process is not None
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                raise AssertionError(f"the worker exited: {self.text()}")
            if f"{self.name} ready." in self.text():
                return self
            time.sleep(0.1)
        raise AssertionError(f"the worker did not get ready: {self.text()}")

    def text(self) -> str:
        return self.log.read_text(errors="replace") if self.log.exists() else ""


@dataclass(frozen=True)
class Scaled:
    """The queue backend's servers for a test session: a database, a queue, one worker."""

    database_url: str
    broker_url: str
    queue: str
    worker: QueueWorker


MakeClient = Callable[..., TestClient]


def stop_all(workers: list[QueueWorker]) -> None:
    """SIGTERM to all first, then wait: a warm shutdown over RabbitMQ can take seconds each."""
    for worker in workers:
        if worker.process is not None and worker.process.poll() is None:
            worker.process.send_signal(signal.SIGTERM)
    for worker in workers:
        worker.stop()


def slow_correct(k: int, iterations: int = 2000) -> bytes:
    """A correct shader that takes a while to grade (about 0.2 s per 1000 iterations on llvmpipe)."""
    source = (EXAMPLES / "ggsample10.vert").read_text()
    loop = (
        "  float slow = 0.0;\n"
        f"  for (int i = 0; i < {iterations}; ++i) slow += sin(float(i) * n.x);\n"
        "  idiff = kdiff * e + vec3(slow * 1e-30);"
    )
    assert "  idiff = kdiff * e;" in source
    return (source.replace("  idiff = kdiff * e;", loop) + f"\n// {k}\n").encode()


def rows(database_url: str, batch_id: str) -> list[dict[str, Any]]:
    """The batch's rows as stored, straight from the database."""
    from sqlalchemy import create_engine, text

    engine = create_engine(database_url)
    try:
        with engine.connect() as connection:
            result = connection.execute(
                text(
                    "SELECT id, filename, state, passed, score, attempts, claimed_by FROM submissions "
                    "WHERE batch_id = :b ORDER BY position"
                ),
                {"b": batch_id},
            )
            return [dict(r._mapping) for r in result]
    finally:
        engine.dispose()
