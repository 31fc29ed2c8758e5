"""Throughput of the engine's worker pool alone, without the web service: the ceiling a
batch can reach on this machine.

    python benchmarks/bench_pool.py [--files 200] [--workers 2]
"""

from __future__ import annotations

import argparse
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from grader import (
    GradeConfig,
    PoolConfig,
    WorkerPool,
)

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--files", type=int, default=200)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    correct = (ROOT / "examples" / "ggsample10.vert").read_bytes()
    wrong = (ROOT / "examples" / "wrong-cosine.vert").read_bytes()
    # distinct files, half wrong, graded as batch items are: no images
    items = [(correct if k % 2 == 0 else wrong) + f"\n// {k}\n".encode() for k in range(args.files)]
    config = GradeConfig(images=False)
    with WorkerPool(PoolConfig(workers=args.workers)) as pool:
        started = time.perf_counter()
        with ThreadPoolExecutor(args.workers) as threads:
            reports = list(threads.map(lambda data: pool.grade(data, "batch.vert", config).report, items))
        elapsed = time.perf_counter() - started
    assert sum(r.passed for r in reports) == (args.files + 1) // 2
    rate = args.files / elapsed
    print(f"{args.files} files, {args.workers} workers: {elapsed:.1f} s, {rate:.1f} submissions/s")


if __name__ == "__main__":
    main()
