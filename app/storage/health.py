"""Whether the storage answers: which errors are the storage's, and a watch that knows.

A database that refuses connections, a backend terminated under a transaction, a data
disk that is full: none of them is a job's fault or a client's, and all of them pass.
`storage_fault` names the class of such an error (or None for any other error);
`StorageWatch` keeps the last word on the storage in memory, from a probe made off the
event loop every few seconds and from the faults the service meets meanwhile, so
/healthz answers from memory and the grading threads can wait for the storage to come
back instead of failing their jobs (docs/service.md, "When things go wrong").
"""

from __future__ import annotations

import errno
import functools
import logging
import os
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, Protocol

from sqlalchemy import exc as sa_exc

from app.core.config import Settings

log = logging.getLogger("app.storage")

DISK_FULL, UNREACHABLE = "disk_full", "storage_unreachable"
_FULL_ERRNOS = {errno.ENOSPC, errno.EDQUOT}
_BROKEN_ERRNOS = {errno.EIO, errno.EROFS}
# Words of a full disk in the databases' own messages: SQLite's SQLITE_FULL ("database or
# disk is full") and PostgreSQL's 53100 ("could not extend file ...: No space left on device").
_FULL_WORDS = ("disk is full", "no space left", "disk full", "could not extend file")
PROBE_BYTES = 64 * 1024  # a probe write: more than a page, so a disk with a few bytes left fails it


# The kinds of exception a storage fault arrives as (what the routes' handler catches).
STORAGE_ERRORS: tuple[type[Exception], ...] = (
    sa_exc.DBAPIError,
    sa_exc.DisconnectionError,
    sa_exc.TimeoutError,
    OSError,
)


def _chain(error: BaseException) -> Iterator[BaseException]:
    seen: set[int] = set()
    current: BaseException | None = error
    while current is not None and id(current) not in seen:
        seen.add(id(current))
        yield current
        current = current.__cause__ or current.__context__


def storage_fault(error: BaseException) -> str | None:
    """`disk_full`, `storage_unreachable`, or None when `error` is not the storage's.

    Only errors of the connection or the disk count: a constraint or a bad value is a
    bug or bad input, and retrying it would never end."""
    for cause in _chain(error):
        if isinstance(cause, OSError) and cause.errno in _FULL_ERRNOS:
            return DISK_FULL
        if isinstance(cause, OSError) and cause.errno in _BROKEN_ERRNOS:
            return UNREACHABLE
        if isinstance(cause, sa_exc.OperationalError | sa_exc.InterfaceError | sa_exc.DisconnectionError):
            said = str(getattr(cause, "orig", cause)).lower()
            return DISK_FULL if any(word in said for word in _FULL_WORDS) else UNREACHABLE
        if isinstance(cause, sa_exc.TimeoutError):  # no connection came from the pool in time
            return UNREACHABLE
    return None


def probe_storage(ping: Callable[[], object], data_dir: Path | None) -> None:
    """Raise what the storage raises: a query, and a real write where files are kept
    (the data dir holds SQLite, the images and previews); a full disk fails the write."""
    ping()
    if data_dir is None:
        return
    probe = data_dir / ".storage-probe"
    try:
        with probe.open("wb") as handle:
            handle.write(b"\0" * PROBE_BYTES)
            handle.flush()
            os.fsync(handle.fileno())
    finally:
        probe.unlink(missing_ok=True)


class StorageWatch:
    """The storage's state, from a probe every `every_s` (more often while it is down)
    and from the faults reported meanwhile (`report`); read from memory."""

    def __init__(self, probe: Callable[[], None], every_s: float = 2.0) -> None:
        self._probe = probe
        self.every_s = every_s
        self._lock = threading.Lock()
        self._healthy = threading.Event()
        self._healthy.set()
        self._wake = threading.Event()
        self._stopping = threading.Event()
        self._thread: threading.Thread | None = None
        self._fault: str | None = None
        self._detail = ""
        self._since = 0.0
        self.outages = 0  # how many times the storage went down since the start
        self.last_recovery_s: float | None = None  # how long the last outage lasted, as seen here

    # -- lifecycle -------------------------------------------------------------------
    def start(self) -> None:
        self._stopping.clear()
        self._thread = threading.Thread(target=self._watch, name="grader-storage-watch", daemon=True)
        self._thread.start()

    def stop(self) -> None:
        self._stopping.set()
        self._wake.set()
        if self._thread is not None:
            self._thread.join(timeout=5)
        self._thread = None

    # -- what is known ---------------------------------------------------------------
    @property
    def ok(self) -> bool:
        return self._healthy.is_set()

    def state(self) -> dict[str, Any]:
        """For /healthz: the fault (None when the storage answers), since when, and why."""
        with self._lock:
            if self._fault is None:
                return {"storage": "ok", "outages": self.outages}
            return {
                "storage": self._fault,
                "storage_down_s": round(time.monotonic() - self._since, 1),
                "storage_error": self._detail,
                "outages": self.outages,
            }

    def report(self, error: BaseException) -> str | None:
        """Tell the watch of an error met elsewhere; its fault (None: not the storage's)."""
        fault = storage_fault(error)
        if fault is not None:
            self._down(fault, error)
        return fault

    def wait_ok(self, stopping: threading.Event, step_s: float = 0.5) -> bool:
        """Block until the storage answers again (True), or `stopping` is set (False)."""
        while not stopping.is_set():
            if self._healthy.wait(step_s):
                return True
        return False

    def check(self) -> None:
        """Probe now, from this thread (the queue backend's monitor calls it)."""
        try:
            self._probe()
        except Exception as error:
            if self.report(error) is None:
                log.exception("the storage probe failed")
            return
        self._up()

    # -- the probe -------------------------------------------------------------------
    def _watch(self) -> None:
        backoff = 0.25
        while not self._stopping.is_set():
            self.check()
            if self.ok:
                backoff = 0.25
                self._wake.wait(self.every_s)
            else:  # down: look again soon, then less often, never rarer than every_s
                self._wake.wait(backoff)
                backoff = min(self.every_s, backoff * 2)
            self._wake.clear()

    def _down(self, fault: str, error: BaseException) -> None:
        with self._lock:
            first = self._fault is None
            if first:
                self._since = time.monotonic()
                self.outages += 1
            self._fault, self._detail = fault, f"{type(error).__name__}: {str(error)[:160]}"
            self._healthy.clear()
        if first:
            log.error("storage fault (%s): %s; grading waits for it", fault, self._detail)
            self._wake.set()  # probe soon, so the recovery is seen soon

    def _up(self) -> None:
        with self._lock:
            if self._fault is None:
                return
            self.last_recovery_s = time.monotonic() - self._since
            self._fault, self._detail = None, ""
            self._healthy.set()
        log.warning("storage answers again after %.1f s; grading resumes", self.last_recovery_s)


class _Pingable(Protocol):
    def ping(self) -> bool: ...


def watch_for(settings: Settings, repository: _Pingable) -> StorageWatch:
    """The watch of this installation's storage: the database, and the data dir where
    the database (SQLite) or the images and previews live there."""
    on_disk = settings.sqlalchemy_url.startswith("sqlite") or not settings.images_in_database
    data_dir = settings.data_dir if on_disk else None
    return StorageWatch(functools.partial(probe_storage, repository.ping, data_dir))
