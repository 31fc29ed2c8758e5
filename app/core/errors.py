"""JSON errors with a message in English and Japanese.

Every error the service answers has the shape
`{"error": {"code", "message", "message_ja"}, "detail": ...}` so a student's page and
a CI log both show something readable; a student's mistake is never a 5xx.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from app.storage.health import DISK_FULL, STORAGE_ERRORS, storage_fault
from grader import Text


class APIError(Exception):
    def __init__(
        self,
        status: int,
        code: str,
        text: Text,
        *,
        detail: Any = None,
        headers: dict[str, str] | None = None,
    ) -> None:
        super().__init__(text.en)
        self.status = status
        self.code = code
        self.text = text
        self.detail = detail
        self.headers = headers

    def response(self) -> JSONResponse:
        body: dict[str, Any] = {"error": {"code": self.code, **self.text.message_fields()}}
        if self.detail is not None:
            body["detail"] = self.detail
        return JSONResponse(body, status_code=self.status, headers=self.headers)  # str and int only


_THINGS = {
    "submission": Text("submission", "提出"),
    "batch": Text("batch", "バッチ"),
    "image": Text("image", "画像"),
    "preview": Text("preview", "プレビュー"),
    "coefficient set": Text("coefficient set", "係数セット"),
    "student": Text("student", "学生"),
}


def not_found(what: str = "submission") -> APIError:
    thing = _THINGS.get(what, Text(what, what))
    return APIError(404, "not_found", Text(f"No such {thing.en}.", f"その{thing.ja}は見つかりません。"))


@dataclass(frozen=True)
class _Limited:
    subject: Text
    setting: str | None  # the setting that changes the limit
    advice: Text


# What each limit applies to, in both languages, the setting that changes it, and what
# to do: a 413 says its own limit (a shader's is not a batch's).
_LIMITED = {
    "shader": _Limited(
        Text("A shader file", "シェーダファイル"),
        "GRADER_MAX_FILE_BYTES",
        Text(
            "Upload only your vertex shader (ggsample10.vert).",
            "頂点シェーダ (ggsample10.vert) だけをアップロードしてください。",
        ),
    ),
    "batch": _Limited(
        Text(
            "A batch upload (one zip, or several shader files together)",
            "バッチのアップロード（zip 1 個、または複数のシェーダファイルの合計）",
        ),
        "GRADER_MAX_ARCHIVE_BYTES",
        Text(
            "Split the submissions into several batches, or leave out files that are not shaders.",
            "提出を複数のバッチに分けるか、シェーダ以外のファイルを除いてください。",
        ),
    ),
    "worksheet": _Limited(
        Text("A grading worksheet", "成績ワークシート"),
        "GRADER_MAX_WORKSHEET_BYTES",
        Text(
            "Upload the CSV of this assignment's 'Download grading worksheet'.",
            "この課題の「評定ワークシートをダウンロード」の CSV をアップロードしてください。",
        ),
    ),
    "sets": _Limited(
        Text("A coefficient file", "係数ファイル"),
        None,
        Text(
            "Upload the JSON of 'python -m grader project-env FILE --json'.",
            "'python -m grader project-env FILE --json' の JSON をアップロードしてください。",
        ),
    ),
    "probe_map": _Limited(
        Text("A light-probe map", "光源マップのファイル"),
        "GRADER_MAX_MAP_BYTES",
        Text("Downsample the map before uploading it.", "縮小してからアップロードしてください。"),
    ),
    "set_upload": _Limited(
        Text(
            "An upload to /api/sets (a coefficient file or a light-probe map)",
            "/api/sets へのアップロード（係数ファイルまたは光源マップ）",
        ),
        "GRADER_MAX_MAP_BYTES",
        Text(
            "Downsample the map, or upload the JSON of 'python -m grader project-env FILE --json'.",
            "マップを縮小するか、'python -m grader project-env FILE --json' の JSON を"
            "アップロードしてください。",
        ),
    ),
    "request": _Limited(
        Text("The body of this request", "このリクエストの本文"),
        None,
        Text("Send only the fields this endpoint takes.", "このエンドポイントの項目だけを送ってください。"),
    ),
}


def _size(limit: int) -> str:
    for unit, scale in (("MiB", 1 << 20), ("KiB", 1 << 10)):
        if limit >= scale:
            return f"{limit / scale:.3g} {unit} ({limit} bytes)"
    return f"{limit} bytes"


def too_large(limit: int, what: str = "shader") -> APIError:
    """413 for `what` (a key of _LIMITED), stating the limit that applies to it."""
    limited = _LIMITED.get(what, _LIMITED["request"])
    subject, setting, advice = limited.subject, limited.setting, limited.advice
    set_by = Text(f", set by {setting}", f"（{setting} で設定）") if setting else Text("", "")
    return APIError(
        413,
        "too_large",
        Text(
            f"{subject.en} may be at most {_size(limit)}{set_by.en}; this one is larger. {advice.en}",
            f"{subject.ja}の上限は {_size(limit)}{set_by.ja}です。これを超えています。{advice.ja}",
        ),
        detail={"limit_bytes": limit, "applies_to": what},
        headers={"Connection": "close"},
    )


_STATUS_TEXT = {
    400: Text("Bad request.", "リクエストが正しくありません。"),
    401: Text("Authentication required.", "認証が必要です。"),
    403: Text("Forbidden.", "権限がありません。"),
    404: Text("Not found.", "見つかりません。"),
    405: Text("Method not allowed.", "このメソッドは使えません。"),
}


STORAGE_RETRY_AFTER_S = 15  # a database restart or a cleaned disk takes seconds, not minutes


def storage_unavailable(fault: str) -> APIError:
    """503 with Retry-After for a storage fault (app.storage.health): nothing the client
    did, and nothing was stored, so sending the same request later is right."""
    said = (
        Text(
            "The service's disk is full, so nothing can be stored now. Nothing was saved: "
            "send it again in a minute. If this lasts, tell your instructor.",
            "サービスのディスクがいっぱいのため、今は保存できません。何も保存されていません。"
            "1 分ほどしてからもう一度送ってください。続くようなら教員に知らせてください。",
        )
        if fault == DISK_FULL
        else Text(
            "The service's storage does not answer right now. Nothing was saved: send it "
            "again in a minute. If this lasts, tell your instructor.",
            "サービスの保存先が今は応答しません。何も保存されていません。"
            "1 分ほどしてからもう一度送ってください。続くようなら教員に知らせてください。",
        )
    )
    return APIError(
        503, fault, said, detail={"retry_after_s": STORAGE_RETRY_AFTER_S},
        headers={"Retry-After": str(STORAGE_RETRY_AFTER_S)},
    )  # fmt: skip


def _missing_text(errors: Sequence[Any]) -> Text:
    """What a request lacks, said where it goes: the shader's advice for the upload's
    `file` only (a missing query parameter was told to send the shader as 'file')."""
    missing = [e for e in errors if e.get("type") == "missing" and e.get("loc")]
    names = ", ".join(str(e["loc"][-1]) for e in missing)
    if any(str(e["loc"][-1]) == "file" for e in missing):
        return Text(
            f"Missing field: {names}. Send the shader as multipart field 'file'.",
            f"項目がありません: {names}。シェーダはマルチパートの 'file' 項目で送ってください。",
        )
    in_query = str(missing[0]["loc"][0]) == "query"
    where = _IN_QUERY if in_query else _IN_BODY
    return Text(
        f"Missing field: {names}. Send it {where.en}.",
        f"項目がありません: {names}。{where.ja}で送ってください。",
    )


_IN_QUERY = Text("in the address (?name=...)", "アドレスのパラメータ (?名前=...)")
_IN_BODY = Text("in the request body", "リクエストの本文")


def install_error_handlers(app: FastAPI) -> None:
    @app.exception_handler(APIError)
    async def _api_error(_request: Request, exc: APIError) -> JSONResponse:
        return exc.response()

    async def _storage_error(request: Request, exc: Exception) -> JSONResponse:
        """A storage fault is a 503 the client may retry; any other error stays a 500.
        Answered as a response, so the keep-alive connection stays open."""
        fault = storage_fault(exc)
        if fault is None:
            raise exc
        watch = getattr(getattr(request.app.state, "runner", None), "storage", None)
        if watch is not None:
            watch.report(exc)  # /healthz says so at once, before the next probe
        return storage_unavailable(fault).response()

    for kind in STORAGE_ERRORS:
        app.add_exception_handler(kind, _storage_error)

    @app.exception_handler(RequestValidationError)
    async def _validation(_request: Request, exc: RequestValidationError) -> JSONResponse:
        missing = [
            str(err["loc"][-1]) for err in exc.errors() if err.get("type") == "missing" and err.get("loc")
        ]
        said = Text("The request has an invalid field.", "リクエストの項目が正しくありません。")
        invalid = sorted({str(e["loc"][-1]) for e in exc.errors() if e.get("loc")})
        if invalid:  # name them: "student: String should have at most 200 characters"
            shown = "; ".join(f"{e['loc'][-1]}: {e['msg']}" for e in exc.errors() if e.get("loc"))
            said = Text(
                f"Invalid field {', '.join(invalid)} ({shown}): correct it and send again.",
                f"項目 {', '.join(invalid)} が正しくありません ({shown})。直してもう一度送ってください。",
            )
        if missing:
            said = _missing_text(exc.errors())
        errors = [{"loc": list(e["loc"]), "msg": e["msg"], "type": e["type"]} for e in exc.errors()]
        return APIError(422, "invalid_request", said, detail=errors).response()

    @app.exception_handler(StarletteHTTPException)
    async def _http(_request: Request, exc: StarletteHTTPException) -> JSONResponse:
        said = _STATUS_TEXT.get(exc.status_code, Text(str(exc.detail), str(exc.detail)))
        return APIError(exc.status_code, "http_error", said, headers=getattr(exc, "headers", None)).response()
