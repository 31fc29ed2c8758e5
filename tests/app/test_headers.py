"""Security headers on every response, and HEAD wherever GET is (issue 11, item 10)."""

from __future__ import annotations

import io
import re
import zipfile
from collections.abc import Callable, Iterator
from typing import Any

import httpx
import pytest
from fastapi.testclient import TestClient

from app.http.headers import DOCS_PATHS
from tests.utils.web import AUTH, EXAMPLES, HTTP, TOKEN, LiveServer, wait_batch

SOURCE = (EXAMPLES / "ggsample10.vert").read_bytes()


def _assert_secured(response: httpx.Response) -> None:
    headers = response.headers
    assert headers["x-content-type-options"] == "nosniff", response.url
    policy = headers["content-security-policy"]
    # ours, or a route's own stricter one (an SVG chart's default-src 'none')
    assert "frame-ancestors 'none'" in policy and "default-src '" in policy, response.url
    assert headers["referrer-policy"] == "same-origin"
    assert headers["x-frame-options"] == "DENY"


@pytest.fixture(scope="module")
def graded(client: TestClient) -> dict[str, Any]:
    body: dict[str, Any] = client.post(
        "/api/submissions?wait=true", files={"file": ("a.vert", SOURCE)}
    ).json()
    return body


def test_every_kind_of_response_carries_the_headers(client: TestClient, graded: dict[str, Any]) -> None:
    sid = graded["id"]
    image = next(iter(graded["links"]["images"].values()))
    answers = [
        client.get("/"),
        client.get(f"/s/{sid}"),
        client.get(f"/api/submissions/{sid}"),
        client.get(image),
        client.get(f"/api/submissions/{sid}/source"),
        client.get("/static/style.css"),
        client.get("/healthz"),
        client.get("/openapi.json"),
        client.get("/api/submissions/nope"),  # 404
        client.post("/api/batches"),  # 401 from the body limit's guard
        client.post("/api/submissions", files={"file": ("a.vert", b"x" * 70000)}),  # 413
        client.post("/api/submissions"),  # 422
        client.put("/healthz"),  # 405
    ]
    assert [a.status_code for a in answers] == [200] * 8 + [404, 401, 413, 422, 405]
    for answer in answers:
        _assert_secured(answer)
    # the pages run no inline script (data rides in a JSON block), and a template that needs
    # one has a fresh nonce per response
    for page in answers[:2]:
        scripts = re.findall(r"<script([^>]*)>", page.text)
        assert scripts and all("src=" in a or 'type="application/json"' in a for a in scripts), scripts
        assert "'unsafe-inline'" not in page.headers["content-security-policy"]
    nonces = {client.get("/").headers["content-security-policy"].split("'nonce-")[1] for _ in range(3)}
    assert len(nonces) == 3


def test_an_unhandled_error_still_carries_the_headers(make_local_client: Callable[..., TestClient]) -> None:
    app = make_local_client().app  # an app of its own (started), so the route added stays there

    async def boom() -> None:
        raise RuntimeError("a bug of ours")

    app.add_api_route("/test-boom", boom)  # type: ignore[attr-defined]
    # not entered: the app is running already; this client only reports the 500 as one
    answer = TestClient(app, raise_server_exceptions=False).get("/test-boom")
    assert answer.status_code == 500
    _assert_secured(answer)
    assert answer.json()["error"]["code"] == "internal_error" and answer.json()["error"]["message_ja"]


def test_the_api_docs_get_a_policy_their_inline_script_runs_under(client: TestClient) -> None:
    for path in DOCS_PATHS[:2]:
        answer = client.get(path)
        assert answer.status_code == 200
        assert "<script>" in answer.text or path != "/docs"  # Swagger UI starts from an inline script
        policy = answer.headers["content-security-policy"]
        assert "'unsafe-inline'" in policy.split("script-src")[1].split(";")[0]
        assert "frame-ancestors 'none'" in policy


# -- HEAD, over a real uvicorn --------------------------------------------------------


@pytest.fixture(scope="module")
def live(tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    server = LiveServer(tmp_path_factory.mktemp("head"), GRADER_WORKERS="1")
    server.start()
    yield server
    server.stop()


def _get_urls(live: LiveServer) -> list[str]:
    """Every GET route of the service (from its OpenAPI document, plus the pages and
    static files it leaves out), with real ids filled in."""
    graded = HTTP.post(
        f"{live.url}/api/submissions?wait=true", files={"file": ("a.vert", SOURCE)}, timeout=90
    ).json()
    archive = io.BytesIO()
    with zipfile.ZipFile(archive, "w") as z:
        z.writestr("Aiko_101_assignsubmission_file_/ggsample10.vert", SOURCE)
    with httpx.Client(base_url=live.url, timeout=90) as http:
        batch = http.post("/api/batches", files={"archive": ("m.zip", archive.getvalue())}, headers=AUTH)
        wait_batch(http, batch.json()["id"])
        paths = http.get("/openapi.json").json()["paths"]
    values = {
        "submission_id": graded["id"],
        "batch_id": batch.json()["id"],
        "name": next(iter(graded["links"]["images"])),
    }
    urls = ["/", f"/s/{graded['id']}", "/static/style.css", "/docs", "/openapi.json"]
    required = {"/api/students/attempts": "?key=moodle:101"}  # the batch's participant Aiko
    for path, operations in paths.items():
        if "get" in operations:
            urls.append(path.format(**values) + required.get(path, ""))
    return urls


def test_head_answers_wherever_get_does(live: LiveServer) -> None:
    urls = _get_urls(live)
    assert len(urls) >= 14
    # Uncompressed: a page carries its request's CSP nonce (its inline style), so two
    # answers differ in 22 random characters, the same length plain, not gzipped.
    plain = {"Authorization": f"Bearer {TOKEN}", "Accept-Encoding": "identity"}
    with httpx.Client(base_url=live.url, timeout=90, headers=plain) as http:
        for url in urls:
            got = http.get(url)
            assert got.status_code == 200, (url, got.text[:200])
            head = http.head(url)
            assert head.status_code == 200, url
            assert head.content == b"", url
            assert head.headers.get("content-type") == got.headers.get("content-type"), url
            changing = "event-stream" in got.headers["content-type"] or url == "/metrics"  # counters move
            if "content-length" in got.headers and not changing:
                assert head.headers["content-length"] == got.headers["content-length"], url
            _assert_secured(head)
    # a method no route has is still a 405
    assert HTTP.request("PATCH", f"{live.url}/healthz").status_code == 405
