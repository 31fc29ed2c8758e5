"""What locating by values (grader.values) adds to a failing grade.

    MESA_SHADER_CACHE_DISABLE=true python benchmarks/bench_trace.py [--dir benchmarks/heldout6] [--rounds 3]

Grades every failing shader of the set twice a round on one warm engine, with
`GradeConfig.values` off and on in alternating order, and prints the medians of the
process CPU time (every thread of the process: llvmpipe's compile and draw threads too)
and of the wall time, per shader and over all, and the statements each program had traced.  With
Mesa's shader cache on, an instrumented program compiled before comes from the disk cache: disable it
to measure the compile a new submission pays.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from grader import GradeConfig  # noqa: E402
from grader.engine import Engine  # noqa: E402
from grader.values.probes import probe  # noqa: E402


def _timed(engine: Engine, data: bytes, name: str, values: bool) -> tuple[float, float, bool]:
    config = GradeConfig(images=False, strict_compiler=False, values=values)
    cpu, wall = time.process_time(), time.perf_counter()
    report = engine.grade(data, name, config).report
    return time.process_time() - cpu, time.perf_counter() - wall, report.passed


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--dir", type=Path, default=ROOT / "benchmarks" / "heldout6")
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    engine = Engine()
    added_cpu: list[float] = []
    added_wall: list[float] = []
    for path in sorted(args.dir.glob("*.vert")):
        data = path.read_bytes()
        if _timed(engine, data, path.name, False)[2]:
            continue  # passing grades never trace values
        on: list[tuple[float, float]] = []
        off: list[tuple[float, float]] = []
        for turn in range(args.rounds):
            for values in (turn % 2 == 0, turn % 2 == 1):
                cpu, wall, _ = _timed(engine, data, path.name, values)
                (on if values else off).append((cpu, wall))
        cpu = statistics.median(c for c, _ in on) - statistics.median(c for c, _ in off)
        wall = statistics.median(w for _, w in on) - statistics.median(w for _, w in off)
        added_cpu.append(cpu)
        added_wall.append(wall)
        probed = probe(data.decode("utf-8", errors="replace"), "idiff")
        traced = len(probed.statements) if probed is not None else 0
        print(f"{path.name:45s} traced {traced:4d}  +cpu {1000 * cpu:7.1f} ms  +wall {1000 * wall:7.1f} ms")
    if added_cpu:
        middle = statistics.median(added_cpu)
        print(
            f"\n{len(added_cpu)} failing shaders: added CPU median {1000 * middle:.1f} ms "
            f"(max {1000 * max(added_cpu):.1f}), wall median {1000 * statistics.median(added_wall):.1f} ms "
            f"(max {1000 * max(added_wall):.1f})"
        )


if __name__ == "__main__":
    main()
