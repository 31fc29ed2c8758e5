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


def too_large(limit: int, what: str = "file") -> APIError:
    return APIError(
        413,
        "too_large",
        f"The {what} is larger than the limit of {limit} bytes. Upload only your vertex shader.",
        f"{'ファイル' if what == 'file' else 'アップロード'}が上限の {limit} バイトを超えています。"
        "頂点シェーダだけをアップロードしてください。",
        detail={"limit_bytes": limit},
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
