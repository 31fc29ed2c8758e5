"""Request bodies limited while they stream, and refused before a byte is read when the
sender may not send them at all.

Each request finds its rule by method and path: the largest body it may have, what that
limit applies to (the 413 says both), and a guard run on the headers alone, before any of
the body is read (the instructor token, the upload rate limit).  Bytes are counted as the
route reads them, so a chunked upload without Content-Length is stopped as surely as one
that declares its size.  Past the limit the server reads on for at most `drain_bytes`
(1 MiB) and discards them, so that a client that overshoots a little still reads the 413
cleanly; then it answers with `Connection: close` and reads nothing more.

A request whose body the route never read (a refusal, a GET with a body) is also answered
with `Connection: close`: otherwise uvicorn keeps the connection and reads the rest of
the body to throw it away, which lets a stranger make the server read without end.

Why not Starlette's RequestBodyLimitMiddleware (FastAPI's `max_body_size`): its 413 is
plain text without the limit, it leaves the connection open (uvicorn then reads the whole
remaining body, however large), and FastAPI reads a form body before it runs a route's
dependencies, so a token checked there comes after the upload; the guard here cannot.
"""

from __future__ import annotations

import re
from collections.abc import Awaitable, Callable, Sequence
from dataclasses import dataclass

from starlette.requests import Request
from starlette.responses import Response
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from app.core.errors import APIError, too_large

Guard = Callable[[Request], Awaitable[APIError | None]]
# The refusal as a person's page when the request came from one (app.views.error_pages:
# a form posted with Accept: text/html); None leaves it JSON.  Passed in, not imported:
# the middleware knows no templates.
PageFor = Callable[[Request, Response], Response | None]
DRAIN_BYTES = 1024 * 1024
_NO_BODY = frozenset({"GET", "HEAD", "OPTIONS", "TRACE"})


@dataclass(frozen=True)
class BodyRule:
    """`limit` is what the 413 states (a file's size); `envelope` the multipart framing and
    small fields allowed on top of it."""

    pattern: str  # a regular expression matched against the whole path
    limit: int
    what: str  # a key of app.core.errors' limits: "shader", "batch", "worksheet", ...
    methods: frozenset[str] = frozenset({"POST", "PUT", "PATCH", "DELETE"})
    envelope: int = 64 * 1024
    guard: Guard | None = None

    def matches(self, method: str, path: str) -> bool:
        return method in self.methods and re.fullmatch(self.pattern, path) is not None

    @property
    def body_limit(self) -> int:
        return self.limit + self.envelope


class _TooLarge(Exception):
    """Raised into the route when its body passes the limit; the middleware answers."""


def _declared_length(scope: Scope) -> int | None:
    for name, value in scope["headers"]:
        if name == b"content-length":
            try:
                return int(value)
            except ValueError:
                return None
    return None


def _has_body(scope: Scope) -> bool:
    for name, value in scope["headers"]:
        if name == b"transfer-encoding" or (name == b"content-length" and value.strip() not in (b"", b"0")):
            return True
    return False


class BodyLimit:
    def __init__(
        self,
        app: ASGIApp,
        rules: Sequence[BodyRule],
        default: BodyRule,
        drain_bytes: int = DRAIN_BYTES,
        page_for: PageFor | None = None,
    ) -> None:
        self.app = app
        self.rules = tuple(rules)
        self.default = default
        self.drain_bytes = drain_bytes
        self.page_for = page_for

    def rule_for(self, method: str, path: str) -> BodyRule | None:
        if method in _NO_BODY:
            return None
        return next((rule for rule in self.rules if rule.matches(method, path)), self.default)

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        rule = self.rule_for(scope["method"], scope["path"])
        if rule is None:
            await _Unread(self.app, scope, receive, send).run()
            return
        if rule.guard is not None:
            refusal = await rule.guard(Request(scope))
            if refusal is not None:
                await _answer(refusal, scope, receive, send, self.page_for)
                return
        declared = _declared_length(scope)
        if declared is not None and declared > rule.body_limit:
            await _answer(too_large(rule.limit, rule.what), scope, receive, send, self.page_for)
            return
        await _Counted(self.app, scope, receive, send, rule, self.drain_bytes, self.page_for).run()


async def _answer(
    error: APIError, scope: Scope, receive: Receive, send: Send, page_for: PageFor | None
) -> None:
    response: Response = error.response()
    page = page_for(Request(scope), response) if page_for is not None else None
    response = page if page is not None else response
    response.headers["connection"] = "close"  # and read no more of this request
    await response(scope, receive, send)


class _Unread:
    """A request whose route may leave its body unread: then close instead of draining it."""

    def __init__(self, app: ASGIApp, scope: Scope, receive: Receive, send: Send) -> None:
        self.app, self.scope, self.receive, self.send = app, scope, receive, send
        self.body_done = not _has_body(scope)

    async def receive_tracked(self) -> Message:
        message = await self.receive()
        if message["type"] != "http.request" or not message.get("more_body", False):
            self.body_done = True
        return message

    async def send_tracked(self, message: Message) -> None:
        if message["type"] == "http.response.start" and not self.body_done:
            headers = [(k, v) for k, v in message.get("headers", []) if k.lower() != b"connection"]
            message = {**message, "headers": [*headers, (b"connection", b"close")]}
        await self.send(message)

    async def run(self) -> None:
        await self.app(self.scope, self.receive_tracked, self.send_tracked)


class _Counted(_Unread):
    def __init__(
        self,
        app: ASGIApp,
        scope: Scope,
        receive: Receive,
        send: Send,
        rule: BodyRule,
        drain_bytes: int,
        page_for: PageFor | None,
    ) -> None:
        super().__init__(app, scope, receive, send)
        self.rule = rule
        self.drain_bytes = drain_bytes
        self.page_for = page_for
        self.received = 0
        self.exceeded = False
        self.started = False

    async def receive_tracked(self) -> Message:
        if self.exceeded:
            raise _TooLarge
        message = await super().receive_tracked()
        if message["type"] == "http.request":
            self.received += len(message.get("body", b""))
            if self.received > self.rule.body_limit:
                await self._drain()
                self.exceeded = True
                raise _TooLarge
        return message

    async def _drain(self) -> None:
        """Read on (and discard) up to drain_bytes, so that a client still sending a little
        more than the limit is not cut off before it can read the answer."""
        stop = self.rule.body_limit + self.drain_bytes
        while not self.body_done and self.received <= stop:
            message = await super().receive_tracked()
            self.received += len(message.get("body", b""))

    async def send_tracked(self, message: Message) -> None:
        if self.exceeded:
            return  # the route's own answer to the failed read (a 400) is replaced by the 413
        if message["type"] == "http.response.start":
            self.started = True
        await super().send_tracked(message)

    async def run(self) -> None:
        try:
            await super().run()
        except Exception:
            if not self.exceeded:
                raise
        if self.exceeded and not self.started:
            refusal = too_large(self.rule.limit, self.rule.what)
            await _answer(refusal, self.scope, self.receive, self.send, self.page_for)
