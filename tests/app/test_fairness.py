"""One client's runaway shaders do not starve another's upload (issue 11, item 7), on a
real uvicorn with the local runner (tests/app/scale/test_queue_fairness.py: the queue)."""

from __future__ import annotations

from collections.abc import Callable

from tests.utils.fairness import client_from, newcomer_served_beside_runaways, states
from tests.utils.processes import busy_cores
from tests.utils.stored import database_of
from tests.utils.web import LiveServer


def test_a_newcomer_is_served_while_another_clients_runaways_grade(
    live_server_factory: Callable[..., LiveServer],
) -> None:
    server = live_server_factory(GRADER_TIMEOUT_S="3", GRADER_WORKERS="2")
    database = database_of(server.data_dir)
    with (
        busy_cores(),
        client_from("127.0.0.2", server, 120) as hog,
        client_from("127.0.0.3", server, 120) as newcomer,
    ):
        runaway = newcomer_served_beside_runaways(hog, newcomer, database)
        finished = [i for i, state in zip(runaway, states(hog, runaway), strict=True) if state == "done"]
        assert {hog.get(f"/api/submissions/{i}").json()["status"] for i in finished} <= {"timeout"}
