"""Waiting on conditions, not clocks: tests poll for a state and fail only at a deadline
far beyond any expected time (a hang), so a busy machine slows them without failing them."""

from __future__ import annotations

import time
from collections.abc import Callable


def wait_until(condition: Callable[[], bool], timeout: float = 60.0, what: str = "condition") -> None:
    """Poll `condition` until it holds; fail after `timeout` seconds (a deadline for a hang,
    never a measured time)."""
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out waiting for {what}")
        time.sleep(0.02)
