"""How many light-probe projections run at once, so instructors cannot starve students.

A projection (POST /api/sets with a map) is a child process that may take a core and a
few hundred MiB for up to `map_timeout_s`; forty-two at once pushed a student's upload
to 22.6 s (issue 24).  The gate lets `at_once` run (GRADER_MAP_PROJECTIONS, 1 by
default), keeps up to `waiting` more in line, first come first served
(GRADER_MAP_PROJECTIONS_WAITING), and answers any beyond those 429 with Retry-After.
One gate per app, in its event loop.

The gate is taken in the route, after the upload was received; but 42 maps of 7 MiB
arriving at once are 290 MiB of multipart parsing in the web process, which delayed a
student's upload as much as the projections did (benchmarks/bench_probe_flood.py).  So
`ProjectionAdmission`, an ASGI layer inside the body limit (after the instructor's
token is checked), also admits at most `at_once + waiting` requests to POST /api/sets
whose body is larger than any coefficient file (a map), and answers the rest 429 before
their body is read.
"""

from __future__ import annotations

import asyncio
from collections import deque
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from starlette.requests import Request
from starlette.responses import Response
from starlette.types import ASGIApp, Receive, Scope, Send

from app.core.errors import APIError
from app.http.bodylimit import PageFor
from grader import Text

RETRY_AFTER_S = 30  # about one projection of a large map


class ProjectionGate:
    def __init__(self, at_once: int, waiting: int) -> None:
        self.at_once = at_once
        self.max_waiting = waiting
        self._running = 0
        self._line: deque[asyncio.Future[None]] = deque()
        self.admitted = 0  # map uploads inside ProjectionAdmission (being received or in the route)

    @property
    def running(self) -> int:
        return self._running

    @property
    def waiting(self) -> int:
        return sum(1 for f in self._line if not f.done())

    @property
    def full(self) -> bool:
        """No room for another map upload: every place is taken, projecting or waiting."""
        places = self.at_once + self.max_waiting
        return self.admitted >= places or (self._running >= self.at_once and self.waiting >= self.max_waiting)

    def busy(self) -> APIError:
        return APIError(
            429,
            "projections_busy",
            Text(
                f"{self._running} light probes are being projected and {self.waiting} are waiting, "
                f"the most this service takes at once. Try again in {RETRY_AFTER_S} s "
                "(or project the probe yourself with 'python -m grader project-env FILE --json' "
                "and upload the JSON).",
                f"光源マップの射影が {self._running} 件実行中、{self.waiting} 件待ちで、"
                f"同時に受け付けられる上限です。{RETRY_AFTER_S} 秒ほどしてからやり直すか、"
                "'python -m grader project-env FILE --json' で自分で射影して"
                " JSON をアップロードしてください。",
            ),
            headers={"Retry-After": str(RETRY_AFTER_S)},
        )

    async def acquire(self) -> None:
        """A slot, now or after those before; the gate's 429 when the line is full."""
        if self._running < self.at_once and not self.waiting:
            self._running += 1
            return
        if self.waiting >= self.max_waiting:
            raise self.busy()
        turn: asyncio.Future[None] = asyncio.get_running_loop().create_future()
        self._line.append(turn)
        try:
            await turn  # release() hands its slot over: `_running` stays as it is
        except asyncio.CancelledError:
            if turn.done() and not turn.cancelled():
                self.release()  # handed a slot just as the client went away: pass it on
            raise

    def release(self) -> None:
        while self._line:
            turn = self._line.popleft()
            if not turn.done():
                turn.set_result(None)
                return
        self._running -= 1

    @asynccontextmanager
    async def slot(self) -> AsyncIterator[None]:
        await self.acquire()
        try:
            yield
        finally:
            self.release()


class ProjectionAdmission:
    """ASGI: POST /api/sets bodies larger than `threshold` bytes (a map: no coefficient file
    is that large) are let in at most as many at once as the gate has places; the others
    get the gate's 429 before their body is read."""

    def __init__(
        self, app: ASGIApp, gate: ProjectionGate, threshold: int, page_for: PageFor | None = None
    ) -> None:
        self.app = app
        self.gate = gate
        self.threshold = threshold
        self.page_for = page_for  # the 429 as a page for a browser (app.http.bodylimit)

    def _is_map_upload(self, scope: Scope) -> bool:
        if scope["type"] != "http" or scope["method"] != "POST" or scope["path"].rstrip("/") != "/api/sets":
            return False
        for name, value in scope["headers"]:
            if name == b"transfer-encoding":
                return True  # no length said: it may be a map
            if name == b"content-length":
                return not value.strip().isdigit() or int(value) > self.threshold
        return False

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if not self._is_map_upload(scope):
            await self.app(scope, receive, send)
            return
        if self.gate.full:
            response: Response = self.gate.busy().response()
            page = self.page_for(Request(scope), response) if self.page_for is not None else None
            response = page if page is not None else response
            response.headers["connection"] = "close"  # and read none of this body
            await response(scope, receive, send)
            return
        self.gate.admitted += 1
        try:
            await self.app(scope, receive, send)
        finally:
            self.gate.admitted -= 1
