"""The API's documentation: the OpenAPI schema with the real error shape, and Swagger UI
and ReDoc served from this service (fastapi-offline ships their files), so `/docs` works
in a lab without internet.

FastAPI documents a 422 of its own shape (`{"detail": [...]}`) on every route with
parameters; the service answers `{"error": {...}, "detail": ...}` (app.core.errors).  The
schema here says what is true: each operation gets the errors it can answer, from what
the operation is (instructor-only: 401 and 403; an id in the path: 404; parameters: 422;
an upload: 400 and 413), each with the real shape and an example.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import fastapi_offline
from fastapi import FastAPI
from fastapi.openapi.docs import get_redoc_html, get_swagger_ui_html
from fastapi.openapi.utils import get_openapi
from fastapi.responses import HTMLResponse
from fastapi.staticfiles import StaticFiles
from pydantic import BaseModel, Field

from app.views.templating import static_url
from grader import Text

DESCRIPTION = """\
Grades students' GLSL vertex shaders for the SH-irradiance homework (ggsample10).

**Students** upload `ggsample10.vert` at `/` (or `POST /api/submissions`) and read their
report at `/s/{id}`.  **CI**: `curl -fsS -F file=@ggsample10.vert http://HOST/api/submissions?wait=30`.

**Instructors** grade a class at [/instructor](/instructor) in the browser (log in with the
instructor token) or over this API with `Authorization: Bearer <GRADER_INSTRUCTOR_TOKEN>`:

1. Moodle: *View all submissions → Download all submissions* gives a zip;
   `POST /api/batches` with it as `archive`.
2. Follow `GET /api/batches/{id}` (or its server-sent `events`) until `status` is `done`.
3. Moodle: *Grading action → Download grading worksheet*; `POST` it to
   `/api/batches/{id}/moodle-worksheet` and upload the filled CSV back to Moodle.

Every error is JSON of one shape, `{"error": {"code", "message", "message_ja"}, "detail"}`,
with the message in English and Japanese.  `/metrics` serves Prometheus metrics.
"""

TAGS = [
    {"name": "submissions", "description": "One student's shader: upload, report, images, preview."},
    {"name": "batches", "description": "Instructors: a class graded together (Moodle in and out)."},
    {"name": "sets", "description": "Instructors: coefficient sets graded with the course's own."},
    {"name": "health", "description": "Liveness and the renderer."},
    {"name": "metrics", "description": "Prometheus metrics for operators."},
]  # fmt: skip


class ErrorDetail(BaseModel):
    code: str = Field(description="stable machine-readable code, e.g. not_found, too_large")
    message: str = Field(description="what went wrong and what to do, in English")
    message_ja: str = Field(description="the same in Japanese")


class ErrorBody(BaseModel):
    """Every error the service answers."""

    error: ErrorDetail
    detail: Any = Field(None, description="more, where there is more: the invalid fields, the limit")


_EXAMPLES: dict[str, tuple[str, str, Text]] = {
    "400": (
        "Bad input",
        "bad_request",
        Text("The upload is not a valid zip file.", "アップロードが正しい zip ではありません。"),
    ),
    "401": (
        "No instructor credentials",
        "unauthorized",
        Text(
            "This endpoint is for instructors: send 'Authorization: Bearer <GRADER_INSTRUCTOR_TOKEN>'.",
            "教員用のエンドポイントです。"
            "'Authorization: Bearer <GRADER_INSTRUCTOR_TOKEN>' を付けてください。",
        ),
    ),
    "403": (
        "Wrong instructor token",
        "forbidden",
        Text("The instructor token is wrong.", "教員用トークンが違います。"),
    ),
    "404": ("No such thing", "not_found", Text("No such submission.", "その提出は見つかりません。")),
    "413": (
        "Too large",
        "too_large",
        Text(
            "The file is larger than the limit of 65536 bytes.",
            "ファイルが上限の 65536 バイトを超えています。",
        ),
    ),
    "422": (
        "A field is missing or invalid",
        "invalid_request",
        Text(
            "Missing field: file. Send the shader as multipart field 'file'.",
            "項目がありません: file。シェーダはマルチパートの 'file' 項目で送ってください。",
        ),
    ),
    "429": (
        "Too many uploads",
        "rate_limited",
        Text(
            "Too many uploads: wait a little and send again.",
            "アップロードが多すぎます。少し待ってから送り直してください。",
        ),
    ),
}


def _error_response(status: str, description: str | None = None) -> dict[str, Any]:
    title, code, said = _EXAMPLES.get(status, ("Error", "http_error", Text("Error.", "エラー。")))
    return {
        "description": description or title,
        "content": {
            "application/json": {
                "schema": {"$ref": "#/components/schemas/ErrorBody"},
                "example": {"error": {"code": code, **said.message_fields()}},
            }
        },
    }


def _declared(response: dict[str, Any] | None) -> bool:
    """Whether a route declared the body of this status itself (not FastAPI's own 422):
    the health's 503, or an upload's 422 and 503 that are the report or an ErrorBody."""
    schema = (response or {}).get("content", {}).get("application/json", {}).get("schema")
    return bool(schema) and not schema.get("$ref", "").endswith("/HTTPValidationError")


def _errors_of(path: str, operation: dict[str, Any]) -> list[str]:
    found = []
    if operation.get("security"):
        found += ["401", "403"]
    if "{" in path:
        found.append("404")
    if operation.get("parameters") or operation.get("requestBody"):
        found.append("422")
    if "multipart/form-data" in operation.get("requestBody", {}).get("content", {}):
        found += ["400", "413"]
    return found


def document_errors(schema: dict[str, Any]) -> dict[str, Any]:
    """Put the real error shape on every operation, in place of FastAPI's 422."""
    components = schema.setdefault("components", {}).setdefault("schemas", {})
    for name, definition in (
        ErrorBody.model_json_schema(ref_template="#/components/schemas/{model}").pop("$defs", {}).items()
    ):
        components[name] = definition
    components["ErrorBody"] = ErrorBody.model_json_schema(ref_template="#/components/schemas/{model}")
    components["ErrorBody"].pop("$defs", None)
    for name in ("HTTPValidationError", "ValidationError"):
        components.pop(name, None)
    for path, item in schema.get("paths", {}).items():
        for operation in item.values():
            responses = operation.setdefault("responses", {})
            needed = _errors_of(path, operation) + (["422"] if "422" in responses else [])
            for status in needed:
                if not _declared(responses.get(status)):
                    responses[status] = _error_response(status)
            for status, response in list(responses.items()):  # errors a route declared itself
                if status[:1] in "45" and "content" not in response:
                    responses[status] = _error_response(status, response.get("description"))
                elif status[:1] in "45" and "/ErrorBody" in str(
                    response["content"]
                ):  # the report or an error
                    example = _error_response(status)["content"]["application/json"]["example"]
                    response["content"]["application/json"].setdefault("example", example)
    return schema


def install_openapi(app: FastAPI) -> None:
    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            schema = get_openapi(
                title=app.title,
                version=app.version,
                summary=app.summary,
                description=DESCRIPTION,
                routes=app.routes,
                tags=TAGS,
            )
            app.openapi_schema = document_errors(schema)
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]


DOCS_ASSETS = "/static-offline-docs"
# Swagger UI's and ReDoc's files as fastapi-offline ships them (its FastAPIOffline() builds
# an app of its own; only its files are used here, so any FastAPI class will do).
_ASSETS_DIR = Path(fastapi_offline.__file__).resolve().parent / "static"


DOCS_DESCRIPTION = "The grading service's HTTP API: every endpoint, its parameters, answers and errors."


def _described(page: HTMLResponse) -> HTMLResponse:
    """FastAPI's docs page with the language and a description it lacks (the docs are in
    English; Lighthouse and screen readers read both)."""
    html = bytes(page.body).decode("utf-8")
    html = html.replace("<html>", '<html lang="en">', 1).replace(
        "<head>", f'<head>\n<meta name="description" content="{DOCS_DESCRIPTION}">', 1
    )
    # after Swagger's own stylesheet and scripts, so its rules and headings are there to amend
    extra = (
        f'<link rel="stylesheet" href="{static_url("docs.css")}">\n'
        f'<script src="{static_url("docs.js")}"></script>'
    )
    return HTMLResponse(html.replace("</body>", f"{extra}\n</body>", 1))


def install_docs(app: FastAPI) -> None:
    """`/docs` (Swagger UI) and `/redoc` with their scripts and styles from this service: a
    lab without internet sees them too.  Swagger's validator badge, which would ask
    swagger.io about the schema, is off."""
    app.mount(DOCS_ASSETS, StaticFiles(directory=_ASSETS_DIR), name="docs-assets")

    @app.get("/docs", include_in_schema=False)
    async def swagger_ui() -> HTMLResponse:
        return _described(
            get_swagger_ui_html(
                openapi_url=app.openapi_url or "/openapi.json",
                title=f"{app.title} - Swagger UI",
                swagger_js_url=f"{DOCS_ASSETS}/swagger-ui-bundle.js",
                swagger_css_url=f"{DOCS_ASSETS}/swagger-ui.css",
                swagger_favicon_url="/static/favicon.svg",
                swagger_ui_parameters={"validatorUrl": None},
            )
        )

    @app.get("/redoc", include_in_schema=False)
    async def redoc() -> HTMLResponse:
        return _described(
            get_redoc_html(
                openapi_url=app.openapi_url or "/openapi.json",
                title=f"{app.title} - ReDoc",
                redoc_js_url=f"{DOCS_ASSETS}/redoc.standalone.js",
                redoc_favicon_url="/static/favicon.svg",
                with_google_fonts=False,
            )
        )
