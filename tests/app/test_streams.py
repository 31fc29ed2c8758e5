"""Event streams are capped per client address and in all (issue 24 item 6): past a cap
the answer is 429 with Retry-After and the reason; a closed stream gives its place
back.  On a real uvicorn, each client from its own loopback address."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import ExitStack, contextmanager

import httpx

from tests.utils.fairness import client_from
from tests.utils.waiting import wait_until
from tests.utils.web import LiveServer, runaway_source


@contextmanager
def following(http: httpx.Client, url: str) -> Iterator[Iterator[str]]:
    """An open event stream, its first event read (so the server has counted it).  What
    is yielded is its lines: dropping that iterator would close the connection."""
    with http.stream("GET", url) as response:
        assert response.status_code == 200, response.read()
        lines = response.iter_lines()
        assert next(lines).startswith("event: state")
        yield lines


def refusal(http: httpx.Client, url: str) -> httpx.Response | None:
    """The answer when it is a refusal (None while the server gives a stream)."""
    with http.stream("GET", url) as response:
        if response.status_code == 200:
            return None
        response.read()
        return response


def test_streams_past_a_clients_cap_or_the_total_get_429(
    live_server_factory: Callable[..., LiveServer],
) -> None:
    server = live_server_factory(
        GRADER_WORKERS="1",
        GRADER_TIMEOUT_S="120",  # the runaway grades, its streams open, for the whole test
        GRADER_MAX_STREAMS_PER_CLIENT="2",
        GRADER_MAX_STREAMS="3",
    )
    with ExitStack() as stack:
        a, b, c = (stack.enter_context(client_from(f"127.0.0.{k}", server, 60)) for k in (2, 3, 4))
        made = a.post("/api/submissions", files={"file": ("runaway.vert", runaway_source())})
        assert made.status_code == 201
        url = f"/s/{made.json()['id']}/events"
        first = stack.enter_context(ExitStack())
        first.enter_context(following(a, url))
        stack.enter_context(following(a, url))
        mine = refusal(a, url)
        assert mine is not None and mine.status_code == 429
        assert int(mine.headers["Retry-After"]) > 0
        assert mine.json()["error"]["code"] == "too_many_streams"
        assert "your address" in mine.json()["error"]["message"]
        stack.enter_context(following(b, url))  # another address still gets one: 3 in all
        full = refusal(c, url)
        assert full is not None and full.status_code == 429 and "Retry-After" in full.headers
        assert "your address" not in full.json()["error"]["message"]  # the total, not c's own
        assert a.get("/healthz").status_code == 200  # only streams are capped
        first.close()  # a's first stream ends: its place is given back
        wait_until(lambda: refusal(c, url) is None, what="a place for c once a's stream closed")
