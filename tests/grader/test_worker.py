"""Isolation: a runaway or crashing shader kills only its worker, never the caller."""

from __future__ import annotations

import concurrent.futures
import contextlib
import os
import signal
import threading
import time
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import pytest

from grader.config import GradeConfig
from grader.errors import WorkerError
from grader.isolation.pool import PoolConfig, WorkerPool
from tests.utils.processes import busy_cores, group_members
from tests.utils.waiting import wait_until

CORPUS = Path(__file__).parent / "corpus"
CORRECT = (CORPUS / "correct_int_literals.vert").read_bytes()
SLOW = (CORPUS / "slow_loop.vert").read_bytes()
CORRECT_SLOW = (CORPUS / "correct_slow.vert").read_bytes()  # about a second a grade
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
    # SLOW runs for hours: a report at all means the caller did not wait for the loop (a
    # pool that did would hang here until the suite's per-test timeout), so no clock.
    report = pool.grade(SLOW, "slow.vert", GradeConfig(timeout_s=limit, images=False)).report
    assert report.status == "timeout" and not report.passed and report.score == 0
    assert report.codes == ["timeout"] and "1.5" in report.diagnoses[0].message
    assert pool.stats()["restarts"] == before + 1
    assert pool.grade(CORRECT, "next.vert", FAST).report.passed


def _kill_busy_workers(pool: WorkerPool, times: int, stop: threading.Event) -> list[int]:
    """SIGKILL a worker that is running a job (a driver crash seen from outside), `times`
    times, each time only once every worker is busy, so the kill lands mid-job."""
    killed: list[int] = []
    while len(killed) < times and not stop.is_set():
        if pool.stats()["busy"] < pool.config.workers:
            time.sleep(0.01)
            continue
        pids = [pid for pid in pool.worker_pids() if pid not in killed]
        if not pids:
            time.sleep(0.01)
            continue
        victim = pids[0]
        with contextlib.suppress(ProcessLookupError):
            os.kill(victim, signal.SIGKILL)
            killed.append(victim)
        wait_until(lambda v=victim: v not in pool.worker_pids(), what="the killed worker to be dropped")
    return killed


def test_worker_killed_mid_job_is_retried_and_the_correct_shader_passes(pool: WorkerPool) -> None:
    deaths = pool.stats()["deaths"]
    stop = threading.Event()
    killer = concurrent.futures.ThreadPoolExecutor(1).submit(_kill_busy_workers, pool, 1, stop)
    report = pool.grade(CORRECT_SLOW, "slow-but-right.vert", FAST).report
    stop.set()
    (killed,) = killer.result(timeout=60)
    assert pool.stats()["deaths"] == deaths + 1  # the kill hit the job, which ran again
    assert report.status == "graded" and report.passed and report.score == 100
    assert "internal_error" not in report.codes and "driver_crash" not in report.codes
    assert killed not in pool.worker_pids()


def test_two_deaths_are_the_shaders_doing_a_graded_driver_crash(pool: WorkerPool) -> None:
    stop = threading.Event()
    killer = concurrent.futures.ThreadPoolExecutor(1).submit(_kill_busy_workers, pool, 2, stop)
    report = pool.grade(CORRECT_SLOW, "crashes.vert", FAST).report
    stop.set()
    assert len(killer.result(timeout=60)) == 2
    assert report.status == "graded" and not report.passed and report.score == 0
    assert report.codes == ["driver_crash"]
    crash = report.diagnoses[0]
    assert "recursion" in crash.message and "再帰" in crash.message_ja
    assert crash.detail["exitcodes"] == [-signal.SIGKILL, -signal.SIGKILL]
    assert pool.grade(CORRECT, "after.vert", FAST).report.passed


def nested_macros(levels: int) -> bytes:
    """A shader whose macros each double the nesting of the one before: N13 expands to an
    expression nested 8192 deep, which Mesa's compiler cannot hold in a worker's memory
    (measured: it takes all of a 1, 4 or 8 GB address-space limit and segfaults).  Never
    graded outside a pool with a memory limit: in the caller's process it eats the machine."""
    text = (CORPUS / "correct_int_literals.vert").read_text(encoding="utf-8")
    macros = "#define N1(x) ((x) * 0.5 + 0.25)\n" + "".join(
        f"#define N{k}(x) N{k - 1}(N{k - 1}(x))\n" for k in range(2, levels + 1)
    )
    anchor = "  idiff = kdiff * e;"
    assert anchor in text and "void main(void)" in text
    text = text.replace("void main(void)", f"{macros}void main(void)")
    return text.replace(anchor, f"  e += vec3(N{levels}(n.x)) * 1e-30;\n{anchor}").encode()


def test_a_shader_that_crashes_the_driver_twice_is_a_graded_driver_crash() -> None:
    """A real shader, not a kill from outside: each fresh worker dies compiling it."""
    with WorkerPool(PoolConfig(workers=1, memory_limit_mb=1024, warm_up=None)) as small:
        report = small.grade(nested_macros(13), "nested.vert", replace(FAST, timeout_s=120)).report
        assert report.status == "graded" and not report.passed and report.score == 0
        assert report.codes == ["driver_crash"], report.codes
        exitcodes = report.diagnoses[0].detail["exitcodes"]
        assert exitcodes in ([-signal.SIGSEGV] * 2, [-signal.SIGABRT] * 2), exitcodes  # its own crash
        assert small.stats()["deaths"] == 2
        assert small.grade(CORRECT, "after.vert", FAST).report.passed  # the pool goes on


def test_killed_worker_mid_batch_every_correct_shader_passes() -> None:
    """Issue 11, item 3 as found: a batch graded on two workers, one SIGKILLed mid-job,
    with a busy process on every core."""
    with WorkerPool(PoolConfig(workers=2, warm_up=None)) as two, busy_cores():
        stop = threading.Event()
        killer = concurrent.futures.ThreadPoolExecutor(1).submit(_kill_busy_workers, two, 1, stop)
        with concurrent.futures.ThreadPoolExecutor(2) as batch:
            reports = list(batch.map(lambda k: two.grade(CORRECT_SLOW, f"s{k}.vert", FAST).report, range(6)))
        stop.set()
        assert len(killer.result(timeout=60)) == 1
        assert two.stats()["deaths"] == 1
    assert [r.file for r in reports] == [f"s{k}.vert" for k in range(6)]
    assert all(r.status == "graded" and r.passed and r.score == 100 for r in reports)


def test_closing_the_pool_kills_busy_workers_and_their_process_groups() -> None:
    two = WorkerPool(PoolConfig(workers=1, warm_up=None))
    (pid,) = two.worker_pids()
    assert os.getpgid(pid) == pid  # each worker leads its own group
    errors: list[BaseException] = []

    def grade_slow() -> None:
        try:
            two.grade(SLOW, "slow.vert", GradeConfig(timeout_s=60, images=False))
        except WorkerError as exc:
            errors.append(exc)

    thread = threading.Thread(target=grade_slow)
    thread.start()
    wait_until(lambda: two.stats()["busy"] == 1, what="the slow job to start")
    two.close()
    thread.join(timeout=30)
    assert not thread.is_alive() and len(errors) == 1  # not graded, not a report
    wait_until(lambda: not group_members(pid), what="the worker's group to be gone")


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
