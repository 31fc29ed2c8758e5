"""What the measured diagnosis costs: this tree against a baseline commit, A/B interleaved.

    python benchmarks/bench_diagnosis.py --baseline 36e3400 --rounds 15 [--blas-threads 1] [--json out.json]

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
    def __init__(self, tree: Path, blas_threads: int | None) -> None:
        env = {**os.environ, "PYTHONPATH": str(tree)}
        if blas_threads:
            env["OPENBLAS_NUM_THREADS"] = str(blas_threads)
        self.process = subprocess.Popen(
            [sys.executable, "-c", WORKER], cwd=tree, env=env,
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


def run(baseline: Path, rounds: int, blas_threads: int | None = None) -> dict[str, Any]:
    workers = {"baseline": Worker(baseline, blas_threads), "this tree": Worker(ROOT, blas_threads)}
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
    return {"rounds": rounds, "blas_threads": blas_threads, "medians_ms": table, "codes": codes}


def capture_costs(repeats: int) -> dict[str, float]:
    """In this tree, one warm program: the capture of the 14 graded frames alone, with the
    baseline's 11 probes over every vertex (zero, sh[j] = (1, 1, 1), sh[9]), and with
    this tree's 31 per-channel probes over the probe vertices; medians (ms), interleaved."""
    import time
    from dataclasses import replace

    import numpy as np

    from grader import GradeConfig, decode_shader, load_scene
    from grader.engine import Engine
    from grader.pipelines.sets import coefficient_sets
    from grader.scenes.frames import graded_frames
    from grader.source.compile import compile_shader

    engine, config = Engine(), GradeConfig(images=False, strict_compiler=False)
    scene = load_scene("ggsample10")
    source = decode_shader(SHADERS["term: k5 sign"].read_bytes(), max_bytes=config.max_source_bytes)
    program = compile_shader(engine.ctx, source, scene).program
    assert program is not None
    renderer = engine.renderer(scene, config)
    arrays = renderer.vertex_arrays(program, probes=True)
    frames = graded_frames(scene, coefficient_sets(scene, config), (), config.image_size)
    old = [np.zeros((10, 3))] + [np.eye(10)[j][:, None] * np.ones(3) for j in range(10)]
    new = [np.zeros((10, 3))]
    for k in [*range(9), 9]:
        for c in range(3):
            sh = np.zeros((10, 3))
            sh[k, c] = 1.0
            new.append(sh)
    kinds = {
        "graded frames only": lambda: renderer.capture(program, frames, arrays),
        "+ baseline probes (11 x all vertices)": lambda: renderer.capture(
            program, frames + [replace(frames[0], sh=sh) for sh in old], arrays
        ),
        "+ these probes (31 x probe vertices)": lambda: renderer.capture(
            program, frames, arrays, [replace(frames[0], sh=sh) for sh in new]
        ),
    }
    times: dict[str, list[float]] = {name: [] for name in kinds}
    for capture in kinds.values():
        capture()  # the JIT
    for _ in range(repeats):
        for name, capture in kinds.items():
            start = time.perf_counter()
            capture()
            times[name].append((time.perf_counter() - start) * 1000)
    arrays.release()
    program.release()
    return {name: _median(values) for name, values in times.items()}


def _print(result: dict[str, Any]) -> None:
    threads = f", OPENBLAS_NUM_THREADS={result['blas_threads']}" if result.get("blas_threads") else ""
    print(f"medians of {result['rounds']} interleaved rounds (ms{threads}): baseline → this tree")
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
    parser.add_argument("--capture-repeats", type=int, default=150, help="0: skip the capture comparison")
    parser.add_argument(
        "--blas-threads", type=int, help="OPENBLAS_NUM_THREADS for both workers (1: no thread contention)"
    )
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="bench-diagnosis-") as folder:
        tree = Path(folder) / "baseline"
        subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(tree), args.baseline],
                       check=True, capture_output=True)  # fmt: skip
        try:
            result = run(tree, args.rounds, args.blas_threads)
        finally:
            subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(tree)], check=False)
    if args.capture_repeats:
        result["capture_ms"] = capture_costs(args.capture_repeats)
    _print(result)
    for name, value in result.get("capture_ms", {}).items():
        print(f"capture, {name:40} {value:7.2f} ms")
    if args.json:
        args.json.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
