"""Benchmark: a batch through the task queue against the local pool, on this machine.

    python benchmarks/bench_queue.py [--files 500] [--broker redis://127.0.0.1:6379/0]
        [--postgres postgresql+psycopg://postgres@127.0.0.1:5432/postgres] [--json out.json]

Both runs grade the same zip of N distinct shaders (half correct, half wrong) with
two grading processes in all:
- local: `python -m app` with SQLite and its own pool of 2 workers (the default);
- queue: `python -m app` with PostgreSQL and the broker, and two `python -m app.worker
  --concurrency 1` processes (one grading process each).
Figures: submissions per second from the start of the upload to the last result, and
the p50/p95 time from the start of the upload to each submission's stored result (the
row's `updated_at`, written with the result).  Needs the `scale` extra and the servers.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import secrets
import signal
import subprocess
import sys
import tempfile
import time
import zipfile
from collections.abc import Iterator
from contextlib import contextmanager
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import httpx
from benchlib import client, free_port, machine, percentile
from sqlalchemy import create_engine, select, text
from sqlalchemy.engine import make_url

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
TOKEN = "bench-token-Yt6pW3nQ8zLr2Kx5"
AUTH = {"Authorization": f"Bearer {TOKEN}"}
SEED = (1 << 128) + 1_234_567  # a hand-set seed needs 128 bits


def batch_zip(count: int) -> bytes:
    correct = (EXAMPLES / "ggsample10.vert").read_bytes()
    wrong = (EXAMPLES / "wrong-cosine.vert").read_bytes()
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        for k in range(count):
            z.writestr(f"s{k:04d}.vert", (correct if k % 2 == 0 else wrong) + f"\n// {k}\n".encode())
    return out.getvalue()


def start(command: list[str], env: dict[str, str], log: Path) -> subprocess.Popen[bytes]:
    with log.open("ab") as handle:
        return subprocess.Popen(command, cwd=ROOT, env=env, stdout=handle, stderr=subprocess.STDOUT)


def wait_for(check: Any, what: str, timeout: float = 120.0) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            if check():
                return
        except (httpx.HTTPError, OSError):
            pass
        time.sleep(0.1)
    raise SystemExit(f"bench_queue: {what} did not come up within {timeout:.0f} s")


def stop(process: subprocess.Popen[bytes]) -> None:
    if process.poll() is None:
        process.send_signal(signal.SIGTERM)
        try:
            process.wait(timeout=30)
        except subprocess.TimeoutExpired:
            process.kill()


def run_batch(url: str, archive: bytes, database_url: str) -> dict[str, Any]:
    started_wall = datetime.now(UTC)
    with client(base_url=url, headers=AUTH, timeout=120) as http:
        started = time.monotonic()
        response = http.post("/api/batches", files={"archive": ("b.zip", archive)})
        response.raise_for_status()
        batch_id = response.json()["id"]
        accepted = time.monotonic() - started
        while (progress := http.get(f"/api/batches/{batch_id}").json())["status"] != "done":
            time.sleep(0.1)
    from app.storage.models import Submission

    engine = create_engine(database_url)
    with engine.connect() as connection:
        rows = connection.execute(
            select(Submission.updated_at, Submission.attempts).where(Submission.batch_id == batch_id)
        ).all()
    engine.dispose()
    finished = [r[0] if r[0].tzinfo else r[0].replace(tzinfo=UTC) for r in rows]
    attempts = [int(r[1]) for r in rows]
    latencies = [(t - started_wall).total_seconds() for t in finished]
    span = max(latencies)
    return {
        "files": len(finished),
        "passed": progress["passed"],
        "upload_accepted_s": round(accepted, 3),
        "upload_to_last_result_s": round(span, 2),
        "submissions_per_s": round(len(finished) / span, 1),
        "upload_to_result_p50_s": round(percentile(latencies, 50), 2),
        "upload_to_result_p95_s": round(percentile(latencies, 95), 2),
        "max_attempts": max(attempts),
        "total_attempts": sum(attempts),
    }


def base_env(data_dir: Path) -> dict[str, str]:
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
        "GRADER_DATA_DIR": str(data_dir),
        "GRADER_INSTRUCTOR_TOKEN": TOKEN,
        "GRADER_HIDDEN_SEED": str(SEED),
        "GRADER_MAX_ZIP_MEMBERS": "5000",
    }
    for name in ("DATABASE_URL", "GRADER_DATABASE_URL", "GRADER_BROKER_URL", "GRADER_REDIS_URL"):
        env.pop(name, None)
    return env


def local_run(archive: bytes, folder: Path) -> dict[str, Any]:
    data_dir = folder / "local"
    data_dir.mkdir()
    env = {**base_env(data_dir), "GRADER_WORKERS": "2"}
    port = free_port()
    url = f"http://127.0.0.1:{port}"
    web = start(
        [sys.executable, "-m", "app", "--port", str(port), "--log-level", "warning"],
        env,
        folder / "local.log",
    )
    try:
        wait_for(lambda: httpx.get(f"{url}/healthz", timeout=1).status_code == 200, "the local service")
        return run_batch(url, archive, f"sqlite:///{data_dir / 'grader.db'}")
    finally:
        stop(web)


@contextmanager
def bench_database(postgres: str) -> Iterator[str]:
    """A database of its own for one run, dropped afterwards (FORCE: a worker that was
    killed may still hold a connection)."""
    name = f"shgrader_bench_{secrets.token_hex(3)}"
    admin = create_engine(postgres, isolation_level="AUTOCOMMIT")
    with admin.connect() as connection:
        connection.execute(text(f'CREATE DATABASE "{name}"'))
    try:
        yield make_url(postgres).set(database=name).render_as_string(hide_password=False)
    finally:
        with admin.connect() as connection:
            connection.execute(text(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)'))
        admin.dispose()


def stop_all(processes: list[subprocess.Popen[bytes]]) -> None:
    """SIGTERM to every process still running first, so they stop side by side."""
    for process in processes:
        if process.poll() is None:
            process.send_signal(signal.SIGTERM)
    for process in processes:
        stop(process)


def queue_run(archive: bytes, folder: Path, postgres: str, broker: str) -> dict[str, Any]:
    with bench_database(postgres) as database_url:
        return _queue_batch(archive, folder, database_url, broker)


def _queue_batch(archive: bytes, folder: Path, database_url: str, broker: str) -> dict[str, Any]:
    data_dir = folder / "queue"
    data_dir.mkdir()
    env = {
        **base_env(data_dir),
        "DATABASE_URL": database_url,
        "GRADER_BROKER_URL": broker,
        "GRADER_QUEUE_NAME": f"shgrader-bench-{secrets.token_hex(3)}",
    }
    processes: list[subprocess.Popen[bytes]] = []
    try:
        for k in range(2):
            command = [sys.executable, "-m", "app.worker", "--concurrency", "1", f"--hostname=bench{k}@local"]
            processes.append(start(command, env, folder / f"worker-{k}.log"))
        port = free_port()
        url = f"http://127.0.0.1:{port}"
        processes.append(
            start(
                [sys.executable, "-m", "app", "--port", str(port), "--log-level", "warning"],
                env,
                folder / "web.log",
            )
        )
        wait_for(
            lambda: httpx.get(f"{url}/healthz", timeout=1).json()["workers"]["processes"] == 2,
            "the queue service",
        )
        return run_batch(url, archive, database_url)
    finally:
        stop_all(processes)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--files", type=int, default=500)
    parser.add_argument("--broker", default="redis://127.0.0.1:6379/0")
    parser.add_argument("--postgres", default="postgresql+psycopg://postgres@127.0.0.1:5432/postgres")
    parser.add_argument("--json", type=Path, default=None, help="also write the figures here")
    args = parser.parse_args()
    archive = batch_zip(args.files)
    figures: dict[str, Any] = {
        "machine": machine(),
        "files": args.files,
        "broker": args.broker.split("://")[0],
    }
    with tempfile.TemporaryDirectory(prefix="bench-queue-") as temporary:
        folder = Path(temporary)
        figures["local"] = local_run(archive, folder)
        print("local pool (SQLite, 2 grading processes):", json.dumps(figures["local"]), flush=True)
        figures["queue"] = queue_run(archive, folder, args.postgres, args.broker)
        print("queue (PostgreSQL, 2 workers x 1 process):", json.dumps(figures["queue"]), flush=True)
    figures["machine"]["load_average_after"] = [round(v, 2) for v in os.getloadavg()]
    print(f"\n{'':34}{'local pool':>12}{'queue':>12}")
    for key, label in (
        ("submissions_per_s", "submissions per second"),
        ("upload_to_result_p50_s", "upload to result p50 (s)"),
        ("upload_to_result_p95_s", "upload to result p95 (s)"),
        ("upload_to_last_result_s", "upload to last result (s)"),
        ("max_attempts", "most attempts of one job"),
    ):
        print(f"{label:34}{figures['local'][key]:>12}{figures['queue'][key]:>12}")
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2) + "\n")


if __name__ == "__main__":
    main()
