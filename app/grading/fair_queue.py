"""Jobs waiting for a grading worker, fair across clients.

One client (an address uploading runaway shaders, or a script) must not starve the
class: at most `max_active` of one client's jobs grade at once, the rest wait in that
client's own line, and the lines are served round-robin, so a newcomer's upload gets
the next free worker.  Students' uploads (priority 0) still go before batch items
(priority 1).  A batch is one client without a cap: an instructor's batch may use every
free worker, but it takes turns with the students' uploads of its priority only.

A standard-library queue cannot do this (a priority queue serves in order of arrival,
whoever sent it), and nothing in the package lists keeps per-key lines with an
active-job cap in memory; it is a condition variable over dictionaries.
"""

from __future__ import annotations

import threading
from collections import OrderedDict, deque
from collections.abc import Callable
from dataclasses import dataclass


@dataclass(frozen=True)
class Job:
    submission_id: str
    priority: int
    client: str


class FairQueue:
    """`put` jobs, `take` the next one a worker may run, `finish` it when graded.

    `admit`, if given, is asked last whether a job may start (a slot shared with other
    processes, app.grading.client_slots); a job it refuses keeps its client's turn, and
    `take` asks again every `admit_poll_s`, since the slot is freed elsewhere."""

    def __init__(
        self,
        max_active: int,
        uncapped_prefix: str = "batch:",
        admit: Callable[[Job], bool] | None = None,
        admit_poll_s: float = 0.1,
    ) -> None:
        self.max_active = max(1, max_active)
        self.uncapped_prefix = uncapped_prefix
        self._admit = admit
        self._admit_poll_s = admit_poll_s
        self._ready = threading.Condition()
        # priority -> client -> its waiting jobs; a client's place in the OrderedDict is
        # its turn (served clients move to the end).
        self._lines: dict[int, OrderedDict[str, deque[Job]]] = {}
        self._active: dict[str, int] = {}
        self._closed = False

    def put(self, job: Job) -> None:
        with self._ready:
            lines = self._lines.setdefault(job.priority, OrderedDict())
            lines.setdefault(job.client, deque()).append(job)
            self._ready.notify()

    def take(self) -> Job | None:
        """The next job a free worker may grade (blocking); None once closed."""
        with self._ready:
            while True:
                if self._closed:
                    return None
                job = self._next()
                if job is not None:
                    self._active[job.client] = self._active.get(job.client, 0) + 1
                    return job
                self._ready.wait(self._admit_poll_s if self._admit is not None and len(self._lines) else None)

    def finish(self, job: Job) -> None:
        with self._ready:
            left = self._active.get(job.client, 1) - 1
            if left > 0:
                self._active[job.client] = left
            else:
                self._active.pop(job.client, None)
            self._ready.notify_all()

    def reopen(self) -> None:
        with self._ready:
            self._closed = False

    def close(self) -> None:
        with self._ready:
            self._closed = True
            self._ready.notify_all()

    def __len__(self) -> int:
        with self._ready:
            return sum(len(line) for lines in self._lines.values() for line in lines.values())

    def active(self, client: str) -> int:
        with self._ready:
            return self._active.get(client, 0)

    def _may_start(self, client: str) -> bool:
        if client.startswith(self.uncapped_prefix):
            return True
        return self._active.get(client, 0) < self.max_active

    def _next(self) -> Job | None:
        for priority in sorted(self._lines):
            lines = self._lines[priority]
            for client in list(lines):
                if not self._may_start(client):
                    continue
                if self._admit is not None and not self._admit(lines[client][0]):
                    continue
                line = lines.pop(client)  # served: its next turn is after everyone else's
                job = line.popleft()
                if line:
                    lines[client] = line
                if not lines:
                    del self._lines[priority]
                return job
        return None
