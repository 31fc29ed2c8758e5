"""The queue backend: Celery over Redis or RabbitMQ (`GRADER_BROKER_URL`).

The web process's `CeleryJobRunner` only publishes job ids and reads the database; the
workers (`python -m app.worker`, `app/grading/queue_worker.py`) grade.  A message carries nothing but
a submission id, so it can be delivered twice without harm: the worker claims the row
with a lease (`Repository.claim_leased`), a job already done is skipped, and one held by
a live worker is left to it.  The settings that make a message survive a worker's death
are here, in `make_celery`, for both sides.
"""

from __future__ import annotations

import asyncio
import contextlib
import functools
import logging
import threading
import time
from collections.abc import Sequence
from typing import Any

import anyio.to_thread
from amqp.exceptions import ChannelError
from celery import Celery
from kombu import Exchange, Queue

from app.core.config import Settings
from app.grading.client_slots import SharedClientSlots
from app.grading.progress import Progress, has_pictures, is_batch_key, is_graded, shown_stage
from app.grading.publish_gate import SLOT_LEASE_S, PublishGate
from app.storage.files import NO_PREVIEW, PREVIEW, ImageStore
from app.storage.health import watch_for
from app.storage.models import STATE_DONE
from app.storage.repository import JobProgress, Repository

log = logging.getLogger("app.queue")

GRADE, RENDER_IMAGES, RENDER_PREVIEW = "shgrader.grade", "shgrader.render_images", "shgrader.render_preview"
INTERACTIVE, BATCH = 0, 1  # the runner's priorities: someone is waiting; a batch item
HEARTBEAT_S = 5.0  # workers write a heartbeat this often ...
LIVE_S = 20.0  # ... and count as alive while the last one is at most this old


def is_redis(url: str) -> bool:
    return url.startswith(("redis://", "rediss://", "redis+socket://"))


def message_priority(broker_url: str, priority: int) -> int:
    """Redis's transport pops priority 0 first; RabbitMQ delivers the highest number first."""
    interactive = priority == INTERACTIVE
    if is_redis(broker_url):
        return 0 if interactive else 9
    return 9 if interactive else 0


def make_celery(settings: Settings) -> Celery:
    """The Celery app both sides use: at-least-once delivery, one message per thread."""
    broker = settings.broker_url
    if not broker:
        raise ValueError("the queue backend needs GRADER_BROKER_URL")
    name = settings.queue_name
    redis = is_redis(broker)
    celery = Celery("shgrader", broker=broker, set_as_current=False)
    transport: dict[str, Any] = {}
    arguments: dict[str, Any] | None = None
    if redis:
        visibility_s = settings.redis_visibility_s
        restore_every = max(1.0, min(10.0, visibility_s / 10.0))
        transport = {
            # A message a worker took but did not acknowledge goes back to the queue after
            # this long (a worker killed mid-job): a job's lease and a margin (config.py).
            "visibility_timeout": visibility_s,
            "unacked_restore_interval": restore_every,
            "unacked_restore_throttle": 1,
            # This installation's own bookkeeping keys, so several can share one Redis.
            "unacked_key": f"{name}.unacked",
            "unacked_index_key": f"{name}.unacked_index",
            "unacked_mutex_key": f"{name}.unacked_mutex",
            "socket_timeout": 30.0,
            "socket_connect_timeout": 10.0,
        }
    else:
        arguments = {"x-max-priority": 9}
    celery.conf.update(
        broker_transport_options=transport,
        broker_connection_retry_on_startup=True,
        task_queues=[
            Queue(
                name, Exchange(name, type="direct"), routing_key=name, queue_arguments=arguments, durable=True
            )
        ],
        task_default_queue=name,
        task_default_exchange=name,
        task_default_routing_key=name,
        task_create_missing_queues=False,
        # Acknowledge after the task returned, that is after its result is stored; a
        # worker that dies first leaves the message to be delivered again.
        task_acks_late=True,
        task_reject_on_worker_lost=True,
        worker_prefetch_multiplier=1,
        task_default_delivery_mode="persistent",
        task_ignore_result=True,  # results live in the database, not in Celery
        task_serializer="json",
        accept_content=["json"],
        worker_send_task_events=False,
        task_send_sent_event=False,
        worker_hijack_root_logger=False,
        worker_redirect_stdouts=False,
    )
    return celery


class CeleryJobRunner:
    """The web side of the queue backend: publish ids, wait by reading the database."""

    def __init__(self, settings: Settings, repository: Repository, files: ImageStore) -> None:
        self.settings = settings
        self.repository = repository
        self.files = files
        self.celery = make_celery(settings)
        assert settings.broker_url
        self.broker_url = settings.broker_url
        # Its workers grade elsewhere: what a request waits on is read from the database,
        # one query for all of them every `wait_poll_s` while any waits (`_poll`).
        self.progress = Progress(on_watch=self._start_poll)
        self._poller: asyncio.Task[None] | None = None
        self._stopping = threading.Event()
        self._monitor: threading.Thread | None = None
        self._health: dict[str, Any] = self._no_workers()
        self._last_sweep = time.monotonic()
        self.stale_after_s = max(600.0, 4.0 * settings.redis_visibility_s)
        self.storage = watch_for(settings, repository)  # probed by the monitor, every 2 s
        # Students' jobs wait here until their client may start another (fairness), the
        # cap counted in Redis for all web processes when one is configured.
        redis_url = settings.shared_redis_url
        self._slots = (
            SharedClientSlots(redis_url, settings.queue_name, settings.max_active_per_client, SLOT_LEASE_S)
            if redis_url
            else None
        )
        # A job out stops counting when the database says it is done, or its worker died
        # (its lease lapsed, by one more lease: a worker stalled on a loaded machine
        # renews late), or it was never claimed by the time the sweep would publish it
        # again (its message lost): never after a time since publishing, since on a busy
        # machine a live job waits and grades longer than a lease.
        self._gate = PublishGate(
            settings.max_active_per_client,
            self._publish,
            functools.partial(repository.job_states, grace_s=settings.lease_s),
            self.stale_after_s,
            self._slots,
        )

    # -- lifecycle -------------------------------------------------------------------
    def start(self) -> None:
        """Publish again what is pending (a crash between storing and publishing loses nothing)."""
        self._stopping.clear()
        pending = self.repository.pending()
        for priority in (INTERACTIVE, BATCH):
            ids = [i for i, p in pending if (INTERACTIVE if p == INTERACTIVE else BATCH) == priority]
            with contextlib.suppress(Exception):
                self.submit_many(ids, priority)
        self._refresh()
        self._gate.start()
        self._monitor = threading.Thread(target=self._watch, name="grader-queue-monitor", daemon=True)
        self._monitor.start()

    def stop(self) -> None:
        self._stopping.set()
        self._gate.stop()
        if self._monitor is not None:
            self._monitor.join(timeout=5)
        self._monitor = None
        if self._slots is not None:
            self._slots.close()
        self.celery.close()

    # -- jobs ------------------------------------------------------------------------
    def _send(self, name: str, args: list[Any], priority: int, producer: Any = None) -> None:
        self.celery.send_task(
            name,
            args=args,
            queue=self.settings.queue_name,
            priority=message_priority(self.broker_url, priority),
            producer=producer,
        )

    def submit(self, submission_id: str, priority: int, client: str | None = None) -> None:
        self.submit_many([submission_id], priority, client)

    def submit_many(self, submission_ids: Sequence[str], priority: int, client: str | None = None) -> None:
        """A student's jobs go through the fairness gate (app.grading.publish_gate);
        batches and restored jobs are published at once."""
        for submission_id in submission_ids:
            self.progress.restart(submission_id)  # a regrade: its last grade is not this one
        if client is not None and not client.startswith("batch:"):
            self._gate.submit(submission_ids, priority, client)
            return
        self._publish(list(submission_ids), priority)

    def _publish(self, submission_ids: list[str], priority: int) -> None:
        """One connection for the lot.  If the broker is down the rows stay pending in the
        database and the monitor publishes them again later (`stale_after_s`)."""
        if not submission_ids:
            return
        try:
            with self.celery.producer_or_acquire() as producer:
                for submission_id in submission_ids:
                    self._send(GRADE, [submission_id], priority, producer)
        except Exception:
            log.exception(
                "could not publish %d job(s); they stay pending in the database", len(submission_ids)
            )

    # -- waiting ---------------------------------------------------------------------
    async def wait(self, submission_id: str, timeout: float) -> bool:
        if await self.progress.until(submission_id, is_graded, timeout):
            return True
        row = await anyio.to_thread.run_sync(self.repository.get_submission, submission_id)
        return row is not None and row.state == "done"

    async def wait_pictures(self, submission_id: str, timeout: float) -> bool:
        return await self.progress.until(submission_id, has_pictures, timeout)

    def _start_poll(self) -> None:
        if self._poller is None or self._poller.done():
            self._poller = asyncio.get_running_loop().create_task(self._poll())

    async def _poll(self) -> None:
        """One query every `wait_poll_s` for all the keys requests wait on, while any
        does; what it finds is told to `progress`, as the local runner's threads tell it.
        A batch's counts are counted by its reader: its key is only told to look again."""
        while keys := self.progress.watched():
            ids = [key for key in keys if not is_batch_key(key)]
            try:
                for k in range(0, len(ids), 500):
                    found = await anyio.to_thread.run_sync(self.repository.progress_among, ids[k : k + 500])
                    for submission_id, job in found.items():
                        self._tell(submission_id, job)
            except Exception:
                log.exception("polling for the progress of submissions failed")
            for key in filter(is_batch_key, keys):
                self.progress.tick(key)
            await asyncio.sleep(self.settings.wait_poll_s)

    def _tell(self, submission_id: str, job: JobProgress) -> None:
        now = self.progress.snapshot(submission_id)
        if job.state != STATE_DONE and now.graded:  # queued again since (a regrade, elsewhere too)
            self.progress.restart(submission_id)
            now = self.progress.snapshot(submission_id)
        stage = shown_stage(job.state, job.stage)
        if stage != now.stage and not now.graded:
            self.progress.stage(submission_id, stage)
        if job.state == STATE_DONE and not now.graded:
            self.progress.graded(submission_id)
        if job.images_ready and not now.pictures:
            self.progress.pictures(submission_id)

    async def _until(self, check: Any, timeout: float) -> bool:
        deadline = time.monotonic() + timeout
        delay = 0.02
        while time.monotonic() < deadline:
            if await anyio.to_thread.run_sync(check):
                return True
            await asyncio.sleep(delay)
            delay = min(0.25, delay * 1.5)
        return bool(await anyio.to_thread.run_sync(check))

    # -- on demand -------------------------------------------------------------------
    async def render_images(self, submission_id: str, config_key: str, timeout: float) -> bool:
        def ready() -> bool:
            row = self.repository.get_submission(submission_id)
            return row is not None and row.images_ready and row.config_key == config_key

        async def draw() -> bool:
            if await anyio.to_thread.run_sync(ready):
                return True
            args = [submission_id, config_key]
            await anyio.to_thread.run_sync(self._send, RENDER_IMAGES, args, INTERACTIVE)
            return await self._until(ready, timeout)

        return await self.progress.once(f"images:{submission_id}", draw)

    async def render_preview(self, submission_id: str, config_key: str, timeout: float) -> bool:
        def ready() -> bool:
            return any(
                self.files.read(submission_id, config_key, n) is not None for n in (PREVIEW, NO_PREVIEW)
            )

        async def draw() -> bool:
            args = [submission_id, config_key]
            await anyio.to_thread.run_sync(self._send, RENDER_PREVIEW, args, INTERACTIVE)
            return await self._until(ready, timeout)

        return await self.progress.once(f"preview:{submission_id}", draw)

    # -- health ----------------------------------------------------------------------
    def health(self) -> dict[str, Any]:
        return self._health

    def _no_workers(self) -> dict[str, Any]:
        return {
            "status": "degraded",
            "reasons": ["workers_down"],
            "backend": "celery",
            "broker": Settings.redact(self.broker_url),
            "queue": self.settings.queue_name,
            "gl_renderer": None,
            "gl_version": None,
            "workers": {"size": 0, "idle": 0, "busy": 0, "completed": 0, "restarts": 0, "processes": 0,
                        "queued_jobs": None},
        }  # fmt: skip

    def queue_length(self) -> int | None:
        """Messages waiting in the broker (not those a worker holds), or None if unreachable."""
        try:
            with self.celery.connection_for_read() as connection:
                channel: Any = connection.default_channel
                try:
                    declared = channel.queue_declare(self.settings.queue_name, passive=True)
                except ChannelError:  # not declared yet, or (Redis) an empty list, which does not exist
                    return 0
                return int(declared.message_count)
        except Exception as exc:
            log.debug("queue length unavailable: %s", exc)
            return None

    def _refresh(self) -> None:
        health = self._no_workers()
        self.storage.check()
        try:
            beats = self.repository.workers_seen(LIVE_S)
        except Exception as error:
            if self.storage.report(error) is None:
                log.exception("reading the workers' heartbeats failed")
            beats = []
        workers = health["workers"]
        for beat in sorted(beats, key=lambda b: b.id):
            health["gl_renderer"] = health["gl_renderer"] or beat.gl_renderer
            health["gl_version"] = health["gl_version"] or beat.gl_version
            workers["size"] += beat.size
            workers["busy"] += beat.busy
            workers["completed"] += beat.completed
            workers["restarts"] += beat.restarts
            workers["processes"] += 1
        workers["idle"] = max(0, workers["size"] - workers["busy"])
        workers["hosts"] = [
            {"id": b.id, "size": b.size, "busy": b.busy, "restarts": b.restarts,
             "gl_renderer": b.gl_renderer, "seen_at": b.seen_at.isoformat()}
            for b in beats
        ]  # fmt: skip
        workers["queued_jobs"] = self.queue_length()
        health.update(self._verdict(bool(beats), workers["queued_jobs"] is not None))
        self._health = health

    def _verdict(self, workers_seen: bool, broker_answers: bool) -> dict[str, Any]:
        """`ok`, or `degraded` and why.  Heartbeats live in the database: with the storage
        down, not seeing them says nothing of the workers."""
        storage = self.storage.state()
        reasons = [] if storage["storage"] == "ok" else [storage["storage"]]
        if not workers_seen and not reasons:
            reasons.append("workers_down")
        if not broker_answers:
            reasons.append("broker_unreachable")
        return {"status": "degraded" if reasons else "ok", "reasons": reasons, **storage}

    def _watch(self) -> None:
        """Supervised: an error of one round is logged, never the monitor's end (/healthz
        would keep its last word for good)."""
        while not self._stopping.wait(2.0):
            try:
                self._refresh()
                if time.monotonic() - self._last_sweep > min(60.0, self.stale_after_s):
                    self._last_sweep = time.monotonic()
                    self._sweep()
            except Exception:
                log.exception("the queue monitor met an error; it goes on")

    def _sweep(self) -> None:
        """Publish again jobs pending for long (a broker that lost its messages, a failed publish)."""
        try:
            stale = self.repository.stale_pending(self.stale_after_s)
        except Exception:
            log.exception("looking for stale jobs failed")
            return
        if stale:
            log.warning(
                "publishing %d job(s) again that were pending for over %.0f s", len(stale), self.stale_after_s
            )
            self.submit_many(stale, BATCH)
