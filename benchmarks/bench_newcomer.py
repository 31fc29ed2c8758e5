"""Benchmark: how long a newcomer waits while another client's runaway shaders grade.

    python benchmarks/bench_newcomer.py [--rounds 12] [--backends local,queue] [--json out.json]

The promise (issue 11): a newcomer's upload is answered within 4 s while another
client's eight runaway shaders grade.  For each backend this starts the real service
with two grading processes in all (the local pool of 2 on SQLite; or PostgreSQL, Redis
as broker and one `python -m app.worker --concurrency 2`) and the default time limit,
starts one CPU hog per core, then in each round: keeps at least eight runaway shaders
(`tests/grader/corpus/slow_loop.vert`, each outlasting the limit) unfinished from one
address (127.0.0.2), waits until one of them grades, and times a correct shader's
`POST /api/submissions?wait=true` from another address (127.0.0.3), upload to answer;
then pauses 2.3 s.  Prints the median and the maximum.  The queue backend needs the `scale` extra and the
servers on their standard local ports.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import secrets
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from functools import partial
from pathlib import Path
from typing import Any

import httpx
from bench_queue import base_env, bench_database, machine, start, stop, stop_all, wait_for
from benchlib import free_port

ROOT = Path(__file__).resolve().parent.parent
RUNAWAY = (ROOT / "tests" / "grader" / "corpus" / "slow_loop.vert").read_bytes()
CORRECT = (ROOT / "examples" / "ggsample10.vert").read_bytes()
BACKLOG = 8
# Between rounds; not a divisor of the time limit, so the rounds fall at every point of
# a runaway's run, its time-out and its worker's restart included.
PAUSE_S = 2.3


def _spin() -> None:
    while True:
        pass


@contextmanager
def cpu_hogs() -> Iterator[int]:
    hogs = [
        multiprocessing.get_context("fork").Process(target=_spin, daemon=True)
        for _ in range(os.cpu_count() or 1)
    ]
    for hog in hogs:
        hog.start()
    try:
        yield len(hogs)
    finally:
        for hog in hogs:
            hog.kill()
            hog.join(timeout=5)


def web(env: dict[str, str], log: Path) -> tuple[subprocess.Popen[bytes], str]:
    port = free_port()
    command = [sys.executable, "-m", "app", "--port", str(port), "--log-level", "warning"]
    return start(command, env, log), f"http://127.0.0.1:{port}"


@contextmanager
def local_service(folder: Path) -> Iterator[str]:
    env = {**base_env(folder), "GRADER_WORKERS": "2"}
    process, url = web(env, folder / "web.log")
    try:
        wait_for(lambda: httpx.get(f"{url}/healthz", timeout=1).status_code == 200, "the local service")
        yield url
    finally:
        stop(process)


@contextmanager
def queue_service(folder: Path, postgres: str, broker: str) -> Iterator[str]:
    with bench_database(postgres) as database_url:
        yield from _queue_service(folder, database_url, broker)


def _queue_service(folder: Path, database_url: str, broker: str) -> Iterator[str]:
    env = {
        **base_env(folder),
        "DATABASE_URL": database_url,
        "GRADER_BROKER_URL": broker,
        "GRADER_QUEUE_NAME": f"shgrader-bench-{secrets.token_hex(3)}",
    }
    command = [sys.executable, "-m", "app.worker", "--concurrency", "2", "--hostname=newcomer@local"]
    processes = [start(command, env, folder / "worker.log")]
    try:
        process, url = web(env, folder / "web.log")
        processes.append(process)
        wait_for(
            lambda: httpx.get(f"{url}/healthz", timeout=1).json()["workers"]["processes"] == 1,
            "the queue service",
        )
        yield url
    finally:
        stop_all(processes)


def client(url: str, address: str) -> httpx.Client:
    return httpx.Client(base_url=url, transport=httpx.HTTPTransport(local_address=address), timeout=120)


def states(http: httpx.Client, ids: list[str]) -> list[str]:
    return [http.get(f"/api/submissions/{i}").json()["state"] for i in ids]


def any_running(http: httpx.Client, ids: list[str]) -> bool:
    return "running" in states(http, ids)


def rounds(url: str, count: int) -> list[dict[str, Any]]:
    figures: list[dict[str, Any]] = []
    with client(url, "127.0.0.2") as hog, client(url, "127.0.0.3") as newcomer:
        runaways: list[str] = []
        for k in range(count):
            unfinished = [i for i, s in zip(runaways, states(hog, runaways), strict=True) if s != "done"]
            while len(unfinished) < BACKLOG:
                source = RUNAWAY + f"\n// runaway {len(runaways)}\n".encode()
                made = hog.post("/api/submissions", files={"file": ("spin.vert", source)})
                made.raise_for_status()
                runaways.append(made.json()["id"])
                unfinished.append(runaways[-1])
            wait_for(partial(any_running, hog, list(unfinished)), "a runaway to grade")
            source = CORRECT + f"\n// newcomer {k} {secrets.token_hex(4)}\n".encode()
            began = time.perf_counter()
            answer = newcomer.post("/api/submissions?wait=true", files={"file": ("mine.vert", source)})
            seconds = time.perf_counter() - began
            body = answer.json()
            figures.append(
                {
                    "seconds": round(seconds, 3),
                    "status_code": answer.status_code,
                    "passed": body.get("passed"),
                    "runaways_unfinished": sum(s != "done" for s in states(hog, runaways)),
                }
            )
            print(
                f"  round {k}: {seconds:.2f} s, {answer.status_code}, passed={body.get('passed')}", flush=True
            )
            time.sleep(PAUSE_S)
    return figures


def summary(figures: list[dict[str, Any]]) -> dict[str, Any]:
    seconds = [f["seconds"] for f in figures]
    return {
        "median_s": round(statistics.median(seconds), 2),
        "max_s": round(max(seconds), 2),
        "all_passed": all(f["passed"] is True for f in figures),
        "rounds": figures,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=12)
    parser.add_argument("--backends", default="local,queue")
    parser.add_argument("--broker", default="redis://127.0.0.1:6379/0")
    parser.add_argument("--postgres", default="postgresql+psycopg://postgres@127.0.0.1:5432/postgres")
    parser.add_argument("--json", type=Path, default=None, help="also write the figures here")
    args = parser.parse_args()
    results: dict[str, Any] = {"machine": machine()}
    with tempfile.TemporaryDirectory(prefix="bench-newcomer-") as temporary:
        for backend in args.backends.split(","):
            folder = Path(temporary) / backend
            folder.mkdir()
            service = (
                local_service(folder)
                if backend == "local"
                else queue_service(folder, args.postgres, args.broker)
            )
            with service as url, cpu_hogs() as hogs:
                print(f"{backend} ({hogs} CPU hogs):", flush=True)
                results[backend] = summary(rounds(url, args.rounds))
            print(f"{backend}: median {results[backend]['median_s']} s, max {results[backend]['max_s']} s")
    results["machine"]["load_average_after"] = [round(v, 2) for v in os.getloadavg()]
    print(json.dumps({k: v for k, v in results.items() if k == "machine"}))
    if args.json:
        args.json.write_text(json.dumps(results, indent=2) + "\n")


if __name__ == "__main__":
    main()
