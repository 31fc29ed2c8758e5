"""What every response carries, and HEAD answered wherever GET is.

Security headers: `X-Content-Type-Options: nosniff` (a student's source served as text
is never run as a script), a Content-Security-Policy with `frame-ancestors 'none'` (no
page of ours inside another site's frame, so no clickjacking), `Referrer-Policy` (a
result page's address, which holds the submission id, does not leave the site).

The pages' scripts and styles are files under /static (a page's data rides in a
`<script type="application/json">` block, which is not run).  A template that needs an
inline script or style gives it the request's nonce, `{{ request.state.csp_nonce }}`.
Inline `style="..."` attributes are not allowed: use classes in style.css.
The interactive API docs (Swagger UI, ReDoc) are HTML that FastAPI writes with an inline
script and assets from a CDN; only their paths get a policy that allows that.

Both layers sit outside everything else (`HeaderedFastAPI`), so even the 500 of an
unhandled error and the 413 of the body limit carry the headers.
"""

from __future__ import annotations

import secrets
from collections.abc import Iterable

from fastapi import FastAPI
from starlette.types import ASGIApp, Message, Receive, Scope, Send

_PAGE_POLICY = (
    "default-src 'self'; script-src 'self' 'nonce-{nonce}'; style-src 'self' 'nonce-{nonce}'; "
    "img-src 'self' data: blob:; connect-src 'self'; object-src 'none'; base-uri 'none'; "
    "form-action 'self'; frame-ancestors 'none'"
)
_DOCS_POLICY = (
    "default-src 'self'; script-src 'self' 'unsafe-inline' https://cdn.jsdelivr.net; "
    "style-src 'self' 'unsafe-inline' https://cdn.jsdelivr.net https://fonts.googleapis.com; "
    "font-src 'self' https://fonts.gstatic.com; "
    "img-src 'self' data: https://fastapi.tiangolo.com https://cdn.redoc.ly; "
    "worker-src 'self' blob:; connect-src 'self'; object-src 'none'; base-uri 'none'; "
    "frame-ancestors 'none'"
)
DOCS_PATHS = ("/docs", "/redoc", "/docs/oauth2-redirect")
REFERRER_POLICY = "same-origin"


def content_security_policy(path: str, nonce: str, docs_paths: Iterable[str] = DOCS_PATHS) -> str:
    return _DOCS_POLICY if path in docs_paths else _PAGE_POLICY.format(nonce=nonce)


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
        policy = content_security_policy(scope["path"], nonce, self.docs_paths)
        extra = [
            (b"x-content-type-options", b"nosniff"),
            (b"content-security-policy", policy.encode("ascii")),
            (b"referrer-policy", REFERRER_POLICY.encode("ascii")),
            (b"x-frame-options", b"DENY"),  # frame-ancestors for browsers that predate CSP 2
        ]

        async def send_with_headers(message: Message) -> None:
            if message["type"] == "http.response.start":
                headers = list(message.get("headers", []))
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


class HeaderedFastAPI(FastAPI):
    """FastAPI with HEAD answered and the security headers put on every response, the
    error middleware's 500 included (both wrap the whole middleware stack)."""

    def build_middleware_stack(self) -> ASGIApp:
        return SecurityHeaders(HeadAsGet(super().build_middleware_stack()))
