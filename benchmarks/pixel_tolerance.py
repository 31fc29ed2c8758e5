"""Measure what per-pixel grading of the reflection scenes must tolerate, and what it must not.

For each map layout and texture size: the largest and the 99.9th-percentile error of
the reference shader (float32 on the driver, sampling the discretised map) against the
float64 reference (sampling the procedural environment itself), over every covered
pixel of every graded frame; then the smallest error of each plausible mistake.

    python benchmarks/pixel_tolerance.py [--sizes 128 256 512 1024 2048]
"""

from __future__ import annotations

import argparse
from dataclasses import replace

import numpy as np

from grader import GradeConfig, decode_shader, load_scene
from grader.engine import Engine
from grader.gpu.gbuffer import PixelRenderer
from grader.pipelines.sets import coefficient_sets
from grader.reference.effects import PixelInputs, reference_colours
from grader.scenes.frames import graded_frames
from grader.scenes.model import Scene
from grader.source.compile import compile_shader

# Mistakes as edits of the reference shader: (name, old text, new text).
MISTAKES = [
    ("no reflection (template's diffuse only)", "+ kspec * s", "+ 0.0 * s"),
    ("normal not re-normalized per pixel", "vec3 nn = normalize(n);", "vec3 nn = n;"),
    ("view vector not normalized", "vec3 v = normalize(-p.xyz / p.w);", "vec3 v = -p.xyz / 2.5;"),
    (
        "reflect(v, n): the opposite direction",
        "vec3 r = 2.0 * dot(nn, v) * nn - v;",
        "vec3 r = reflect(v, nn);",
    ),
    ("map sampled by the normal", "vec3 r = 2.0 * dot(nn, v) * nn - v;", "vec3 r = nn;"),
    ("(1 - kspec) left out", "kdiff * (1.0 - kspec) * e", "kdiff * e"),
]


def errors(engine: Engine, scene: Scene, source: str, config: GradeConfig) -> np.ndarray:
    """|student − reference| over all covered pixels of all graded frames (largest channel)."""
    compiled = compile_shader(engine.ctx, decode_shader(source.encode(), max_bytes=1 << 16), scene)
    assert compiled.program is not None, compiled.log
    renderer = PixelRenderer(engine.ctx, scene, engine.renderer(scene, config).mesh, config.image_size)
    arrays = renderer.vertex_arrays(compiled.program)
    frames = graded_frames(scene, coefficient_sets(scene, config), (), config.image_size)
    images = renderer.draw_frames(compiled.program, arrays, frames)
    out = []
    for frame, tile, image in zip(frames, renderer.gbuffer(frames), images, strict=True):
        reference = reference_colours(scene, PixelInputs(frame, tile.normals, tile.positions))
        out.append(np.abs(image[tile.mask] - reference).max(axis=1))
    arrays.release()
    compiled.program.release()
    renderer.release()
    return np.concatenate(out)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--sizes", type=int, nargs="*", default=[128, 256, 512, 1024, 2048])
    args = parser.parse_args()
    engine = Engine()
    config = GradeConfig(images=False, diagnose=False, strict_compiler=False)
    for name in ("irradiance-reflection", "irradiance-reflection-cube"):
        base = load_scene(name)
        assert base.environment is not None
        source = base.read_shader(base.reference_shader)
        print(f"{name} (layout {base.environment.layout}), reference shader, {config.image_size}:")
        for size in args.sizes:
            if base.environment.layout == "cube" and size > 1024:
                continue
            scene = base.model_copy(update={"environment": replace_env(base, size)})
            e = errors(engine, scene, source, replace(config, scene=name))
            print(
                f"  size {size:5d}: max {e.max():.2e}  99.9% {np.percentile(e, 99.9):.2e}  "
                f"median {np.median(e):.2e}  ({e.size} pixels)"
            )
        print(f"  mistakes at the scene's own size {base.environment.size}:")
        for label, old, new in MISTAKES:
            assert old in source, old
            e = errors(engine, base, source.replace(old, new), replace(config, scene=name))
            print(f"    {label:<42} max {e.max():.3g}  99th percentile {np.percentile(e, 99):.3g}")


def replace_env(scene: Scene, size: int):  # type: ignore[no-untyped-def]
    assert scene.environment is not None
    return scene.environment.model_copy(update={"size": size})


if __name__ == "__main__":
    main()
