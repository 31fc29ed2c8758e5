"""Grade in worker processes, each with its own warm EGL context.

A shader can loop for minutes or crash the driver; neither may take the caller with
it.  Each job runs in a worker process under a wall-clock limit (and a memory limit);
a worker past its limit is killed and replaced, and the caller gets a report with
status `timeout` in words a student understands.  Workers start from a fork server
that has already imported the engine, so a replacement is ready in tens of
milliseconds.

A worker that dies mid-job (a signal, a segfault in the driver, the memory limit) may
have died of something else than the shader: the job is retried once on another
worker.  Only a second death is the shader's doing, graded as a failure with the code
`driver_crash`.

Each worker leads a process group of its own (its glslangValidator children belong to
it) and asks the kernel to kill it when its parent, the fork server, goes: closing the
pool kills every group, busy workers included, and a service killed outright leaves
nothing spinning either: the fork server ends when its parent does (workers give up
their copy of the pipe that tells it so), and the workers die with the fork server.
"""

from __future__ import annotations

import contextlib
import ctypes
import ctypes.util
import multiprocessing
import multiprocessing.connection
import os
import queue
import signal
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from grader.bounded import limit_own_memory
from grader.config import GradeConfig
from grader.errors import WorkerError
from grader.isolation.faults import STAGE_NAMES, STARTED, crash_diagnosis, stage_code, timeout_diagnosis
from grader.isolation.fork_server import ENGINE_MODULES
from grader.report import Diagnosis, GradeOutcome, failure_report

_READY_TIMEOUT_S = 60.0
# How long a worker whose pipe closed is given to end: its exit status is the diagnosis
# (driver_crash), and a process that held a 1 GB address space takes seconds to tear down
# on a busy machine (5 s lost the status at load 15: exit code None).
_DEATH_WAIT_S = 60.0
_STAGE_POLL_S = 0.05  # how often a job's stage is looked at, when someone listens
# Told the name of each stage a job enters: "compiling", "running", "scoring".
StageListener = Callable[[str], None]
_PR_SET_PDEATHSIG = 1  # linux/prctl.h


@dataclass(frozen=True)
class PoolConfig:
    workers: int = 2
    memory_limit_mb: int | None = 4096  # address space per worker; None: no limit
    start_method: str = "forkserver"
    warm_up: GradeConfig | None = field(default_factory=GradeConfig)  # graded once at start


def _die_with_parent() -> None:
    """Linux: SIGKILL this process when its parent (the fork server) exits."""
    name = ctypes.util.find_library("c")
    if name is None:
        return
    with contextlib.suppress(OSError, AttributeError):
        ctypes.CDLL(name, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)


def _let_the_fork_server_go() -> None:
    """Close this worker's copy of the pipe by which the fork server learns that the
    service has gone.  Every forked worker inherits its write end, and the fork server
    waits for EOF on it: a worker holding it keeps the fork server alive after the
    service was killed, and so itself, since it dies with the fork server."""
    from multiprocessing import forkserver

    server = getattr(forkserver, "_forkserver", None)
    fd = getattr(server, "_forkserver_alive_fd", None)
    if isinstance(fd, int):
        with contextlib.suppress(OSError):
            os.close(fd)
        server._forkserver_alive_fd = None  # type: ignore[union-attr]


def _worker_main(conn: multiprocessing.connection.Connection, pool: PoolConfig, stage: Any) -> None:
    """The worker loop: one Engine (one GL context) for every job it is sent."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the parent decides when workers stop
    os.setpgid(0, 0)  # a group of its own: closing the pool kills it with its children
    _die_with_parent()
    if pool.start_method == "forkserver":
        _let_the_fork_server_go()
    limit_own_memory(pool.memory_limit_mb)
    from threadpoolctl import threadpool_limits

    from grader.engine import Engine, template_source

    # One BLAS thread: the pool runs a worker per core, and BLAS's own threads on top of
    # them only contend with the others and with llvmpipe's (the reference's (n, 9) by
    # (9, 3) product on the bunny took 9.5 ms with OpenBLAS's threads against 0.45 ms
    # with one, at load 20 on 2 cores; docs/engine-bench.md).
    threadpool_limits(1)
    try:
        engine = Engine()
        if pool.warm_up is not None:
            engine.grade(template_source(pool.warm_up.scene), "warm-up", pool.warm_up)
    except Exception as exc:
        conn.send(("failed", f"{type(exc).__name__}: {exc}"))
        return

    def tell(ended: str) -> None:
        stage.value = stage_code(ended)

    engine.stage_listener = tell
    try:
        conn.send(("ready", {**engine.info, "pid": os.getpid()}))
        while True:
            job = conn.recv()
            if job is None:
                return
            stage.value = STARTED
            kind, data, filename, config = job
            if kind == "grade":
                conn.send(("done", engine.grade(data, filename, config)))
            elif kind == "grade_staged":  # the report first, then its pictures
                conn.send(("done", engine.grade_staged(data, filename, config)))
                if conn.recv() is None:  # drawn once the caller has the report: see grade_staged
                    return
                conn.send(("images", engine.draw_pending()))
            else:
                conn.send(("done", engine.preview(data, config)))
    except (EOFError, OSError):
        return  # the pool closed or gave up on this worker
    finally:
        engine.close()


# After a job's first answer, while the worker is still held: reads what else it sends
# and says whether the worker may take the next job.
_Then = Callable[[Any, multiprocessing.connection.Connection, GradeConfig], bool]


class _Worker:
    def __init__(self, mp: Any, pool: PoolConfig) -> None:
        self.conn, child = mp.Pipe()
        self.stage = mp.Value("i", STARTED, lock=False)  # grader.isolation.faults' stages
        self.process = mp.Process(target=_worker_main, args=(child, pool, self.stage), daemon=True)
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
        """Kill the worker's process group (it and what it started), then reap it."""
        pid = self.process.pid
        if pid is not None and self.process.is_alive():
            try:
                os.killpg(pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):  # not yet its own group
                self.process.kill()
        self.process.join(timeout=5)
        # close() kills a busy worker while its caller's thread, woken by the closed pipe,
        # kills it again: the second close of the same descriptor raised EBADF over the
        # caller's WorkerError (seen as a flaky test_closing_the_pool_kills_busy_workers...).
        with contextlib.suppress(OSError):
            self.conn.close()


def _answered(worker: _Worker, timeout_s: float, on_stage: StageListener | None) -> bool:
    """Whether the worker answers within `timeout_s`; meanwhile `on_stage` is told each
    stage it enters (a listener's failure never costs the job its grade)."""
    if on_stage is None:
        return worker.conn.poll(timeout_s)
    deadline = time.monotonic() + timeout_s
    told = ""
    while True:
        name = STAGE_NAMES.get(worker.stage.value, "running")
        if name != told:
            told = name
            with contextlib.suppress(Exception):
                on_stage(name)
        left = deadline - time.monotonic()
        if left <= 0:
            return False
        if worker.conn.poll(min(_STAGE_POLL_S, left)):
            return True


@dataclass(frozen=True)
class PreviewOutcome:
    animation: tuple[bytes, str] | None  # (WebP bytes, media type)
    reason: str  # "" | "compile_error" (or link/rejected) | "timeout" | "driver_crash"


class _WorkerDied(Exception):
    """The worker running a job died; `exitcode` is its exit status (negative: signal)."""

    def __init__(self, exitcode: int | None) -> None:
        super().__init__(f"grading worker died (exit code {exitcode})")
        self.exitcode = exitcode


class WorkerPool:
    """A fixed number of warm workers; `grade` is blocking and safe to call from threads."""

    def __init__(self, config: PoolConfig | None = None) -> None:
        self.config = config or PoolConfig()
        self._mp = multiprocessing.get_context(self.config.start_method)
        if self.config.start_method == "forkserver":
            self._mp.set_forkserver_preload(ENGINE_MODULES)
        self._idle: queue.Queue[_Worker | None] = queue.Queue()  # None: closed
        self._lock = threading.Lock()
        self._closed = False
        self.restarts = 0
        self.deaths = 0  # workers that died mid-job (each such job is retried once)
        self.completed = 0
        self.busy = 0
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
            "deaths": self.deaths,
        }

    def _replace(self, worker: _Worker) -> None:
        """Kill a worker and start its replacement; return once the fresh one is idle.

        The caller whose job ended the worker (a time-out, a crash) waits for the
        replacement before its report goes back: until then the pool is one worker
        short, and a caller that went on at once would let its client's next job take
        the other worker, so a newcomer's upload waited for the restart (measured:
        benchmarks/bench_newcomer.py, docs/service.md).  The wait is a fresh worker's
        start, well under a second on an idle machine.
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
                except WorkerError:
                    continue  # wait_ready killed it; the next attempt starts afresh
                with self._lock:
                    self._live.add(fresh)
                self._idle.put(fresh)
                return

        thread = threading.Thread(target=start, name="grader-worker-restart", daemon=True)
        self._starting.append(thread)
        thread.start()
        thread.join(timeout=3 * _READY_TIMEOUT_S + 10)

    def _run(
        self,
        kind: str,
        data: bytes,
        filename: str,
        config: GradeConfig,
        then: _Then | None = None,
        on_stage: StageListener | None = None,
    ) -> tuple[Any, Diagnosis | None, str]:
        """Run a job; a worker death is retried once, and a second is the shader's doing."""
        exitcodes: list[int | None] = []
        while True:
            try:
                return self._run_once(kind, data, filename, config, then, on_stage)
            except _WorkerDied as died:
                exitcodes.append(died.exitcode)
                self.deaths += 1
                if len(exitcodes) >= 2:
                    return None, crash_diagnosis(exitcodes), "driver_crash"

    def _run_once(
        self,
        kind: str,
        data: bytes,
        filename: str,
        config: GradeConfig,
        then: _Then | None = None,
        on_stage: StageListener | None = None,
    ) -> tuple[Any, Diagnosis | None, str]:
        if self._closed:
            raise WorkerError("the worker pool is closed")
        worker = self._idle.get()
        if worker is None:
            self._idle.put(worker)  # wake the next caller waiting too
            raise WorkerError("the worker pool is closed")
        if not worker.process.is_alive():  # died while idle: not this job's doing
            self._replace(worker)
            return self._run_once(kind, data, filename, config, then, on_stage)
        with self._lock:
            self.busy += 1
        healthy = True
        try:
            try:
                worker.stage.value = STARTED  # not the stage the last job ended in
                worker.conn.send((kind, data, filename, config))
                if _answered(worker, config.timeout_s, on_stage):
                    _done, result = worker.conn.recv()
                    worker.jobs += 1
                    if then is not None:  # more answers follow on the same worker
                        healthy = then(result, worker.conn, config)
                    return result, None, ""
                healthy = False
                stage = worker.stage.value
                return (
                    None,
                    timeout_diagnosis(config.timeout_s, stage, data, config.max_source_bytes),
                    "timeout",
                )
            except (EOFError, OSError) as exc:
                healthy = False
                worker.process.join(timeout=_DEATH_WAIT_S)
                if self._closed:
                    raise WorkerError("the worker pool closed during the job") from exc
                raise _WorkerDied(worker.process.exitcode) from exc
        finally:
            with self._lock:
                self.busy -= 1
                self.completed += 1
            if healthy:
                self._idle.put(worker)
            else:
                self._replace(worker)

    def grade(
        self, data: bytes, filename: str, config: GradeConfig, on_stage: StageListener | None = None
    ) -> GradeOutcome:
        """Grade one submission; never raises for anything the shader does.  `on_stage`
        (from this thread) is told each stage the job enters."""
        started = time.perf_counter()
        result, diagnosis, status = self._run("grade", data, filename, config, on_stage=on_stage)
        if diagnosis is None:
            assert isinstance(result, GradeOutcome)
            return result
        if status == "driver_crash":  # the shader's doing: a graded failure, not ours
            report = failure_report(data, filename, config, "graded", diagnosis)
        else:
            report = failure_report(data, filename, config, status, diagnosis)
        report.timings_ms["total"] = (time.perf_counter() - started) * 1000.0
        return GradeOutcome(report)

    def grade_staged(
        self,
        data: bytes,
        filename: str,
        config: GradeConfig,
        on_report: Callable[[GradeOutcome], None],
        on_stage: StageListener | None = None,
    ) -> dict[str, bytes] | None:
        """Grade verdict first: `on_report` gets the report as soon as it is known (from
        this thread), and once it returned the same worker draws the frames' pictures from the values its
        capture kept, and they are returned: PNGs by name, {} when the grade has none,
        None when drawing failed (the report stands; they can be drawn on request).
        Never raises for anything the shader does; an exception of `on_report` is
        raised once the worker is back.  `on_stage` as for `grade`, until the report."""
        started = time.perf_counter()
        drawn: list[dict[str, bytes] | None] = [None]
        errors: list[Exception] = []

        def then(outcome: Any, conn: multiprocessing.connection.Connection, limit: GradeConfig) -> bool:
            try:
                on_report(outcome)
            except Exception as exc:
                errors.append(exc)
            try:  # a death or overrun while drawing is no grade's: the report stands
                # The worker draws once `on_report` is done with the report (stored, its
                # reader woken): drawing (llvmpipe's threads, two PNG threads) takes every
                # core, which storing the report would otherwise share with it.
                conn.send("draw")
                if not conn.poll(limit.timeout_s):
                    return False
                drawn[0] = conn.recv()[1]
                return True
            except (EOFError, OSError):
                return False

        _result, diagnosis, status = self._run("grade_staged", data, filename, config, then, on_stage)
        if errors:
            raise errors[0]
        if diagnosis is not None:  # no report came: the same words as `grade`
            graded = "graded" if status == "driver_crash" else status
            report = failure_report(data, filename, config, graded, diagnosis)
            report.timings_ms["total"] = (time.perf_counter() - started) * 1000.0
            on_report(GradeOutcome(report))
        return drawn[0]

    def preview(self, data: bytes, config: GradeConfig) -> tuple[bytes, str] | None:
        """The animated preview, or None when the shader does not compile or times out."""
        return self.preview_outcome(data, config).animation

    def preview_outcome(self, data: bytes, config: GradeConfig) -> PreviewOutcome:
        """The animated preview, or why there is none: a slow shader is not one that
        does not compile."""
        result, diagnosis, status = self._run("preview", data, "preview", config)
        if diagnosis is not None:
            return PreviewOutcome(None, status)
        return PreviewOutcome(result, "" if result is not None else "compile_error")

    def close(self) -> None:
        """Stop every worker, busy ones included, by process group; callers waiting for a
        worker, or whose job was running, get `WorkerError` (the job was not graded)."""
        self._closed = True
        for thread in self._starting:
            thread.join(timeout=_READY_TIMEOUT_S)
        while True:
            try:
                worker = self._idle.get_nowait()
            except queue.Empty:
                break
            if worker is None:
                continue
            with contextlib.suppress(OSError):
                worker.conn.send(None)
            worker.process.join(timeout=2)
            worker.kill()
        with self._lock:
            busy = list(self._live)
            self._live.clear()
        for worker in busy:
            worker.kill()
        self._idle.put(None)  # wakes a caller waiting for a worker
