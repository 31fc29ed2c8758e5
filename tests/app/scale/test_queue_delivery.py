"""No job lost, none graded twice: real workers killed, a web process restarted, two
workers on one batch, over Redis and RabbitMQ, state in PostgreSQL."""

from __future__ import annotations

import io
import json
import signal
import zipfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest
from fastapi.testclient import TestClient

from app.grading.queue import make_celery
from app.main import create_app
from tests.utils.scaled import (
    AMQP,
    REDIS,
    RUN,
    SEED,
    QueueWorker,
    forget_queue,
    need_broker,
    need_postgres,
    postgres_database,
    queue_name,
    rows,
    service_env,
    slow_correct,
    stop_all,
)
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, EXAMPLES, HTTP, LiveServer, settings_for, wait_batch

pytestmark = pytest.mark.services

WRONG = (EXAMPLES / "wrong-cosine.vert").read_bytes()
# An 8 s limit (the slow items take about 0.5 s alone, several times that with every
# core busy) gives a lease of 21 s (2 x limit + 5): how long a dead worker's job waits
# before another takes it over.  Redis hands an unacknowledged message out again after
# the visibility timeout, by default tied to the limit (the lease + 5 s: 26 s here; it
# was 120 s whatever the limit), so these tests run with the default (issue 24).
FAST = {"GRADER_TIMEOUT_S": "8"}


def batch_zip(count: int, iterations: int) -> bytes:
    """Even items: correct and slow to grade; odd items: wrong and quick."""
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        for k in range(count):
            z.writestr(
                f"s{k:02d}.vert", slow_correct(k, iterations) if k % 2 == 0 else WRONG + f"// {k}\n".encode()
            )
    return out.getvalue()


def check_results(results: list[dict[str, Any]], count: int) -> None:
    assert len(results) == count
    assert len({r["submission_id"] for r in results}) == count
    for row in results:
        k = int(row["file"][1:3])
        assert row["state"] == "done"
        assert row["passed"] is (k % 2 == 0), row
        assert row["score"] == 100.0 if k % 2 == 0 else row["score"] < 100.0


@pytest.fixture()
def database(tmp_path: Path) -> Iterator[str]:
    need_postgres()
    with postgres_database("delivery") as url:
        yield url


def start_workers(env: dict[str, str], folder: Path, count: int, concurrency: int) -> list[QueueWorker]:
    # A worker's name is global on the broker (RabbitMQ keeps its control queue exclusive to
    # one connection): this run's token in it, or a parallel run's worker of the same test
    # makes this one exit with RESOURCE_LOCKED.
    workers = [
        QueueWorker(
            env, folder / f"worker-{k}.log", concurrency=concurrency, name=f"w{k}-{RUN}-{folder.name}@test"
        ).start()
        for k in range(count)
    ]
    try:
        for worker in workers:
            worker.wait_ready()
    except BaseException:  # the ones that did start would outlive the test, names and all
        stop_all(workers)
        raise
    return workers


@pytest.mark.parametrize(("limit_s", "visibility_s"), [(10.0, 30.0), (8.0, 26.0), (60.0, 130.0)])
def test_redis_redelivers_a_dead_workers_job_after_its_lease_not_120_s(
    tmp_path: Path, limit_s: float, visibility_s: float
) -> None:
    """The visibility timeout follows the time limit (a job's lease, 2 x limit + 5, and
    5 s more); it was 120 s whatever the limit, so a killed worker's job waited 2 minutes."""
    redis = {"broker_url": REDIS, "queue_name": "q", "hidden_seed": SEED}
    settings = settings_for(tmp_path, **redis, timeout_s=limit_s)
    options = make_celery(settings).conf.broker_transport_options
    assert options["visibility_timeout"] == visibility_s > settings.lease_s
    assert options["unacked_restore_interval"] <= visibility_s / 10 + 1
    chosen = settings_for(tmp_path, **redis, visibility_timeout_s=40.0)
    assert make_celery(chosen).conf.broker_transport_options["visibility_timeout"] == 40.0
    with pytest.raises(ValueError, match="must exceed a job's lease"):
        settings_for(tmp_path, **redis, visibility_timeout_s=20.0)


@pytest.mark.parametrize("broker", [REDIS, AMQP], ids=["redis", "rabbitmq"])
def test_a_worker_killed_mid_job_leaves_it_to_another(database: str, broker: str, tmp_path: Path) -> None:
    need_broker(broker)
    queue = queue_name("kill")
    env = service_env(database, broker, queue, tmp_path, **FAST)
    workers = start_workers(env, tmp_path, 2, concurrency=1)
    settings = settings_for(
        tmp_path / "web", DATABASE_URL=database, broker_url=broker, queue_name=queue, hidden_seed=SEED,
        timeout_s=8.0,
    )  # fmt: skip
    try:
        with TestClient(create_app(settings)) as client:
            response = client.post(
                "/api/batches", files={"archive": ("b.zip", batch_zip(12, 3000))}, headers=AUTH
            )
            assert response.status_code == 202
            batch_id = response.json()["id"]
            victim, survivor = workers

            def held_by_victim() -> list[str]:
                return [
                    r["id"] for r in rows(database, batch_id)
                    if r["state"] == "running" and r["claimed_by"] == victim.name
                    and r["filename"][1:3] != "00"
                ]  # fmt: skip

            def stopped_holding_a_job() -> list[str] | None:
                """The victim's jobs, read while it is stopped (SIGSTOP: its threads store the
                results, so nothing it holds can change before the kill); let go if none."""
                if not held_by_victim():
                    return None
                assert victim.process is not None
                victim.process.send_signal(signal.SIGSTOP)
                held = held_by_victim()
                if not held:  # it stored that job between the two looks: let it go on
                    victim.process.send_signal(signal.SIGCONT)
                return held or None

            in_flight = wait_until(stopped_holding_a_job, 180, every=0.01, what="the victim to hold a job")
            victim.kill()  # in the middle of grading `in_flight`: no acknowledgement was sent
            stored = {r["id"]: r for r in rows(database, batch_id)}
            assert [
                i for i, r in stored.items() if r["state"] == "running" and r["claimed_by"] == victim.name
            ] == (in_flight)  # still its own: the kill came before the result was stored
            assert sum(r["state"] == "done" for r in stored.values()) < 12

            done = wait_batch(client, batch_id, timeout=240)  # a hang bound: the lease runs out first
            assert done["done"] == 12 and done["passed"] == 6 and done["failed"] == 6
            results = client.get(f"/api/batches/{batch_id}/results.json", headers=AUTH).json()["results"]
        check_results(results, 12)
        final = {r["id"]: r for r in rows(database, batch_id)}
        for submission_id in in_flight:  # graded again, by the other worker, and stored once
            assert final[submission_id]["claimed_by"] == survivor.name
            assert final[submission_id]["attempts"] == 2
        assert all(r["attempts"] == 1 for i, r in final.items() if i not in in_flight)
    finally:
        stop_all(workers)
        forget_queue(broker, queue)


def test_the_web_process_restarted_mid_batch(database: str, tmp_path: Path) -> None:
    broker = need_broker(REDIS)
    queue = queue_name("restart")
    env = service_env(database, broker, queue, tmp_path, **FAST)
    workers = start_workers(env, tmp_path, 1, concurrency=2)
    web_env = {k: v for k, v in env.items() if k != "DATABASE_URL"}
    web_env["GRADER_DATABASE_URL"] = database  # LiveServer drops DATABASE_URL from its environment
    first = LiveServer(tmp_path / "web", **web_env).start()
    second: LiveServer | None = None
    try:
        response = HTTP.post(
            f"{first.url}/api/batches",
            files={"archive": ("b.zip", batch_zip(30, 2000))},
            headers=AUTH,
            timeout=30,
        )
        assert response.status_code == 202
        batch_id = response.json()["id"]

        def three_done() -> dict[str, Any] | None:
            progress: dict[str, Any] = HTTP.get(f"{first.url}/api/batches/{batch_id}", headers=AUTH).json()
            return progress if progress["done"] >= 3 else None

        progress = wait_until(three_done, 180, what="three of the batch to be graded")
        first.kill()
        assert 3 <= progress["done"] < 30, "the restart must come in the middle of the batch"

        second = LiveServer(tmp_path / "web", **web_env).start()  # publishes every pending job again
        with httpx.Client(base_url=second.url, timeout=30) as http:
            done = wait_batch(http, batch_id, timeout=120)
            assert done["total"] == 30 and done["passed"] == 15 and done["failed"] == 15
            results = http.get(f"/api/batches/{batch_id}/results.json", headers=AUTH).json()["results"]
            csv_lines = (
                http.get(f"/api/batches/{batch_id}/results.csv", headers=AUTH).text.strip().splitlines()
            )
        check_results(results, 30)
        assert len(csv_lines) == 31
        # The duplicate messages found their jobs done or held: none was graded twice.
        assert [r["attempts"] for r in rows(database, batch_id)] == [1] * 30
    finally:
        for server in (first, second):
            if server is not None:
                server.stop()
        stop_all(workers)
        forget_queue(broker, queue)


def test_two_workers_share_one_batch(database: str, tmp_path: Path) -> None:
    COUNT = 24
    broker = need_broker(AMQP)
    queue = queue_name("share")
    env = service_env(database, broker, queue, tmp_path, **FAST)
    workers = start_workers(env, tmp_path, 2, concurrency=1)
    settings = settings_for(
        tmp_path / "web", DATABASE_URL=database, broker_url=broker, queue_name=queue, hidden_seed=SEED
    )
    try:
        with TestClient(create_app(settings)) as client:
            response = client.post(
                "/api/batches", files={"archive": ("b.zip", batch_zip(COUNT, 2000))}, headers=AUTH
            )
            batch_id = response.json()["id"]
            # A student's upload meanwhile goes before the queued items (RabbitMQ priorities).
            student = client.post(
                "/api/submissions?wait=true",
                files={"file": ("s.vert", (EXAMPLES / "ggsample10.vert").read_bytes())},
            )
            assert student.status_code == 201 and student.json()["passed"] is True
            assert client.get(f"/api/batches/{batch_id}", headers=AUTH).json()["done"] < COUNT - 6
            events = []
            with client.stream("GET", f"/api/batches/{batch_id}/events?interval=0.1", headers=AUTH) as stream:
                for line in stream.iter_lines():
                    if line.startswith("data: "):
                        events.append(json.loads(line[6:]))
            results = client.get(f"/api/batches/{batch_id}/results.json", headers=AUTH).json()["results"]
            health = client.get("/healthz").json()
        assert events[-1]["status"] == "done" and events[-1]["done"] == COUNT
        assert [e["done"] for e in events] == sorted(e["done"] for e in events)
        check_results(results, COUNT)
        stored = rows(database, batch_id)
        by_worker = {w.name: sum(r["claimed_by"] == w.name for r in stored) for w in workers}
        assert all(n >= 3 for n in by_worker.values()), by_worker  # both took a fair share
        assert sum(by_worker.values()) == COUNT
        assert [r["attempts"] for r in stored] == [1] * COUNT
        assert health["workers"]["processes"] == 2 and health["workers"]["size"] == 2
    finally:
        stop_all(workers)
        forget_queue(broker, queue)


def test_jobs_stored_while_the_broker_was_down_are_published_at_the_next_start(
    database: str, tmp_path: Path
) -> None:
    """The web process stores first and publishes second: with the broker unreachable the
    upload still succeeds, and the next start publishes what is pending."""
    broker = need_broker(REDIS)
    queue = queue_name("down")
    common = {"DATABASE_URL": database, "queue_name": queue, "hidden_seed": SEED}
    down = settings_for(tmp_path / "web", broker_url="redis://127.0.0.1:9/0", **common)  # nothing listens
    with TestClient(create_app(down)) as client:
        # Stored, then published: the broker's absence is logged, not waited for (a hang
        # would end at the suite's per-test timeout).
        response = client.post("/api/batches", files={"archive": ("b.zip", batch_zip(6, 10))}, headers=AUTH)
        assert response.status_code == 202
        batch_id = response.json()["id"]
        health = client.get("/healthz")
        assert health.status_code == 503 and health.json()["status"] == "degraded"
        assert {"workers_down", "broker_unreachable"} <= set(health.json()["reasons"])
    assert {r["state"] for r in rows(database, batch_id)} == {"queued"}

    env = service_env(database, broker, queue, tmp_path, **FAST)
    workers = start_workers(env, tmp_path, 1, concurrency=2)
    try:
        with TestClient(create_app(settings_for(tmp_path / "web", broker_url=broker, **common))) as client:
            done = wait_batch(client, batch_id, timeout=60)
            assert done["done"] == 6 and done["passed"] == 3
        assert [r["attempts"] for r in rows(database, batch_id)] == [1] * 6
    finally:
        stop_all(workers)
        forget_queue(broker, queue)
