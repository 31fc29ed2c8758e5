"""`python -m grader bench`: what grading costs on this machine, stage by stage.

Each run grades a different shader (the reference with one harmless constant
changed), so the driver compiles and JITs it anew as it would a new student's file;
grading the same text twice would measure the driver's caches instead.
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import statistics
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import moderngl
import numpy as np

from grader.config import GradeConfig
from grader.engine import Engine
from grader.gpu.context import uncached
from grader.output.images import encode_png, to_display
from grader.reference.catalog import load_scene

_STAGES = ("decode", "compile", "capture", "reference", "scoring", "diagnosis", "images", "total")


def variant(source: str, index: int) -> bytes:
    """The reference shader made unique: a term of 1e-9 that no tolerance sees."""
    unique = f"  idiff = kdiff * e + vec3({index + 1}.0e-12);"
    return source.replace("  idiff = kdiff * e;", unique).encode("utf-8")


_JIT_SERIAL = itertools.count()


def percentile(values: list[float], q: float) -> float:
    return float(np.percentile(np.asarray(values), q))


def _measure(engine: Engine, source: str, config: GradeConfig, runs: int, offset: int) -> dict[str, Any]:
    per_stage: dict[str, list[float]] = {stage: [] for stage in _STAGES}
    for i in range(runs):
        report = engine.grade(variant(source, offset + i), "bench.vert", config).report
        if not report.passed:
            raise RuntimeError(f"benchmark shader failed: {report.codes}")
        for stage in _STAGES:
            per_stage[stage].append(report.timings_ms.get(stage, 0.0))
    return {stage: {"p50": percentile(v, 50), "p95": percentile(v, 95)} for stage, v in per_stage.items()}


def _floors(engine: Engine, config: GradeConfig) -> dict[str, float]:
    """What the machine does at best for each stage's core work (median of 20, ms)."""
    ctx = engine.ctx
    scene = load_scene(config.scene)
    renderer = engine.renderer(scene, config)
    n = renderer.mesh.vertex_count
    frames = 14 + 11  # graded frames and probe frames
    passthrough = ctx.program(
        vertex_shader="#version 410 core\nlayout(location=0) in vec3 pv;\nout vec3 idiff;\n"
        "void main(){ idiff = pv; gl_Position = vec4(pv, 1.0); }",
        fragment_shader=scene.read_shader(scene.fixed_shaders["fragment"]),
        varyings=("idiff", "gl_Position"),
    )
    vao = ctx.vertex_array(passthrough, [(renderer.positions, "3f", "pv")])
    out = ctx.buffer(reserve=n * 28 * frames)

    def timed(fn: Any) -> float:
        samples = []
        for _ in range(20):
            start = time.perf_counter()
            fn()
            samples.append((time.perf_counter() - start) * 1000.0)
        return statistics.median(samples)

    def feedback() -> None:
        for i in range(frames):
            vao.transform(out, mode=moderngl.POINTS, vertices=n, buffer_offset=i * n * 28)
        out.read()

    homework = scene.read_shader(scene.reference_shader)
    fragment = scene.read_shader(scene.fixed_shaders["fragment"])

    def jit() -> float:
        """The driver's compile of a new homework shader: its first draw minus a repeat."""
        program = ctx.program(
            # A source Mesa's shader cache has never seen, in this process or a past one.
            vertex_shader=uncached(variant(homework, next(_JIT_SERIAL)).decode()),
            fragment_shader=fragment,
            varyings=("idiff", "gl_Position"),
        )
        array = renderer.vertex_arrays(program)
        durations = []
        for _ in range(2):
            start = time.perf_counter()
            array.points.transform(out, mode=moderngl.POINTS, vertices=n)
            out.read(size=16)
            durations.append((time.perf_counter() - start) * 1000.0)
        array.release()
        program.release()
        return durations[0] - durations[1]

    rng = np.random.default_rng(0)
    normals = rng.normal(size=(n * 14, 3))
    image = np.full((config.image_size[1], config.image_size[0], 3), 0.5, dtype=np.float32)
    clips = np.zeros((14, n, 4))  # the student's tiles; the reference's are cached
    colours = np.zeros((14, n, 3))
    floors = {
        "transform feedback, pass-through shader, all frames (capture floor)": timed(feedback),
        "the driver's JIT of a new homework shader (first draw minus a repeat; inside capture)": (
            statistics.median(jit() for _ in range(10))
        ),
        "float64 formula over all graded vertices (reference floor)": timed(
            lambda: (normals @ np.ones((3, 9))) @ np.ones((9, 3))
        ),
        "clear and read back an atlas of 14 empty tiles (images floor, GPU part)": timed(
            lambda: renderer.draw_vertex_colours(clips, colours)
        ),
        "one PNG encode of a flat tile (images floor, per picture)": timed(
            lambda: encode_png(to_display(image))
        ),
    }
    vao.release()
    passthrough.release()
    out.release()
    return floors


def _cold_start(file: Path) -> float:
    """A new process to its first verdict: `python -m grader grade FILE`, wall clock."""
    start = time.perf_counter()
    subprocess.run(
        [sys.executable, "-m", "grader", "grade", str(file), "--json"],
        check=False, capture_output=True,
    )  # fmt: skip
    return (time.perf_counter() - start) * 1000.0


def run_bench(args: argparse.Namespace) -> int:
    engine = Engine()
    scene = load_scene("ggsample10")
    source = scene.read_shader(scene.reference_shader)
    full = GradeConfig()
    vertex_only = replace(full, images=False, diagnose=False, strict_compiler=False)
    engine.grade(variant(source, 10_000), "warm.vert", full)  # contexts, buffers, JIT warm
    results: dict[str, Any] = {
        "machine": {**engine.info, "cpus": os.cpu_count(), "load_average": os.getloadavg()},
        "mesh": {
            "name": f"{engine.renderer(scene, full).mesh.name} (the scene's default)",
            "vertices": engine.renderer(scene, full).mesh.vertex_count,
        },
        "full": _measure(engine, source, full, args.runs, 0),
        "vertex_only": _measure(engine, source, vertex_only, args.runs, 100_000),
        "floors_ms": _floors(engine, full),
    }
    if args.mesh:
        mesh_config = replace(full, mesh=Path(args.mesh).resolve())
        engine.grade(variant(source, 20_000), "warm.vert", mesh_config)
        results["full_on_mesh"] = _measure(engine, source, mesh_config, max(5, args.runs // 4), 200_000)
    sample = Path(scene.folder / scene.reference_shader)
    cold = [_cold_start(sample) for _ in range(5)]
    results["cold_start_ms"] = {"p50": percentile(cold, 50), "p95": percentile(cold, 95)}
    print(format_bench(results))
    if args.json:
        Path(args.json).write_text(json.dumps(results, indent=2), encoding="utf-8")
    return 0


def format_bench(results: dict[str, Any]) -> str:
    machine = results["machine"]
    lines = [
        f"renderer: {machine['gl_renderer']}  ({machine['gl_version']}), {machine['cpus']} CPUs, "
        f"load average at start {machine['load_average'][0]:.2f}",
        f"mesh: {results['mesh']['name']}, {results['mesh']['vertices']} vertices",
        "",
        f"{'stage':<12} {'full p50':>9} {'full p95':>9} {'vertex-only p50':>16} {'p95':>7}",
    ]
    for stage in _STAGES:
        f, v = results["full"][stage], results["vertex_only"][stage]
        lines.append(f"{stage:<12} {f['p50']:9.1f} {f['p95']:9.1f} {v['p50']:16.1f} {v['p95']:7.1f}")
    if "full_on_mesh" in results:
        m = results["full_on_mesh"]["total"]
        lines.append(f"\nfull grade on the given mesh: p50 {m['p50']:.1f} ms, p95 {m['p95']:.1f} ms")
    cold = results["cold_start_ms"]
    lines.append(f"new process to first verdict: p50 {cold['p50']:.0f} ms, p95 {cold['p95']:.0f} ms")
    lines.append("\nfloors (what the machine does at best, median ms):")
    lines += [f"  {value:8.2f}  {name}" for name, value in results["floors_ms"].items()]
    return "\n".join(lines)
