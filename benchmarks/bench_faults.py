"""Benchmark: what the service does under storage faults and a killed worker (issue 24).

    python benchmarks/bench_faults.py [--outage 12] [--full 15] [--files 24]
        [--only local-outage,local-disk,queue-outage,worker-kill] [--json out.json]

Against real processes (`python -m app`, `python -m app.worker`), the local servers on
their standard ports (PostgreSQL, Redis):
- local-outage: the local runner on PostgreSQL behind a TCP proxy that, while a batch
  grades, cuts every connection and refuses new ones for `--outage` seconds;
- local-disk: the local runner (SQLite) on a small tmpfs filled for `--full` seconds
  while a batch grades (needs the right to mount: root or CAP_SYS_ADMIN);
- queue-outage: the queue backend (Redis, one worker of two grading processes) through
  the same proxy;
- worker-kill: two queue workers on Redis, one SIGKILLed while it grades a job, with
  the default visibility timeout (tied to GRADER_TIMEOUT_S, 10 s).
Figures: how long /healthz took to say `degraded` and `ok` again, what an upload got
meanwhile, how long after the storage came back the next grade was stored, and whether
every job was graded once and right; for the kill, how long from the kill to the job's
grade stored by the other worker.  The proxy, tmpfs and worker helpers are the tests'
(tests/utils/outage.py, tests/utils/scaled.py).
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import sys
import tempfile
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import httpx

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from benchmarks.benchlib import client  # noqa: E402
from tests.utils.faults import batch_zip, multipart  # noqa: E402
from tests.utils.outage import fill, proxied_database, small_disk  # noqa: E402
from tests.utils.scaled import (  # noqa: E402
    REDIS,
    RUN,
    QueueWorker,
    forget_queue,
    postgres_database,
    queue_name,
    rows,
    service_env,
    stop_all,
)
from tests.utils.web import AUTH, EXAMPLES, LiveServer  # noqa: E402

CORRECT = (EXAMPLES / "ggsample10.vert").read_bytes()


def until(check: Callable[[], Any], timeout: float, every: float = 0.05) -> tuple[Any, float]:
    """(the first truthy value of `check`, seconds it took); SystemExit past `timeout`."""
    started = time.monotonic()
    while time.monotonic() - started < timeout:
        try:
            value = check()
        except (httpx.HTTPError, OSError):
            value = None
        if value:
            return value, time.monotonic() - started
        time.sleep(every)
    raise SystemExit(f"bench_faults: nothing after {timeout:.0f} s ({check})")


def health_is(http: httpx.Client, status: int) -> Callable[[], dict[str, Any] | None]:
    def check() -> dict[str, Any] | None:
        answer = http.get("/healthz", timeout=5)
        return answer.json() if answer.status_code == status else None

    return check


def done_count(http: httpx.Client, batch_id: str) -> int:
    return int(http.get(f"/api/batches/{batch_id}", headers=AUTH).json()["done"])


def upload_status(http: httpx.Client) -> dict[str, Any]:
    body, kind = multipart(CORRECT)
    answer = http.post("/api/submissions", content=body, headers={"Content-Type": kind})
    return {"status": answer.status_code, "retry_after": answer.headers.get("Retry-After")}


def through_fault(
    url: str, count: int, begin: Callable[[], None], end: Callable[[], None], hold_s: float
) -> dict[str, Any]:
    """A batch of `count`; once 2 are graded, `begin` the fault, hold it, `end` it."""
    figures: dict[str, Any] = {"files": count, "fault_s": hold_s}
    with client(base_url=url, timeout=60) as http:
        answer = http.post("/api/batches", files={"archive": ("b.zip", batch_zip(count))}, headers=AUTH)
        answer.raise_for_status()
        batch_id = answer.json()["id"]
        until(lambda: done_count(http, batch_id) >= 2, 300)
        figures["done_before"] = done_count(http, batch_id)
        begin()
        began = time.monotonic()
        health, figures["healthz_degraded_after_s"] = until(health_is(http, 503), 120)
        figures["reasons"] = health["reasons"]
        figures["upload_during"] = upload_status(http)
        time.sleep(max(0.0, hold_s - (time.monotonic() - began)))
        end()
        ended = time.monotonic()
        _, figures["healthz_ok_after_s"] = until(health_is(http, 200), 300)
        stuck = done_count(http, batch_id)
        until(lambda: done_count(http, batch_id) > stuck or stuck == count, 300)
        figures["next_grade_after_s"] = round(time.monotonic() - ended, 2)
        until(lambda: done_count(http, batch_id) == count, 600, every=0.2)
        figures["all_graded_after_s"] = round(time.monotonic() - ended, 2)
        progress = http.get(f"/api/batches/{batch_id}", headers=AUTH).json()
        figures["passed"], figures["not_graded"] = progress["passed"], progress["not_graded"]
        figures["upload_after"] = upload_status(http)
        figures["batch_id"] = batch_id
    return {k: round(v, 2) if isinstance(v, float) else v for k, v in figures.items()}


def attempts(database_url: str, batch_id: str) -> dict[str, int]:
    found = [int(r["attempts"]) for r in rows(database_url, batch_id)]
    return {"max_attempts": max(found), "jobs_claimed_again": sum(a > 1 for a in found)}


def local_outage(folder: Path, args: argparse.Namespace) -> dict[str, Any]:
    with proxied_database("bfault") as (database_url, proxy):
        server = LiveServer(folder / "lo", GRADER_DATABASE_URL=database_url, GRADER_WORKERS="2").start()
        try:
            figures = through_fault(server.url, args.files, proxy.down, proxy.up, args.outage)
        finally:
            server.stop()
        return {**figures, **attempts(database_url, figures["batch_id"])}


def local_disk(folder: Path, args: argparse.Namespace) -> dict[str, Any]:
    disk = folder / "disk"
    with small_disk(disk, size_mb=64):
        server = LiveServer(disk / "data", GRADER_WORKERS="2").start()
        filler: list[Path] = []
        try:
            return through_fault(
                server.url,
                args.files,
                lambda: filler.append(fill(disk)),
                lambda: filler[0].unlink(),
                args.full,
            )
        finally:
            server.stop()


@contextmanager
def queue_service(
    folder: Path, database_url: str, workers: int, concurrency: int, **extra: str
) -> Iterator[tuple[LiveServer, list[QueueWorker]]]:
    queue = queue_name("bfault")
    env = service_env(database_url, REDIS, queue, folder / "web", GRADER_TIMEOUT_S="10", **extra)
    started = [
        QueueWorker(env, folder / f"w{k}.log", concurrency=concurrency, name=f"b{k}-{RUN}@bench").start()
        for k in range(workers)
    ]
    server = LiveServer(folder / "web", **{**env, "GRADER_DATABASE_URL": env["DATABASE_URL"]})
    try:
        for worker in started:
            worker.wait_ready()
        server.start()
        with client(base_url=server.url) as http:
            until(health_is(http, 200), 120)
        yield server, started
    finally:
        server.stop()
        stop_all(started)
        forget_queue(REDIS, queue)


def queue_outage(folder: Path, args: argparse.Namespace) -> dict[str, Any]:
    with (
        proxied_database("bqfault") as (database_url, proxy),
        queue_service(folder, database_url, 1, 2) as (server, _),
    ):
        figures = through_fault(server.url, args.files, proxy.down, proxy.up, args.outage)
        return {**figures, **attempts(database_url, figures["batch_id"])}


def worker_kill(folder: Path, args: argparse.Namespace) -> dict[str, Any]:
    """Kill the worker that grades a job; time until the other stored its grade."""
    visibility_s = args.visibility or 30.0  # the default: 2 x GRADER_TIMEOUT_S + 10
    chosen = {"GRADER_VISIBILITY_TIMEOUT_S": str(args.visibility)} if args.visibility else {}
    with (
        postgres_database("bkill") as database_url,
        queue_service(folder, database_url, 2, 1, **chosen) as (server, workers),
        client(base_url=server.url, timeout=60) as http,
    ):
        answer = http.post("/api/batches", files={"archive": ("b.zip", batch_zip(8, 6000))}, headers=AUTH)
        batch_id = answer.json()["id"]
        victim = workers[0]

        def held() -> list[str]:
            return [
                str(r["id"]) for r in rows(database_url, batch_id)
                if r["state"] == "running" and r["claimed_by"] == victim.name
            ]  # fmt: skip

        def stopped_holding() -> str | None:
            """The victim's job, read again while it is stopped (SIGSTOP), so the kill
            comes before its grade is stored; let go if it stored it meanwhile."""
            if not held():
                return None
            assert victim.process is not None
            victim.process.send_signal(signal.SIGSTOP)
            jobs = held()
            if not jobs:
                victim.process.send_signal(signal.SIGCONT)
            return jobs[0] if jobs else None

        job, _ = until(stopped_holding, 300, every=0.01)
        victim.kill()
        killed = time.monotonic()

        def regraded() -> bool:
            return any(r["id"] == job and r["state"] == "done" for r in rows(database_url, batch_id))

        until(regraded, 600, every=0.1)
        took = time.monotonic() - killed
        final = next(r for r in rows(database_url, batch_id) if r["id"] == job)
        return {
            "grader_timeout_s": 10.0,
            "visibility_timeout_s": visibility_s,
            "kill_to_regraded_s": round(took, 2),
            "regraded_by_other": final["claimed_by"] == workers[1].name,
            "attempts": final["attempts"],
        }


SCENARIOS = {
    "local-outage": local_outage,
    "local-disk": local_disk,
    "queue-outage": queue_outage,
    "worker-kill": worker_kill,
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--outage", type=float, default=12.0, help="seconds the database is away")
    parser.add_argument("--full", type=float, default=15.0, help="seconds the data disk is full")
    parser.add_argument("--files", type=int, default=24)
    parser.add_argument(
        "--visibility", type=float, default=None, help="worker-kill: a visibility timeout to set"
    )
    parser.add_argument("--only", default=",".join(SCENARIOS))
    parser.add_argument("--json", type=Path, default=None)
    args = parser.parse_args()
    figures: dict[str, Any] = {"cpus": os.cpu_count(), "load_average_before": os.getloadavg()}
    with tempfile.TemporaryDirectory(prefix="bench-faults-") as temporary:
        for name in args.only.split(","):
            folder = Path(temporary) / name
            folder.mkdir()
            figures[name] = SCENARIOS[name](folder, args)
            print(name, json.dumps(figures[name]), flush=True)
    figures["load_average_after"] = os.getloadavg()
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2) + "\n")


if __name__ == "__main__":
    main()
