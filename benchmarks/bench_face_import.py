"""What importing the engine's face costs a new interpreter, A/B across checkouts.

    python benchmarks/bench_face_import.py [--rounds 30] [--json OUT] [CHECKOUT ...]

Each round runs, in every checkout given (default: this one) and in turn, a new
`python -X importtime -c "import grader"` and `... "import
typing, dataclasses; import grader"` (as in any process that grades or serves: the
engine's rooms and pydantic import both, and `ast` with dataclasses) with that checkout
first on the path, and reads the face's cumulative import time (what the face and
everything it imports cost, the interpreter's own start left out) off the importtime
lines.  The order of the checkouts alternates from round to round on a
shared machine.  Prints medians and ranges (µs) and the load average before and after.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parents[1]
# name shown -> (the program, the module whose cumulative time is read)
CASES = {
    "grader": ("import grader", "grader"),
    "grader after typing, dataclasses": ("import typing, dataclasses; import grader", "grader"),
}


def _cumulative_us(checkout: Path, program: str, module: str) -> int:
    env = {**os.environ, "PYTHONPATH": str(checkout)}
    done = subprocess.run(
        [sys.executable, "-X", "importtime", "-c", program],
        cwd=checkout, env=env, capture_output=True, text=True, check=True,
    )  # fmt: skip
    for line in done.stderr.splitlines():
        fields = [f.strip() for f in line.removeprefix("import time:").split("|")]
        if len(fields) == 3 and fields[2] == module:
            return int(fields[1])
    raise SystemExit(f"{checkout}: no importtime line for {module}: {done.stderr[-400:]}")


def _summary(values: list[int]) -> dict[str, float]:
    return {"median": statistics.median(values), "min": min(values), "max": max(values)}


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").split("\n")[0])
    parser.add_argument("checkouts", nargs="*", type=Path, default=[HERE])
    parser.add_argument("--rounds", type=int, default=30)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    checkouts = [c.resolve() for c in args.checkouts]
    times: dict[tuple[Path, str], list[int]] = {(c, n): [] for c in checkouts for n in CASES}
    load_before = os.getloadavg()
    for k in range(args.rounds):
        for checkout in checkouts if k % 2 == 0 else checkouts[::-1]:
            for name, (program, module) in CASES.items():
                times[checkout, name].append(_cumulative_us(checkout, program, module))
    load_after = os.getloadavg()
    print(f"load average before {load_before[0]:.2f}, after {load_after[0]:.2f}; {args.rounds} rounds")
    results: dict[str, dict[str, dict[str, float]]] = {}
    for (checkout, name), values in times.items():
        s = results.setdefault(str(checkout), {})[name] = _summary(values)
        print(f"{checkout}: import {name} median {s['median']:.0f} µs ({s['min']:.0f}-{s['max']:.0f})")
    if args.json:
        out = {"rounds": args.rounds, "load": [load_before, load_after], "results": results}
        args.json.write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
