"""Wait on a condition, not on the clock: a test never asserts how long something took."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TypeVar

T = TypeVar("T")


def wait_until(
    check: Callable[[], T | None], timeout: float = 120.0, every: float = 0.05, what: str = ""
) -> T:
    """Call `check` until it returns something truthy and return that; fail after `timeout`
    seconds (a bound for a hung service, far above any expected wait, never a measure)."""
    deadline = time.monotonic() + timeout
    while True:
        value = check()
        if value:
            return value
        if time.monotonic() > deadline:
            raise AssertionError(f"still waiting after {timeout:g} s: {what or check}")
        time.sleep(every)
