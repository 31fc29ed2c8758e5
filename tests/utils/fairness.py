"""The fairness scenario every backend keeps (issue 11, item 7): one client's eight
runaway shaders, then another client's upload, served on the next free worker.  The
two clients connect from two loopback addresses, as two students' browsers would."""

from __future__ import annotations

import httpx

from tests.utils.stored import one_grading, others_when_started
from tests.utils.waiting import wait_until
from tests.utils.web import EXAMPLES, ROOT, LiveServer, graded_body

SLOW = (ROOT / "tests" / "grader" / "corpus" / "slow_loop.vert").read_bytes()  # runs past the limit
CORRECT = (EXAMPLES / "ggsample10.vert").read_bytes()


def client_from(address: str, server: LiveServer, timeout: float) -> httpx.Client:
    transport = httpx.HTTPTransport(local_address=address)
    return httpx.Client(base_url=server.url, transport=transport, timeout=timeout)


def states(http: httpx.Client, ids: list[str]) -> list[str]:
    return [http.get(f"/api/submissions/{i}").json()["state"] for i in ids]


def newcomer_served_beside_runaways(
    hog: httpx.Client, newcomer: httpx.Client, database_url: str
) -> list[str]:
    """The scenario, its checks made; the runaways' ids, for a backend's own checks."""
    runaways = []
    for k in range(8):
        response = hog.post("/api/submissions", files={"file": (f"r{k}.vert", SLOW)})
        assert response.status_code == 201
        runaways.append(response.json()["id"])
    # One snapshot of all eight (asked one by one, a runaway may end and the next
    # begin between two answers).
    first = wait_until(lambda: one_grading(database_url, runaways), what="the first runaway to grade")
    # At most one runaway of that client grades at once (GRADER_MAX_ACTIVE_PER_CLIENT=1).
    assert first.count("running") == 1, first
    made = newcomer.post("/api/submissions", files={"file": ("mine.vert", CORRECT)})
    assert made.status_code == 201
    mine = made.json()["id"]
    # Served on the next free worker: most runaways were still waiting when it began
    # (read when it began, not when it was done: how long a grade takes is the machine's).
    seen_then = wait_until(
        lambda: others_when_started(database_url, mine, runaways), what="the newcomer's job to start"
    )
    assert seen_then.count("done") <= 2 and seen_then.count("queued") >= 5, seen_then
    body = wait_until(lambda: graded_body(newcomer, mine), what="the newcomer's grade")
    assert body["passed"] is True, body
    return runaways
