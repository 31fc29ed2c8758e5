"""Work that grows with its input, off the event loop and under a time bound (issue 24).

The event loop serves every client: one request drawing a pathological input on it
froze the whole process (28 s for a result page, 250 s for a diff).  Work that grows
with its input goes either to a thread, when it is bounded by its own construction
(the highlighting and the diff check a deadline as they go, app.views.source_view and
app.views.diff_view), or to a child process killed at its bound (`in_child`), when a
single library call can run away (the class's similarity over pygments' tokens)
or when its Python would hold the interpreter lock for long (highlighting a file
larger than a course's shaders).  Each caller has a plain fallback for the bound.

At most `CHILDREN` children at a time: each is a CPU the graders also need; a caller
that cannot have one within its own bound gets the fallback as if the work had run
out of time.  The children are grader.run_bounded's (grader.bounded), which
also projects the light probes: one runner for one-shot jobs.

The work done in threads of this process (`off_loop`: a result page's highlighting,
report parsing for a class's tables and charts) gets its own few threads
(`HEAVY_THREADS`, app.state.heavy_work): pure Python holds the interpreter lock, so each
such thread slows the event loop a little, and the database calls of every request
(anyio's shared 40 threads) must never wait behind a queue of heavy pages.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import Any, TypeVar

import anyio.to_thread
from starlette.requests import Request

from grader import BoundExceeded, ChildLimits, run_bounded

T = TypeVar("T")
CHILDREN = 2
MEMORY_LIMIT_MB = 4096  # the grading workers' default: the fork server's engine imports count
HEAVY_THREADS = 2  # pure Python: more threads add no speed, only waits for the event loop
_slots = threading.BoundedSemaphore(CHILDREN)


def heavy_work_limiter() -> anyio.CapacityLimiter:
    """The heavy work's threads (app.state.heavy_work; made in the app's lifespan)."""
    return anyio.CapacityLimiter(HEAVY_THREADS)


async def off_loop(request: Request, work: Callable[..., T], *args: Any) -> T:
    """`work(*args)` in one of the heavy work's threads, the event loop free meanwhile."""
    limiter: anyio.CapacityLimiter = request.app.state.heavy_work
    return await anyio.to_thread.run_sync(work, *args, limiter=limiter)


def in_child(target: Callable[..., T], *args: Any, timeout_s: float) -> T:
    """`target(*args)` in a child process, or BoundExceeded: "timeout" past `timeout_s`
    (waiting for a free child included), "too_large" past its memory, "crashed".
    Blocking: call it from a thread (anyio.to_thread.run_sync)."""
    deadline = time.monotonic() + timeout_s
    if not _slots.acquire(timeout=timeout_s):
        raise BoundExceeded("timeout", f"no child process was free within {timeout_s:g} s")
    try:
        left = max(deadline - time.monotonic(), 0.001)
        return run_bounded(target, *args, limits=ChildLimits(left, MEMORY_LIMIT_MB))
    finally:
        _slots.release()
