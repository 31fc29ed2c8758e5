"""Grade a vertex-stage assignment at every vertex, by transform feedback.

The graded frames and the diagnosis's probes are captured in one pass; the float64
reference of the course's frames, its clip positions and (once drawn) its images are
cached per renderer, angles and course sets, so a warm engine computes them once for
many submissions; each submission's hidden sets add only their coefficients' part.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from grader.config import GradeConfig
from grader.diagnosis.evidence import probe_frames, vertex_evidence
from grader.diagnosis.per_vertex import diagnose
from grader.diagnosis.pointers import Pointers
from grader.gpu.renderer import Captured
from grader.meter import count
from grader.pipelines.base import (
    GradeRun,
    Image,
    ReferenceCache,
    frame_pictures,
    image_error,
    largest_finite,
    outcome,
    record_verdict,
    reference_png,
)
from grader.pipelines.far_side import with_worst_views
from grader.pipelines.hidden_sets import grades_sh
from grader.pipelines.loop_limit import fail_cut_loops, fail_endless_loops
from grader.pipelines.output_paths import fail_unwritten, fail_unwritten_elsewhere
from grader.pipelines.scoring import score_frames
from grader.pipelines.zeros import zero_warnings
from grader.reference.effects import VertexInputs, reference_colours
from grader.report import Diagnosis, FrameResult, GradeOutcome
from grader.scenes.frames import Frame, graded_frames
from grader.source.uniform_alias import passed_uniform

Array = NDArray[np.float64]
EXPECTED_CACHE = 8  # reference entries kept per engine (about 15 MB each with images)


@dataclass(eq=False)
class CourseReference:
    """What a correct shader produces for the frames of the course's and the
    instructor's sets, for one scene, mesh and list of those sets: the same for every
    submission, so it is computed once and cached."""

    inputs: list[VertexInputs]
    colours: Array  # (course frames, vertices, 3)
    clip: Array  # (course frames, vertices, 4)
    images: list[Image] | None = None  # drawn on first use
    pngs: dict[int, bytes] = field(default_factory=dict)  # by place in `inputs`


@dataclass(eq=False)
class ExpectedFrames:
    """One grade's reference, in the order of its frames: the cached course frames' and
    the frames of the hidden sets this submission drew, computed for it.  The two parts
    stay apart (on the bunny a stacked copy of all frames cost 9 ms a grade); `colours`
    stacks them for the consumers that read every frame at once."""

    frames: list[Frame]
    inputs: list[VertexInputs]
    course: CourseReference
    places: list[int | None]  # each frame's place in `course`; None for a hidden frame
    hidden_colours: Array  # (hidden frames, vertices, 3), in the order of `frames`
    hidden_clip: Array  # (hidden frames, vertices, 4)

    @cached_property
    def shown(self) -> list[int]:
        """The course frames' numbers, in their order in `course`."""
        return [k for k, place in enumerate(self.places) if place is not None]

    @cached_property
    def hidden(self) -> list[int]:
        """The hidden frames' numbers, in their order in `hidden_colours`."""
        return [k for k, place in enumerate(self.places) if place is None]

    def parts(self) -> list[tuple[list[int], Array, Array]]:
        """(frame numbers, their colours, their clip positions) for the course frames and
        for the hidden ones, leaving out a part without frames."""
        course = (self.shown, self.course.colours, self.course.clip)
        hidden = (self.hidden, self.hidden_colours, self.hidden_clip)
        return [part for part in (course, hidden) if part[0]]

    @cached_property
    def colours(self) -> Array:  # (frames, vertices, 3)
        stacked = np.empty((len(self.frames), *self.course.colours.shape[1:]))
        stacked[self.shown], stacked[self.hidden] = self.course.colours, self.hidden_colours
        return stacked


class VertexPipeline:
    def __init__(self) -> None:
        self.cache: ReferenceCache[CourseReference] = ReferenceCache(EXPECTED_CACHE)
        # numpy and zlib release the GIL: the frames' pictures are made on two threads.
        self._threads = ThreadPoolExecutor(max_workers=2, thread_name_prefix="grader-images")

    def forget(self) -> None:
        self.cache.clear()

    def close(self) -> None:
        self._threads.shutdown()

    def run(self, run: GradeRun) -> GradeOutcome:
        scene, config = run.scene, run.config
        expected = self._reference(run)
        frames = expected.frames
        probes = []
        if config.diagnose and grades_sh(scene):
            probes = probe_frames(scene, run.sets, frames[0].angle, config, run.program)
        run.timer("reference")
        extra = 1 if run.loop_check else 0  # the loop sentinel's output (grader.source.loops)
        captured = run.renderer.capture(run.program, frames, run.arrays, probes, extra)
        count("capture:vertex_frames", len(frames))
        count("capture:probe_frames", len(probes))
        run.timer("capture")
        results = _score(expected, captured, config)
        results = with_worst_views(
            frames, results, run.renderer.mesh, captured.outputs, expected.course.colours, expected.shown
        )
        record_verdict(run, results, config.tolerance)
        run.timer("scoring")
        # One root cause, one error: a loop the driver cut (or would hang on) explains the
        # output's numbers, so neither the unwritten-output check nor the colour diagnosis
        # runs after it; before the pictures, since a deferred picture step returns early.
        if run.loop_check:
            fail_cut_loops(run.renderer, scene, run.loop_check, captured.extra, frames, run.report)
            fail_endless_loops(run.renderer, scene, run.loop_check, frames, run.report)
            run.timer("loop_check")
        looped = "loop_limit" in run.report.codes
        skip = run.output_skip
        skipped = looped or (
            skip is not None
            and (
                fail_unwritten(skip, captured.outputs, len(frames), run.report)
                or fail_unwritten_elsewhere(
                    skip, run.renderer, run.program, run.arrays, frames[0], run.report, 7 + extra
                )
            )
        )
        if not looped:  # what GLSL leaves undefined on some vertices: warnings
            run.report.diagnoses += zero_warnings(run.renderer, scene, run.compiler_text, frames)
        if config.diagnose and not skipped:
            evidence = vertex_evidence(
                scene, run.sets, run.renderer.probe_indices if probes else None, probes, captured,
                lambda: expected.colours, expected.inputs, results, config,
            )  # fmt: skip
            evidence.pointers = Pointers(
                run.source_text, uniform=passed_uniform(run.source_text, "sh"), output=scene.output
            )
            run.report.diagnoses += diagnose(evidence)
            run.timer("diagnosis")
        if config.diagnose and not run.report.passed:
            run.report.diagnoses = _causes_named(run.report.diagnoses, run.source_text, scene.output)
            if config.repair and probes and not skipped:
                run.report.diagnoses = _repaired(run, expected, captured)
                run.timer("repair")
            if config.values and probes and not skipped:
                run.report.diagnoses = _traced(run, expected, captured)
                run.timer("values")
        pictures: dict[str, bytes] = {}
        if config.images and run.defer_pictures:
            # Verdict first: the captured values and the cached reference wait in the
            # worker, and the pictures are drawn from them once the report is out.
            run.pending = lambda: self._pictures(run, expected, captured)
            run.report.images = sorted(
                f"{kind}-{k}" for k, f in enumerate(frames) if not f.hidden
                for kind in ("student", "reference", "difference")
            )  # fmt: skip
            return GradeOutcome(run.report, {})
        if config.images:
            pictures = self._pictures(run, expected, captured)
            run.timer("images")
        return outcome(run, pictures)

    def _reference(self, run: GradeRun) -> ExpectedFrames:
        """The graded frames and their reference.

        The course frames' part does not depend on the student: computed once per scene,
        mesh and course sets, with (once drawn) its images.  The hidden sets are drawn
        per submission, so their frames' part (nine coefficients over the mesh, on the
        course frames' geometry) is computed for each grade.
        """
        config = run.config
        frames = graded_frames(run.scene, run.sets, config.extra_angles, config.image_size)
        course_sets = tuple(s for s in run.sets if not s.hidden)
        course = self.cache.get(run, course_sets)
        if course is None:
            course = self._course(run, [f for f in frames if not f.hidden])
            self.cache.put(run, course, course_sets)
        places: list[int | None] = []
        for frame in frames:
            places.append(None if frame.hidden else sum(p is not None for p in places))
        hidden = {k: _hidden_inputs(run, course, frames[k]) for k, p in enumerate(places) if p is None}
        inputs = [hidden[k] if p is None else course.inputs[p] for k, p in enumerate(places)]
        vertices = course.colours.shape[1]
        hidden_colours = np.empty((len(hidden), vertices, 3))
        hidden_clip = np.empty((len(hidden), vertices, 4))
        for row, made in enumerate(hidden.values()):
            hidden_colours[row] = reference_colours(run.scene, made)
            hidden_clip[row] = made.clip_positions
        count("reference:hidden_frames", len(hidden))
        return ExpectedFrames(frames, inputs, course, places, hidden_colours, hidden_clip)

    def _course(self, run: GradeRun, frames: list[Frame]) -> CourseReference:
        count("reference:course")
        inputs = [VertexInputs(run.renderer.mesh, f) for f in frames]
        return CourseReference(
            inputs=inputs,
            colours=np.stack([reference_colours(run.scene, i) for i in inputs]),
            clip=np.stack([i.clip_positions for i in inputs]),
        )

    def _pictures(self, run: GradeRun, expected: ExpectedFrames, captured: Captured) -> dict[str, bytes]:
        """The course frames' pictures, and their image errors into the report.

        A hidden frame is never pictured, whether the report waits for the pictures or
        not: its pictures are never shown, its grade is per vertex, and on the default
        mesh its tiles were 8 of 28 drawn and read back (a third of the picture step)."""
        course, shown = expected.course, expected.shown
        clips, colours = captured.positions[shown], captured.outputs[shown]
        if course.images is None:
            # The student's tiles first, then the reference's until its images are kept,
            # each always in the same place (the rasterizer's rounding depends on it).
            clips = np.concatenate([clips, course.clip])
            colours = np.concatenate([colours, course.colours])
        tiles = run.renderer.draw_vertex_colours(clips, colours)
        count("images:frames", len(shown))
        students = tiles[: len(shown)]
        if course.images is None:
            course.images = [np.ascontiguousarray(tile) for tile in tiles[len(shown) :]]
        references = course.images

        def pictures(place: int) -> tuple[float | None, dict[str, bytes]]:
            error = image_error(students[place], references[place])
            if place not in course.pngs:
                course.pngs[place] = reference_png(references[place])
            k = shown[place]
            made = frame_pictures(k, students[place], course.pngs[place], error, run.config.tolerance)
            return largest_finite(error), made

        images: dict[str, bytes] = {}
        report = run.report
        for k, (largest, made) in zip(shown, self._threads.map(pictures, range(len(shown))), strict=True):
            report.frames[k] = replace(report.frames[k], image_max_abs_error=largest)
            images.update(made)
        return images


def _causes_named(diagnoses: list[Diagnosis], text: str, output: str) -> list[Diagnosis]:
    """A failing grade's diagnoses, one root cause first (a sum started from an undefined
    value explains a whole-output finding), every error naming the expression on its line."""
    from grader.diagnosis.program import name_expressions
    from grader.diagnosis.proven_right import off_proven_lines
    from grader.diagnosis.undefined_start import undefined_start

    pointers = Pointers(text, uniform=passed_uniform(text, "sh"), output=output)
    named = name_expressions(undefined_start(diagnoses, text, pointers.uniform, output), pointers)
    return off_proven_lines(named, text)


def _repaired(run: GradeRun, expected: ExpectedFrames, captured: Captured) -> list[Diagnosis]:
    """The main line where a small edit repairs the program (`grader.repair`), never one
    the program proves right: a repair can also change a slide constant defined under its
    own name (`c3 = 0.743125` made k5 repairs `c3 * sh[6] * (3.0 * z * z - 1.0)`), which
    the student must not edit (`grader.diagnosis.proven_right`)."""
    from grader.diagnosis.proven_right import off_proven_lines
    from grader.repair.locate import choose_sample, located_by_repair

    renderer = run.renderer
    sample = choose_sample(expected.frames, renderer.probe_indices, expected.colours, captured.outputs)
    diagnoses, tolerance = run.report.diagnoses, run.config.tolerance
    try:
        repaired = located_by_repair(diagnoses, renderer, run.compiler_text, sample, tolerance)
    except RecursionError:  # a pathologically nested source: the reader's lines stand
        return diagnoses
    return off_proven_lines(repaired, run.source_text)


def _traced(run: GradeRun, expected: ExpectedFrames, captured: Captured) -> list[Diagnosis]:
    """The main line where the statements' values go wrong (`grader.values`), on the
    graded frame that fails most."""
    from grader.values.locate import located_by_values

    error = np.abs(captured.outputs.astype(np.float64) - expected.colours)
    worst = int(np.argmax(np.where(np.isfinite(error), error, np.inf).max(axis=(1, 2))))
    diagnoses = run.report.diagnoses
    try:
        frame, reference = expected.frames[worst], expected.colours[worst]
        return located_by_values(diagnoses, run.renderer, run.compiler_text, frame, reference)
    except RecursionError:  # a pathologically nested source: the reader's lines stand
        return diagnoses


def _score(expected: ExpectedFrames, captured: Captured, config: GradeConfig) -> list[FrameResult]:
    """Every frame scored, the course frames against the cached reference and the hidden
    ones against theirs, each part in one pass."""
    results: dict[int, FrameResult] = {}
    for ks, colours, clip in expected.parts():
        # Consecutive frames (the usual course part) are read in place, not copied.
        rows: slice | list[int] = slice(ks[0], ks[-1] + 1) if ks == list(range(ks[0], ks[-1] + 1)) else ks
        frames = [expected.frames[k] for k in ks]
        scored = score_frames(frames, captured.outputs[rows], captured.positions[rows], colours, clip, config)
        results.update(zip(ks, scored, strict=True))
    return [results[k] for k in range(len(expected.frames))]


def _hidden_inputs(run: GradeRun, course: CourseReference, frame: Frame) -> VertexInputs:
    """A hidden frame's inputs: the course frame's at the same angle, shaded with the
    hidden set (its geometry shared), or inputs of its own where no course frame has its
    matrices."""
    for known in course.inputs:
        if known.frame.angle == frame.angle:
            return known.shaded_with(frame)
    return VertexInputs(run.renderer.mesh, frame)
