"""Grade a fragment-stage assignment per pixel.

One atlas of the student's images (the graded frames, then the diagnosis's probes)
and one G-buffer atlas of the same frames are drawn and read back once each; the
float64 reference is evaluated at every covered pixel from the G-buffer's normal
and position, by the scene's effects alone.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from grader.config import DEFAULT_TOLERANCE, GradeConfig
from grader.diagnosis.per_pixel import PixelEvidence, diagnose_pixels
from grader.gpu.gbuffer import GBufferTile, PixelRenderer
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
from grader.pipelines.loop_limit import fail_cut_pixels, fail_endless_pixels
from grader.pipelines.scoring import score_pixels
from grader.reference.effects import PixelInputs, reference_colours, scene_needs
from grader.report import GradeOutcome
from grader.scenes.frames import Frame, graded_frames, make_frame
from grader.scenes.model import Scene

Array = NDArray[np.float64]
PIXEL_CACHE = 2  # entries kept: each holds a G-buffer (about 30 MB at 320 × 240)


@dataclass(eq=False)
class PixelExpected:
    """What a correct shader produces, per pixel, for one scene, mesh, size and sets."""

    frames: list[Frame]
    gbuffer: list[GBufferTile]
    reference: list[Array]


def colour_tolerance(scene: Scene, config: GradeConfig) -> float:
    """The scene's own measured tolerance (docs/scenes.md) unless the caller chose one:
    the default tolerance is measured for per-vertex values, not for sampled maps."""
    if scene.tolerance is not None and config.tolerance == DEFAULT_TOLERANCE:
        return scene.tolerance
    return config.tolerance


def _probes(scene: Scene, first: int, config: GradeConfig) -> dict[str, int]:
    """The probe tiles drawn after the graded frames (from tile `first` on), chosen by
    the inputs the scene's effects read: what the scene does not grade is not probed."""
    needs = scene_needs(scene) if config.diagnose else frozenset()
    wanted = [
        name for name, need in (("sh_zero", "sh_coefficients"), ("dark_maps", "environment")) if need in needs
    ]
    return {name: first + i for i, name in enumerate(wanted)}


class PixelPipeline:
    def __init__(self) -> None:
        # The G-buffer and the reference do not depend on the student: kept per renderer
        # (scene, mesh, size), angles and sets, like the per-vertex reference.
        self.cache: ReferenceCache[PixelExpected] = ReferenceCache(PIXEL_CACHE)

    def forget(self) -> None:
        self.cache.clear()

    def close(self) -> None:
        pass  # nothing runs beside it

    def run(self, run: GradeRun) -> GradeOutcome:
        assert isinstance(run.renderer, PixelRenderer)
        scene, config, sets = run.scene, run.config, run.sets
        known = self.cache.get(run)
        frames = known.frames if known else graded_frames(scene, sets, config.extra_angles, config.image_size)
        probes = _probes(scene, len(frames), config)
        images, cuts = self._draw(run, frames, probes)
        expected = known or self._reference(run, frames)
        run.timer("reference")
        tolerance = colour_tolerance(scene, config)
        gbuffer = expected.gbuffer
        outputs = [images[k][g.mask] for k, g in enumerate(gbuffer)]
        results = [
            score_pixels(f, outputs[k], expected.reference[k], tolerance) for k, f in enumerate(frames)
        ]
        record_verdict(run, results, tolerance, positions_graded=False)
        run.timer("scoring")
        if run.loop_check:  # the fragment shader carries the loop sentinel
            fail_cut_pixels(run.loop_check, cuts[: len(frames)], [g.mask for g in gbuffer], run.report)
            fail_endless_pixels(run.renderer, scene, run.loop_check, frames[0], gbuffer[0].mask, run.report)
            run.timer("loop_check")
        # A cut loop explains the colours: no colour diagnosis after it (one root cause).
        if config.diagnose and "loop_limit" not in run.report.codes:
            first = gbuffer[0].mask
            evidence = PixelEvidence(
                results=results,
                outputs=outputs,
                masks=[g.mask for g in gbuffer],
                tolerance=tolerance,
                sh_zero=images[probes["sh_zero"]][first] if "sh_zero" in probes else None,
                dark_maps=images[probes["dark_maps"]][first] if "dark_maps" in probes else None,
            )
            run.report.diagnoses += diagnose_pixels(evidence)
            run.timer("diagnosis")
        pictures: dict[str, bytes] = {}
        if config.images:
            pictures = _pictures(run, frames, images, expected, tolerance)
            count("images:frames", len(frames))
            run.timer("images")
        return outcome(run, pictures)

    def _draw(
        self, run: GradeRun, frames: list[Frame], probes: dict[str, int]
    ) -> tuple[list[Image], list[NDArray[np.float32]]]:
        """The student's images of the graded frames, then of the probes, and where the
        program carries the loop sentinel, its cut maps (grader.pipelines.loop_limit)."""
        assert isinstance(run.renderer, PixelRenderer)
        drawn = list(frames)
        if "sh_zero" in probes:
            zero = np.zeros_like(frames[0].sh)
            drawn.append(
                make_frame(run.scene, run.sets, 0, frames[0].angle, run.config.image_size, sh_override=zero)
            )
        if "dark_maps" in probes:
            drawn.append(frames[0])
        dark = frozenset({probes["dark_maps"]}) if "dark_maps" in probes else frozenset()
        if run.loop_check:
            images, cuts = run.renderer.draw_frames_and_cuts(run.program, run.arrays, drawn, dark=dark)
        else:
            images, cuts = run.renderer.draw_frames(run.program, run.arrays, drawn, dark=dark), []
        count("capture:pixel_frames", len(drawn))
        run.timer("capture")
        return images, cuts

    def _reference(self, run: GradeRun, frames: list[Frame]) -> PixelExpected:
        assert isinstance(run.renderer, PixelRenderer)
        gbuffer = run.renderer.gbuffer(frames)
        count("gbuffer:frames", len(frames))
        reference = [
            reference_colours(run.scene, PixelInputs(f, g.normals, g.positions))
            for f, g in zip(frames, gbuffer, strict=True)
        ]
        made = PixelExpected(frames, gbuffer, reference)
        self.cache.put(run, made)
        return made


def _pictures(
    run: GradeRun, frames: list[Frame], images: list[Image], expected: PixelExpected, tolerance: float
) -> dict[str, bytes]:
    """The student's image as drawn, the reference painted onto the same pixels, and
    their difference; only the course frames' pictures are shown."""
    pictures: dict[str, bytes] = {}
    report = run.report
    background = np.asarray(run.scene.clear_color[:3], dtype=np.float32)
    for k, frame in enumerate(frames):
        student = images[k]
        ref = np.empty_like(student)
        ref[:] = background
        ref[expected.gbuffer[k].mask] = expected.reference[k]
        error = image_error(student, ref)
        report.frames[k] = replace(report.frames[k], image_max_abs_error=largest_finite(error))
        if not frame.hidden:
            pictures.update(frame_pictures(k, student, reference_png(ref), error, tolerance))
    return pictures
