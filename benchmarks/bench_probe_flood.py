"""A student's upload while instructors flood POST /api/sets with light probes (issue 24).

    PYTHONPATH=. python benchmarks/bench_probe_flood.py [--probes 42] [--height 1024] [--caps 64 1]
                                           [--rounds 3] [--json OUT]

For each cap (GRADER_MAP_PROJECTIONS; 64 stands for "uncapped", the old behaviour) a
fresh `python -m app` is started, a student's `?wait=true` upload is timed alone, then
`--probes` instructors post a 2H × H lat-long probe at once while the student uploads
`--rounds` times in a row; printed: the student's times (alone, and under the flood),
and how many projections were answered 201 and 429.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

import httpx
import numpy as np
from benchlib import Service, client

from grader.probes.mapfiles import write_envmap
from grader.sh.envmap import EnvMap

ROOT = Path(__file__).resolve().parents[1]
TOKEN = "bench-token-Yt6pW3nQ8zLr2Kx5"  # 128 bits at least, or the service refuses to start
AUTH = {"Authorization": f"Bearer {TOKEN}"}


def probe_bytes(height: int) -> bytes:
    rng = np.random.default_rng(1)
    pixels = (0.5 + rng.random((height, 2 * height, 3))).astype(np.float32)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "flood.hdr"
        write_envmap(path, EnvMap(pixels))
        return path.read_bytes()


def student_upload(http: httpx.Client, k: int) -> float:
    source = (ROOT / "examples" / "ggsample10.vert").read_text() + f"\n// round {k}\n"
    start = time.perf_counter()
    answer = http.post("/api/submissions?wait=true", files={"file": ("s.vert", source.encode())}, timeout=600)
    answer.raise_for_status()
    return time.perf_counter() - start


def run_cap(cap: int, probe: bytes, probes: int, rounds: int) -> dict[str, Any]:
    with tempfile.TemporaryDirectory() as data:
        service = Service(
            ROOT,
            Path(data),
            GRADER_INSTRUCTOR_TOKEN=TOKEN,
            GRADER_MAP_PROJECTIONS=str(min(cap, 8)),
            GRADER_MAP_PROJECTIONS_WAITING=str(64 if cap > 8 else 4),
        )
        http = client(base_url=service.url)  # one for the student and the instructors (thread-safe)
        try:
            student_upload(http, -1)  # warm
            alone = [student_upload(http, k) for k in range(rounds)]
            statuses: list[int] = []

            def instructor(i: int) -> None:
                try:
                    answer = http.post(
                        "/api/sets",
                        files={"file": (f"p{i}.hdr", probe)},
                        headers=AUTH,
                        timeout=900,
                    )
                except httpx.HTTPError:  # e.g. the connection closed mid-upload: counted as 0
                    statuses.append(0)
                    return
                statuses.append(answer.status_code)

            threads = [threading.Thread(target=instructor, args=(i,)) for i in range(probes)]
            for thread in threads:
                thread.start()
            time.sleep(1.0)  # let the flood arrive before the student uploads
            flooded = [student_upload(http, 100 + k) for k in range(rounds)]
            for thread in threads:
                thread.join()
        finally:
            http.close()
            service.stop()
    return {
        "cap": cap if cap <= 8 else "uncapped (8 at once, 64 waiting)",
        "student_alone_s": [round(t, 2) for t in alone],
        "student_under_flood_s": [round(t, 2) for t in flooded],
        "median_alone_s": round(statistics.median(alone), 2),
        "median_under_flood_s": round(statistics.median(flooded), 2),
        "projections_201": statuses.count(201),
        "projections_429": statuses.count(429),
        "other": sorted({s for s in statuses if s not in (201, 429)}),
    }


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--probes", type=int, default=42)
    parser.add_argument("--height", type=int, default=1024)
    parser.add_argument("--caps", type=int, nargs="+", default=[64, 1])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    probe = probe_bytes(args.height)
    results = [run_cap(cap, probe, args.probes, args.rounds) for cap in args.caps]
    out = {
        "command": "python benchmarks/bench_probe_flood.py " + " ".join(sys.argv[1:]),
        "probe": f"{2 * args.height}x{args.height} lat-long .hdr, {len(probe)} bytes",
        "cores": len(os.sched_getaffinity(0)),
        "load_average_after": os.getloadavg(),
        "results": results,
    }
    text = json.dumps(out, indent=1)
    print(text)
    if args.json:
        Path(args.json).write_text(text + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
