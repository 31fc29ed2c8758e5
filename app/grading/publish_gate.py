"""Fairness on the queue backend: a client's jobs wait in the web process until that
client has fewer than `GRADER_MAX_ACTIVE_PER_CLIENT` jobs out for grading.

The broker serves its queue in order (students' priority before batches): once eight
runaway uploads of one address are in it, a newcomer's upload waits behind them.  So a
student's job is published only when its client may start another, taking turns with
other clients (app.grading.fair_queue), and counts as out until the database says it
is done.  With `slots` (app.grading.client_slots, in Redis) the cap holds across every
web process: a job is published only once it holds one of its client's shared slots,
renewed while it grades and given back when it is done.  Batch jobs ("batch:" clients)
and jobs restored at start are published at once, as before.  A job out for longer
than `give_up_after_s` (the sweep's threshold: its message was lost, the sweep publishes
it again) stops counting, so no client waits for ever; a job that merely waits in the
broker or on a slow worker still counts.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Sequence

from app.grading.client_slots import SharedClientSlots
from app.grading.fair_queue import FairQueue, Job

log = logging.getLogger("app.queue")
_POLL_S = 0.2
_RENEW_S = 3.0  # how often the shared slots of jobs out are renewed (their lease: SLOT_LEASE_S)
SLOT_LEASE_S = 15.0


class PublishGate:
    def __init__(
        self,
        max_active: int,
        publish: Callable[[list[str], int], None],
        done_among: Callable[[Sequence[str]], set[str]],
        give_up_after_s: float,
        slots: SharedClientSlots | None = None,
    ) -> None:
        self._slots = slots
        admit = None if slots is None else (lambda job: slots.take(job.client, job.submission_id))
        self._line = FairQueue(max_active, admit=admit)
        self._renewed = time.monotonic()
        self._publish = publish
        self._done_among = done_among
        self._give_up_after_s = give_up_after_s
        self._out: dict[str, tuple[Job, float]] = {}
        self._lock = threading.Lock()
        self._stopping = threading.Event()
        self._threads: list[threading.Thread] = []

    def start(self) -> None:
        self._stopping.clear()
        self._line.reopen()
        for target, name in ((self._dispatch, "grader-gate-publish"), (self._watch, "grader-gate-watch")):
            thread = threading.Thread(target=target, name=name, daemon=True)
            thread.start()
            self._threads.append(thread)

    def stop(self) -> None:
        self._stopping.set()
        self._line.close()
        for thread in self._threads:
            thread.join(timeout=5)
        self._threads.clear()

    def submit(self, submission_ids: Sequence[str], priority: int, client: str) -> None:
        for submission_id in submission_ids:
            self._line.put(Job(submission_id, priority, client))

    def waiting(self) -> int:
        return len(self._line)

    def _dispatch(self) -> None:
        while not self._stopping.is_set():
            job = self._line.take()
            if job is None:
                return
            with self._lock:
                self._out[job.submission_id] = (job, time.monotonic())
            try:
                self._publish([job.submission_id], job.priority)
            except Exception:  # it stays pending in the database; the sweep publishes it
                log.exception("could not publish %s", job.submission_id)
                self._finish([job.submission_id])

    def _watch(self) -> None:
        while not self._stopping.wait(_POLL_S):
            with self._lock:
                out = dict(self._out)
            if not out:
                continue
            try:
                done = self._done_among(list(out))
            except Exception:
                log.exception("could not read which published jobs are done")
                continue
            now = time.monotonic()
            stale = {i for i, (_job, since) in out.items() if now - since > self._give_up_after_s}
            self._finish(sorted(done | stale))
            if self._slots is not None and now - self._renewed > _RENEW_S:
                self._renewed = now
                ended = done | stale
                self._slots.renew((job.client, i) for i, (job, _since) in out.items() if i not in ended)

    def _finish(self, submission_ids: Sequence[str]) -> None:
        for submission_id in submission_ids:
            with self._lock:
                entry = self._out.pop(submission_id, None)
            if entry is not None:
                if self._slots is not None:
                    self._slots.release(entry[0].client, submission_id)
                self._line.finish(entry[0])
