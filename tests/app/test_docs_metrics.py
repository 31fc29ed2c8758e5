"""Offline API docs with the real error shape, the index page's links, and /metrics."""

from __future__ import annotations

import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from prometheus_client.parser import text_string_to_metric_families

from app.main import create_app
from tests.utils.scaled import (
    QUEUE_TIMEOUT_S,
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
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, HTTP, free_port, settings_for

METHODS = ("get", "post", "put", "patch", "delete")


def operations(schema: dict[str, Any]) -> list[tuple[str, str, dict[str, Any]]]:
    return [
        (path, method, op)
        for path, item in schema["paths"].items()
        for method, op in item.items()
        if method in METHODS
    ]


def test_every_operation_has_a_summary_and_a_description(client: TestClient) -> None:
    schema = client.get("/openapi.json").json()
    missing = [
        f"{method.upper()} {path}"
        for path, method, op in operations(schema)
        if not op.get("summary") or not op.get("description")
    ]
    assert missing == []
    assert "instructor" in schema["info"]["description"].lower()


def test_errors_are_documented_with_the_real_shape(client: TestClient) -> None:
    schema = client.get("/openapi.json").json()
    components = schema["components"]["schemas"]
    assert "HTTPValidationError" not in components
    assert set(components["ErrorBody"]["properties"]) == {"error", "detail"}
    assert set(components["ErrorDetail"]["required"]) == {"code", "message", "message_ja"}
    for path, method, op in operations(schema):
        responses = op["responses"]
        if op.get("parameters") or op.get("requestBody"):
            assert "422" in responses, (method, path)
        if op.get("security"):
            assert {"401", "403"} <= set(responses), (method, path)
        for status, response in responses.items():
            if status.startswith(("4", "5")):
                body = response["content"]["application/json"]
                if (path, status) == ("/healthz", "503"):  # degraded: the health itself, with its reasons
                    assert body["schema"] == {"$ref": "#/components/schemas/Health"}
                    continue
                error = {"$ref": "#/components/schemas/ErrorBody"}
                # an upload's 422 and 503 may be its report too (fail_on_error): either shape
                assert body["schema"] == error or error in body["schema"].get("anyOf", []), (path, status)
                assert set(body["example"]["error"]) == {"code", "message", "message_ja"}
    # and the example is what the service really answers
    real = client.post("/api/submissions", files={}).json()
    documented = schema["paths"]["/api/submissions"]["post"]["responses"]["422"]["content"]
    assert real["error"]["code"] == documented["application/json"]["example"]["error"]["code"]


def test_docs_and_redoc_load_their_files_from_this_service(client: TestClient) -> None:
    for page in ("/docs", "/redoc"):
        html = client.get(page).text
        sources = re.findall(r'(?:src|href)="([^"]+)"', html) + re.findall(r"url: '([^']+)'", html)
        assert sources, page
        for source in sources:
            assert source.startswith("/"), (page, source)  # no other host
            assert client.get(source).status_code == 200, source
        assert "cdn." not in html and "fonts.googleapis" not in html
    assert '"validatorUrl": null' in client.get("/docs").text.replace("'", '"')


def test_index_links_to_the_instructor_area_and_the_docs(client: TestClient) -> None:
    html = client.get("/?lang=en").text
    assert 'href="/instructor"' in html or 'href="/instructor/batches"' in html
    assert 'href="/docs"' in html
    client.cookies.clear()


def sample(text: str, name: str, **labels: str) -> float | None:
    for family in text_string_to_metric_families(text):
        for s in family.samples:
            if s.name == name and all(s.labels.get(k) == v for k, v in labels.items()):
                return float(s.value)
    return None


def counted(text: str, backend: str, *statuses: str) -> str | None:
    """The scrape once a grade of each status is counted: a grade's duration is observed
    after its report is stored, so whoever waited for the verdict may scrape before that."""
    found = [
        sample(text, "grader_grade_duration_seconds_count", backend=backend, status=status)
        for status in statuses
    ]
    return text if None not in found else None


def test_metrics_count_requests_jobs_and_grades(
    make_local_client: Callable[..., TestClient], correct_source: bytes, xor_source: bytes
) -> None:
    client = make_local_client()
    for source in (correct_source, xor_source):
        response = client.post("/api/submissions?wait=true", files={"file": ("s.vert", source)})
        assert response.status_code == 201
    client.get("/api/submissions/no-such-id")
    client.get("/no/such/page/12345")
    response = client.get("/metrics")
    assert response.status_code == 200
    assert response.headers["content-type"].startswith("text/plain")
    text = wait_until(
        lambda: counted(client.get("/metrics").text, "local", "graded", "compile_error"),
        timeout=60,
        what="both grades on /metrics",
    )
    assert sample(text, "grader_http_requests_total", method="POST", route="/api/submissions") == 2
    assert (
        sample(text, "grader_http_requests_total", route="/api/submissions/{submission_id}", status="404")
        == 1
    )
    assert sample(text, "grader_http_requests_total", route="unmatched", status="404") == 1
    assert "12345" not in text and "no-such-id" not in text  # route templates, never raw paths
    assert (sample(text, "grader_http_request_duration_seconds_count", route="/api/submissions") or 0) >= 2
    assert sample(text, "grader_jobs", backend="local", state="done") == 2
    assert sample(text, "grader_jobs", backend="local", state="queued") == 0
    assert sample(text, "grader_grade_duration_seconds_count", backend="local", status="graded") == 1
    assert sample(text, "grader_grade_duration_seconds_count", backend="local", status="compile_error") == 1
    assert sample(text, "grader_worker_restarts_total", backend="local") is not None
    assert sample(text, "grader_workers", backend="local", state="idle") is not None
    # the batch list is counted under its own route too
    client.get("/api/batches", headers=AUTH)
    again = client.get("/metrics").text
    assert sample(again, "grader_http_requests_total", method="GET", route="/api/batches") == 1


@pytest.mark.services
def test_metrics_of_the_queue_backend_read_the_database_and_the_heartbeats(
    queue_client: TestClient, correct_source: bytes
) -> None:
    response = queue_client.post("/api/submissions?wait=true", files={"file": ("s.vert", correct_source)})
    assert response.status_code == 201 and response.json()["passed"]

    def scraped_with_a_live_worker() -> str | None:  # heartbeats are read every 2 s
        text = queue_client.get("/metrics").text
        return text if (sample(text, "grader_workers", backend="celery", state="idle") or 0) > 0 else None

    text = wait_until(scraped_with_a_live_worker, timeout=60, what="a worker's heartbeat on /metrics")
    assert (sample(text, "grader_jobs", backend="celery", state="done") or 0) >= 1
    assert sample(text, "grader_worker_restarts_total", backend="celery") is not None
    assert sample(text, "grader_jobs", backend="local", state="done") is None


@pytest.mark.services
def test_a_queue_worker_serves_its_own_grade_durations(tmp_path: Path, correct_source: bytes) -> None:
    """Grades happen in the worker: its --metrics-port has their histogram."""
    need_postgres()
    broker = need_broker(REDIS)
    with postgres_database("metrics") as database_url:
        queue = queue_name("metrics")
        env = service_env(database_url, broker, queue, tmp_path, GRADER_TIMEOUT_S=str(QUEUE_TIMEOUT_S))
        port = free_port()
        worker = QueueWorker(env, tmp_path / "worker.log", concurrency=1, options=(f"--metrics-port={port}",))
        try:
            worker.start().wait_ready()
            settings = settings_for(
                tmp_path / "web", DATABASE_URL=database_url, broker_url=broker, queue_name=queue,
                hidden_seed=SEED, timeout_s=QUEUE_TIMEOUT_S,
            )  # fmt: skip
            with TestClient(create_app(settings)) as client:
                response = client.post(
                    "/api/submissions?wait=true", files={"file": ("s.vert", correct_source)}
                )
                assert response.status_code == 201 and response.json()["passed"]
            text = wait_until(
                lambda: counted(
                    HTTP.get(f"http://127.0.0.1:{port}/metrics", timeout=10).text, "celery", "graded"
                ),
                timeout=60,
                what="the grade on the worker's /metrics",
            )
            assert sample(text, "grader_grade_duration_seconds_count", backend="celery", status="graded") == 1
            # one grading process, busy or not (it may still draw the pictures after the verdict)
            busy = sample(text, "grader_workers", backend="celery", state="busy")
            assert (
                busy is not None
                and busy + (sample(text, "grader_workers", backend="celery", state="idle") or 0) == 1
            )
            assert sample(text, "grader_worker_restarts_total", backend="celery") == 0
            assert sample(text, "grader_jobs", backend="celery", state="done") is None  # the web's to say
        finally:
            worker.stop()
            forget_queue(broker, queue)
            forget_queue(broker, f"{queue}-ratelimit")
