"""How long the event loop's thread computes without coming back to the loop.

A task wakes every `TICK_S` and reads the CPU time its own thread (the loop's) has
spent since the last wake (`time.thread_time`): the work of whatever callbacks ran in
between.  A request that highlights, diffs or plots on the loop shows as a long busy
stretch however loaded the machine is, while a loop that is merely waiting for the
processor (a CPU hog per core) shows none, because waiting costs no CPU.  That makes it
the measure of "nothing heavy on the event loop" that a wall-clock probe cannot be on a
busy machine (docs/service.md, "Nothing heavy on the event loop").

Served in /metrics as `grader_event_loop_busy_seconds`, a histogram of those stretches.
"""

from __future__ import annotations

import asyncio
import contextlib
import time
from collections.abc import AsyncIterator

from prometheus_client import CollectorRegistry, Histogram

TICK_S = 0.02
BUSY_BUCKETS = (0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0)


@contextlib.asynccontextmanager
async def watching_the_loop(registry: CollectorRegistry) -> AsyncIterator[Histogram]:
    """The busy-stretch histogram, observed by a task on the running loop until exit."""
    busy = Histogram(
        "grader_event_loop_busy_seconds",
        "CPU time the event loop's thread spent between two of its 20 ms ticks.",
        buckets=BUSY_BUCKETS,
        registry=registry,
    )

    async def tick() -> None:
        last = time.thread_time()
        while True:
            await asyncio.sleep(TICK_S)
            now = time.thread_time()
            busy.observe(now - last)
            last = now

    task = asyncio.get_running_loop().create_task(tick(), name="loop-watch")
    try:
        yield busy
    finally:
        task.cancel()
        with contextlib.suppress(asyncio.CancelledError):
            await task
