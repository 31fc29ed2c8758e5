"""`python -m grader`: grade, render, list scenes, benchmark.

Exit status of `grade`: 0 when every file passed, 1 when any did not, 2 for a usage
or internal error.  Other tools depend on this shape; keep it.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from grader.config import GradeConfig, Rubric
from grader.errors import GraderError, SceneError
from grader.output.text import format_report
from grader.reference.catalog import load_scene
from grader.scenes.catalog import scene_files
from grader.scenes.coefficient_files import read_coefficient_file

EXIT_PASSED, EXIT_FAILED, EXIT_ERROR = 0, 1, 2


def parse_rubric(text: str) -> Rubric:
    """`course=60,hidden=30,positions=10` (any subset; the rest keep their defaults)."""
    names = {"course": "course_sets", "hidden": "hidden_sets", "positions": "positions"}
    weights: dict[str, float] = {}
    for part in filter(None, (p.strip() for p in text.split(","))):
        key, _, value = part.partition("=")
        if key not in names:
            raise argparse.ArgumentTypeError(f"unknown rubric part {key!r}; use {', '.join(names)}")
        try:
            weights[names[key]] = float(value)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(f"rubric weight {value!r} is not a number") from exc
        if weights[names[key]] < 0:
            raise argparse.ArgumentTypeError("rubric weights cannot be negative")
    return Rubric(**weights)


def instructor_sets(files: list[str]) -> tuple[tuple[str, tuple[tuple[float, float, float], ...]], ...]:
    """Named extra sets (their order-2 part) from JSON files, for GradeConfig.extra_sets."""
    found = []
    for name in files:
        for set_name, coefficients in read_coefficient_file(Path(name)):
            if coefficients.shape[0] < 9:
                raise SceneError(f"set {set_name!r} in {name} has fewer than nine coefficients")
            rows = tuple((float(r), float(g), float(b)) for r, g, b in coefficients[:9])
            found.append((set_name, rows))
    return tuple(found)


def _config(args: argparse.Namespace) -> GradeConfig:
    config = GradeConfig(
        scene=args.scene,
        timeout_s=args.timeout,
        images=False,
        hidden_sets=args.hidden,
        hidden_seed=args.seed,
        extra_angles=tuple(args.angles),
        rubric=args.rubric,
        extra_sets=instructor_sets(args.sets),
    )
    if args.mesh:
        config = replace(config, mesh=Path(args.mesh).resolve())
    return config


def _grade(args: argparse.Namespace) -> int:
    from grader.isolation.pool import PoolConfig, WorkerPool

    config = _config(args)
    load_scene(config.scene)
    inputs = []
    for name in args.files:
        try:
            inputs.append((name, Path(name).read_bytes()))
        except OSError as exc:
            print(f"grader: cannot read {name}: {exc.strerror}", file=sys.stderr)
            return EXIT_ERROR
    workers = max(1, min(len(inputs), os.cpu_count() or 1))
    pool_config = PoolConfig(workers=workers, warm_up=None)
    with WorkerPool(pool_config) as pool:
        from concurrent.futures import ThreadPoolExecutor

        with ThreadPoolExecutor(max_workers=workers) as threads:
            reports = list(threads.map(lambda item: pool.grade(item[1], item[0], config).report, inputs))
    if args.json:
        dicts = [r.to_dict() for r in reports]
        print(json.dumps(dicts[0] if len(dicts) == 1 else dicts, ensure_ascii=False, indent=2))
    else:
        print("\n\n".join(format_report(r) for r in reports))
    if any(r.status == "internal_error" for r in reports):
        return EXIT_ERROR
    return EXIT_PASSED if all(r.passed for r in reports) else EXIT_FAILED


def _render(args: argparse.Namespace) -> int:
    from grader.engine import Engine

    config = replace(_config(args), images=True, image_size=tuple(args.size))
    data = Path(args.file).read_bytes()
    with Engine() as engine:
        outcome = engine.grade(data, args.file, config)
        preview = engine.preview(data, config)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for name, png in outcome.images.items():
        _write_atomic(out / f"{name}.png", png)
    if preview is not None:
        _write_atomic(out / "preview.webp", preview[0])
    print(format_report(outcome.report))
    print(f"wrote {len(outcome.images) + (preview is not None)} files to {out}")
    return EXIT_PASSED if outcome.report.passed else EXIT_FAILED


def _write_atomic(path: Path, data: bytes) -> None:
    temporary = path.with_name(f".{path.name}.tmp")
    temporary.write_bytes(data)
    temporary.replace(path)


def _scenes(args: argparse.Namespace) -> int:
    from grader.reference.effects import scene_needs

    rows: list[dict[str, Any]] = []
    for name in scene_files():
        scene = load_scene(name)
        rows.append(
            {
                "name": scene.name,
                "title": scene.title,
                "student_stage": scene.student_stage,
                "student_file": scene.student_file,
                "grading": scene.grading,
                "effects": [e.model_dump() for e in scene.effects],
                "inputs": sorted(scene_needs(scene)),  # what the reference computes, nothing more
            }
        )
    if args.json:
        print(json.dumps(rows, ensure_ascii=False, indent=2))
    else:
        for row in rows:
            effects = ", ".join(e["kind"] for e in row["effects"])
            print(f"{row['name']:<27} {row['student_stage']:<8} {effects:<32} {row['title']}")
    return EXIT_PASSED


def _bench(args: argparse.Namespace) -> int:
    from grader.commands.bench import run_bench

    return run_bench(args)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m grader", description=__doc__)
    commands = parser.add_subparsers(dest="command", required=True)

    def common(p: argparse.ArgumentParser) -> None:
        p.add_argument("--scene", default="ggsample10", help="scene to grade against")
        p.add_argument("--mesh", help="Wavefront OBJ to grade on instead of the scene's mesh")
        p.add_argument("--timeout", type=float, default=10.0, help="seconds per submission")
        p.add_argument("--hidden", type=int, default=GradeConfig.hidden_sets, help="hidden sets")
        p.add_argument("--seed", type=int, default=GradeConfig.hidden_seed, help="seed of the hidden sets")
        p.add_argument(
            "--angles", type=float, nargs="*", default=[], metavar="RAD",
            help="extra model angles (radians) at which every course set is graded too",
        )  # fmt: skip
        p.add_argument(
            "--sets", action="append", default=[], metavar="FILE",
            help="extra coefficient sets to grade with, as JSON (project-env --json or the "
            "course's shcoeff.json layout); may be given several times",
        )  # fmt: skip
        p.add_argument(
            "--rubric", type=parse_rubric, default=Rubric(),
            help="weights, e.g. course=60,hidden=30,positions=10",
        )  # fmt: skip

    grade = commands.add_parser("grade", help="grade shader files")
    grade.add_argument("files", nargs="+", metavar="FILE")
    grade.add_argument("--json", action="store_true", help="print JSON reports")
    common(grade)
    grade.set_defaults(handler=_grade)

    render = commands.add_parser("render", help="write the PNGs and the animated preview")
    render.add_argument("file", metavar="FILE")
    render.add_argument("--out", required=True, metavar="DIR")
    render.add_argument("--size", type=int, nargs=2, default=(640, 480), metavar=("W", "H"))
    common(render)
    render.set_defaults(handler=_render)

    scenes = commands.add_parser("scenes", help="list the scenes and their effects")
    scenes.add_argument("--json", action="store_true")
    scenes.set_defaults(handler=_scenes)

    bench = commands.add_parser("bench", help="grading latency benchmark")
    bench.add_argument("--runs", type=int, default=40)
    bench.add_argument("--mesh", help="OBJ to benchmark on as well (e.g. the course's bunny)")
    bench.add_argument("--json", metavar="FILE", help="also write the figures as JSON")
    bench.set_defaults(handler=_bench)

    from grader.commands.accuracy import add_accuracy_parser
    from grader.commands.project_env import add_project_env_parser

    add_accuracy_parser(commands)
    add_project_env_parser(commands)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse exits 2 on usage errors, 0 on --help
        return int(exc.code or 0)
    try:
        result: int = args.handler(args)
        return result
    except GraderError as exc:
        print(f"grader: {exc}", file=sys.stderr)
        return EXIT_ERROR
