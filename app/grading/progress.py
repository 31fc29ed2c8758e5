"""Grading progress as events: the one way a request waits for a job.

A runner tells its `Progress` what happens to a submission, from whatever thread it
grades on: the stage a job enters, that its grade is stored, that its pictures are.
Requests wait on the event loop for the next change of a key (a submission's id, or
`batch:ID` for a batch's counts) and read what they answer from the database as
before; nothing here is stored, and nothing here polls.  The local runner tells it the
moment its threads store something; the queue runner, whose workers grade on other
machines, has no such moment and tells it what its one database poll finds
(app/grading/queue.py).
"""

from __future__ import annotations

import asyncio
import contextlib
import itertools
import threading
from collections import OrderedDict
from collections.abc import Awaitable, Callable
from dataclasses import dataclass, field, replace

from app.storage.models import STATE_DONE, STATE_RUNNING

KEEP = 4096  # keys remembered with no one waiting on them, the latest changed kept
WORKER_STAGES = ("compiling", "running", "scoring")  # what a worker says of a running job
_BATCH = "batch:"


@dataclass(frozen=True)
class Snapshot:
    """What is known of a key now; `version` grows with every change of any key."""

    version: int = 0
    stage: str | None = None
    graded: bool = False
    pictures: bool = False


@dataclass
class _Entry:
    now: Snapshot = field(default_factory=Snapshot)
    waiters: list[asyncio.Future[None]] = field(default_factory=list)


def shown_stage(state: str, stage: str | None) -> str:
    """What a student waits on: queued, then the worker's stage (compiling, running,
    scoring; compiling until the worker has said), done once stored."""
    if state == STATE_DONE:
        return "done"
    if state == STATE_RUNNING:
        return stage if stage in WORKER_STAGES else "compiling"
    return "queued"


def batch_key(batch_id: str) -> str:
    """The key whose changes say that a batch's counts may have changed."""
    return f"{_BATCH}{batch_id}"


def is_batch_key(key: str) -> bool:
    return key.startswith(_BATCH)


class Progress:
    """Per key, the latest stage and milestones, told from any thread and awaited on the
    event loop.  `on_watch` is called (on the loop) whenever a request starts waiting on
    a key: the queue runner starts its poll there."""

    def __init__(self, on_watch: Callable[[], None] | None = None, keep: int = KEEP) -> None:
        self._entries: OrderedDict[str, _Entry] = OrderedDict()
        self._lock = threading.Lock()
        self._versions = itertools.count(1)
        self._on_watch = on_watch
        self._keep = keep
        self._flights: dict[str, asyncio.Task[bool]] = {}

    # -- told by the runners (any thread) ----------------------------------------------
    def stage(self, key: str, name: str) -> None:
        self._change(key, stage=name)

    def graded(self, key: str) -> None:
        self._change(key, graded=True)

    def pictures(self, key: str) -> None:
        self._change(key, pictures=True)

    def tick(self, key: str) -> None:
        """Something its readers read elsewhere changed (a batch's counts)."""
        self._change(key)

    def restart(self, key: str) -> None:
        """Queued to be graded again: what it reached before no longer holds (a key not
        known has nothing to forget: a batch of thousands queued makes no entries)."""
        with self._lock:
            if key not in self._entries:
                return
        self._change(key, stage=None, graded=False, pictures=False)

    def _change(self, key: str, **what: object) -> None:
        with self._lock:
            entry = self._entries.get(key) or _Entry()
            self._entries[key] = entry
            self._entries.move_to_end(key)
            entry.now = replace(entry.now, version=next(self._versions), **what)  # type: ignore[arg-type]
            woken, entry.waiters = entry.waiters, []
            self._forget_old()
        for future in woken:
            future.get_loop().call_soon_threadsafe(_resolve, future)

    def _forget_old(self) -> None:
        for key in list(itertools.islice(self._entries, max(0, len(self._entries) - self._keep))):
            if not self._entries[key].waiters:
                del self._entries[key]

    # -- read by requests (on the loop) --------------------------------------------------
    def snapshot(self, key: str) -> Snapshot:
        with self._lock:
            entry = self._entries.get(key)
            return entry.now if entry is not None else Snapshot()

    def watched(self) -> list[str]:
        """The keys some request waits on now."""
        with self._lock:
            return [key for key, entry in self._entries.items() if entry.waiters]

    async def next(self, key: str, after: int, timeout: float) -> Snapshot:
        """The key's state once it changed after `after` (a version), or as it is after
        `timeout` seconds."""
        future: asyncio.Future[None] = asyncio.get_running_loop().create_future()
        with self._lock:
            entry = self._entries.get(key)
            if entry is not None and entry.now.version > after:
                return entry.now
            if entry is None:
                entry = self._entries[key] = _Entry()
            entry.waiters.append(future)
        if self._on_watch is not None:
            self._on_watch()
        try:
            with contextlib.suppress(TimeoutError):
                await asyncio.wait_for(future, timeout)
        finally:
            with self._lock:
                entry = self._entries.get(key)
                if entry is not None and future in entry.waiters:
                    entry.waiters.remove(future)
        return self.snapshot(key)

    async def until(
        self,
        key: str,
        reached: Callable[[Snapshot], bool],
        timeout: float,
        stored: Callable[[], Awaitable[bool]] | None = None,
    ) -> bool:
        """Whether `reached` holds of the key within `timeout` seconds.  `stored` (the
        database's word) is asked once, before waiting, for what happened before this
        process was told of it or in another process."""
        loop = asyncio.get_running_loop()
        deadline = loop.time() + timeout
        now = self.snapshot(key)
        if reached(now):
            return True
        if stored is not None and await stored():
            return True
        while not reached(now):
            left = deadline - loop.time()
            if left <= 0:
                return False
            now = await self.next(key, now.version, left)
        return True

    async def once(self, key: str, work: Callable[[], Awaitable[bool]]) -> bool:
        """`work`'s answer, run once for all the requests that ask for the same key at
        the same time (one drawing of a submission's pictures); a request that goes away
        does not cancel it for the others."""
        flight = self._flights.get(key)
        if flight is None or flight.done():

            async def run() -> bool:
                return await work()

            flight = self._flights[key] = asyncio.ensure_future(run())
            flight.add_done_callback(lambda done: self._landed(key, done))
        return await asyncio.shield(flight)

    def _landed(self, key: str, flight: asyncio.Task[bool]) -> None:
        if self._flights.get(key) is flight:
            del self._flights[key]
        if not flight.cancelled():
            flight.exception()  # each asker got it; none left is no reason to log it


def is_graded(now: Snapshot) -> bool:
    return now.graded


def has_pictures(now: Snapshot) -> bool:
    return now.pictures


def _resolve(future: asyncio.Future[None]) -> None:
    if not future.done():
        future.set_result(None)
