"""At most so many open event streams per client address and in all (429 past them).

An event stream holds a connection (and on the queue backend a place in its database
poll) for as long as it is open: 400 streams from one address made another student's
upload 15 times slower (issue 24).  The cap counts open streams, which `limits` (the upload limiter's
library) cannot: it counts requests in time windows, and a stream is one request that
lasts.  So the count is kept here, per web process (each process's streams cost that
process), taken before the stream starts and given back when its response ends,
however it ends (finished, client gone, server stopping: app/api/sse.py).
"""

from __future__ import annotations

import threading
from collections.abc import Callable

from starlette.requests import Request

from app.core.errors import APIError
from grader import Text

RETRY_AFTER_S = 5


class StreamSlots:
    def __init__(self, per_client: int, total: int) -> None:
        self.per_client = per_client
        self.total = total
        self.open: dict[str, int] = {}
        self.count = 0
        self._lock = threading.Lock()

    def take(self, client: str) -> Callable[[], None]:
        """A slot for `client`, or APIError 429; returns what gives it back (once)."""
        with self._lock:
            mine = self.open.get(client, 0)
            if mine >= self.per_client or self.count >= self.total:
                raise _refusal(mine >= self.per_client)
            self.open[client] = mine + 1
            self.count += 1
        given: list[bool] = []

        def give_back() -> None:
            with self._lock:
                if given:
                    return
                given.append(True)
                self.count -= 1
                left = self.open[client] - 1
                if left:
                    self.open[client] = left
                else:
                    del self.open[client]

        return give_back


def take_stream_slot(request: Request) -> Callable[[], None]:
    """This request's client's slot (app.state.streams), or APIError 429."""
    slots: StreamSlots = request.app.state.streams
    return slots.take(request.client.host if request.client else "unknown")


def _refusal(per_client: bool) -> APIError:
    text = (
        Text(
            "Too many live progress streams from your address: close some of the pages that follow "
            f"a grading, or reload this one in {RETRY_AFTER_S} s.",
            "このアドレスからの進行状況の接続が多すぎます。採点を表示中のページをいくつか閉じるか、"
            f"{RETRY_AFTER_S} 秒後にこのページを再読み込みしてください。",
        )
        if per_client
        else Text(
            f"The service is following too many gradings at once: reload the page in {RETRY_AFTER_S} s.",
            "サービスが同時に表示している採点が多すぎます。"
            f"{RETRY_AFTER_S} 秒後にページを再読み込みしてください。",
        )
    )
    return APIError(429, "too_many_streams", text, headers={"Retry-After": str(RETRY_AFTER_S)})
