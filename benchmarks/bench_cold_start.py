"""A new process to its first verdict, A/B across checkouts, interleaved round by round.

    python benchmarks/bench_cold_start.py [--rounds 12] [--json OUT] [CHECKOUT ...]

Each round runs `python -m grader grade shaders/ggsample10/reference.vert --json` once
in every checkout given (default: this one), in turn, with that checkout first on
PYTHONPATH, and takes the wall clock; on a shared machine the order of the checkouts
alternates from round to round, so neither side always runs after the other.  Also
timed per round: importing `grader.engine` alone in a new interpreter (what the pool's
fork server does before its first worker forks).  Prints medians and ranges and the
load average before and after.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]
SHADER = Path("shaders/ggsample10/reference.vert")


def _timed(checkout: Path, args: list[str]) -> float:
    env = {**os.environ, "PYTHONPATH": str(checkout)}
    start = time.perf_counter()
    done = subprocess.run([sys.executable, *args], cwd=checkout, env=env, capture_output=True, check=False)
    elapsed = (time.perf_counter() - start) * 1000.0
    if done.returncode not in (0, 1):  # 1: graded and failed; anything else is no verdict
        raise SystemExit(f"{checkout}: exit {done.returncode}: {done.stderr.decode()[-400:]}")
    return elapsed


def _summary(values: list[float]) -> dict[str, float]:
    return {"median": statistics.median(values), "min": min(values), "max": max(values)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("checkouts", nargs="*", type=Path, default=[HERE])
    parser.add_argument("--rounds", type=int, default=12)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    checkouts = [c.resolve() for c in args.checkouts]
    first: dict[Path, list[float]] = {c: [] for c in checkouts}
    engine_import: dict[Path, list[float]] = {c: [] for c in checkouts}
    load_before = os.getloadavg()
    for k in range(args.rounds):
        order = checkouts if k % 2 == 0 else checkouts[::-1]
        for checkout in order:
            first[checkout].append(_timed(checkout, ["-m", "grader", "grade", str(SHADER), "--json"]))
            engine_import[checkout].append(_timed(checkout, ["-c", "import grader.engine"]))
    load_after = os.getloadavg()
    results = {
        str(c): {"first_verdict_ms": _summary(first[c]), "import_engine_ms": _summary(engine_import[c])}
        for c in checkouts
    }
    print(f"load average before {load_before[0]:.2f}, after {load_after[0]:.2f}; {args.rounds} rounds")
    for name, r in results.items():
        f, i = r["first_verdict_ms"], r["import_engine_ms"]
        print(
            f"{name}: first verdict median {f['median']:.0f} ms ({f['min']:.0f}-{f['max']:.0f}), "
            f"import grader.engine {i['median']:.0f} ms ({i['min']:.0f}-{i['max']:.0f})"
        )
    if args.json:
        out = {"rounds": args.rounds, "load": [load_before, load_after], "results": results}
        args.json.write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
