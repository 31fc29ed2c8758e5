"""Grade in worker processes, each with its own warm EGL context.

A shader can loop for minutes or crash the driver; neither may take the caller with
it.  Each job runs in a worker process under a wall-clock limit (and a memory limit);
a worker past its limit is killed and replaced, and the caller gets a report with
status `timeout` or `internal_error` in words a student understands.  Workers start
from a fork server that has already imported the engine, so a replacement is ready
in tens of milliseconds.
"""

from __future__ import annotations

import contextlib
import hashlib
import multiprocessing
import multiprocessing.connection
import os
import queue
import resource
import signal
import threading
import time
from dataclasses import dataclass, field
from typing import Any

from grader.config import GradeConfig
from grader.errors import WorkerError
from grader.report import Diagnosis, GradeOutcome, GradeReport

_READY_TIMEOUT_S = 60.0


@dataclass(frozen=True)
class PoolConfig:
    workers: int = 2
    memory_limit_mb: int | None = 4096  # address space per worker; None: no limit
    start_method: str = "forkserver"
    warm_up: GradeConfig | None = field(default_factory=GradeConfig)  # graded once at start


def _worker_main(conn: multiprocessing.connection.Connection, pool: PoolConfig) -> None:
    """The worker loop: one Engine (one GL context) for every job it is sent."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent decides when workers stop
    if pool.memory_limit_mb:
        limit = pool.memory_limit_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    from grader.engine import Engine, template_source

    try:
        engine = Engine()
        if pool.warm_up is not None:
            engine.grade(template_source(pool.warm_up.scene), "warm-up", pool.warm_up)
    except Exception as exc:
        conn.send(("failed", f"{type(exc).__name__}: {exc}"))
        return
    try:
        conn.send(("ready", {**engine.info, "pid": os.getpid()}))
        while True:
            job = conn.recv()
            if job is None:
                return
            kind, data, filename, config = job
            if kind == "grade":
                conn.send(("done", engine.grade(data, filename, config)))
            else:
                conn.send(("done", engine.preview(data, config)))
    except (EOFError, OSError):
        return  # the pool closed or gave up on this worker


class _Worker:
    def __init__(self, mp: Any, pool: PoolConfig) -> None:
        self.conn, child = mp.Pipe()
        self.process = mp.Process(target=_worker_main, args=(child, pool), daemon=True)
        self.process.start()
        child.close()
        self.info: dict[str, Any] = {}
        self.jobs = 0

    def wait_ready(self) -> None:
        if not self.conn.poll(_READY_TIMEOUT_S):
            self.kill()
            raise WorkerError("a grading worker did not start within a minute")
        try:
            kind, payload = self.conn.recv()
        except (EOFError, OSError) as exc:
            self.kill()
            raise WorkerError("a grading worker died while starting") from exc
        if kind != "ready":
            self.kill()
            raise WorkerError(f"a grading worker could not create its GL context: {payload}")
        self.info = payload

    def kill(self) -> None:
        if self.process.is_alive():
            self.process.kill()
        self.process.join(timeout=5)
        self.conn.close()


def failure_report(
    data: bytes, filename: str, config: GradeConfig, status: str, diagnosis: Diagnosis
) -> GradeReport:
    report = GradeReport(file=filename, status=status, scene=config.scene)  # type: ignore[arg-type]
    report.source_sha256 = hashlib.sha256(data).hexdigest()
    report.diagnoses.append(diagnosis)
    return report


def _timeout_diagnosis(limit: float) -> Diagnosis:
    return Diagnosis(
        "timeout", "error",
        f"Grading stopped after {limit:g} seconds: the shader runs too long. Look for a loop "
        "that never ends or runs far more often than needed; the expected shader needs no loop.",
        f"{limit:g} 秒で採点を打ち切りました。シェーダの実行に時間がかかりすぎます。"
        "終わらないループや必要以上に回るループがないか確認してください。"
        "正解のシェーダにループは要りません。",
        detail={"limit_s": limit},
    )  # fmt: skip


def _crash_diagnosis(exitcode: int | None) -> Diagnosis:
    return Diagnosis(
        "internal_error", "error",
        "The graphics driver stopped while running this shader (it crashed or ran out of "
        "memory). Simplify the shader; if it is the expected formula, tell your instructor.",
        "このシェーダの実行中にグラフィックスドライバが停止しました（クラッシュまたは"
        "メモリ不足）。シェーダを簡単にしてください。式が正しいのに起きる場合は教員に"
        "知らせてください。",
        detail={"exitcode": exitcode},
    )  # fmt: skip


class WorkerPool:
    """A fixed number of warm workers; `grade` is blocking and safe to call from threads."""

    def __init__(self, config: PoolConfig | None = None) -> None:
        self.config = config or PoolConfig()
        self._mp = multiprocessing.get_context(self.config.start_method)
        if self.config.start_method == "forkserver":
            self._mp.set_forkserver_preload(["grader.engine"])
        self._idle: queue.Queue[_Worker] = queue.Queue()
        self._lock = threading.Lock()
        self._closed = False
        self.restarts = 0
        self.completed = 0
        self.busy = 0
        self.replacement_errors: list[str] = []
        self._starting: list[threading.Thread] = []
        self._live: set[_Worker] = set()
        workers = [_Worker(self._mp, self.config) for _ in range(self.config.workers)]
        for worker in workers:
            worker.wait_ready()
            self._live.add(worker)
            self._idle.put(worker)
        self.info: dict[str, Any] = dict(workers[0].info) if workers else {}

    def __enter__(self) -> WorkerPool:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def worker_pids(self) -> list[int]:
        """The process ids of the live workers, idle or busy."""
        with self._lock:
            return sorted(w.process.pid for w in self._live if w.process.pid is not None)

    def stats(self) -> dict[str, Any]:
        return {
            "size": self.config.workers,
            "idle": self._idle.qsize(),
            "busy": self.busy,
            "completed": self.completed,
            "restarts": self.restarts,
        }

    def _replace(self, worker: _Worker) -> None:
        """Kill a worker and start its replacement in the background.

        The caller whose job timed out gets its report at once; the fresh worker joins
        the idle queue when its context is ready.
        """
        worker.kill()
        with self._lock:
            self.restarts += 1
            self._live.discard(worker)

        def start() -> None:
            for _attempt in range(3):
                if self._closed:
                    return
                fresh = _Worker(self._mp, self.config)
                try:
                    fresh.wait_ready()
                except WorkerError as exc:
                    self.replacement_errors.append(str(exc))
                    continue
                with self._lock:
                    self._live.add(fresh)
                self._idle.put(fresh)
                return

        thread = threading.Thread(target=start, name="grader-worker-restart", daemon=True)
        self._starting.append(thread)
        thread.start()

    def _run(
        self, kind: str, data: bytes, filename: str, config: GradeConfig
    ) -> tuple[Any, Diagnosis | None, str]:
        if self._closed:
            raise WorkerError("the worker pool is closed")
        worker = self._idle.get()
        with self._lock:
            self.busy += 1
        healthy = True
        try:
            try:
                worker.conn.send((kind, data, filename, config))
                if worker.conn.poll(config.timeout_s):
                    _done, result = worker.conn.recv()
                    worker.jobs += 1
                    return result, None, ""
                healthy = False
                return None, _timeout_diagnosis(config.timeout_s), "timeout"
            except (EOFError, OSError):
                healthy = False
                worker.process.join(timeout=5)
                return None, _crash_diagnosis(worker.process.exitcode), "internal_error"
        finally:
            with self._lock:
                self.busy -= 1
                self.completed += 1
            if healthy:
                self._idle.put(worker)
            else:
                self._replace(worker)

    def grade(self, data: bytes, filename: str, config: GradeConfig) -> GradeOutcome:
        """Grade one submission; never raises for anything the shader does."""
        started = time.perf_counter()
        result, diagnosis, status = self._run("grade", data, filename, config)
        if diagnosis is None:
            assert isinstance(result, GradeOutcome)
            return result
        report = failure_report(data, filename, config, status, diagnosis)
        report.timings_ms["total"] = (time.perf_counter() - started) * 1000.0
        return GradeOutcome(report)

    def preview(self, data: bytes, config: GradeConfig) -> tuple[bytes, str] | None:
        """The animated preview, or None when the shader does not compile or times out."""
        result, diagnosis, _status = self._run("preview", data, "preview", config)
        return result if diagnosis is None else None

    def close(self) -> None:
        self._closed = True
        for thread in self._starting:
            thread.join(timeout=_READY_TIMEOUT_S)
        while True:
            try:
                worker = self._idle.get_nowait()
            except queue.Empty:
                break
            with contextlib.suppress(OSError):
                worker.conn.send(None)
            worker.process.join(timeout=2)
            worker.kill()
