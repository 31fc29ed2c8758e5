"""The one way a route answers with server-sent events (sse-starlette's response).

Every stream takes its place under the caps of app/http/streams.py before it starts
(429 past them) and gives it back when the response ends, however it ends: finished,
the client gone (sse-starlette notices a disconnect even on an idle stream and cancels
the generator), or the server stopping.  A comment goes out every `KEEP_ALIVE_S` while
nothing else does, so proxies keep the connection open.  Routes yield `Event`s and
never format the protocol or poll for the client themselves.
"""

from __future__ import annotations

import json
from collections.abc import AsyncIterator, Callable
from typing import Any

from sse_starlette import EventSourceResponse, ServerSentEvent
from starlette.requests import Request
from starlette.types import Receive, Scope, Send

from app.http.streams import take_stream_slot

KEEP_ALIVE_S = 15.0


def event(name: str, data: dict[str, Any] | str) -> ServerSentEvent:
    """One named event; a dict is sent as JSON (UTF-8 as it is, not escaped)."""
    text = data if isinstance(data, str) else json.dumps(data, ensure_ascii=False)
    return ServerSentEvent(text, event=name)


def event_stream(
    request: Request, events: AsyncIterator[ServerSentEvent], retry_ms: int | None = None
) -> EventSourceResponse:
    """The response for `events`, under the stream caps (raises APIError 429 past them);
    `retry_ms` first, when given: how long a browser's EventSource waits to reconnect."""
    give_back = take_stream_slot(request)
    return _HeldEvents(events if retry_ms is None else _after_retry(retry_ms, events), give_back)


async def _after_retry(
    retry_ms: int, events: AsyncIterator[ServerSentEvent]
) -> AsyncIterator[ServerSentEvent]:
    yield ServerSentEvent(retry=retry_ms)
    async for item in events:
        yield item


class _HeldEvents(EventSourceResponse):
    """Gives its stream slot back when the response ends, however it ends."""

    def __init__(self, events: AsyncIterator[ServerSentEvent], give_back: Callable[[], None]) -> None:
        super().__init__(events, ping=KEEP_ALIVE_S, sep="\n", headers={"Cache-Control": "no-store"})
        self.give_back = give_back

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        try:
            await super().__call__(scope, receive, send)
        finally:
            self.give_back()
