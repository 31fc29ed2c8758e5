"""What locating by values (grader.values) adds to a failing grade.

    MESA_SHADER_CACHE_DISABLE=true python benchmarks/bench_trace.py [--dir benchmarks/heldout6] [--rounds 3]

Grades every shader of the set on one warm engine (`GradeConfig.values` on) `rounds`
times and measures the values step itself: the process CPU time (every thread of the
process: llvmpipe's compile and draw threads too) and the wall time spent inside
`grader.values.locate.located_by_values`, which the grade calls on failing grades only.
Prints the medians per failing shader and over all, and the statements each program had
traced.  A difference of whole grades with the step on and off (as bench_repair.py does)
drowns this step's tens of milliseconds in the noise of a shared machine, so the step
is timed where it runs.  With Mesa's shader cache on, an instrumented program compiled
before comes from the disk cache: disable it to measure the compile a new submission pays.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import grader.values.locate as values_locate  # noqa: E402
from grader import GradeConfig  # noqa: E402
from grader.engine import Engine  # noqa: E402
from grader.values.probes import probe  # noqa: E402

SPENT: list[tuple[float, float]] = []  # (cpu, wall) of each call of the step
_STEP = values_locate.located_by_values


def _timed_step(*args: Any, **kwargs: Any) -> Any:
    cpu, wall = time.process_time(), time.perf_counter()
    try:
        return _STEP(*args, **kwargs)
    finally:
        SPENT.append((time.process_time() - cpu, time.perf_counter() - wall))


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--dir", type=Path, default=ROOT / "benchmarks" / "heldout6")
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    values_locate.located_by_values = _timed_step  # type: ignore[assignment]
    engine = Engine()
    config = GradeConfig(images=False, strict_compiler=False)
    cpus: list[float] = []
    walls: list[float] = []
    for path in sorted(args.dir.glob("*.vert")):
        data = path.read_bytes()
        spent: list[tuple[float, float]] = []
        for _ in range(args.rounds):
            SPENT.clear()
            if engine.grade(data, path.name, config).report.passed:
                break  # a passing grade never runs the step
            spent += SPENT or [(0.0, 0.0)]  # a grade that stopped before it (a compile error)
        if not spent:
            continue
        cpu, wall = statistics.median(c for c, _ in spent), statistics.median(w for _, w in spent)
        cpus.append(cpu)
        walls.append(wall)
        probed = probe(data.decode("utf-8", errors="replace"), "idiff")
        traced = len(probed.statements) if probed is not None else 0
        print(f"{path.name:45s} traced {traced:4d}  cpu {1000 * cpu:7.1f} ms  wall {1000 * wall:7.1f} ms")
    if cpus:
        print(
            f"\n{len(cpus)} failing shaders: values step CPU median {1000 * statistics.median(cpus):.1f} ms "
            f"(max {1000 * max(cpus):.1f}, mean {1000 * statistics.mean(cpus):.1f}), wall median "
            f"{1000 * statistics.median(walls):.1f} ms (max {1000 * max(walls):.1f})"
        )


if __name__ == "__main__":
    main()
