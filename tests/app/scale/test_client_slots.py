"""The per-client grading slots shared by web processes, against the real local Redis:
the cap, a slot given back, and a slot of a process that died (stopped renewing) ending
with its lease."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from app.grading.client_slots import SharedClientSlots
from tests.utils.scaled import REDIS, forget_queue, need, queue_name
from tests.utils.waiting import wait_until

pytestmark = pytest.mark.services


@pytest.fixture()
def prefix() -> Iterator[str]:
    need(REDIS, 6379, "Redis")
    name = queue_name("slots")
    yield name
    forget_queue(REDIS, name)


def test_two_processes_share_one_cap_and_a_given_back_slot(prefix: str) -> None:
    first, second = (SharedClientSlots(REDIS, prefix, cap=1, lease_s=60) for _ in range(2))
    try:
        assert first.take("10.0.0.2", "a")
        assert not second.take("10.0.0.2", "b")  # the same client through the other process
        assert second.take("10.0.0.3", "c")  # another client is not held up
        assert first.take("10.0.0.2", "a")  # renewing its own slot is not a second one
        first.release("10.0.0.2", "a")
        assert second.take("10.0.0.2", "b")
    finally:
        first.close()
        second.close()


def test_a_slot_nobody_renews_ends_with_its_lease(prefix: str) -> None:
    dead, alive = SharedClientSlots(REDIS, prefix, 1, lease_s=0.5), SharedClientSlots(REDIS, prefix, 1, 60)
    try:
        assert dead.take("10.0.0.2", "a")
        dead.close()  # the process is gone: it neither renews nor gives the slot back
        assert not alive.take("10.0.0.2", "b")
        wait_until(lambda: alive.take("10.0.0.2", "b"), 30, what="the dead process's lease to end")
    finally:
        alive.close()
