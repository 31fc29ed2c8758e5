"""PNG encoding of a grade's pictures: the engine's own encoder against Pillow's, A/B.

    python benchmarks/bench_png.py [--rounds 30]

Encodes the pictures of one real grade (student, reference and difference of each course
frame, 320 × 240) both ways, interleaved round by round so a busy machine slows both
alike, and prints the median time per grade's pictures and the bytes they take.
"""

from __future__ import annotations

import argparse
import io
import statistics
import time

import numpy as np
from numpy.typing import NDArray
from PIL import Image

from grader import GradeConfig, load_scene
from grader.engine import Engine
from grader.output.images import encode_png


def pillow_png(pixels: NDArray[np.uint8], level: int) -> bytes:
    out = io.BytesIO()
    Image.fromarray(pixels).save(out, format="PNG", compress_level=level)
    return out.getvalue()


def pictures() -> list[NDArray[np.uint8]]:
    """Every picture of a grade of the reference, decoded back to pixels."""
    scene = load_scene("ggsample10")
    with Engine() as engine:
        outcome = engine.grade(scene.read_shader(scene.reference_shader).encode(), "r.vert", GradeConfig())
    return [np.asarray(Image.open(io.BytesIO(png)).convert("RGB")) for png in outcome.images.values()]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rounds", type=int, default=30)
    args = parser.parse_args()
    images = pictures()
    encoders = {
        "engine (Sub filter, zlib 1)": encode_png,
        "Pillow compress_level=1": lambda p: pillow_png(p, 1),
        "Pillow default (6)": lambda p: pillow_png(p, 6),
    }
    times: dict[str, list[float]] = {name: [] for name in encoders}
    sizes: dict[str, int] = {}
    for _ in range(args.rounds):
        for name, encode in encoders.items():
            start = time.perf_counter()
            made = [encode(image) for image in images]
            times[name].append((time.perf_counter() - start) * 1000.0)
            sizes[name] = sum(len(m) for m in made)
    print(f"{len(images)} pictures of {images[0].shape[1]} × {images[0].shape[0]}, {args.rounds} rounds")
    for name in encoders:
        print(f"{name:<30} median {statistics.median(times[name]):7.1f} ms   {sizes[name] / 1024:7.0f} KiB")


if __name__ == "__main__":
    main()
