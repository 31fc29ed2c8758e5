"""What saying where a failed frame's largest error lies costs a grade.

    python benchmarks/bench_far_side.py [--rounds 20] [--bunny PATH] [--json OUT]

`grader.pipelines.far_side.worst_vertex_view` on every course frame of the course's
sets (each as if it failed), with a random output against a zero reference, on the
default mesh and (if given) the course's bunny: the median over rounds of the time per
failed frame, in ms.  A frame that passes costs nothing.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from benchlib import machine

from grader import load_scene
from grader.pipelines.far_side import worst_vertex_view
from grader.scenes.coefficients import load_coefficient_sets
from grader.scenes.frames import graded_frames
from grader.scenes.mesh import Mesh, load_obj, scene_mesh


def per_frame_ms(mesh: Mesh, rounds: int) -> float:
    scene = load_scene("ggsample10")
    frames = graded_frames(scene, load_coefficient_sets(scene.folder / scene.coefficients))
    reference = np.zeros((mesh.vertex_count, 3))
    output = np.random.default_rng(0).random((mesh.vertex_count, 3)).astype(np.float32)
    times = []
    for _ in range(rounds):
        start = time.perf_counter()
        for frame in frames:
            worst_vertex_view(frame, mesh, output, reference)
        times.append((time.perf_counter() - start) * 1000.0 / len(frames))
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").split("\n")[0])
    parser.add_argument("--rounds", type=int, default=20)
    parser.add_argument("--bunny", type=Path)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    meshes = {"default": scene_mesh(load_scene("ggsample10"))}
    if args.bunny:
        meshes["bunny"] = load_obj(args.bunny)
    result = {
        "machine": machine(),
        "ms_per_failed_frame": {
            name: {"vertices": mesh.vertex_count, "median_ms": round(per_frame_ms(mesh, args.rounds), 3)}
            for name, mesh in meshes.items()
        },
    }
    print(json.dumps(result, indent=2))
    if args.json:
        args.json.write_text(json.dumps(result, indent=2) + "\n")


if __name__ == "__main__":
    main()
