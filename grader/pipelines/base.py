"""What every pipeline shares: the run it is handed, the reference cache, the verdict
and the picture step.

A pipeline turns a linked program into a scored report.  The per-vertex and the
per-pixel pipelines differ in how they capture the student's values and compute the
reference; they share the cache of references (which never depend on the student),
the pass rule and the score, and how a frame's three pictures are made.
"""

from __future__ import annotations

import time
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Generic, Protocol, TypeVar

import moderngl
import numpy as np
from numpy.typing import NDArray

from grader.config import GradeConfig
from grader.gpu.renderer import ProgramArrays, SceneRenderer
from grader.meter import count
from grader.output.images import channel_max, difference_map, encode_png, to_display
from grader.pipelines.loop_limit import LoopCheck
from grader.pipelines.scoring import rubric_parts, submission_passed
from grader.report import FrameResult, GradeOutcome, GradeReport, course_pictures, picture_name
from grader.scenes.coefficients import CoefficientSet
from grader.scenes.model import Scene
from grader.source.paths import Skip

T = TypeVar("T")
Image = NDArray[np.float32]


@dataclass
class Timer:
    """Adds the milliseconds since the last call to the named stage of a report."""

    timings: dict[str, float]
    start: float = field(default_factory=time.perf_counter)
    listener: Callable[[str], None] | None = None  # told each stage that ended (the pool's watch)

    def __call__(self, stage: str) -> None:
        now = time.perf_counter()
        self.timings[stage] = self.timings.get(stage, 0.0) + (now - self.start) * 1000.0
        self.start = now
        if self.listener is not None:
            self.listener(stage)


@dataclass
class GradeRun:
    """One grade of one linked program: everything a pipeline reads and fills in."""

    program: moderngl.Program
    arrays: ProgramArrays
    renderer: SceneRenderer
    scene: Scene
    sets: tuple[CoefficientSet, ...]
    report: GradeReport
    config: GradeConfig
    timer: Callable[[str], None]
    source_text: str = ""  # the student's decoded file: the diagnosis points at its lines
    loop_check: LoopCheck | None = None  # the program carries the loop sentinel
    # The program first writes a sentinel into the output (grader.source.paths): where
    # the tree says a path may skip writing it, and there.
    output_skip: Skip | None = None
    # Staged (verdict first): the pipeline leaves its pictures to `pending`, which the
    # engine calls after the report has been sent.
    defer_pictures: bool = False
    pending: Callable[[], dict[str, bytes]] | None = None
    compiler_text: str = ""  # the text the driver compiled (grader.source.decode)


class Pipeline(Protocol):
    """Captures a program's output, scores it against the reference, diagnoses, draws."""

    def run(self, run: GradeRun) -> GradeOutcome: ...

    def forget(self) -> None:
        """Drop every cached reference."""

    def close(self) -> None:
        """Stop what the pipeline runs beside the engine (threads)."""


class ReferenceCache(Generic[T]):
    """The most recently used references, keyed by renderer (scene, mesh, size), the
    extra angles and the sets: none of it depends on the student.  A pipeline may key
    by part of the run's sets (the per-vertex one: the course's, without the hidden
    sets that each submission draws anew)."""

    def __init__(self, size: int) -> None:
        self.size = size
        self._entries: OrderedDict[tuple[object, ...], T] = OrderedDict()

    @staticmethod
    def key(run: GradeRun, sets: tuple[CoefficientSet, ...] | None = None) -> tuple[object, ...]:
        # A renderer is one scene, mesh and image size, and lives as long as the engine.
        chosen = run.sets if sets is None else sets
        named = tuple((s.name, s.coefficients.tobytes()) for s in chosen)
        return (id(run.renderer), run.config.extra_angles, named)

    def get(self, run: GradeRun, sets: tuple[CoefficientSet, ...] | None = None) -> T | None:
        key = self.key(run, sets)
        found = self._entries.get(key)
        if found is not None:
            self._entries.move_to_end(key)
            count("reference:cached")
        return found

    def put(self, run: GradeRun, entry: T, sets: tuple[CoefficientSet, ...] | None = None) -> None:
        self._entries[self.key(run, sets)] = entry
        while len(self._entries) > self.size:
            self._entries.popitem(last=False)

    def clear(self) -> None:
        self._entries.clear()


def record_verdict(
    run: GradeRun, results: list[FrameResult], tolerance: float, positions_graded: bool = True
) -> None:
    """The frames, the tolerances they were judged by, the pass rule and the rubric's
    parts and score, written into the report."""
    config, report = run.config, run.report
    report.frames = results
    report.tolerance = tolerance
    report.position_tolerance = config.position_tolerance if positions_graded else None
    report.passed = submission_passed(results, config.position_tolerance)
    report.score_parts = rubric_parts(
        results, config.rubric, config.position_tolerance, positions_graded=positions_graded
    )
    report.score = round(sum(p.points for p in report.score_parts), 2)
    report.status = "graded"
    report.pictures = course_pictures(results)


def largest_finite(error: NDArray[np.float32]) -> float | None:
    largest = np.fmax.reduce(error, axis=None)  # passes over NaN; finite unless inf is there
    if np.isfinite(largest):
        return float(largest)
    finite = error[np.isfinite(error)]
    return float(finite.max()) if finite.size else None


def frame_pictures(
    k: int, student: Image, reference_png: bytes, error: NDArray[np.float32], tolerance: float
) -> dict[str, bytes]:
    """Frame k's three pictures, by the names a report lists."""
    return {
        picture_name("student", k): encode_png(to_display(student)),
        picture_name("reference", k): reference_png,
        picture_name("difference", k): encode_png(difference_map(error, tolerance)),
    }


def image_error(student: Image, reference: Image) -> NDArray[np.float32]:
    return channel_max(np.abs(student - reference))


def reference_png(reference: Image) -> bytes:
    return encode_png(to_display(reference))


def outcome(run: GradeRun, pictures: dict[str, bytes]) -> GradeOutcome:
    run.report.images = sorted(pictures)
    return GradeOutcome(run.report, pictures)
