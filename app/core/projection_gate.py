"""How many light-probe projections run at once, so instructors cannot starve students.

A projection (POST /api/sets with a map) is a child process that may take a core and a
few hundred MiB for up to `map_timeout_s`; forty-two at once pushed a student's upload
to 22.6 s (issue 24).  The gate lets `at_once` run (GRADER_MAP_PROJECTIONS, 1 by
default), keeps up to `waiting` more in line, first come first served
(GRADER_MAP_PROJECTIONS_WAITING), and answers any beyond those 429 with Retry-After at
once, before anything is read or started.  One gate per app, in its event loop.
"""

from __future__ import annotations

import asyncio
from collections import deque
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from app.core.errors import APIError
from grader import Text

RETRY_AFTER_S = 30  # about one projection of a large map


class ProjectionGate:
    def __init__(self, at_once: int, waiting: int) -> None:
        self.at_once = at_once
        self.max_waiting = waiting
        self._running = 0
        self._line: deque[asyncio.Future[None]] = deque()

    @property
    def running(self) -> int:
        return self._running

    @property
    def waiting(self) -> int:
        return sum(1 for f in self._line if not f.done())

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
