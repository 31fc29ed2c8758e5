"""Who grades: the `JobRunner` protocol and its local implementation over the engine's pool.

Routes only store a submission and `submit` its id; a runner claims the row, grades,
stores the result and wakes whoever waits.  The other implementation,
`app.grading.queue.CeleryJobRunner`, sends the jobs to Celery workers on other
processes or machines (docs/scale-out.md); routes do not know which one runs.
"""

from __future__ import annotations

import functools
import logging
import threading
from collections.abc import Callable, Sequence
from typing import Any, Protocol

import anyio.to_thread

from app.grading.fair_queue import FairQueue, Job
from app.grading.progress import Progress, batch_key, has_pictures, is_graded
from app.grading.store import StoredGrading
from app.storage.health import StorageWatch, watch_for
from app.storage.models import STATE_DONE

log = logging.getLogger("app.runner")
RETRY_AFTER_S = 1.0  # pause before a job the engine failed on is graded again
# A job the storage failed under goes back to the queue at once (the threads wait for the
# storage before they take it); failing again while the storage seems fine, it waits
# 0.5, 1, 2 ... up to this many seconds: never a hot loop, never given up on.
STORAGE_BACKOFF_MAX_S = 10.0
WORKERS_DOWN = "workers_down"


class JobRunner(Protocol):
    def start(self) -> None:
        """Begin taking jobs; jobs a previous process left pending are queued again."""

    def stop(self) -> None:
        """Stop taking jobs; pending ones stay in the database for the next start."""

    def submit(self, submission_id: str, priority: int, client: str | None = None) -> None:
        """Grade a stored submission (0: a student is waiting; 1: a batch item).  Jobs of one
        `client` (an address; "batch:ID" for a batch) take turns with other clients'."""

    def submit_many(self, submission_ids: Sequence[str], priority: int, client: str | None = None) -> None:
        """`submit` for each, in order (a batch); may block, so routes call it from a thread."""

    progress: Progress  # what requests wait on: stages, graded, pictures (app.grading.progress)

    async def wait(self, submission_id: str, timeout: float) -> bool:
        """True once the submission is graded, False after `timeout` seconds."""

    async def wait_pictures(self, submission_id: str, timeout: float) -> bool:
        """True once the worker that graded a student's upload is done with its pictures
        (stored, or left to be drawn on request), False after `timeout` seconds."""

    async def render_images(self, submission_id: str, config_key: str, timeout: float) -> bool:
        """Draw and store the images of a grade stored without them; True once they are stored."""

    async def render_preview(self, submission_id: str, config_key: str, timeout: float) -> bool:
        """Draw and store the animated preview (or the marker that there is none); True when done."""

    def health(self) -> dict[str, Any]:
        """Cheap facts for /healthz, answered from memory: `status` (`ok`, or `degraded`
        with its `reasons`: storage_unreachable, disk_full, workers_down, broker_unreachable),
        the renderer and the workers' state."""


class LocalJobRunner:
    """Threads that feed the engine's `WorkerPool`, one per worker: students before batch
    items, and round-robin across clients with a cap on each (app.grading.fair_queue)."""

    def __init__(self, grading: StoredGrading) -> None:
        self.grading = grading
        self.pool = grading.pool
        self.repository = grading.repository
        self._queue = FairQueue(grading.settings.max_active_per_client)
        self._threads: list[threading.Thread] = []
        self._stopping = threading.Event()
        self._lock = threading.Lock()
        self.progress = Progress()  # told by the threads the moment they store something
        self._queued: set[str] = set()
        self._running: set[str] = set()
        self._batch_of: dict[str, str] = {}  # running batch items: their batch's key
        self._storage_failures: dict[str, int] = {}  # jobs the storage failed under, in a row
        self.storage: StorageWatch = watch_for(grading.settings, grading.repository)

    # -- lifecycle -------------------------------------------------------------------
    def start(self) -> None:
        self._stopping.clear()
        self._queue.reopen()
        self.storage.start()
        for k in range(self.pool.config.workers):
            thread = threading.Thread(target=self._loop, name=f"grader-job-{k}", daemon=True)
            thread.start()
            self._threads.append(thread)
        for submission_id, priority in self.repository.pending():
            self.submit(submission_id, priority)

    def stop(self) -> None:
        self._stopping.set()
        self._queue.close()
        for thread in self._threads:
            thread.join(timeout=0.5)
        self._threads.clear()
        self.storage.stop()

    # -- jobs ------------------------------------------------------------------------
    def submit(self, submission_id: str, priority: int, client: str | None = None) -> None:
        with self._lock:
            if submission_id in self._queued:
                return  # already waiting for a thread; grading it twice gives the same result anyway
            self._queued.add(submission_id)
            self.progress.restart(submission_id)  # a regrade: its last grade is not this one
        # A job restored at start has no known client: it is its own.
        self._queue.put(Job(submission_id, priority, client or f"job:{submission_id}"))

    def submit_many(self, submission_ids: Sequence[str], priority: int, client: str | None = None) -> None:
        for submission_id in submission_ids:
            self.submit(submission_id, priority, client)

    def queue_length(self) -> int:
        return len(self._queue)

    def _loop(self) -> None:
        """One grading thread, supervised: no exception ends it, only `stop`.  While the
        storage is down it takes no job (claiming one would only fail)."""
        while not self._stopping.is_set():
            try:
                if not self.storage.wait_ok(self._stopping):
                    return
                job = self._queue.take()
                if job is None or self._stopping.is_set():
                    return
                self._take(job)
            except Exception:  # a bug of ours, never the job's end: it was put back by _run
                log.exception("the grading loop met an error; it goes on")
                self._stopping.wait(RETRY_AFTER_S)

    def _take(self, job: Job) -> None:
        slot = _ClientSlot(self._queue, job)
        try:
            self._run(job, slot.give_back)
        finally:
            slot.give_back()

    def _run(self, job: Job, verdict_stored: Callable[[], None]) -> None:
        """Grade a job; whatever happens it ends graded, queued again, or left pending in
        the database for the next start (when stopping)."""
        submission_id = job.submission_id
        with self._lock:
            self._queued.discard(submission_id)
            self._running.add(submission_id)
        then = "notify"
        try:
            then = "notify" if self._grade(submission_id, verdict_stored) else "retry"
        except Exception as error:
            then = self._failed(submission_id, error)
        finally:
            if self._stopping.is_set():
                then = "notify"  # pending in the database: the next start grades it
            if then == "retry":
                self._retry(job)  # whoever waits keeps waiting: it is not graded yet
            elif then == "storage":
                self._after_storage(job)
            else:
                self._notify(submission_id)

    def _failed(self, submission_id: str, error: Exception) -> str:
        """What comes after a job raised: `storage` (the storage's fault: the job waits for
        it, its attempts untouched), `retry` or `notify` (stored as not graded)."""
        if self.storage.report(error) is not None:
            log.warning("grading %s met a storage fault (%s); it waits for the storage", submission_id, error)
            return "storage"
        log.exception("grading %s failed", submission_id, exc_info=error)
        if self._stopping.is_set():
            return "notify"
        try:
            return "retry" if self.grading.store_failure(submission_id, retry=True) else "notify"
        except Exception as again:
            if self.storage.report(again) is None:
                log.exception("storing the failure of %s failed; it is graded again", submission_id)
                return "retry"
            return "storage"

    def _after_storage(self, job: Job) -> None:
        """Back to the queue, at once the first time (the threads wait for the storage
        before taking it), after a growing pause when it fails again and again."""
        with self._lock:
            self._running.discard(job.submission_id)
            failures = self._storage_failures.get(job.submission_id, 0) + 1
            self._storage_failures[job.submission_id] = failures
        if failures == 1:
            self.submit(job.submission_id, job.priority, job.client)
            return
        pause = min(STORAGE_BACKOFF_MAX_S, 0.5 * 2 ** (failures - 2))
        timer = threading.Timer(pause, self.submit, (job.submission_id, job.priority, job.client))
        timer.daemon = True
        timer.start()

    def _grade(self, submission_id: str, verdict_stored: Callable[[], None]) -> bool:
        row = self.repository.claim(submission_id)
        if row is None:
            return True
        if row.batch_id:
            batch = batch_key(row.batch_id)
            with self._lock:
                self._batch_of[submission_id] = batch  # its counts change again when it ends
            self.progress.tick(batch)  # one more running
        else:
            self.progress.stage(submission_id, "compiling")

        def stored() -> None:
            # whoever waits is woken with the report, before the pictures; and the
            # client's next job may grade while this one's pictures are drawn
            self._notify(submission_id)
            verdict_stored()

        def entered(stage: str) -> None:
            self.progress.stage(submission_id, stage)

        def pictures() -> None:
            self.progress.pictures(submission_id)

        return self.grading.grade_stored(row, on_stored=stored, on_stage=entered, on_pictures=pictures)

    def _retry(self, job: Job) -> None:
        """An internal error is not a grade: grade the job again after a pause."""
        with self._lock:
            self._running.discard(job.submission_id)
        timer = threading.Timer(RETRY_AFTER_S, self.submit, (job.submission_id, job.priority, job.client))
        timer.daemon = True
        timer.start()

    # -- waiting ---------------------------------------------------------------------
    def _notify(self, submission_id: str) -> None:
        with self._lock:
            self._running.discard(submission_id)
            self._storage_failures.pop(submission_id, None)
            batch = self._batch_of.pop(submission_id, None)
        self.progress.graded(submission_id)
        if batch is not None:
            self.progress.tick(batch)

    async def wait(self, submission_id: str, timeout: float) -> bool:
        with self._lock:
            ours = submission_id in self._queued or submission_id in self._running
        # Not a job of this process (graded before it started): the database says.
        stored = None if ours else functools.partial(self._done_in_storage, submission_id)
        if await self.progress.until(submission_id, is_graded, timeout, stored):
            return True
        return await self._done_in_storage(submission_id)

    async def _done_in_storage(self, submission_id: str) -> bool:
        row = await anyio.to_thread.run_sync(self.repository.get_submission, submission_id)
        return row is not None and row.state == STATE_DONE

    async def wait_pictures(self, submission_id: str, timeout: float) -> bool:
        return await self.progress.until(submission_id, has_pictures, timeout)

    # -- on demand -------------------------------------------------------------------
    async def render_images(self, submission_id: str, config_key: str, timeout: float) -> bool:
        async def draw() -> bool:
            drawn = await anyio.to_thread.run_sync(self.grading.draw_images, submission_id, config_key)
            if drawn:
                self.progress.pictures(submission_id)
            return drawn

        return await self.progress.once(f"images:{submission_id}", draw)

    async def render_preview(self, submission_id: str, config_key: str, timeout: float) -> bool:
        return await self.progress.once(
            f"preview:{submission_id}",
            functools.partial(anyio.to_thread.run_sync, self.grading.draw_preview, submission_id, config_key),
        )

    def health(self) -> dict[str, Any]:
        info = self.pool.info
        storage = self.storage.state()
        reasons = [] if storage["storage"] == "ok" else [storage["storage"]]
        threads = list(self._threads)
        alive = sum(thread.is_alive() for thread in threads)
        if alive < len(threads) or not threads:
            reasons.append(WORKERS_DOWN)
        return {
            "status": "degraded" if reasons else "ok",
            "reasons": reasons,
            **storage,
            "gl_renderer": info.get("gl_renderer"),
            "gl_version": info.get("gl_version"),
            "workers": {**self.pool.stats(), "queued_jobs": self.queue_length(), "threads_alive": alive},
        }


class _ClientSlot:
    """A job's place under its client's cap (app.grading.fair_queue), given back once:
    when its verdict is stored, or when the job ends without one.  The pictures drawn
    after the verdict do not hold it: a student's next upload waited for the last one's
    pictures before (benchmarks/bench_upload.py, docs/service.md)."""

    def __init__(self, queue: FairQueue, job: Job) -> None:
        self._queue, self._job = queue, job
        self._lock = threading.Lock()
        self._held = True

    def give_back(self) -> None:
        with self._lock:
            held, self._held = self._held, False
        if held:
            self._queue.finish(self._job)
