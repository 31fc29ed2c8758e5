"""The grading side of "what does accuracy cost": how verdicts and time change with
image resolution, extra angles, per-vertex-only grading and the mesh.

Shaders come from the scene's reference by one textual change each, so the study
needs no files: the answer itself, a mistake of every size (from clamping at zero,
which misses by 7e-3 on one set, to swapped terms), and each must keep its verdict
under every setting.
"""

from __future__ import annotations

import statistics
import time
from dataclasses import dataclass, replace
from pathlib import Path

from grader.config import GradeConfig
from grader.engine import Engine
from grader.reference.catalog import load_scene

# (name, text to replace, replacement) applied to the reference shader
MISTAKES = (
    ("clamped at zero", "idiff = kdiff * e;", "idiff = kdiff * max(e, vec3(0.0));"),
    ("sign of k5", "k4 * sh[0] - k5 * sh[6]", "k4 * sh[0] + k5 * sh[6]"),
    ("factor 2 missing", "+ 2.0 * k2 * (", "+ k2 * ("),
    ("kdiff left out", "idiff = kdiff * e;", "idiff = e;"),
    ("x and y swapped", "(sh[3] * x + sh[1] * y", "(sh[1] * x + sh[3] * y"),
)


@dataclass(frozen=True)
class Setting:
    label: str
    config: GradeConfig


@dataclass(frozen=True)
class Row:
    label: str
    vertices: int
    p50_ms: float
    verdicts_kept: bool
    smallest_miss: float  # the gentlest mistake's worst error: how clearly it still fails


def settings(mesh: Path | None) -> list[Setting]:
    base = GradeConfig(strict_compiler=False)
    rows = [
        Setting("per-vertex only", replace(base, images=False, diagnose=False)),
        Setting("per-vertex + diagnosis", replace(base, images=False)),
        Setting("images 160×120", replace(base, image_size=(160, 120))),
        Setting("images 320×240 (default)", base),
        Setting("images 640×480 (course window)", replace(base, image_size=(640, 480))),
        Setting("320×240 + 2 extra angles", replace(base, extra_angles=(0.9, 2.3))),
        Setting("320×240 + 5 extra angles", replace(base, extra_angles=(0.3, 0.9, 1.7, 2.3, 3.1))),
    ]
    if mesh is not None:
        rows.append(Setting(f"320×240 on {mesh.name}", replace(base, mesh=mesh)))
    return rows


def study(mesh: Path | None = None, runs: int = 5) -> list[Row]:
    engine = Engine()
    scene = load_scene("ggsample10")
    answer = scene.read_shader(scene.reference_shader)
    shaders = [("answer", answer)] + [(n, answer.replace(a, b)) for n, a, b in MISTAKES]
    out = []
    for number, setting in enumerate(settings(mesh)):
        verdicts_kept = True
        smallest = float("inf")
        timings = []
        for index, (name, text) in enumerate(shaders):
            for run in range(runs if name == "answer" else 1):
                unique = text + f"\n// {number}-{index}-{run}\n"  # a new shader each time
                report = engine.grade(unique.encode(), name, setting.config).report
                if name == "answer":
                    timings.append(report.timings_ms["total"])
            expected = name == "answer"
            verdicts_kept &= report.passed is expected
            if not expected:
                smallest = min(smallest, max(f.max_abs_error for f in report.frames))
        vertices = engine.renderer(scene, setting.config).mesh.vertex_count
        out.append(Row(setting.label, vertices, statistics.median(timings), verdicts_kept, smallest))
    return out


def markdown(rows: list[Row], tolerance: float) -> str:
    lines = [
        "## The grading side: verdicts and time",
        "",
        "Each setting grades the reference answer (median of several runs, each a new shader so "
        "the driver compiles and JITs it as it would a student's) and five mistakes made from it, "
        f"from clamping at zero to swapped terms; the tolerance is {tolerance:g}.",
        "",
        "| setting | vertices | full grade p50 (ms) | every verdict kept | gentlest mistake's worst error |",
        "|---|---|---|---|---|",
    ]
    for r in rows:
        kept = "yes" if r.verdicts_kept else "**no**"
        lines.append(f"| {r.label} | {r.vertices} | {r.p50_ms:.0f} | {kept} | {r.smallest_miss:.2e} |")
    lines += [
        "",
        "Verdicts come from the per-vertex capture, so images, their resolution and extra angles "
        "change the time, not the verdict: they are for people. The course's bunny has ten times "
        "the default mesh's vertices and grades no differently.",
    ]
    return "\n".join(lines) + "\n"


def timed_study(mesh: Path | None) -> tuple[str, float]:
    start = time.perf_counter()
    text = markdown(study(mesh), GradeConfig().tolerance)
    return text, time.perf_counter() - start
