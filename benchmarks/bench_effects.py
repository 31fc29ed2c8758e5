"""What each effect costs per million points, and what each scene's full grade costs.

    python benchmarks/bench_effects.py [--points 1000000] [--runs 15]

Effects run on fresh inputs each time, so a figure includes computing the inputs the
effect declares (normals, view and reflection vectors, map samples).  Scenes are
graded with their own reference shader in a warm engine, diagnosis on, without and
with images; the last column lists what the grade computed, from `engine.touched`.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
from dataclasses import replace
from typing import Any

import numpy as np

from grader import GradeConfig, load_coefficient_sets, load_scene
from grader.engine import Engine
from grader.reference.effects import PixelInputs, evaluate
from grader.scenes.catalog import scene_files
from grader.scenes.frames import graded_frames
from grader.scenes.model import Effect
from grader.sh.slide import unit_normals

_EFFECTS: list[tuple[str, dict[str, Any]]] = [
    ("ambient", {"kind": "ambient", "light": [0.1, 0.1, 0.15]}),
    ("lambert_point, 1 light", {"kind": "lambert_point"}),
    ("lambert_point, 2 lights", load_scene("ambient-point").effects[1].model_dump()),
    ("sh_irradiance", {"kind": "sh_irradiance"}),
    ("irradiance_map", {"kind": "irradiance_map"}),
    ("reflection_map", {"kind": "reflection_map"}),
    ("blend (sh_irradiance + reflection_map)", load_scene("irradiance-reflection").effects[0].model_dump()),
]


def _median_ms(fn: Any, runs: int) -> float:
    samples = []
    for _ in range(runs):
        start = time.perf_counter()
        fn()
        samples.append((time.perf_counter() - start) * 1000.0)
    return statistics.median(samples)


def bench_effects(points: int, runs: int) -> None:
    scene = load_scene("irradiance-reflection")  # has every material constant and a map
    scene = scene.model_copy(update={"material": scene.material.model_copy(update={"kamb": (0.8, 0.8, 0.8)})})
    frame = graded_frames(scene, load_coefficient_sets(scene.folder / scene.coefficients))[0]
    rng = np.random.default_rng(1)
    normals = unit_normals(rng.normal(size=(points, 3)))
    positions = np.hstack([rng.normal(size=(points, 3)) * 0.3 + [0, 0, -2.5], np.ones((points, 1))])
    print(f"effects, per {points / 1e6:g} million points (median of {runs}):")
    for label, params in _EFFECTS:
        effect = Effect.model_validate(params)
        evaluate(scene, effect, PixelInputs(frame, normals, positions))  # map cache warm
        ms = _median_ms(lambda e=effect: evaluate(scene, e, PixelInputs(frame, normals, positions)), runs)
        print(f"  {label:<40} {ms * 1e6 / points:8.1f} ms")


def bench_scenes(runs: int) -> None:
    engine = Engine()
    print(
        f"scenes, warm engine (reference cached), reference shader, median of {runs} grades "
        f"({engine.info['gl_renderer']}):"
    )
    print(f"  {'scene':<27} {'per-vertex/pixel':>16} {'with images':>12}  computed")
    for name in scene_files():
        scene = load_scene(name)
        data = scene.read_shader(scene.reference_shader).encode()
        config = GradeConfig(scene=name, images=False, strict_compiler=False)
        engine.grade(data, "warm", replace(config, images=True))
        # What the scene computes when its reference is not cached yet (the first grade
        # with these settings); the timings below are later grades, as a service sees them.
        engine.forget_references()
        engine.grade(data, "cold", config)
        computed = ", ".join(f"{k}={v}" for k, v in sorted(engine.touched.items()))
        totals = []
        for images in (False, True):
            runs_config = replace(config, images=images)
            samples = []
            for _ in range(runs):
                report = engine.grade(data, "bench", runs_config).report
                assert report.passed, (name, report.codes)
                samples.append(report.timings_ms["total"])
            totals.append(statistics.median(samples))
        print(f"  {name:<27} {totals[0]:13.0f} ms {totals[1]:9.0f} ms  {computed}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--points", type=int, default=1_000_000)
    parser.add_argument("--runs", type=int, default=15)
    args = parser.parse_args()
    print(
        f"{platform.processor() or platform.machine()}, {platform.python_version()}, numpy {np.__version__}"
    )
    bench_effects(args.points, max(3, args.runs // 3))
    bench_scenes(args.runs)


if __name__ == "__main__":
    main()
