"""Every JSON answer goes out through its model (issue 21, item 1).

A route returns its model and FastAPI validates it against the route's `response_model`,
so a bogus body is an error, never an answer; and real graded answers of every status,
through every JSON route of submissions and batches, are what `/openapi.json` says for
that route and status, checked with a JSON Schema validator against the document.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import jsonschema
import pytest
from fastapi import Request
from fastapi.exceptions import ResponseValidationError
from fastapi.testclient import TestClient
from httpx import Response

from app.api.routes.submissions import submission_body
from app.api.schemas import BatchProgress, GradedSubmission
from tests.utils.scaled import MakeClient
from tests.utils.waiting import wait_until
from tests.utils.web import AUTH, EXAMPLES, graded_body, runaway_source, upload

CORRECT = (EXAMPLES / "ggsample10.vert").read_bytes()
SOURCES = {
    "passed": CORRECT,
    "failed": (EXAMPLES / "wrong-cosine.vert").read_bytes(),
    # +inf in every channel: a failure whose numbers go out as null
    "non_finite": CORRECT.replace(b"idiff = ", b"idiff = vec3(intBitsToFloat(0x7f800000)) + ", 1),
    "compile_error": b"void main() {",
    "rejected": b"\xff\xfe\x00garbage",
    "timeout": runaway_source(),
}
STATUS_OF = {"passed": "graded", "failed": "graded", "non_finite": "graded"}


class Document:
    """The app's OpenAPI document: the schema of each route's answer for each status."""

    def __init__(self, client: TestClient) -> None:
        self.schema: dict[str, Any] = client.get("/openapi.json").json()
        self.checked: set[tuple[str, str, int]] = set()

    def check(self, method: str, path: str, answer: Response) -> Any:
        """`answer`'s body, after validating it against the document's schema for it."""
        declared = self.schema["paths"][path][method]["responses"][str(answer.status_code)]
        body_schema = declared["content"]["application/json"]["schema"]
        body = answer.json()
        schema = {**body_schema, "components": self.schema["components"]}
        jsonschema.Draft202012Validator(schema).validate(body)
        self.checked.add((method, path, answer.status_code))
        return body


@pytest.fixture(scope="module")
def graded(make_local_client: MakeClient) -> TestClient:
    """An app whose time limit makes the runaway shader a `timeout` soon, and that a
    correct grade still keeps with every core busy (3 s did not, once, in a full run on
    2 cores: the correct shader came back `timeout`)."""
    return make_local_client(timeout_s=8.0)


def test_a_bogus_body_is_never_answered(make_local_client: MakeClient) -> None:
    client = make_local_client()
    app: Any = client.app

    async def bogus_progress() -> dict[str, Any]:
        return {"id": 1, "status": "bogus"}

    app.add_api_route("/bogus-progress", bogus_progress, response_model=BatchProgress)
    with pytest.raises(ResponseValidationError):
        client.get("/bogus-progress")

    # A graded answer is a dataclass (the engine's report and the app's fields): pydantic
    # passes a dataclass instance through unchecked unless told to check it again.
    body = client.post("/api/submissions?wait=true", files={"file": ("a.vert", CORRECT)}).json()

    async def bogus_report(request: Request) -> GradedSubmission:
        real = submission_body(request, app.state.repository.get_submission(body["id"]))
        assert isinstance(real, GradedSubmission) and real.passed is True
        return replace(real, score="bogus")  # type: ignore[arg-type]

    app.add_api_route("/bogus-report", bogus_report, response_model=GradedSubmission)
    with pytest.raises(ResponseValidationError):
        client.get("/bogus-report")


def test_every_status_through_every_route_is_what_the_document_says(graded: TestClient) -> None:
    document = Document(graded)
    ids: dict[str, str] = {}
    for name, source in SOURCES.items():
        answer = upload(graded, source, name=f"{name}.vert", wait=True)
        assert answer.status_code == 201, (name, answer.text)
        body = document.check("post", "/api/submissions", answer)
        assert body["state"] == "done" and body["status"] == STATUS_OF.get(name, name), (name, body)
        assert (body["passed"] is True) == (name == "passed")
        ids[name] = body["id"]
        failing = upload(graded, source, name=f"{name}.vert", wait=True, fail_on_error=True)
        assert failing.status_code == (201 if name == "passed" else 422), (name, failing.text)
        document.check("post", "/api/submissions", failing)

    frames = document.check(
        "get", "/api/submissions/{submission_id}", graded.get(f"/api/submissions/{ids['non_finite']}")
    )["frames"]
    assert any(f.get("max_abs_error", 0) is None for f in frames)  # inf went out as null

    scores: dict[str, float] = {}
    for name, submission_id in ids.items():
        again = graded.get(f"/api/submissions/{submission_id}")
        assert again.status_code == 200
        assert document.check("get", "/api/submissions/{submission_id}", again)["status"] == STATUS_OF.get(
            name, name
        )
        sheet = graded.get(f"/api/submissions/{submission_id}/gradescope.json")
        assert sheet.status_code == 200
        score = document.check("get", "/api/submissions/{submission_id}/gradescope.json", sheet)["score"]
        assert math.isfinite(score)
        scores[name] = score
    assert all(scores["passed"] > score for name, score in scores.items() if name != "passed")

    queued = upload(graded, CORRECT)  # without wait: 201 at once, queued
    assert queued.status_code == 201
    assert document.check("post", "/api/submissions", queued)["state"] in ("queued", "running", "done")

    created = graded.post(
        "/api/batches",
        headers=AUTH,
        files=[("files", (f"{name}.vert", source)) for name, source in SOURCES.items()],
    )
    assert created.status_code == 202, created.text
    batch = document.check("post", "/api/batches", created)
    progress = document.check(
        "get", "/api/batches/{batch_id}", graded.get(f"/api/batches/{batch['id']}", headers=AUTH)
    )
    assert progress["total"] == len(SOURCES)
    pending = graded.get(f"/api/batches/{batch['id']}/results.json", headers=AUTH)
    document.check("get", "/api/batches/{batch_id}/results.json", pending)

    def finished() -> dict[str, Any] | None:
        body: dict[str, Any] = graded.get(f"/api/batches/{batch['id']}", headers=AUTH).json()
        return body if body["status"] == "done" else None

    wait_until(finished, timeout=300)
    results = graded.get(f"/api/batches/{batch['id']}/results.json", headers=AUTH)
    rows = document.check("get", "/api/batches/{batch_id}/results.json", results)["results"]
    assert sorted(row["status"] for row in rows) == sorted(STATUS_OF.get(n, n) for n in SOURCES)
    assert {"post", "get"} <= {method for method, _, _ in document.checked}


def test_answers_past_the_wait_bound_are_what_the_document_says(make_local_client: MakeClient) -> None:
    """Pending answers: 202 (and 503 with fail_on_error) with Retry-After, then the
    pending report, then 409 from Gradescope's shape until it is graded."""
    client = make_local_client(timeout_s=3.0, wait_timeout_s=0.2)
    document = Document(client)
    for query, status in ({"wait": True}, 202), ({"wait": True, "fail_on_error": True}, 503):
        answer = upload(client, runaway_source(), name="r.vert", **query)
        assert answer.status_code == status, answer.text
        assert int(answer.headers["Retry-After"]) > 0
        body = document.check("post", "/api/submissions", answer)
        assert body["state"] in ("queued", "running") and "passed" not in body and "note" not in body
        later = client.get(f"/api/submissions/{body['id']}")
        if later.json()["state"] != "done":
            assert document.check("get", "/api/submissions/{submission_id}", later)["file"] == "r.vert"
            sheet = client.get(f"/api/submissions/{body['id']}/gradescope.json")
            if sheet.status_code == 409:
                document.check("get", "/api/submissions/{submission_id}/gradescope.json", sheet)
        submission_id = body["id"]
        done = wait_until(lambda: graded_body(client, submission_id), timeout=120)  # noqa: B023
        assert done["status"] == "timeout"
