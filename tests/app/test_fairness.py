"""One client's runaway shaders do not starve another's upload (issue 11, item 7), on a
real uvicorn: the two clients connect from two loopback addresses."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import httpx

from tests.utils.waiting import wait_until
from tests.utils.web import EXAMPLES, ROOT, LiveServer

SLOW = (ROOT / "tests" / "grader" / "corpus" / "slow_loop.vert").read_bytes()  # runs past the limit
CORRECT = (EXAMPLES / "ggsample10.vert").read_bytes()


def client_from(address: str, server: LiveServer) -> httpx.Client:
    transport = httpx.HTTPTransport(local_address=address)
    return httpx.Client(base_url=server.url, transport=transport, timeout=120)


def states(http: httpx.Client, ids: list[str]) -> list[str]:
    return [http.get(f"/api/submissions/{i}").json()["state"] for i in ids]


def test_a_newcomer_is_served_while_another_clients_runaways_grade(
    live_server_factory: Callable[..., LiveServer], cpu_hogs: int
) -> None:
    server = live_server_factory(GRADER_TIMEOUT_S="3", GRADER_WORKERS="2")
    with client_from("127.0.0.2", server) as hog, client_from("127.0.0.3", server) as newcomer:
        runaway = []
        for k in range(8):
            response = hog.post("/api/submissions", files={"file": (f"r{k}.vert", SLOW)})
            assert response.status_code == 201
            runaway.append(response.json()["id"])
        wait_until(lambda: "running" in states(hog, runaway), what="the first runaway to grade")
        # At most one runaway of that client grades at once (GRADER_MAX_ACTIVE_PER_CLIENT=1).
        assert states(hog, runaway).count("running") == 1
        answer = newcomer.post("/api/submissions?wait=true", files={"file": ("mine.vert", CORRECT)})
        seen_then = states(hog, runaway)
        body: dict[str, Any] = answer.json()
        assert answer.status_code == 201 and body["state"] == "done" and body["passed"] is True
        # Served on the next free worker: most runaways were still waiting when it was done.
        assert seen_then.count("done") <= 2 and seen_then.count("queued") >= 5, seen_then
        finished = [i for i, state in zip(runaway, states(hog, runaway), strict=True) if state == "done"]
        assert {hog.get(f"/api/submissions/{i}").json()["status"] for i in finished} <= {"timeout"}
