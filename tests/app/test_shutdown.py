"""Stopping the service mid-grade leaves no process behind (issue 11, item 10): the fork
server and every grading worker (their process groups) end with the web process."""

from __future__ import annotations

import os
import signal
from collections.abc import Callable

import pytest

from tests.utils.processes import descendants, group_members, running
from tests.utils.waiting import wait_until
from tests.utils.web import HTTP, LiveServer, runaway_source

runaway = runaway_source


@pytest.mark.parametrize(
    "stop", [signal.SIGTERM, signal.SIGINT, signal.SIGKILL], ids=["SIGTERM", "SIGINT", "SIGKILL"]
)
def test_stopping_the_web_process_mid_grade_ends_every_child(
    live_server_factory: Callable[..., LiveServer], stop: signal.Signals
) -> None:
    server = live_server_factory(GRADER_TIMEOUT_S="600")
    assert server.process is not None
    created = HTTP.post(f"{server.url}/api/submissions", files={"file": ("spin.vert", runaway())}, timeout=30)
    assert created.status_code == 201
    state = f"{server.url}/api/submissions/{created.json()['id']}"
    wait_until(lambda: HTTP.get(state, timeout=10).json()["state"] == "running", what="grading to start")
    children = descendants(server.process.pid)
    workers = [pid for pid in children if os.getpgid(pid) == pid]  # each worker leads a group
    assert len(workers) >= 2, children  # the pool's workers (and the fork server above them)
    server.process.send_signal(stop)
    server.process.wait(timeout=60)
    # A worker left spinning would run for minutes; everything ends within the deadline.
    wait_until(
        lambda: not any(running(pid) for pid in children), 30, what="every child of the service to end"
    )
    assert [group for group in workers if group_members(group)] == []
