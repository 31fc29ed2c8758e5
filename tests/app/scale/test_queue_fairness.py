"""The queue backend keeps the promises of the local one (issue 11, items 7 and 10): a
newcomer's upload is served while another client's runaways grade, and a worker stopped
mid-grade leaves no process behind.  Real PostgreSQL, Redis, Celery and uvicorn."""

from __future__ import annotations

import os
import signal
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import httpx
import pytest

from tests.app.test_engine_faults import write_sphere_obj
from tests.app.test_shutdown import runaway
from tests.utils.fairness import CORRECT, SLOW, client_from, newcomer_served_beside_runaways, states
from tests.utils.processes import busy_cores, descendants, group_members, running
from tests.utils.scaled import (
    REDIS,
    QueueWorker,
    forget_queue,
    need_broker,
    need_postgres,
    postgres_database,
    queue_name,
    service_env,
)
from tests.utils.stored import one_grading, others_when_started
from tests.utils.waiting import wait_until
from tests.utils.web import HTTP, LiveServer, graded_body

pytestmark = pytest.mark.services


@pytest.fixture()
def database() -> Iterator[str]:
    need_postgres()
    with postgres_database("fair") as url:
        yield url


@dataclass(frozen=True)
class QueueService:
    """A queue worker and web servers on one database and one queue."""

    worker: QueueWorker
    servers: list[LiveServer]
    database_url: str

    @property
    def server(self) -> LiveServer:
        return self.servers[0]


StartService = Callable[..., QueueService]


@pytest.fixture()
def queue_service(database: str, tmp_path: Path) -> Iterator[StartService]:
    """Starts the queue backend (`start(name, concurrency, web=1, **settings)`): a worker,
    ready, then `web` web servers; all stopped and the queue forgotten after the test."""
    started: list[tuple[str, str, QueueWorker, list[LiveServer]]] = []

    def start(name: str, concurrency: int, web: int = 1, **settings: str) -> QueueService:
        broker = need_broker(REDIS)
        queue = queue_name(name)
        env = service_env(database, broker, queue, tmp_path, **settings)
        worker = QueueWorker(env, tmp_path / "worker.log", concurrency=concurrency).start()
        servers: list[LiveServer] = []
        started.append((broker, queue, worker, servers))
        worker.wait_ready()
        web_env = {**{k: v for k, v in env.items() if k != "DATABASE_URL"}, "GRADER_DATABASE_URL": database}
        for k in range(web):
            servers.append(LiveServer(tmp_path / f"web{k}", **web_env).start())
        return QueueService(worker, servers, database)

    yield start
    for broker, queue, worker, servers in started:
        for server in servers:
            server.stop()
        worker.stop()
        forget_queue(broker, queue)
        forget_queue(broker, f"{queue}-ratelimit")


def test_a_newcomer_is_served_while_another_clients_runaways_grade(queue_service: StartService) -> None:
    service = queue_service("fair", 2, GRADER_TIMEOUT_S="3", GRADER_VISIBILITY_TIMEOUT_S="25")
    server = service.server
    with (
        busy_cores(),
        client_from("127.0.0.2", server, 30) as hog,
        client_from("127.0.0.3", server, 30) as newcomer,
    ):
        newcomer_served_beside_runaways(hog, newcomer, service.database_url)


class RunningCount:
    """The most of `ids` seen running at once, read in one query (one snapshot) at a time."""

    def __init__(self, database_url: str, ids: list[str]) -> None:
        from sqlalchemy import create_engine, text

        self.engine = create_engine(database_url)
        self.query = text("SELECT count(*) FROM submissions WHERE state = 'running' AND id = ANY(:ids)")
        self.ids = ids
        self.most = 0
        self.stopping = threading.Event()
        self.thread = threading.Thread(target=self.watch, daemon=True)

    def watch(self) -> None:
        with self.engine.connect() as connection:
            while not self.stopping.wait(0.02):
                running = connection.execute(self.query, {"ids": self.ids}).scalar_one()
                self.most = max(self.most, int(running))
                connection.rollback()

    def __enter__(self) -> RunningCount:
        self.thread.start()
        return self

    def __exit__(self, *_: object) -> None:
        self.stopping.set()
        self.thread.join(timeout=10)
        self.engine.dispose()


def test_the_per_client_cap_holds_across_two_web_processes(queue_service: StartService) -> None:
    """One client uploading through two web processes (behind a load balancer) still has one
    job grading at a time, while a worker slot is free; a newcomer still gets that slot."""
    service = queue_service("cap", 2, web=2, GRADER_TIMEOUT_S="3", GRADER_VISIBILITY_TIMEOUT_S="25")
    servers = service.servers
    hogs = [client_from("127.0.0.2", s, 30) for s in servers]
    newcomer = client_from("127.0.0.3", servers[1], 30)
    runaways = []
    for k in range(4):  # alternately through each web process
        made = hogs[k % 2].post("/api/submissions", files={"file": (f"r{k}.vert", SLOW)})
        assert made.status_code == 201
        runaways.append(made.json()["id"])
    database = service.database_url
    with RunningCount(database, runaways) as seen:
        wait_until(lambda: one_grading(database, runaways), what="the first runaway to grade")
        made = newcomer.post("/api/submissions", files={"file": ("mine.vert", CORRECT)})
        assert made.status_code == 201
        mine = made.json()["id"]
        seen_then = wait_until(
            lambda: others_when_started(database, mine, runaways), what="the newcomer's job to start"
        )
        answer = wait_until(lambda: graded_body(newcomer, mine), what="the newcomer's grade")
        wait_until(lambda: states(hogs[0], runaways) == ["done"] * 4, 180, what="every runaway to be graded")
    assert answer["passed"] is True, answer
    assert seen_then.count("queued") >= 1, seen_then  # it went before the client's later runaways
    assert seen.most == 1, f"{seen.most} of one client's jobs graded at once"
    assert [hogs[0].get(f"/api/submissions/{i}").json()["status"] for i in runaways] == ["timeout"] * 4
    for http in (*hogs, newcomer):
        http.close()


@pytest.mark.parametrize("stop", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_stopping_a_queue_worker_mid_grade_ends_every_child(
    queue_service: StartService, stop: signal.Signals
) -> None:
    service = queue_service("stop", 2, GRADER_TIMEOUT_S="600", GRADER_VISIBILITY_TIMEOUT_S="1300")
    worker, server = service.worker.process, service.server
    assert worker is not None
    made = HTTP.post(f"{server.url}/api/submissions", files={"file": ("spin.vert", runaway())}, timeout=30)
    state = f"{server.url}/api/submissions/{made.json()['id']}"
    wait_until(lambda: HTTP.get(state, timeout=10).json()["state"] == "running", what="grading to start")
    children = descendants(worker.pid)
    groups = [pid for pid in children if os.getpgid(pid) == pid]  # each grading process leads one
    assert len(groups) >= 2, children
    worker.send_signal(stop)
    # Celery's warm shutdown waits for the running task; the pool ends it and its group.
    worker.wait(timeout=120)
    wait_until(lambda: not any(running(pid) for pid in children), 30, what="every child of the worker to end")
    assert [group for group in groups if group_members(group)] == []


def test_an_internal_error_on_the_queue_backend_is_retried_then_graded(
    queue_service: StartService, tmp_path: Path
) -> None:
    """A real transient fault of ours: the mesh to grade on is missing, then appears."""
    mesh = tmp_path / "late.obj"
    server = queue_service("retry", 1, GRADER_MESH=str(mesh), GRADER_TIMEOUT_S="8").server
    with httpx.Client(base_url=server.url, timeout=30) as http:
        made = http.post("/api/submissions", files={"file": ("ok.vert", CORRECT)})
        url = f"/api/submissions/{made.json()['id']}"
        note = wait_until(lambda: http.get(url).json().get("note"), what="the retry note")
        assert "retry" in note["en"] and http.get(url).json()["state"] != "done"
        write_sphere_obj(mesh)
        wait_until(lambda: http.get(url).json()["state"] == "done", 180, what="the retry to grade")
        graded = http.get(url).json()
    assert graded["status"] == "graded" and graded["passed"] is True
