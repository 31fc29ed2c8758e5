"""Fairness on the queue backend: a client's jobs wait in the web process until that
client has fewer than `GRADER_MAX_ACTIVE_PER_CLIENT` jobs out for grading.

The broker serves its queue in order (students' priority before batches): once eight
runaway uploads of one address are in it, a newcomer's upload waits behind them.  So a
student's job is published only when its client may start another, taking turns with
other clients (app.grading.fair_queue), and counts as out until the database says it
is done.  With `slots` (app.grading.client_slots, in Redis) the cap holds across every
web process: a job is published only once it holds one of its client's shared slots,
renewed while it grades and given back when it is done.  Batch jobs ("batch:" clients)
and jobs restored at start are published at once, as before.

A job stops counting only when the database says it ended or vanished, never after a
time since it was published: a runaway shader legitimately takes the time limit, the
restart of its grading process (long on a loaded machine) and its wait in the broker.
Vanished means its row is gone, or running with its lease over for one more lease (its
worker renews the lease while it grades, app.grading.queue_worker, so it died; the
extra lease forgives a worker that a loaded machine stalled), or still unclaimed
`unclaimed_after_s` after it was published (its message was lost; the sweep publishes
it again).  So no client waits for ever, and none gets two jobs graded at once.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Sequence

from app.grading.client_slots import SharedClientSlots
from app.grading.fair_queue import FairQueue, Job
from app.storage.models import STATE_DONE, STATE_QUEUED
from app.storage.repository import LAPSED

log = logging.getLogger("app.queue")
_POLL_S = 0.2
_RENEW_S = 3.0  # how often the shared slots of jobs out are renewed (their lease: SLOT_LEASE_S)
SLOT_LEASE_S = 15.0


class PublishGate:
    def __init__(
        self,
        max_active: int,
        publish: Callable[[list[str], int], None],
        job_states: Callable[[Sequence[str]], dict[str, str]],
        unclaimed_after_s: float,
        slots: SharedClientSlots | None = None,
    ) -> None:
        self._slots = slots
        admit = None if slots is None else (lambda job: slots.take(job.client, job.submission_id))
        self._line = FairQueue(max_active, admit=admit)
        self._renewed = time.monotonic()
        self._publish = publish
        self._job_states = job_states
        self._unclaimed_after_s = unclaimed_after_s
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
                states = self._job_states(list(out))
            except Exception:
                log.exception("could not read the states of the published jobs")
                continue
            now = time.monotonic()
            ended = {i for i, (_job, since) in out.items() if self._ended(i, states.get(i), now - since)}
            self._finish(sorted(ended))
            if self._slots is not None and now - self._renewed > _RENEW_S:
                self._renewed = now
                self._slots.renew((job.client, i) for i, (job, _since) in out.items() if i not in ended)

    def _ended(self, submission_id: str, state: str | None, out_for_s: float) -> bool:
        """Done, or vanished (see the module's docstring): it no longer counts as out."""
        if state == STATE_DONE:
            return True
        vanished = (
            "its row is gone" if state is None
            else "its worker stopped renewing its lease" if state == LAPSED
            else "it was never claimed" if state == STATE_QUEUED and out_for_s > self._unclaimed_after_s
            else None
        )  # fmt: skip
        if vanished is not None:
            log.warning("job %s no longer counts as out for grading: %s", submission_id, vanished)
        return vanished is not None

    def _finish(self, submission_ids: Sequence[str]) -> None:
        for submission_id in submission_ids:
            with self._lock:
                entry = self._out.pop(submission_id, None)
            if entry is not None:
                if self._slots is not None:
                    self._slots.release(entry[0].client, submission_id)
                self._line.finish(entry[0])
