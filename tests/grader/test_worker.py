"""Isolation: a runaway or crashing shader kills only its worker, never the caller."""

from __future__ import annotations

import os
import signal
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from grader.config import GradeConfig
from grader.isolation.pool import PoolConfig, WorkerPool

CORPUS = Path(__file__).parent / "corpus"
CORRECT = (CORPUS / "correct_int_literals.vert").read_bytes()
SLOW = (CORPUS / "slow_loop.vert").read_bytes()
FAST = GradeConfig(images=False, strict_compiler=False)


@pytest.fixture(scope="module")
def pool() -> Iterator[WorkerPool]:
    with WorkerPool(PoolConfig(workers=1, warm_up=None)) as p:
        yield p


def test_pool_reports_its_renderer(pool: WorkerPool) -> None:
    assert pool.info["gl_version"] and pool.info["gl_renderer"]
    assert pool.grade(CORRECT, "a.vert", FAST).report.passed


def test_slow_shader_times_out_and_the_next_job_is_graded(pool: WorkerPool) -> None:
    before = pool.stats()["restarts"]
    limit = 1.5
    started = time.monotonic()
    report = pool.grade(SLOW, "slow.vert", GradeConfig(timeout_s=limit, images=False)).report
    waited = time.monotonic() - started
    assert report.status == "timeout" and not report.passed and report.score == 0
    assert report.codes == ["timeout"] and "1.5" in report.diagnoses[0].message
    assert waited < limit + 5.0  # the caller got its answer; it did not wait for the loop
    assert pool.stats()["restarts"] == before + 1
    assert pool.grade(CORRECT, "next.vert", FAST).report.passed


def test_worker_killed_mid_job_becomes_internal_error(pool: WorkerPool) -> None:
    result: dict[str, object] = {}

    def grade_slow() -> None:
        result["report"] = pool.grade(SLOW, "slow.vert", GradeConfig(timeout_s=30, images=False)).report

    (pid,) = pool.worker_pids()
    thread = threading.Thread(target=grade_slow)
    thread.start()
    time.sleep(1.0)
    os.kill(pid, signal.SIGKILL)  # what a driver crash looks like from outside
    thread.join(timeout=20)
    assert not thread.is_alive()
    report = result["report"]
    assert report.status == "internal_error"  # type: ignore[attr-defined]
    assert "driver" in report.diagnoses[0].message  # type: ignore[attr-defined]
    assert pool.grade(CORRECT, "after.vert", FAST).report.passed
    assert pool.worker_pids() != [pid]


def test_memory_limit_is_applied_to_workers() -> None:
    with WorkerPool(PoolConfig(workers=1, memory_limit_mb=3072, warm_up=None)) as limited:
        limits = (Path("/proc") / str(limited.info["pid"]) / "limits").read_text()
    row = next(line for line in limits.splitlines() if line.startswith("Max address space"))
    assert str(3072 * 1024 * 1024) in row


def test_parallel_callers_all_get_their_own_report() -> None:
    with WorkerPool(PoolConfig(workers=2, warm_up=None)) as two:
        names = [f"s{i}.vert" for i in range(6)]
        reports: dict[str, str] = {}

        def one(name: str) -> None:
            reports[name] = two.grade(CORRECT, name, FAST).report.file

        threads = [threading.Thread(target=one, args=(n,)) for n in names]
        for t in threads:
            t.start()
        for t in threads:
            t.join(timeout=60)
    assert reports == {n: n for n in names}
