"""One client's runaway shaders do not starve another's upload (issue 11, item 7), on a
real uvicorn: the two clients connect from two loopback addresses."""

from __future__ import annotations

from collections.abc import Callable

import httpx

from tests.utils.stored import database_of, one_grading, others_when_started
from tests.utils.waiting import wait_until
from tests.utils.web import EXAMPLES, ROOT, LiveServer, graded_body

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
    database = database_of(server.data_dir)
    with client_from("127.0.0.2", server) as hog, client_from("127.0.0.3", server) as newcomer:
        runaway = []
        for k in range(8):
            response = hog.post("/api/submissions", files={"file": (f"r{k}.vert", SLOW)})
            assert response.status_code == 201
            runaway.append(response.json()["id"])
        # One snapshot of all eight (asked one by one, a runaway may end and the next
        # begin between two answers).
        first = wait_until(lambda: one_grading(database, runaway), what="the first runaway to grade")
        # At most one runaway of that client grades at once (GRADER_MAX_ACTIVE_PER_CLIENT=1).
        assert first.count("running") == 1, first
        made = newcomer.post("/api/submissions", files={"file": ("mine.vert", CORRECT)})
        assert made.status_code == 201
        mine = made.json()["id"]
        # Served on the next free worker: most runaways were still waiting when it began
        # (read when it began, not when it was done: how long a grade takes is the machine's).
        seen_then = wait_until(
            lambda: others_when_started(database, mine, runaway), what="the newcomer's job to start"
        )
        assert seen_then.count("done") <= 2 and seen_then.count("queued") >= 5, seen_then
        body = wait_until(lambda: graded_body(newcomer, mine), what="the newcomer's grade")
        assert body["passed"] is True, body
        finished = [i for i, state in zip(runaway, states(hog, runaway), strict=True) if state == "done"]
        assert {hog.get(f"/api/submissions/{i}").json()["status"] for i in finished} <= {"timeout"}
