"""app.loop_watch: a callback computing on the loop is seen as one long busy stretch,
measured in the loop thread's CPU time, so a loaded machine cannot fake or hide it."""

from __future__ import annotations

import asyncio
import time

from prometheus_client import CollectorRegistry

from app.loop_watch import watching_the_loop


def _compute_on_the_loop(cpu_s: float) -> None:
    start = time.thread_time()
    while time.thread_time() - start < cpu_s:
        sum(range(1000))


def _stretches_over(registry: CollectorRegistry, bound: str) -> float:
    count = registry.get_sample_value("grader_event_loop_busy_seconds_count")
    within = registry.get_sample_value("grader_event_loop_busy_seconds_bucket", {"le": bound})
    assert count is not None and within is not None
    return count - within


def test_a_callback_computing_on_the_loop_is_one_long_stretch() -> None:
    registry = CollectorRegistry()

    async def run() -> None:
        async with watching_the_loop(registry):
            await asyncio.sleep(0.2)  # ticks of an idle loop
            assert _stretches_over(registry, "0.25") == 0
            _compute_on_the_loop(0.6)
            await asyncio.sleep(0.1)

    asyncio.run(run())
    assert _stretches_over(registry, "0.5") == 1
    assert registry.get_sample_value("grader_event_loop_busy_seconds_count") >= 3  # type: ignore[operator]


def test_a_loop_that_waits_is_not_busy() -> None:
    """Waiting (for a timer, a socket, the processor) costs the loop's thread no CPU."""
    registry = CollectorRegistry()

    async def run() -> None:
        async with watching_the_loop(registry):
            await asyncio.sleep(0.5)

    asyncio.run(run())
    assert _stretches_over(registry, "0.1") == 0
