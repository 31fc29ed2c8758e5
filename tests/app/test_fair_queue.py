"""The waiting line in front of the workers: a cap per client, round-robin across clients,
students before batch items (app.grading.fair_queue), on real threads."""

from __future__ import annotations

import threading

from app.grading.fair_queue import FairQueue, Job


def jobs(client: str, count: int, priority: int = 0) -> list[Job]:
    return [Job(f"{client}-{k}", priority, client) for k in range(count)]


def test_a_client_at_its_cap_waits_and_others_are_served_round_robin() -> None:
    line = FairQueue(max_active=1)
    for job in jobs("a", 8):
        line.put(job)
    first = line.take()
    assert first is not None and first.client == "a"
    line.put(Job("b-0", 0, "b"))
    line.put(Job("c-0", 0, "c"))
    second, third = line.take(), line.take()  # "a" is at its cap: the newcomers go first
    assert second is not None and third is not None
    assert {second.client, third.client} == {"b", "c"}
    line.finish(first)
    following = line.take()
    assert following is not None and following.submission_id == "a-1"
    assert line.active("a") == 1 and len(line) == 6


def test_students_go_before_batches_and_a_batch_is_not_capped() -> None:
    line = FairQueue(max_active=1)
    for job in jobs("batch:x", 3, priority=1):
        line.put(job)
    line.put(Job("s-0", 0, "student"))
    taken = [line.take() for _ in range(4)]
    assert [j.submission_id for j in taken if j] == ["s-0", "batch:x-0", "batch:x-1", "batch:x-2"]


def test_take_blocks_until_a_job_may_start_and_close_wakes_it() -> None:
    line = FairQueue(max_active=1)
    line.put(Job("a-0", 0, "a"))
    line.put(Job("a-1", 0, "a"))
    running = line.take()
    assert running is not None
    got: list[Job | None] = []
    waiter = threading.Thread(target=lambda: got.append(line.take()))
    waiter.start()
    waiter.join(timeout=0.2)
    assert waiter.is_alive() and not got  # a-1 waits for a-0's worker
    line.finish(running)
    waiter.join(timeout=30)
    assert [j.submission_id for j in got if j] == ["a-1"]
    closer = threading.Thread(target=lambda: got.append(line.take()))
    closer.start()
    line.close()
    closer.join(timeout=30)
    assert not closer.is_alive() and got[-1] is None
