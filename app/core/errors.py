"""JSON errors with a message in English and Japanese.

Every error the service answers has the shape
`{"error": {"code", "message", "message_ja"}, "detail": ...}` so a student's page and
a CI log both show something readable; a student's mistake is never a 5xx.
"""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from app.core.jsonsafe import FiniteJSONResponse


class APIError(Exception):
    def __init__(
        self,
        status: int,
        code: str,
        message: str,
        message_ja: str,
        *,
        detail: Any = None,
        headers: dict[str, str] | None = None,
    ) -> None:
        super().__init__(message)
        self.status = status
        self.code = code
        self.message = message
        self.message_ja = message_ja
        self.detail = detail
        self.headers = headers

    def response(self) -> JSONResponse:
        body: dict[str, Any] = {
            "error": {"code": self.code, "message": self.message, "message_ja": self.message_ja}
        }
        if self.detail is not None:
            body["detail"] = self.detail
        return FiniteJSONResponse(body, status_code=self.status, headers=self.headers)


def not_found(what: str = "submission") -> APIError:
    names = {
        "submission": "提出",
        "batch": "バッチ",
        "image": "画像",
        "preview": "プレビュー",
        "coefficient set": "係数セット",
    }
    return APIError(404, "not_found", f"No such {what}.", f"その{names.get(what, what)}は見つかりません。")


# What each limit applies to, in both languages, the setting that changes it, and what
# to do: a 413 says its own limit (a shader's is not a batch's).
_LIMITED: dict[str, tuple[str, str, str | None, str, str]] = {
    "shader": (
        "A shader file", "シェーダファイル", "GRADER_MAX_FILE_BYTES",
        "Upload only your vertex shader (ggsample10.vert).",
        "頂点シェーダ (ggsample10.vert) だけをアップロードしてください。",
    ),
    "batch": (
        "A batch upload (one zip, or several shader files together)",
        "バッチのアップロード（zip 1 個、または複数のシェーダファイルの合計）", "GRADER_MAX_ARCHIVE_BYTES",
        "Split the submissions into several batches, or leave out files that are not shaders.",
        "提出を複数のバッチに分けるか、シェーダ以外のファイルを除いてください。",
    ),
    "worksheet": (
        "A grading worksheet", "成績ワークシート", "GRADER_MAX_WORKSHEET_BYTES",
        "Upload the CSV of this assignment's 'Download grading worksheet'.",
        "この課題の「評定ワークシートをダウンロード」の CSV をアップロードしてください。",
    ),
    "sets": (
        "A coefficient file", "係数ファイル", None,
        "Upload the JSON of 'python -m grader project-env FILE --json'.",
        "'python -m grader project-env FILE --json' の JSON をアップロードしてください。",
    ),
    "probe_map": (
        "A light-probe map", "光源マップのファイル", "GRADER_MAX_MAP_BYTES",
        "Downsample the map before uploading it.", "縮小してからアップロードしてください。",
    ),
    "set_upload": (
        "An upload to /api/sets (a coefficient file or a light-probe map)",
        "/api/sets へのアップロード（係数ファイルまたは光源マップ）", "GRADER_MAX_MAP_BYTES",
        "Downsample the map, or upload the JSON of 'python -m grader project-env FILE --json'.",
        "マップを縮小するか、'python -m grader project-env FILE --json' の JSON をアップロードしてください。",
    ),
    "request": (
        "The body of this request", "このリクエストの本文", None,
        "Send only the fields this endpoint takes.", "このエンドポイントの項目だけを送ってください。",
    ),
}  # fmt: skip


def _size(limit: int) -> str:
    for unit, scale in (("MiB", 1 << 20), ("KiB", 1 << 10)):
        if limit >= scale:
            return f"{limit / scale:.3g} {unit} ({limit} bytes)"
    return f"{limit} bytes"


def too_large(limit: int, what: str = "shader") -> APIError:
    """413 for `what` (a key of _LIMITED), stating the limit that applies to it."""
    subject, subject_ja, setting, advice, advice_ja = _LIMITED.get(what, _LIMITED["request"])
    set_by = f", set by {setting}" if setting else ""
    set_by_ja = f"（{setting} で設定）" if setting else ""
    return APIError(
        413,
        "too_large",
        f"{subject} may be at most {_size(limit)}{set_by}; this one is larger. {advice}",
        f"{subject_ja}の上限は {_size(limit)}{set_by_ja}です。これを超えています。{advice_ja}",
        detail={"limit_bytes": limit, "applies_to": what},
        headers={"Connection": "close"},
    )


_STATUS_TEXT = {
    400: ("Bad request.", "リクエストが正しくありません。"),
    401: ("Authentication required.", "認証が必要です。"),
    403: ("Forbidden.", "権限がありません。"),
    404: ("Not found.", "見つかりません。"),
    405: ("Method not allowed.", "このメソッドは使えません。"),
}


def install_error_handlers(app: FastAPI) -> None:
    @app.exception_handler(APIError)
    async def _api_error(_request: Request, exc: APIError) -> JSONResponse:
        return exc.response()

    @app.exception_handler(RequestValidationError)
    async def _validation(_request: Request, exc: RequestValidationError) -> JSONResponse:
        missing = [
            str(err["loc"][-1]) for err in exc.errors() if err.get("type") == "missing" and err.get("loc")
        ]
        if missing:
            fields = ", ".join(missing)
            message = f"Missing field: {fields}. Send the shader as multipart field 'file'."
            message_ja = f"項目がありません: {fields}。シェーダはマルチパートの 'file' 項目で送ってください。"
        else:
            message = "The request has an invalid field."
            message_ja = "リクエストの項目が正しくありません。"
        errors = [{"loc": list(e["loc"]), "msg": e["msg"], "type": e["type"]} for e in exc.errors()]
        return APIError(422, "invalid_request", message, message_ja, detail=errors).response()

    @app.exception_handler(StarletteHTTPException)
    async def _http(_request: Request, exc: StarletteHTTPException) -> JSONResponse:
        en, ja = _STATUS_TEXT.get(exc.status_code, (str(exc.detail), str(exc.detail)))
        return APIError(
            exc.status_code, "http_error", en, ja, headers=getattr(exc, "headers", None)
        ).response()
