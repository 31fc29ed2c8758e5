"""Measure what the grading tolerance must separate: float32 noise of correct shaders
and the error of real mistakes.  Writes a markdown table to stdout.

    python benchmarks/tolerance_margins.py [--mesh ../shared/ggsample10/bunny.obj] [--random 200]
"""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path

from grader import GradeConfig
from grader.engine import Engine
from grader.pipelines.hidden_sets import hidden_sets

ROOT = Path(__file__).resolve().parents[1]

CORPUS = ROOT / "tests" / "grader" / "corpus"


def worst(engine: Engine, path: Path, config: GradeConfig) -> tuple[float, str]:
    report = engine.grade(path.read_bytes(), path.name, config).report
    frame = max(report.frames, key=lambda f: f.max_abs_error)
    return frame.max_abs_error, frame.set


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--mesh")
    parser.add_argument("--random", type=int, default=200, help="random plausible sets")
    args = parser.parse_args()
    engine = Engine()
    base = GradeConfig(images=False, diagnose=False, strict_compiler=False)
    if args.mesh:
        base = replace(base, mesh=Path(args.mesh).resolve())
    random_sets = tuple(
        (s.name, tuple(tuple(float(v) for v in row) for row in s.coefficients))
        for s in hidden_sets(args.random, 777)
    )
    with_random = replace(base, extra_sets=random_sets, hidden_sets=0)
    print(f"mesh: {args.mesh or 'default sphere'}; tolerance {base.tolerance:g}\n")
    print(
        "| correct form | worst error, 10 course + 4 hidden sets | worst error, "
        f"{args.random} random plausible sets |"
    )
    print("|---|---|---|")
    for path in sorted(CORPUS.glob("correct_*.vert")):
        course, _ = worst(engine, path, base)
        rand, _ = worst(engine, path, with_random)
        print(f"| {path.stem} | {course:.2e} | {rand:.2e} |")
    print("\n| mistake | worst error | on set |")
    print("|---|---|---|")
    for name in (
        "clamped_output",
        "term_k5_sign",
        "term_missing_factor2",
        "term_swapped_x_y",
        "scale_no_kdiff",
        "normal_space",
        "point_light_term",
        "uses_sh9",
        "pasted_constants",
    ):
        error, where = worst(engine, CORPUS / f"{name}.vert", base)
        print(f"| {name} | {error:.3g} | {where} |")


if __name__ == "__main__":
    main()
