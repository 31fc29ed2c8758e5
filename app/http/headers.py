"""What every response carries, and HEAD answered wherever GET is.

Security headers: `X-Content-Type-Options: nosniff` (a student's source served as text
is never run as a script), a Content-Security-Policy with `frame-ancestors 'none'` (no
page of ours inside another site's frame, so no clickjacking), `Referrer-Policy` (a
result page's address, which holds the submission id, does not leave the site).

The pages' scripts and styles are files under /static (a page's data rides in a
`<script type="application/json">` block, which is not run).  A template that needs an
inline script or style gives it the request's nonce, `{{ request.state.csp_nonce }}`.
Inline `style="..."` attributes are not allowed: use classes in style.css.
The interactive API docs (Swagger UI, ReDoc, served from fastapi-offline's files) are
HTML that FastAPI writes with an inline script; only their paths get a policy that
allows inline scripts and styles.

Both layers sit outside the other middleware (`install_response_layers`), so the 413 of
the body limit carries the headers; the 500 of an unhandled error, which Starlette sends
from outside every middleware, gets them from its handler.
"""

from __future__ import annotations

import secrets
from collections.abc import Iterable

from fastapi import FastAPI, Request
from starlette.responses import Response
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from app.core.errors import APIError
from grader import Text

_PAGE_POLICY = (
    "default-src 'self'; script-src 'self' 'nonce-{nonce}'; style-src 'self' 'nonce-{nonce}'; "
    "img-src 'self' data: blob:; connect-src 'self'; object-src 'none'; base-uri 'none'; "
    "form-action 'self'; frame-ancestors 'none'"
)
_DOCS_POLICY = (
    "default-src 'self'; script-src 'self' 'unsafe-inline'; style-src 'self' 'unsafe-inline'; "
    "img-src 'self' data:; worker-src 'self' blob:; connect-src 'self'; object-src 'none'; "
    "base-uri 'none'; frame-ancestors 'none'"
)
DOCS_PATHS = ("/docs", "/redoc", "/docs/oauth2-redirect")
REFERRER_POLICY = "same-origin"


def content_security_policy(path: str, nonce: str, docs_paths: Iterable[str] = DOCS_PATHS) -> str:
    return _DOCS_POLICY if path in docs_paths else _PAGE_POLICY.format(nonce=nonce)


def framed_by(request: Request, origin: str) -> str:
    """The page's policy with `origin` (one checked "scheme://host[:port]") allowed to
    frame it: an LTI platform showing a student's page inside the course (docs/lti.md)."""
    nonce = getattr(request.state, "csp_nonce", "")
    return _PAGE_POLICY.format(nonce=nonce).replace("frame-ancestors 'none'", f"frame-ancestors {origin}")


def _headers(path: str, nonce: str, docs_paths: Iterable[str]) -> list[tuple[bytes, bytes]]:
    policy = content_security_policy(path, nonce, docs_paths)
    return [
        (b"x-content-type-options", b"nosniff"),
        (b"content-security-policy", policy.encode("ascii")),
        (b"referrer-policy", REFERRER_POLICY.encode("ascii")),
        (b"x-frame-options", b"DENY"),  # frame-ancestors for browsers that predate CSP 2
    ]


def _framed(name: bytes, value: bytes) -> tuple[bytes, bytes]:
    """A route's own policy (an SVG's, say) is kept, with frame-ancestors added if missing."""
    if name.lower() == b"content-security-policy" and b"frame-ancestors" not in value:
        return name, value.rstrip(b"; ") + b"; frame-ancestors 'none'"
    return name, value


class SecurityHeaders:
    """Adds the headers to every HTTP response (a header the route set itself is kept)."""

    def __init__(self, app: ASGIApp, docs_paths: Iterable[str] = DOCS_PATHS) -> None:
        self.app = app
        self.docs_paths = tuple(docs_paths)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        nonce = secrets.token_urlsafe(16)
        scope.setdefault("state", {})["csp_nonce"] = nonce
        extra = _headers(scope["path"], nonce, self.docs_paths)

        async def send_with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                headers = [_framed(name, value) for name, value in message.get("headers", [])]
                present = {name.lower() for name, _ in headers}
                headers += [(name, value) for name, value in extra if name not in present]
                message = {**message, "headers": headers}
            await send(message)

        await self.app(scope, receive, send_with_headers)


class HeadAsGet:
    """HEAD is GET without the body: same status and headers (Content-Length included).

    FastAPI's routes answer only the methods they name, so without this HEAD is a 405.
    The first body message ends the response; what a streaming route sends after it is
    dropped, and the server then tells the route that the client is gone."""

    def __init__(self, app: ASGIApp) -> None:
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope["method"] != "HEAD":
            await self.app(scope, receive, send)
            return
        finished = False

        async def send_without_body(message: Message) -> None:
            nonlocal finished
            if finished:
                return
            if message["type"] == "http.response.body":
                finished = True
                message = {"type": "http.response.body", "body": b"", "more_body": False}
            await send(message)

        await self.app({**scope, "method": "GET"}, receive, send_without_body)


async def _unhandled(request: Request, _exc: Exception) -> Response:
    """The 500 of a bug: JSON in both languages, with the headers (Starlette's error
    middleware sends it outside every other middleware, so they are set here)."""
    response = APIError(
        500,
        "internal_error",
        Text(
            "The service failed on this request. This is a fault of ours, not your mistake: try again, "
            "and tell your instructor if it keeps happening.",
            "サービスがこのリクエストの処理に失敗しました。あなたの誤りではありません。もう一度試し、"
            "続くようなら教員に知らせてください。",
        ),
    ).response()
    for name, value in _headers(request.url.path, secrets.token_urlsafe(16), DOCS_PATHS):
        response.headers[name.decode("ascii")] = value.decode("ascii")
    return response


def install_response_layers(app: FastAPI) -> None:
    """Call after every other add_middleware: both layers must be the outermost."""
    app.add_middleware(HeadAsGet)
    app.add_middleware(SecurityHeaders)
    app.add_exception_handler(Exception, _unhandled)
