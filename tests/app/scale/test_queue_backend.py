"""What only the queue backend has: a worker on another process, images in the database,
one rate limit shared by web processes, the engine's limits inside the worker, priority.

The API, batch and hostile-input tests run on this backend too: `tests/app/conftest.py`
gives them a `client` per backend.  Here `queue_client` is a web process of the queue
backend whose jobs the session's `python -m app.worker` grades.
"""

from __future__ import annotations

import io
import secrets
import zipfile
from datetime import datetime
from typing import Any

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import create_engine, text

from tests.utils.scaled import MakeClient, Scaled, slow_correct
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, EXAMPLES, runaway_source, upload, wait_batch

pytestmark = pytest.mark.services


def _idle(client: TestClient) -> dict[str, Any] | None:
    """/healthz once nothing is queued or being graded (earlier tests' jobs included)."""
    body: dict[str, Any] = client.get("/healthz").json()
    workers = body["workers"]
    return body if workers["queued_jobs"] == 0 and workers["busy"] == 0 else None


def test_healthz_describes_the_queue_and_its_workers(queue_client: TestClient, scaled: Scaled) -> None:
    body = wait_until(lambda: _idle(queue_client), what="the queue to drain")
    assert body["status"] == "ok"
    assert body["backend"] == "celery" and body["queue"] == scaled.queue
    assert body["gl_renderer"] and body["gl_version"]
    workers = body["workers"]
    assert workers["processes"] == 1 and workers["size"] == 2
    assert [h["id"] for h in workers["hosts"]] == [scaled.worker.name]


def test_the_worker_graded_and_the_images_are_in_the_database(
    queue_client: TestClient, correct_source: bytes, scaled: Scaled
) -> None:
    unique = correct_source + f"\n// {secrets.token_hex(4)}\n".encode()  # not graded before
    graded = upload(queue_client, unique, wait=True, fail_on_error=True).json()
    expected = {f"{n}.png" for n in graded["links"]["images"]}
    engine = create_engine(scaled.database_url)

    def stored() -> tuple[str, int, set[str]] | None:
        """The row's grader and attempts, and its blobs once the pictures are in: the
        report is stored first (the answer comes then), the pictures after it."""
        with engine.connect() as connection:
            claimed_by, attempts, config_key = connection.execute(
                text("SELECT claimed_by, attempts, config_key FROM submissions WHERE id = :i"),
                {"i": graded["id"]},
            ).one()
            names = set(
                connection.execute(
                    text("SELECT name FROM blobs WHERE submission_id = :i AND config_key = :k"),
                    {"i": graded["id"], "k": config_key},
                ).scalars()
            )
        return (claimed_by, attempts, names) if expected <= names else None

    try:
        claimed_by, attempts, _names = wait_until(stored, what="the pictures in the database")
    finally:
        engine.dispose()
    assert expected and claimed_by == scaled.worker.name and attempts == 1
    web_dir = queue_client.app.state.settings.data_dir  # type: ignore[attr-defined]
    assert not (web_dir / "images").exists()  # nothing on the web machine's disk


def test_the_rate_limit_is_shared_by_web_processes(
    make_queue_client: MakeClient, scaled: Scaled, xor_source: bytes
) -> None:
    """Two web processes (apps), one bucket in Redis for the address they both see."""
    queue = f"{scaled.queue}-ratelimit"  # a queue of their own: nothing of theirs is graded
    first = make_queue_client(rate_limit_per_minute=1, rate_limit_burst=3, queue_name=queue)
    second = make_queue_client(rate_limit_per_minute=1, rate_limit_burst=3, queue_name=queue)
    codes = [upload(app, xor_source).status_code for app in (first, second, first, second)]
    assert codes == [201, 201, 201, 429]


def test_a_runaway_shader_stops_at_the_limit_in_the_worker(queue_client: TestClient) -> None:
    """The engine's time limit holds inside the queue worker: the grading process is
    replaced (the heartbeat brings the restart to /healthz) and the next job is graded."""
    before = queue_client.get("/healthz").json()["workers"]["restarts"]
    slow = runaway_source()
    response = upload(queue_client, slow, name="slow.vert", wait=True)
    assert response.status_code == 201
    body = response.json()
    assert body["status"] == "timeout" and body["passed"] is False
    correct = (EXAMPLES / "ggsample10.vert").read_bytes()
    assert upload(queue_client, correct, wait=True).json()["passed"] is True
    restarts = wait_until(
        lambda: queue_client.get("/healthz").json()["workers"]["restarts"] > before and True,
        what="the worker's heartbeat to report the restart",
    )
    assert restarts
    assert queue_client.get("/healthz").json()["workers"]["restarts"] == before + 1


def _finished_at(database_url: str, ids: list[str]) -> dict[str, datetime]:
    engine = create_engine(database_url)
    try:
        with engine.connect() as connection:
            result = connection.execute(
                text("SELECT id, updated_at FROM submissions WHERE id = ANY(:ids)"), {"ids": ids}
            )
            return {row.id: row.updated_at for row in result}
    finally:
        engine.dispose()


def test_a_student_waiting_goes_before_a_queued_batch(
    queue_client: TestClient, correct_source: bytes, scaled: Scaled
) -> None:
    """Student uploads and batch items share the queue; the student's message has the
    higher priority, so it is graded as soon as a grading process is free: only the items
    the worker had already taken (two threads, each one in hand and one prefetched) may
    finish before it, however fast or slow the machine is."""
    wait_until(lambda: _idle(queue_client), what="the queue to drain")
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        for k in range(24):
            z.writestr(f"b{k:02d}.vert", slow_correct(k, 2000))
    batch = queue_client.post(
        "/api/batches", files={"archive": ("b.zip", out.getvalue())}, headers=AUTH
    ).json()
    response = upload(queue_client, correct_source, wait=True, fail_on_error=True)
    assert response.status_code == 201
    wait_batch(queue_client, batch["id"])
    items = queue_client.get(f"/api/batches/{batch['id']}/results.json", headers=AUTH).json()["results"]
    student = response.json()["id"]
    finished = _finished_at(scaled.database_url, [student] + [r["submission_id"] for r in items])
    before = [i for i, at in finished.items() if i != student and at < finished[student]]
    assert len(before) <= 6, f"{len(before)} of 24 batch items were graded before the student's upload"
