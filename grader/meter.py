"""What a grade computed, loaded, sampled and drawn, counted by the run itself.

A grade's rooms call `count("effect:sh_irradiance")` and the like; the engine holds the
counter for the length of a grade (`metering`), so nothing passes a counter through
its signatures.  Outside a metered run, counting does nothing.  The counts prove that a
scene pays only for the effects it lists (tests/grader/test_scenes.py).
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

_CURRENT: ContextVar[Counter[str] | None] = ContextVar("grader_meter", default=None)


def count(what: str, amount: int = 1) -> None:
    """Add `amount` to `what` in the current run's meter, if a run is metered."""
    meter = _CURRENT.get()
    if meter is not None:
        meter[what] += amount


@contextmanager
def metering(meter: Counter[str] | None = None) -> Iterator[Counter[str]]:
    """Count into `meter` (a fresh Counter if None) until the block ends."""
    used: Counter[str] = Counter() if meter is None else meter
    token = _CURRENT.set(used)
    try:
        yield used
    finally:
        _CURRENT.reset(token)
