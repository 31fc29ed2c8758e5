"""The one way requests wait for a job (app.grading.progress): told from the grading
threads, awaited on the event loop, with no poll in between."""

from __future__ import annotations

import asyncio
import threading

from fastapi.testclient import TestClient

from app.grading.progress import Progress, batch_key, has_pictures, is_graded, shown_stage
from app.storage.models import STATE_DONE, STATE_QUEUED, STATE_RUNNING
from tests.utils.web import AUTH, EXAMPLES, wait_batch

CORRECT = (EXAMPLES / "ggsample10.vert").read_bytes()


def test_a_waiter_wakes_when_a_grading_thread_says_graded() -> None:
    progress = Progress()

    async def main() -> tuple[bool, bool]:
        # told from another thread once the wait has begun: the loop is woken, not polling
        async def tell_later() -> None:
            while not progress.watched():
                await asyncio.sleep(0)
            threading.Thread(target=progress.graded, args=("a",)).start()

        teller = asyncio.ensure_future(tell_later())
        graded = await progress.until("a", is_graded, 60.0)
        await teller
        pictures = await progress.until("a", has_pictures, 0.01)  # graded is not pictured
        return graded, pictures

    assert asyncio.run(main()) == (True, False)
    assert progress.watched() == []  # a waiter gone is forgotten


def test_what_was_told_before_the_wait_is_not_missed_and_a_regrade_clears_it() -> None:
    progress = Progress()
    progress.graded("a")
    progress.pictures("a")

    async def main() -> list[bool]:
        seen = [await progress.until("a", is_graded, 0.0), await progress.until("a", has_pictures, 0.0)]
        progress.restart("a")  # queued again: its last grade is not the one waited for
        seen.append(await progress.until("a", is_graded, 0.01))
        return seen

    assert asyncio.run(main()) == [True, True, False]


def test_the_database_is_asked_once_for_what_another_process_graded() -> None:
    progress = Progress()
    asked: list[str] = []

    async def stored() -> bool:
        asked.append("once")
        return True

    assert asyncio.run(progress.until("elsewhere", is_graded, 60.0, stored)) is True
    assert asked == ["once"]


def test_next_returns_each_change_in_turn_with_its_stage() -> None:
    progress = Progress()

    async def main() -> list[str | None]:
        start = progress.snapshot("a")
        progress.stage("a", "compiling")
        first = await progress.next("a", start.version, 60.0)  # changed already: at once
        threading.Timer(0.01, progress.stage, ("a", "running")).start()
        second = await progress.next("a", first.version, 60.0)
        same = await progress.next("a", second.version, 0.01)  # nothing new: as it is
        return [first.stage, second.stage, same.stage, str(same.version == second.version)]

    assert asyncio.run(main()) == ["compiling", "running", "running", "True"]


def test_a_key_someone_waits_on_outlives_the_memory_of_old_keys() -> None:
    progress = Progress(keep=2)

    async def main() -> bool:
        waiting = asyncio.ensure_future(progress.until("watched", is_graded, 60.0))
        while "watched" not in progress.watched():
            await asyncio.sleep(0)
        for k in range(10):  # ten other submissions graded meanwhile
            progress.graded(f"other-{k}")
        progress.graded("watched")
        return await waiting

    assert asyncio.run(main()) is True
    assert progress.snapshot("other-0").graded is False  # forgotten: the database says then


def test_a_drawing_asked_for_by_many_requests_runs_once_and_outlives_one_that_leaves() -> None:
    progress = Progress()
    runs: list[int] = []

    async def main() -> list[bool]:
        release = asyncio.Event()

        async def draw() -> bool:
            runs.append(1)
            await release.wait()
            return True

        leaving = asyncio.ensure_future(progress.once("images:a", draw))
        staying = [asyncio.ensure_future(progress.once("images:a", draw)) for _ in range(3)]
        await asyncio.sleep(0)
        leaving.cancel()  # a client that went away
        release.set()
        return list(await asyncio.gather(*staying))

    assert asyncio.run(main()) == [True, True, True]
    assert runs == [1]


def test_stages_as_a_student_reads_them_and_batch_keys() -> None:
    assert shown_stage(STATE_QUEUED, None) == "queued"
    assert shown_stage(STATE_RUNNING, None) == "compiling"  # until the worker has said
    assert shown_stage(STATE_RUNNING, "scoring") == "scoring"
    assert shown_stage(STATE_DONE, "scoring") == "done"
    assert batch_key("b1") == "batch:b1" and batch_key("b1") != "b1"


# -- the runners tell it: on both backends, through the app's own runner ------------------


def test_a_students_pictures_and_a_batchs_items_are_told_to_whoever_waits(client: TestClient) -> None:
    """The picture route and the batch stream wait on these events, not on a poll of
    their own: the local runner's threads tell them, the queue runner's poll does."""
    runner = client.app.state.runner  # type: ignore[attr-defined]
    portal = client.portal  # the app's own event loop
    assert portal is not None
    made = client.post("/api/submissions?wait=true", files={"file": ("a.vert", CORRECT + b"// told\n")})
    assert made.status_code == 201
    submission_id = made.json()["id"]
    assert portal.call(runner.wait_pictures, submission_id, 120.0) is True
    assert client.get(f"/api/submissions/{submission_id}").json()["images"]
    batch = client.post("/api/batches", files=[("files", ("b.vert", CORRECT))], headers=AUTH).json()
    told = portal.call(runner.progress.next, batch_key(batch["id"]), 0, 120.0)
    assert told.version > 0  # a change of its counts was told (a claim, or the grade)
    wait_batch(client, batch["id"])


def test_queuing_what_no_one_follows_keeps_no_memory_of_it() -> None:
    progress = Progress(keep=4)
    progress.graded("student")
    for k in range(100):  # a batch queued
        progress.restart(f"item-{k}")
    assert progress.snapshot("student").graded is True
