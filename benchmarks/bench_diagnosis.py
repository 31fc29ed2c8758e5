"""What the measured diagnosis costs: this tree against a baseline commit, A/B interleaved.

    python benchmarks/bench_diagnosis.py --baseline 36e3400 --rounds 15 [--json out.json]

Two warm worker processes, one importing this tree's engine and one a baseline's
(checked out with `git worktree add --detach` into a temporary folder and removed
afterwards), grade the same shaders in turns: each round sends every shader to both,
alternating which goes first, so the machine's drift (two cores shared with other work)
falls on both alike.  Each grade appends a fresh comment, so the driver compiles and
JITs it anew.  Reported per shader: the medians of the capture stage (where the probes
are drawn), the diagnosis stage and the whole grade, and the differences.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests" / "grader" / "corpus"
SHADERS = {
    "passing (reference)": ROOT / "shaders" / "ggsample10" / "reference.vert",
    "term: k5 sign": CORPUS / "term_k5_sign.vert",
    "term: x, y swapped": CORPUS / "term_swapped_x_y.vert",
    "scale: kdiff left out": CORPUS / "scale_no_kdiff.vert",
    "normal: model space": CORPUS / "normal_space.vert",
    "clamped at 0": CORPUS / "clamped_output.vert",
    "channels: .bgr": CORPUS / "chan_bgr_swizzle.vert",
    "normal: vec4 normalized": CORPUS / "normal_vec4_normalize.vert",
    "gamma 1/2.2": CORPUS / "nl_gamma.vert",
    "extra Lambert term": CORPUS / "extra_lambert_added.vert",
}
STAGES = ("capture", "diagnosis", "total")

# The worker: grades the files named on stdin, one JSON line of timings per grade.
WORKER = """
import json, sys
from grader.config import GradeConfig
from grader.engine import Engine
engine = Engine()
config = GradeConfig(images=False, strict_compiler=False)
for serial, line in enumerate(sys.stdin):
    path = line.strip()
    data = open(path, "rb").read() + f"\\n// bench {serial}\\n".encode()
    report = engine.grade(data, "bench.vert", config).report
    print(json.dumps({"timings": report.timings_ms, "codes": report.codes}), flush=True)
"""


class Worker:
    def __init__(self, tree: Path) -> None:
        self.process = subprocess.Popen(
            [sys.executable, "-c", WORKER], cwd=tree, env={**os.environ, "PYTHONPATH": str(tree)},
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
        )  # fmt: skip

    def grade(self, path: Path) -> dict[str, Any]:
        assert self.process.stdin is not None and self.process.stdout is not None
        self.process.stdin.write(f"{path}\n")
        self.process.stdin.flush()
        return dict(json.loads(self.process.stdout.readline()))

    def close(self) -> None:
        assert self.process.stdin is not None
        self.process.stdin.close()
        self.process.wait(timeout=30)


def _median(values: list[float]) -> float:
    return float(statistics.median(values)) if values else float("nan")


def run(baseline: Path, rounds: int) -> dict[str, Any]:
    workers = {"baseline": Worker(baseline), "this tree": Worker(ROOT)}
    samples: dict[str, dict[str, dict[str, list[float]]]] = {
        name: {side: {stage: [] for stage in STAGES} for side in workers} for name in SHADERS
    }
    codes: dict[str, dict[str, list[str]]] = {name: {} for name in SHADERS}
    try:
        for side in workers:  # warm-up: the first grade of a process pays the context
            workers[side].grade(SHADERS["passing (reference)"])
        for r in range(rounds):
            order = list(workers) if r % 2 == 0 else list(reversed(workers))
            for name, path in SHADERS.items():
                for side in order:
                    result = workers[side].grade(path)
                    codes[name][side] = result["codes"]
                    for stage in STAGES:
                        samples[name][side][stage].append(float(result["timings"].get(stage, 0.0)))
    finally:
        for worker in workers.values():
            worker.close()
    table = {
        name: {
            side: {stage: _median(values) for stage, values in stages.items()}
            for side, stages in sides.items()
        }
        for name, sides in samples.items()
    }
    return {"rounds": rounds, "medians_ms": table, "codes": codes}


def _print(result: dict[str, Any]) -> None:
    print(f"medians of {result['rounds']} interleaved rounds (ms): baseline → this tree")
    print(f"{'shader':26} {'capture':>18} {'diagnosis':>18} {'capture+diagnosis Δ':>20} {'total':>18}")
    for name, sides in result["medians_ms"].items():
        a, b = sides["baseline"], sides["this tree"]
        delta = (b["capture"] + b["diagnosis"]) - (a["capture"] + a["diagnosis"])
        cells = [f"{a[s]:7.1f} → {b[s]:7.1f}" for s in STAGES]
        print(f"{name:26} {cells[0]:>18} {cells[1]:>18} {delta:+20.1f} {cells[2]:>18}")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--baseline", default="36e3400", help="git ref of the diagnosis before issue 10")
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="bench-diagnosis-") as folder:
        tree = Path(folder) / "baseline"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(tree), args.baseline],
                       check=True, capture_output=True)  # fmt: skip
        try:
            result = run(tree, args.rounds)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(tree)], check=False)
    _print(result)
    if args.json:
        args.json.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
