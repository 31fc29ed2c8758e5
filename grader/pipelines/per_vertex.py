"""Grade a vertex-stage assignment at every vertex, by transform feedback.

The graded frames and the diagnosis's probes are captured in one pass; the float64
reference, its clip positions and (once drawn) its images are cached per renderer,
angles and sets, so a warm engine computes them once for many submissions.
"""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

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
from grader.pipelines.loop_limit import fail_cut_loops
from grader.pipelines.scoring import score_frames
from grader.pipelines.sets import grades_sh
from grader.reference.effects import VertexInputs, reference_colours
from grader.report import GradeOutcome
from grader.scenes.frames import Frame, graded_frames

Array = NDArray[np.float64]
EXPECTED_CACHE = 8  # reference entries kept per engine (about 15 MB each with images)


@dataclass(eq=False)
class ExpectedFrames:
    """What a correct shader produces for one scene, mesh and list of sets."""

    frames: list[Frame]
    inputs: list[VertexInputs]
    colours: Array  # (frames, vertices, 3)
    clip: Array  # (frames, vertices, 4)
    images: list[Image] | None = None  # drawn on first use
    pngs: dict[int, bytes] = field(default_factory=dict)


class VertexPipeline:
    def __init__(self) -> None:
        self.cache: ReferenceCache[ExpectedFrames] = ReferenceCache(EXPECTED_CACHE)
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
        results = score_frames(
            frames, captured.outputs, captured.positions, expected.colours, expected.clip, config
        )
        record_verdict(run, results, config.tolerance)
        run.timer("scoring")
        if config.diagnose:
            evidence = vertex_evidence(
                scene, run.sets, run.renderer.probe_indices if probes else None, probes, captured,
                expected.colours, expected.inputs, results, config,
            )  # fmt: skip
            evidence.pointers = Pointers(run.source_text, output=scene.output)
            run.report.diagnoses += diagnose(evidence)
            run.timer("diagnosis")
        if run.loop_check:  # before the pictures: a deferred picture step returns early
            fail_cut_loops(run.renderer, scene, run.loop_check, captured.extra, frames, run.report)
            run.timer("loop_check")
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
            count("images:frames", len(frames))
            run.timer("images")
        return outcome(run, pictures)

    def _reference(self, run: GradeRun) -> ExpectedFrames:
        """The graded frames and their reference, computed once per scene, mesh and sets.

        None of it depends on the student: each later grade with the same settings
        reuses the frames, the float64 reference, and (once drawn) its images.
        """
        cached = self.cache.get(run)
        if cached is not None:
            return cached
        config = run.config
        frames = graded_frames(run.scene, run.sets, config.extra_angles, config.image_size)
        inputs = [VertexInputs(run.renderer.mesh, f) for f in frames]
        made = ExpectedFrames(
            frames=frames,
            inputs=inputs,
            colours=np.stack([reference_colours(run.scene, i) for i in inputs]),
            clip=np.stack([i.clip_positions for i in inputs]),
        )
        self.cache.put(run, made)
        return made

    def _pictures(self, run: GradeRun, expected: ExpectedFrames, captured: Captured) -> dict[str, bytes]:
        """Images of every frame, scored; only the course frames' images are shown."""
        frames, renderer = expected.frames, run.renderer
        count = len(frames)
        if expected.images is None:
            tiles = renderer.draw_vertex_colours(
                np.concatenate([captured.positions[:count], expected.clip]),
                np.concatenate([captured.outputs[:count], expected.colours]),
            )
            expected.images = [np.ascontiguousarray(t) for t in tiles[count:]]
            students = tiles[:count]
        else:
            students = renderer.draw_vertex_colours(captured.positions[:count], captured.outputs[:count])
        references = expected.images

        def pictures(k: int) -> tuple[float | None, dict[str, bytes]]:
            error = image_error(students[k], references[k])
            if frames[k].hidden:
                return largest_finite(error), {}
            if k not in expected.pngs:
                expected.pngs[k] = reference_png(references[k])
            made = frame_pictures(k, students[k], expected.pngs[k], error, run.config.tolerance)
            return largest_finite(error), made

        images: dict[str, bytes] = {}
        report = run.report
        for k, (largest, made) in enumerate(self._threads.map(pictures, range(count))):
            report.frames[k] = replace(report.frames[k], image_max_abs_error=largest)
            images.update(made)
        return images
