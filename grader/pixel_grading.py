"""Grade a fragment-stage assignment per pixel.

One atlas of the student's images (the graded frames, then the diagnosis's probes)
and one G-buffer atlas of the same frames are drawn and read back once each; the
float64 reference is evaluated at every covered pixel from the G-buffer's normal
and position, by the scene's effects alone.
"""

from __future__ import annotations

from collections import Counter, OrderedDict
from collections.abc import Callable
from dataclasses import dataclass, replace

import moderngl
import numpy as np
from numpy.typing import NDArray

from grader.capture import ProgramArrays
from grader.coefficients import CoefficientSet
from grader.config import DEFAULT_TOLERANCE, GradeConfig
from grader.effects import PixelInputs, reference_colours, scene_needs
from grader.frames import Frame, graded_frames, make_frame
from grader.images import channel_max, difference_map, encode_png, to_display
from grader.pixel_capture import GBufferTile, PixelRenderer
from grader.pixel_diagnosis import PixelEvidence, diagnose_pixels
from grader.report import GradeOutcome, GradeReport
from grader.scene import Scene
from grader.scoring import rubric_score, score_pixels, submission_passed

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


def grade_pixels(
    program: moderngl.Program,
    arrays: ProgramArrays,
    renderer: PixelRenderer,
    scene: Scene,
    sets: tuple[CoefficientSet, ...],
    report: GradeReport,
    config: GradeConfig,
    timer: Callable[[str], None],
    touched: Counter[str],
    expected: OrderedDict[tuple[object, ...], PixelExpected],
) -> GradeOutcome:
    # The G-buffer and the reference do not depend on the student: kept per renderer
    # (scene, mesh, size), angles and sets, like the per-vertex reference.
    key = (id(renderer), config.extra_angles, tuple((s.name, s.coefficients.tobytes()) for s in sets))
    known = expected.get(key)
    frames = known.frames if known else graded_frames(scene, sets, config.extra_angles, config.image_size)
    probes = _probes(scene, len(frames), config)
    drawn = list(frames)
    if "sh_zero" in probes:
        zero = np.zeros_like(frames[0].sh)
        drawn.append(make_frame(scene, sets, 0, frames[0].angle, config.image_size, sh_override=zero))
    if "dark_maps" in probes:
        drawn.append(frames[0])
    dark = frozenset({probes["dark_maps"]}) if "dark_maps" in probes else frozenset()
    images = renderer.draw_frames(program, arrays, drawn, dark=dark)
    touched["capture:pixel_frames"] += len(drawn)
    timer("capture")
    if known is None:
        gbuffer = renderer.gbuffer(frames)
        touched["gbuffer:frames"] += len(frames)
        reference = [
            reference_colours(scene, PixelInputs(f, g.normals, g.positions, touched))
            for f, g in zip(frames, gbuffer, strict=True)
        ]
        expected[key] = PixelExpected(frames, gbuffer, reference)
        while len(expected) > PIXEL_CACHE:
            expected.popitem(last=False)
    else:
        expected.move_to_end(key)
        gbuffer, reference = known.gbuffer, known.reference
        touched["reference:cached"] += 1
    timer("reference")
    tolerance = colour_tolerance(scene, config)
    outputs = [images[k][g.mask] for k, g in enumerate(gbuffer)]
    results = [score_pixels(f, outputs[k], reference[k], tolerance) for k, f in enumerate(frames)]
    report.frames = results
    report.passed = submission_passed(results, config.position_tolerance)
    report.score = rubric_score(results, config.rubric, config.position_tolerance, positions_graded=False)
    report.status = "graded"
    timer("scoring")
    if config.diagnose:
        first = gbuffer[0].mask
        evidence = PixelEvidence(
            results=results,
            outputs=outputs,
            masks=[g.mask for g in gbuffer],
            tolerance=tolerance,
            sh_zero=images[probes["sh_zero"]][first] if "sh_zero" in probes else None,
            dark_maps=images[probes["dark_maps"]][first] if "dark_maps" in probes else None,
        )
        report.diagnoses += diagnose_pixels(evidence)
        timer("diagnosis")
    pictures: dict[str, bytes] = {}
    if config.images:
        pictures = _pictures(scene, frames, images, gbuffer, reference, report, tolerance)
        touched["images:frames"] += len(frames)
        timer("images")
    return GradeOutcome(report, pictures)


def _pictures(
    scene: Scene,
    frames: list[Frame],
    images: list[NDArray[np.float32]],
    gbuffer: list[GBufferTile],
    reference: list[Array],
    report: GradeReport,
    tolerance: float,
) -> dict[str, bytes]:
    """The student's image as drawn, the reference painted onto the same pixels, and
    their difference; only the course frames' pictures are shown."""
    pictures: dict[str, bytes] = {}
    for k, frame in enumerate(frames):
        student = images[k]
        ref = np.empty_like(student)
        ref[:] = np.asarray(scene.clear_color[:3], dtype=np.float32)
        ref[gbuffer[k].mask] = reference[k]
        error = channel_max(np.abs(student - ref))
        finite = error[np.isfinite(error)]
        report.frames[k] = replace(
            report.frames[k], image_max_abs_error=float(finite.max()) if finite.size else None
        )
        if frame.hidden:
            continue
        pictures[f"student-{k}"] = encode_png(to_display(student))
        pictures[f"reference-{k}"] = encode_png(to_display(ref))
        pictures[f"difference-{k}"] = encode_png(difference_map(error, tolerance))
    report.images = sorted(pictures)
    return pictures
