"""Verdict first against a naive image-diff grader, on the course's bunny, side by side.

The naive grader is what a grader without per-vertex capture would do: compile the
student's shader, render it and the reference shader at 640 × 480 for the 14 graded
frames (10 course sets, 4 hidden), read both back and compare them pixel by pixel
against the tolerance.  Its GL context is warm and the reference program compiled
once (only the student's is new), so it pays for rendering and comparing, not setup.

The service is measured as a student meets it: `POST /api/submissions?wait=true`
over HTTP on a live service grading on the bunny (`GRADER_MESH`), until the answer
with the verdict and diagnoses; then until the pictures are there (the first
difference image, whose route waits for the worker's picture step); then until the
result page's large comparison is served (three WebPs made from those PNGs on request).
The requests go through one `httpx.Client`, as a browser's go through one browser: each
still opens a connection of its own (no keep-alive), but none pays for a client made
anew, which `httpx.post` does, loading the CA bundle into an SSL context for a plain
http:// request (20 to 40 ms here, measured before the service had the request).
The engine's own verdict is the third: `Engine.grade` in this process, on the same
source and mesh, with the service's settings less the pictures (what a worker computes
before the verdict is stored); upload-to-verdict over it is what the service adds
(the HTTP request, storage, the hand-over to a worker and back).  The three run in
turn, round after round, on the same machine, so load affects them alike.  The
service's part is also read off each upload alone: its time to the answer less the
worker's own `timings_ms.total` in the report it answered (`service_part_ms`), which
no difference between this process's engine and the worker's moves.

    python benchmarks/bench_verdict_first.py --mesh ../shared/ggsample10/bunny.obj --rounds 15

With `--against CHECKOUT` (another commit's tree) a second service runs from there, and
each round uploads to it too, the two services in turn (which first alternates round
by round): an A/B of the service's path in one run, on the same machine's minute.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace
from pathlib import Path
from typing import Any

import httpx
import numpy as np
from threadpoolctl import threadpool_limits

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from benchmarks.benchlib import Service, machine, percentile  # noqa: E402
from grader import GradeConfig, decode_shader, load_scene  # noqa: E402
from grader.engine import Engine  # noqa: E402
from grader.pipelines.sets import coefficient_sets  # noqa: E402
from grader.scenes.frames import graded_frames  # noqa: E402
from grader.source.compile import compile_shader  # noqa: E402

NAIVE_SIZE = (640, 480)


class NaiveImageDiff:
    """Render both shaders at 640 × 480 for the graded frames, compare every pixel."""

    def __init__(self, mesh: Path, tolerance: float) -> None:
        self.engine = Engine()
        self.scene = load_scene("ggsample10")
        self.config = replace(GradeConfig(mesh=mesh), image_size=NAIVE_SIZE)
        self.renderer = self.engine.renderer(self.scene, self.config)
        self.frames = graded_frames(self.scene, coefficient_sets(self.scene, self.config), (), NAIVE_SIZE)
        reference = self.scene.read_shader(self.scene.reference_shader).encode()
        self.reference = self._program(reference)
        self.tolerance = tolerance

    def _program(self, data: bytes) -> Any:
        compiled = compile_shader(self.engine.ctx, decode_shader(data, max_bytes=len(data) + 1), self.scene)
        assert compiled.program is not None, compiled.log
        return compiled.program

    def grade(self, data: bytes) -> bool:
        program = self._program(data)
        arrays = self.renderer.vertex_arrays(program)
        reference_arrays = self.renderer.vertex_arrays(self.reference)
        try:
            passed = True
            for start in range(0, len(self.frames), 7):  # the atlas holds a few 640 × 480 tiles
                chunk = self.frames[start : start + 7]
                own = self.renderer.draw_images(program, arrays, chunk)
                ref = self.renderer.draw_images(self.reference, reference_arrays, chunk)
                passed &= all(
                    float(np.abs(a - b).max()) <= self.tolerance for a, b in zip(own, ref, strict=True)
                )
            return passed
        finally:
            arrays.release()
            reference_arrays.release()
            program.release()


def upload(client: httpx.Client, service: Service, data: bytes) -> tuple[float, float, float, dict[str, Any]]:
    """(ms to the verdict, ms to the first difference picture, ms to the result page's
    large comparison of the first set (yours, the reference, the difference: the WebPs
    the page shows first, asked for together as a browser does), the report)."""
    started = time.perf_counter()
    response = client.post(
        f"{service.url}/api/submissions?wait=true", files={"file": ("ggsample10.vert", data)}, timeout=120
    )
    verdict = (time.perf_counter() - started) * 1000.0
    report: dict[str, Any] = response.json()
    api = f"{service.url}/api/submissions/{report['id']}/images"
    picture = client.get(f"{api}/difference-0.png", timeout=120)
    assert picture.status_code == 200, picture.text
    pictures = (time.perf_counter() - started) * 1000.0
    with ThreadPoolExecutor(3) as browser:
        shown = list(
            browser.map(
                lambda kind: client.get(f"{api}/{kind}-0.webp?size=320", timeout=120),
                ("student", "reference", "difference"),
            )
        )
    assert all(r.status_code == 200 for r in shown)
    return verdict, pictures, (time.perf_counter() - started) * 1000.0, report


def summary(values: list[float]) -> dict[str, float]:
    return {
        "p50": round(statistics.median(values), 1),
        "p90": round(percentile(values, 90), 1),
        "min": round(min(values), 1),
    }


def measure(
    client: httpx.Client, services: list[Service], naive: NaiveImageDiff, correct: bytes, args: Any
) -> dict[str, Any]:
    """The rounds: the naive grader, the engine's verdict, then an upload to each service
    (in turn; with two, which goes first alternates), each round a new source."""
    for k in range(3):  # warm: both workers' references, the naive grader's context
        for service in services:
            upload(client, service, correct + f"\n// warm {k}\n".encode())
        naive.grade(correct + f"\n// warm {k}\n".encode())
    verdict_config = GradeConfig(mesh=args.mesh.resolve(), images=False)
    naive_ms, engine_ms = [], []
    verdict_ms: list[list[float]] = [[] for _ in services]
    pictures_ms: list[list[float]] = [[] for _ in services]
    comparison_ms: list[list[float]] = [[] for _ in services]
    part_ms: list[list[float]] = [[] for _ in services]  # the upload less the worker's own grade
    for k in range(args.rounds):
        source = correct + f"\n// round {k}\n".encode()  # a new file each time, as students send
        started = time.perf_counter()
        assert naive.grade(source)
        naive_ms.append((time.perf_counter() - started) * 1000.0)
        started = time.perf_counter()
        outcome = naive.engine.grade(source, "ggsample10.vert", verdict_config)
        engine_ms.append((time.perf_counter() - started) * 1000.0)
        assert outcome.report.passed
        order = range(len(services)) if k % 2 == 0 else reversed(range(len(services)))
        for side in order:
            verdict, pictures, comparison, report = upload(client, services[side], source)
            assert report["passed"] and report["score"] == 100.0
            verdict_ms[side].append(verdict)
            part_ms[side].append(verdict - float(report["timings_ms"]["total"]))
            pictures_ms[side].append(pictures)
            comparison_ms[side].append(comparison)

    def served(side: int) -> dict[str, Any]:
        verdict = statistics.median(verdict_ms[side])
        return {
            "upload_wait_true_ms": summary(verdict_ms[side]),
            "service_part_ms": summary(part_ms[side]),
            "upload_to_pictures_ms": summary(pictures_ms[side]),
            "upload_to_page_comparison_ms": summary(comparison_ms[side]),
            "speedup_p50": round(statistics.median(naive_ms) / verdict, 2),
            "upload_over_engine_p50": round(verdict / statistics.median(engine_ms), 2),
        }

    figures: dict[str, Any] = {
        "rounds": args.rounds,
        "engine_blas_threads": "one" if args.one_blas_thread else "OpenBLAS's default",
        "mesh": args.mesh.name,
        "naive_image_diff_ms": summary(naive_ms),
        "engine_verdict_ms": summary(engine_ms),
        **served(0),
        "load_average_1min": round(os.getloadavg()[0], 2),
    }
    if len(services) > 1:
        figures["against"] = {"checkout": str(args.against), **served(1)}
    return figures


def main() -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--mesh", type=Path, default=ROOT.parent / "shared" / "ggsample10" / "bunny.obj")
    parser.add_argument("--rounds", type=int, default=15)
    parser.add_argument("--json", type=Path, help="write the figures here too")
    parser.add_argument("--against", type=Path, help="another checkout: its service measured in turn")
    parser.add_argument(
        "--one-blas-thread",
        action="store_true",
        help="hold this process's BLAS to one thread, as the pool's workers are (the engine's "
        "verdict on the same terms as the service's)",
    )
    args = parser.parse_args()
    if args.one_blas_thread:
        threadpool_limits(1)
    if not args.mesh.exists():
        raise SystemExit(f"no mesh at {args.mesh} (the course's bunny.obj)")
    correct = (ROOT / "examples" / "ggsample10.vert").read_bytes()
    described = machine()  # the load before the services start
    naive = NaiveImageDiff(args.mesh.resolve(), GradeConfig().tolerance)
    roots = [ROOT] if args.against is None else [ROOT, args.against.resolve()]
    with tempfile.TemporaryDirectory() as data_dir:
        for k in range(len(roots)):
            (Path(data_dir) / str(k)).mkdir()
        services = [
            Service(root, Path(data_dir) / str(k), GRADER_MESH=str(args.mesh.resolve()), GRADER_WORKERS="2")
            for k, root in enumerate(roots)
        ]
        try:
            # one client for every request, as a browser; a new connection for each
            with httpx.Client(limits=httpx.Limits(max_keepalive_connections=0)) as client:
                figures = {"machine": described, **measure(client, services, naive, correct, args)}
        finally:
            for service in services:
                service.stop()
    print(json.dumps(figures, indent=2))
    if args.json:
        args.json.write_text(json.dumps(figures, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
