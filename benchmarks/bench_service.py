"""Benchmark of the web service on this machine.

    python benchmarks/bench_service.py [--runs 30] [--batch 200] [--json out.json]

Starts `python -m app` on a free loopback port with a fresh data dir and measures:
1. a single `?wait=true` submission end to end (p50, p90) against the engine's own
   in-process grading time of the same shader with the same configuration;
2. a batch of N files (a zip of distinct shaders, half correct): submissions per second
   from upload to the last result;
3. `/healthz` latency (p50, p99) while that batch runs, and while a shader runs into
   the time limit.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import statistics
import tempfile
import threading
import time
import zipfile
from pathlib import Path
from typing import Any

import httpx
from benchlib import Service, percentile

ROOT = Path(__file__).resolve().parent.parent
EXAMPLES = ROOT / "examples"
TOKEN = "bench-token-Yt6pW3nQ8zLr2Kx5"
AUTH = {"Authorization": f"Bearer {TOKEN}"}
RUNAWAY = b"""#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
void main(void)
{
  vec3 n = normalize((mg * nv).xyz);
  vec3 e = vec3(0.0);
  for (int i = 0; i < 200000000; ++i) e += sh[i % 9] * 1e-9 * n.x;
  idiff = e;
  gl_Position = mc * pv;
}
"""


class HealthProbe(threading.Thread):
    def __init__(self, url: str, interval: float = 0.02) -> None:
        super().__init__(daemon=True)
        self.url, self.interval = url, interval
        self.latencies: list[float] = []
        self.stopping = threading.Event()

    def run(self) -> None:
        with httpx.Client(timeout=10) as http:
            while not self.stopping.is_set():
                started = time.perf_counter()
                http.get(f"{self.url}/healthz").raise_for_status()
                self.latencies.append((time.perf_counter() - started) * 1000.0)
                time.sleep(self.interval)

    def finish(self) -> dict[str, float]:
        self.stopping.set()
        self.join()
        return {
            "n": len(self.latencies),
            "p50_ms": round(percentile(self.latencies, 50), 2),
            "p99_ms": round(percentile(self.latencies, 99), 2),
            "max_ms": round(max(self.latencies), 2),
        }


def engine_time(source: bytes, runs: int) -> float:
    """The engine's own grading time in this process, same configuration as the service."""
    from app.core.config import Settings
    from grader.engine import Engine

    config = Settings().grade_config(images=True)
    engine = Engine()
    engine.grade(source, "warm", config)
    times = []
    for _ in range(runs):
        started = time.perf_counter()
        engine.grade(source, "ggsample10.vert", config)
        times.append((time.perf_counter() - started) * 1000.0)
    return statistics.median(times)


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--runs", type=int, default=30)
    parser.add_argument("--batch", type=int, default=200)
    parser.add_argument("--timeout", type=float, default=3.0, help="the service's time limit for the runaway")
    parser.add_argument("--json", help="also write the figures here")
    args = parser.parse_args()
    correct = (EXAMPLES / "ggsample10.vert").read_bytes()
    wrong = (EXAMPLES / "wrong-cosine.vert").read_bytes()
    figures: dict[str, Any] = {"machine": {"cpus": os.cpu_count()}}

    figures["engine_in_process_p50_ms"] = round(engine_time(correct, args.runs), 2)
    with tempfile.TemporaryDirectory() as data_dir:
        server = Service(
            ROOT, Path(data_dir), GRADER_INSTRUCTOR_TOKEN=TOKEN, GRADER_TIMEOUT_S=str(args.timeout)
        )
        try:
            figures["machine"].update(httpx.get(f"{server.url}/healthz").json())
            with httpx.Client(base_url=server.url, timeout=60) as http:
                for _ in range(3):  # warm the connection and the workers' caches
                    http.post("/api/submissions?wait=true", files={"file": ("w.vert", correct)})
                times, inside = [], []
                for k in range(args.runs):
                    source = correct + f"\n// run {k}\n".encode()
                    started = time.perf_counter()
                    response = http.post(
                        "/api/submissions?wait=true&fail_on_error=true",
                        files={"file": ("ggsample10.vert", source)},
                    )
                    times.append((time.perf_counter() - started) * 1000.0)
                    response.raise_for_status()
                    inside.append(times[-1] - float(response.json()["timings_ms"]["total"]))
                figures["single_wait_p50_ms"] = round(statistics.median(times), 2)
                figures["single_wait_p90_ms"] = round(percentile(times, 90), 2)
                # the same request's own engine time, measured inside the worker: not disturbed
                # by what else runs on the machine between the two measurements
                figures["single_overhead_vs_own_engine_time_p50_ms"] = round(statistics.median(inside), 2)
                figures["single_overhead_p50_ms"] = round(
                    figures["single_wait_p50_ms"] - figures["engine_in_process_p50_ms"], 2
                )

                out = io.BytesIO()
                with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
                    for k in range(args.batch):
                        z.writestr(
                            f"s{k:03d}.vert", (correct if k % 2 == 0 else wrong) + f"\n// {k}\n".encode()
                        )
                probe = HealthProbe(server.url)
                probe.start()
                started = time.perf_counter()
                batch = http.post("/api/batches", files={"archive": ("b.zip", out.getvalue())}, headers=AUTH)
                batch.raise_for_status()
                batch_id = batch.json()["id"]
                while http.get(f"/api/batches/{batch_id}", headers=AUTH).json()["status"] != "done":
                    time.sleep(0.05)
                elapsed = time.perf_counter() - started
                figures["batch"] = {
                    "files": args.batch,
                    "seconds": round(elapsed, 2),
                    "submissions_per_s": round(args.batch / elapsed, 2),
                }
                figures["healthz_during_batch"] = probe.finish()

                probe = HealthProbe(server.url)
                probe.start()
                started = time.perf_counter()
                runaway = http.post("/api/submissions?wait=true", files={"file": ("loop.vert", RUNAWAY)})
                figures["runaway"] = {
                    "status": runaway.json().get("status"),
                    "seconds": round(time.perf_counter() - started, 2),
                }
                figures["healthz_during_timeout"] = probe.finish()
        finally:
            server.stop()
    print(json.dumps(figures, indent=2))
    if args.json:
        Path(args.json).write_text(json.dumps(figures, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
