"""Errors as pages for a person in a browser, JSON for everyone else.

A request whose Accept names text/html (a browser following a link, a form posted from
the instructor's page, an unknown address typed in) gets the error as a page in the
service's look and the reader's language, with the message the JSON would carry and a
way back; a script (fetch, curl, a client sending application/json) gets the JSON as
before, byte for byte.  The handlers wrap the JSON ones `install_error_handlers` and
`install_response_layers` put in place, so both answers always say the same thing.
"""

from __future__ import annotations

import inspect
import json
from collections.abc import Awaitable, Callable
from typing import Any

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from starlette.exceptions import HTTPException as StarletteHTTPException
from starlette.responses import HTMLResponse, Response

from app.core.errors import APIError
from app.views.i18n import UI, Phrasebook, choose_language
from app.views.templating import page_templates
from grader import Text

Handler = Callable[[Request, Any], Awaitable[Response]]
AnyHandler = Callable[[Request, Any], Response | Awaitable[Response]]

ERROR_UI = Phrasebook(
    {
        "error_400": Text("This request could not be used", "このリクエストは使えません"),
        "error_401": Text("Please log in", "ログインしてください"),
        "error_403": Text("Not allowed", "権限がありません"),
        "error_404": Text("Page not found", "ページが見つかりません"),
        "error_405": Text("This request could not be used", "このリクエストは使えません"),
        "error_413": Text("The file is too large", "ファイルが大きすぎます"),
        "error_422": Text("This could not be used", "この内容は使えません"),
        "error_429": Text("Too many requests", "リクエストが多すぎます"),
        "error_500": Text("Something went wrong on our side", "サービス側で問題が起きました"),
        "error_503": Text("The service is busy", "サービスが混み合っています"),
        "error_other": Text("This request could not be answered", "このリクエストには応えられません"),
        "error_404_text": Text(
            "There is no page at this address. Check the link, or start again from the home page.",
            "このアドレスのページはありません。リンクを確かめるか、トップページからやり直してください。",
        ),
        "error_code": Text("Error", "エラー"),
        "error_back": Text("Back to the previous page", "前のページに戻る"),
        "error_home": Text("Home", "トップページへ"),
        "error_batches": Text("Back to the batches", "バッチの一覧へ"),
    }
)
_TITLED = {400, 401, 403, 404, 405, 413, 422, 429, 500, 503}
templates = page_templates()


def wants_page(request: Request) -> bool:
    """A browser asking for a document (fetch and API clients don't name text/html)."""
    return "text/html" in request.headers.get("accept", "")


def _message(response: Response, lang: str) -> str:
    try:
        body = json.loads(bytes(response.body))
        error = body["error"]
        return str(error["message_ja"] if lang == "ja" else error["message"])
    except (ValueError, KeyError, TypeError):
        return ""


def _same_site_back(request: Request) -> str | None:
    """The page the reader came from, when it is one of ours (Referrer-Policy: same-origin)."""
    referer = request.headers.get("referer", "")
    origin = f"{request.url.scheme}://{request.url.netloc}"
    if referer.startswith(origin + "/"):
        path = referer[len(origin) :]
        if not path.startswith("//") and path != request.url.path:
            return path
    return None


def error_page(request: Request, response: Response) -> HTMLResponse:
    """`response` (a JSON error) as a page with the same status and headers."""
    lang = choose_language(
        request.query_params.get("lang"), request.cookies.get("lang"), request.headers.get("accept-language")
    )
    status = response.status_code
    words = ERROR_UI.in_language(lang)
    title = words[f"error_{status}"] if status in _TITLED else words["error_other"]
    message = words["error_404_text"] if status == 404 else _message(response, lang)
    instructor = request.url.path.startswith(("/instructor", "/api/batches"))
    context = {
        "lang": lang,
        "t": UI.in_language(lang),
        "e": words,
        "status": status,
        "title": title,
        "message": message,
        "back": _same_site_back(request),
        "home": "/instructor/batches" if instructor else "/",
        "home_label": words["error_batches"] if instructor else words["error_home"],
    }
    page = templates.TemplateResponse(request, "error.html", context, status_code=status)
    for name, value in response.headers.items():
        if name.lower() not in ("content-type", "content-length"):
            page.headers[name] = value
    page.headers["Cache-Control"] = "no-store"
    return page


def page_for_browser(request: Request, response: Response) -> Response | None:
    """A middleware's refusal (too large, no token, too many uploads) as a page when a
    browser page sent the request; None keeps the JSON (app.http.bodylimit's PageFor)."""
    return error_page(request, response) if wants_page(request) else None


def _as_page(json_handler: AnyHandler) -> Handler:
    async def handler(request: Request, exc: Any) -> Response:
        answer = json_handler(request, exc)
        response = await answer if inspect.isawaitable(answer) else answer
        if response.status_code >= 400 and wants_page(request):
            return error_page(request, response)
        return response

    return handler


def install_error_pages(app: FastAPI) -> None:
    """Call after the JSON handlers are installed: each is wrapped, not replaced."""
    for kind in (APIError, RequestValidationError, StarletteHTTPException, Exception):
        json_handler = app.exception_handlers.get(kind)
        if json_handler is not None:
            app.add_exception_handler(kind, _as_page(json_handler))
