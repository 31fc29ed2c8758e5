"""Every JSON route declares its body: /openapi.json lists each field, and the routes
return their models, so FastAPI checks every answer against its response_model (that it
does, on real answers of every status: tests/app/test_answer_schemas.py)."""

from __future__ import annotations

from dataclasses import fields
from typing import Any

from fastapi.testclient import TestClient

from app.api.schemas import (
    SUBMISSION_SCHEMA,
    BatchProgress,
    BatchResults,
    CoefficientSets,
    GradedSubmission,
    Health,
    ResultRow,
)
from grader import Diagnosis, FrameResult, GradeReport
from tests.utils.web import AUTH, upload

JSON = "application/json"


def _schema_of(schema: dict[str, Any], path: str, method: str, status: str) -> dict[str, Any]:
    content = schema["paths"][path][method]["responses"][status]["content"]
    body: dict[str, Any] = content[JSON]["schema"]
    return body


def _component(schema: dict[str, Any], ref: dict[str, Any]) -> dict[str, Any]:
    component: dict[str, Any] = schema["components"]["schemas"][ref["$ref"].rsplit("/", 1)[-1]]
    return component


def test_every_json_route_names_its_body(client: TestClient) -> None:
    schema = client.get("/openapi.json").json()
    unnamed = []
    for path, item in schema["paths"].items():
        for method, operation in item.items():
            for status, response in operation["responses"].items():
                body = response.get("content", {}).get(JSON)
                if status.startswith("2") and body is not None and not body.get("schema"):
                    unnamed.append(f"{method.upper()} {path} {status}")
    assert unnamed == []


def test_batch_status_results_sets_and_health_list_every_field(client: TestClient) -> None:
    schema = client.get("/openapi.json").json()
    for (path, method, status), model in {
        ("/api/batches/{batch_id}", "get", "200"): BatchProgress,
        ("/api/batches/{batch_id}/regrade", "post", "202"): BatchProgress,
        ("/api/batches/{batch_id}/results.json", "get", "200"): BatchResults,
        ("/api/sets", "get", "200"): CoefficientSets,
        ("/healthz", "get", "200"): Health,
    }.items():
        listed = _component(schema, _schema_of(schema, path, method, status))["properties"]
        assert set(listed) == set(model.model_fields), (path, method)
    row = schema["components"]["schemas"]["ResultRow"]["properties"]
    assert set(row) == set(ResultRow.model_fields) >= {"participant_id", "score", "feedback", "url"}
    progress = schema["components"]["schemas"]["BatchProgress"]["properties"]
    assert {"status", "total", "done", "passed", "failed", "queued", "running"} <= set(progress)


def test_answers_are_the_declared_shapes(client: TestClient, correct_source: bytes) -> None:
    Health.model_validate(client.get("/healthz").json())
    created = client.post("/api/batches", files={"files": ("a.vert", correct_source)}, headers=AUTH)
    assert created.status_code == 202
    batch_id = created.json()["id"]
    BatchProgress.model_validate(client.get(f"/api/batches/{batch_id}", headers=AUTH).json())
    results = client.get(f"/api/batches/{batch_id}/results.json", headers=AUTH).json()
    assert set(results) == set(BatchResults.model_fields)
    CoefficientSets.model_validate(client.get("/api/sets", headers=AUTH).json())


def test_a_report_in_openapi_lists_every_field_of_the_engines_report(client: TestClient) -> None:
    schema = client.get("/openapi.json").json()
    components = schema["components"]["schemas"]
    graded = components["GradedSubmission"]["properties"]
    report_fields = {f.name for f in fields(GradeReport)}
    assert report_fields <= set(graded)
    assert {"id", "state", "student", "created_at", "links"} <= set(graded)
    assert {"tolerance", "score_parts", "pictures", "frames", "diagnoses"} <= report_fields
    for name, model in (("FrameResult", FrameResult), ("Diagnosis", Diagnosis)):
        assert set(components[name]["properties"]) == {f.name for f in fields(model)}
    one = _schema_of(schema, "/api/submissions/{submission_id}", "get", "200")
    assert {ref["$ref"].rsplit("/", 1)[-1] for ref in one["anyOf"]} == {
        "GradedSubmission",
        "PendingSubmission",
    }


def test_a_graded_answer_is_the_engines_report_and_the_services_fields(
    client: TestClient, correct_source: bytes
) -> None:
    body = upload(client, correct_source, wait=True, fail_on_error=True).json()
    graded = SUBMISSION_SCHEMA.validate_python(body)
    assert isinstance(graded, GradedSubmission) and graded.passed
    assert graded.pictures and set(body["links"]["images"]) == set(graded.pictures)
    assert (
        graded.score_parts and abs(sum(p.points for p in graded.score_parts) - (graded.score or 0.0)) < 0.05
    )
    assert "hidden_seed" not in body["engine"]["config"]
    again = client.get(f"/api/submissions/{graded.id}").json()
    assert again == body
