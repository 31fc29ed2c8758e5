"""What per-submission hidden sets cost: grades of new sources against grades of one
repeated source, interleaved, on one warm engine.

    python benchmarks/bench_hidden_sets.py [--rounds 8] [--no-images]

A new source draws its own hidden sets (grader.pipelines.hidden_sets.submission_seed): the
course frames' reference, images and PNGs come from the cache either way, and only the
hidden frames' reference (their nine coefficients over the mesh) is computed and drawn
for it, besides drawing the sets themselves.  Run it in two checkouts, one after the
other, to compare (`PYTHONPATH=CHECKOUT python CHECKOUT/benchmarks/bench_hidden_sets.py`).
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from grader import GradeConfig
from grader.engine import Engine

SOURCE = (Path(__file__).resolve().parents[1] / "examples" / "ggsample10.vert").read_text()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rounds", type=int, default=8)
    parser.add_argument("--no-images", action="store_true")
    args = parser.parse_args()
    config = GradeConfig(images=not args.no_images, strict_compiler=False)
    engine = Engine()
    engine.grade(SOURCE.encode(), "warm.vert", config)
    new, same = [], []
    for k in range(args.rounds):
        started = time.perf_counter()
        engine.grade(f"{SOURCE}\n// {k}\n".encode(), "new.vert", config)
        new.append((time.perf_counter() - started) * 1000.0)
        started = time.perf_counter()
        engine.grade(SOURCE.encode(), "same.vert", config)
        same.append((time.perf_counter() - started) * 1000.0)
    print(
        f"median ms: new source {statistics.median(new):.0f}, repeated source {statistics.median(same):.0f}"
    )


if __name__ == "__main__":
    main()
