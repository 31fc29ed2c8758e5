"""The queue worker (`python -m app.worker`): Celery tasks that grade in the engine's warm pool.

One process holds one `grader.WorkerPool` of `GRADER_WORKERS` grading processes
(one EGL context each) and runs Celery's `threads` pool with as many threads: each job
still runs in a grading process under the engine's time and memory limits, so a
runaway shader kills only that process, which the engine replaces.  The worker reads
the same settings as the web process (`DATABASE_URL`, `GRADER_BROKER_URL`, the grading
settings); on a machine with a GPU, the engine's EGL context picks it.

Delivery is at least once (late acknowledgement): a message is acknowledged when its
task has returned, after the result is stored; a worker killed before leaves the
message to the broker, which hands it to another worker.  See docs/scale-out.md.
"""

from __future__ import annotations

import argparse
import logging
import os
import socket
import threading
from typing import Any

from celery import Celery, Task
from celery.signals import worker_shutting_down

from app.core.config import Settings, get_settings
from app.grading.queue import GRADE, HEARTBEAT_S, RENDER_IMAGES, RENDER_PREVIEW, make_celery
from app.grading.store import StoredGrading
from app.metrics import serve_worker_metrics
from app.storage.database import init_database
from app.storage.files import make_store
from app.storage.health import storage_fault
from app.storage.repository import Repository
from grader import PoolConfig, WorkerPool

log = logging.getLogger("app.worker")
MAX_FAILURES = 5  # a job that fails this often (not the shader: the service) gets an error report
STORAGE_RETRY_MAX_S = 5.0  # longest pause between tries of a job while the storage is down


class NotGraded(Exception):
    """The engine failed on a job (an internal error, not a grade): Celery retries it."""


class LeaseRenewal:
    """Renews a claimed job's lease every third of it while the job grades.

    A grade may outlast one lease (a runaway shader takes the time limit, then waits
    for its grading process to be replaced, long on a loaded machine), and a lease run
    out means the worker died: another worker would take the job over, and the web
    process would let its client's next job go.  A renewal that fails is logged and
    tried again at the next beat; it never fails the grade."""

    def __init__(self, repository: Repository, submission_id: str, worker: str, lease_s: float) -> None:
        self.repository = repository
        self.submission_id = submission_id
        self.worker = worker
        self.lease_s = lease_s
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._renew, name=f"grader-lease-{submission_id}", daemon=True)

    def __enter__(self) -> LeaseRenewal:
        self._thread.start()
        return self

    def __exit__(self, *_: object) -> None:
        self._stop.set()
        self._thread.join(timeout=10)

    def _renew(self) -> None:
        while not self._stop.wait(self.lease_s / 3):
            try:
                if not self.repository.renew_lease(self.submission_id, self.worker, self.lease_s):
                    return  # stored, given back or taken over: nothing of ours to renew
            except Exception:
                log.exception("could not renew the lease of job %s; trying again", self.submission_id)


class Grading:
    """What a task needs: the stored grading of this process's pool, and the worker's name."""

    def __init__(self, stored: StoredGrading, name: str) -> None:
        self.stored = stored
        self.repository = stored.repository
        self.name = name

    def grade(self, submission_id: str, own: bool = False) -> float:
        """Grade and store one job; 0 when finished (or nothing to do), else seconds to wait.
        `own`: this worker's last claim of it met a storage fault; it takes it again at once."""
        lease_s = self.stored.settings.lease_s
        row, wait = self.repository.claim_leased(submission_id, self.name, lease_s, own)
        if row is None:
            return wait
        with LeaseRenewal(self.repository, submission_id, self.name, lease_s):
            graded = self.stored.grade_stored(row)
        if not graded:
            raise NotGraded(f"the engine failed on {submission_id}; it is retried")
        return 0.0

    def facts(self) -> dict[str, Any]:
        pool = self.stored.pool
        stats = pool.stats()
        return {
            "pid": os.getpid(),
            "gl_renderer": pool.info.get("gl_renderer"),
            "gl_version": pool.info.get("gl_version"),
            "config_key": self.stored.current_key(),
            **{k: int(stats[k]) for k in ("size", "busy", "completed", "restarts")},
        }


def register_tasks(celery: Celery, grading: Grading) -> None:
    """The three tasks, bound to this process's pool."""

    def failed(task: Task[Any, Any], submission_id: str, exc: Exception, failures: int) -> None:
        """`failures` counts the service's own failures on the job: a storage fault is not
        one (the job waits for the storage however long it is down, docs/service.md)."""
        if storage_fault(exc) is not None:
            log.warning("job %s met a storage fault (%s); retried", submission_id, exc)
            pause = min(STORAGE_RETRY_MAX_S, 0.5 * 2 ** min(task.request.retries, 6))
            # Its claim is still ours: taken again at once then, not after the lease.
            raise task.retry(countdown=pause, exc=exc, kwargs={"failures": failures, "own": True})
        log.exception("job %s failed (attempt %d)", submission_id, failures + 1, exc_info=exc)
        if failures + 1 >= MAX_FAILURES:
            try:
                grading.stored.store_failure(submission_id)
                return
            except Exception as again:  # the failure report must be stored: keep the job
                if storage_fault(again) is None:
                    raise
                raise task.retry(
                    countdown=STORAGE_RETRY_MAX_S, exc=again, kwargs={"failures": failures, "own": True}
                ) from again
        try:
            grading.repository.release(submission_id)
        except Exception:
            log.exception("could not give job %s back; its lease will run out", submission_id)
        raise task.retry(countdown=min(30, 2**failures), exc=exc, kwargs={"failures": failures + 1})

    @celery.task(name=GRADE, bind=True, max_retries=None)
    def grade(task: Task[Any, Any], submission_id: str, failures: int = 0, own: bool = False) -> None:
        try:
            wait = grading.grade(submission_id, own)
        except Exception as exc:
            failed(task, submission_id, exc, failures)
            return
        if wait > 0:  # a live worker holds it: look again when its lease runs out
            raise task.retry(countdown=wait, kwargs={"failures": failures})

    @celery.task(name=RENDER_IMAGES, max_retries=0)
    def render_images(submission_id: str, key: str) -> None:
        grading.stored.draw_images(submission_id, key)

    @celery.task(name=RENDER_PREVIEW, max_retries=0)
    def render_preview(submission_id: str, key: str) -> None:
        grading.stored.draw_preview(submission_id, key)


def _heartbeat(grading: Grading, stop: threading.Event) -> None:
    while True:
        try:
            grading.repository.beat(grading.name, grading.facts())
        except Exception:
            log.exception("heartbeat failed")
        if stop.wait(HEARTBEAT_S):
            return


def _arguments(settings: Settings, argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(
        prog="python -m app.worker", description="Grade jobs from the queue (GRADER_BROKER_URL)."
    )
    parser.add_argument(
        "--concurrency",
        type=int,
        default=settings.workers,
        help="grading processes and threads (GRADER_WORKERS)",
    )
    parser.add_argument("--hostname", default=None, help="Celery's node name (default shgrader-PID@HOST)")
    parser.add_argument("--loglevel", default="info")
    parser.add_argument(
        "--metrics-port", type=int, default=None, help="serve this worker's Prometheus metrics on this port"
    )
    parser.add_argument("--metrics-host", default="127.0.0.1", help="address of the metrics port")
    args = parser.parse_args(argv)
    if not settings.broker_url:
        parser.error("GRADER_BROKER_URL is not set: without a queue the web process grades by itself")
    return args


def _consume(celery: Celery, args: argparse.Namespace, name: str, queue_name: str) -> None:
    """Run Celery's worker until it is told to stop (SIGTERM: warm shutdown)."""
    celery.worker_main(
        [
            "worker",
            "--pool=threads",
            f"--concurrency={args.concurrency}",
            f"--hostname={name}",
            f"--queues={queue_name}",
            f"--loglevel={args.loglevel.upper()}",
            "--without-gossip",
            "--without-mingle",
            "--without-heartbeat",
        ]
    )


def main(argv: list[str] | None = None) -> None:
    settings = get_settings()
    args = _arguments(settings, argv)
    logging.basicConfig(level=args.loglevel.upper(), format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    settings = settings.model_copy(update={"workers": args.concurrency})
    name = args.hostname or f"shgrader-{os.getpid()}@{socket.gethostname()}"

    engine, sessions = init_database(settings.sqlalchemy_url)
    repository = Repository(sessions)
    files = make_store(settings.images_in_database, settings.data_dir, sessions)
    pool_config = PoolConfig(
        workers=args.concurrency,
        memory_limit_mb=settings.memory_limit_mb,
        warm_up=settings.grade_config(images=True),
    )
    pool = WorkerPool(pool_config)
    on_graded = None
    if args.metrics_port is not None:
        on_graded = serve_worker_metrics(args.metrics_port, args.metrics_host, pool.stats).observe
    grading = Grading(StoredGrading(settings, pool, repository, files, on_graded=on_graded), name)
    log.info(
        "worker %s: %d grading processes on %s, configuration %s, queue %s on %s",
        name, args.concurrency, pool.info.get("gl_renderer"), grading.stored.current_key(),
        settings.queue_name, Settings.redact(settings.broker_url),
    )  # fmt: skip
    celery = make_celery(settings)
    register_tasks(celery, grading)
    stop = threading.Event()
    beats = threading.Thread(target=_heartbeat, args=(grading, stop), name="grader-heartbeat", daemon=True)
    beats.start()

    def stop_grading(**_: Any) -> None:
        # Warm shutdown (SIGTERM, SIGINT) waits for running tasks: a runaway would keep them,
        # and its grading process, for the whole limit.  Closing the pool ends them by
        # process group now; their jobs, not acknowledged, go back to the broker.
        threading.Thread(target=pool.close, name="grader-pool-close", daemon=True).start()

    worker_shutting_down.connect(stop_grading, weak=False)
    try:
        _consume(celery, args, name, settings.queue_name)
    finally:
        stop.set()
        beats.join(timeout=5)
        try:
            repository.forget_worker(name)
        except Exception:
            log.exception("could not remove this worker's heartbeat")
        pool.close()
        engine.dispose()
