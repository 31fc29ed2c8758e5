"""Per-frame error measures, the pass rule and the rubric's score."""

from __future__ import annotations

from dataclasses import fields

import numpy as np
from numpy.typing import NDArray

from grader.config import DEFAULT_POSITION_TOLERANCE, GradeConfig, Rubric
from grader.report import FrameResult, GradeReport, ScorePart
from grader.scenes.frames import Frame
from grader.text import Text

# float32 rounding grows with the coefficients (a correct shader's worst error measured
# at about 1.5e-6 x the largest |coefficient|: 1.5e-5 at 10, 1.3e-2 at 9000), and so does
# every mistake's.  Up to the course's magnitudes (below 10) the tolerance is the absolute
# one; beyond, it grows with the set, keeping both margins (docs/grading.md).
COURSE_COEFFICIENT_SCALE = 10.0


def frame_tolerance(tolerance: float, frame: Frame) -> float:
    """The colour tolerance of `frame`: `tolerance`, scaled by its set's largest |coefficient|
    over `COURSE_COEFFICIENT_SCALE` when that is above 1."""
    coefficients = frame.sh[:9]
    largest = float(np.abs(coefficients).max()) if coefficients.size else 0.0
    if not np.isfinite(largest):
        return tolerance
    return tolerance * max(1.0, largest / COURSE_COEFFICIENT_SCALE)


def _rgb(values: NDArray[np.float64]) -> tuple[float, float, float]:
    return (float(values[0]), float(values[1]), float(values[2]))


def _frame_result(
    frame: Frame,
    out: NDArray[np.float64],
    reference: NDArray[np.float64],
    finite: NDArray[np.bool_] | np.bool_,
    position_error: float,
    tolerance: float,
) -> FrameResult:
    """Errors on unclamped values: what the shader computed, before the display clamps it."""
    non_finite = int((~finite).sum())
    error = np.abs(out[finite] - reference[finite])
    if error.size:
        max_rgb, rms_rgb = error.max(axis=0), np.sqrt((error**2).mean(axis=0))
    else:
        max_rgb = rms_rgb = np.full(3, np.inf)
    max_error = float(max_rgb.max())
    # A frame passes on its colours; gl_Position is judged apart (the rubric's
    # "positions" part), so a shader that only moves vertices is told exactly that.
    return FrameResult(
        set=frame.label,
        set_index=frame.set_index,
        hidden=frame.hidden,
        angle=frame.angle,
        max_abs_error=max_error,
        max_abs_error_rgb=_rgb(max_rgb),
        rms_error=float(np.sqrt((rms_rgb**2).mean())),
        rms_error_rgb=_rgb(rms_rgb),
        non_finite=non_finite,
        position_error=position_error,
        passed=non_finite == 0 and max_error <= frame_tolerance(tolerance, frame),
    )


def score_frame(
    frame: Frame,
    output: NDArray[np.float32],
    position: NDArray[np.float32],
    reference: NDArray[np.float64],
    reference_clip: NDArray[np.float64],
    config: GradeConfig,
) -> FrameResult:
    """A per-vertex frame: colours and gl_Position at every vertex."""
    out = output.astype(np.float64)
    placed = np.isfinite(position).all(axis=1)
    finite = np.isfinite(out).all(axis=1) & placed
    w = np.maximum(np.abs(reference_clip[:, 3:4]), 1e-12)
    pos_error = np.abs(position.astype(np.float64) - reference_clip)[placed] / w[placed]
    position_error = float(pos_error.max()) if pos_error.size else float("inf")
    return _frame_result(frame, out, reference, finite, position_error, config.tolerance)


def score_frames(
    frames: list[Frame],
    outputs: NDArray[np.float32],
    positions: NDArray[np.float32],
    reference: NDArray[np.float64],
    reference_clip: NDArray[np.float64],
    config: GradeConfig,
) -> list[FrameResult]:
    """Every per-vertex frame at once, (frames, vertices, channels) arrays: one pass of
    numpy over all of them costs less than many small per-frame passes."""
    count = len(frames)
    out, placed = outputs[:count], positions[:count]
    # In float64, as score_frame does, with the channels first: a maximum over the
    # vertices then runs along memory (on the bunny, 14 frames of 26,037 vertices, the
    # float64 copies and the maximum across the middle axis were most of the 40 ms this
    # took).  The ufuncs widen the float32 outputs as they go.
    error = np.empty((count, out.shape[2], out.shape[1]))
    np.subtract(out.transpose(0, 2, 1), reference.transpose(0, 2, 1), out=error, dtype=np.float64)
    np.abs(error, out=error)
    max_rgb = error.max(axis=2)
    rms_rgb = np.sqrt(np.einsum("fcv,fcv->fc", error, error) / error.shape[2])
    # A vertex's largest component first, then divided by its w: w > 0 and rounding
    # keep the order, so the maximum is the same as dividing every component.
    w = np.maximum(np.abs(reference_clip[:, :, 3]), 1e-12)
    moved = np.empty((count, placed.shape[2], placed.shape[1]))
    np.subtract(placed.transpose(0, 2, 1), reference_clip.transpose(0, 2, 1), out=moved, dtype=np.float64)
    np.abs(moved, out=moved)
    worst = moved.max(axis=1)
    worst /= w
    position_error = worst.max(axis=1)
    # A NaN or an infinity anywhere reaches these maxima (the reference is finite), so
    # they tell whether the careful path is needed without another pass over the outputs.
    if not (np.isfinite(max_rgb).all() and np.isfinite(position_error).all()):
        # Non-finite values need per-vertex masks: the careful, per-frame path.
        return [
            score_frame(f, outputs[k], positions[k], reference[k], reference_clip[k], config)
            for k, f in enumerate(frames)
        ]
    return [
        FrameResult(
            set=f.label,
            set_index=f.set_index,
            hidden=f.hidden,
            angle=f.angle,
            max_abs_error=float(max_rgb[k].max()),
            max_abs_error_rgb=_rgb(max_rgb[k]),
            rms_error=float(np.sqrt((rms_rgb[k] ** 2).mean())),
            rms_error_rgb=_rgb(rms_rgb[k]),
            non_finite=0,
            position_error=float(position_error[k]),
            passed=float(max_rgb[k].max()) <= frame_tolerance(config.tolerance, f),
        )
        for k, f in enumerate(frames)
    ]


def score_pixels(
    frame: Frame, output: NDArray[np.float32], reference: NDArray[np.float64], tolerance: float
) -> FrameResult:
    """A per-pixel frame: colours at every covered pixel.  The fixed vertex shader places
    the vertices, so there is no position to judge (position_error 0)."""
    out = output.astype(np.float64)
    return _frame_result(frame, out, reference, np.isfinite(out).all(axis=1), 0.0, tolerance)


def submission_passed(frames: list[FrameResult], position_tolerance: float) -> bool:
    """Every frame's colours right and gl_Position left as mc * pv everywhere."""
    return bool(frames) and all(f.passed and f.position_error <= position_tolerance for f in frames)


_PART_NAMES = {
    "course_sets": Text("Course coefficient sets", "授業の係数セット"),
    "hidden_sets": Text("Hidden coefficient sets", "非公開の係数セット"),
    "positions": Text("gl_Position = mc * pv", "gl_Position = mc * pv のまま"),
}


def rubric_parts(
    frames: list[FrameResult], rubric: Rubric, position_tolerance: float, positions_graded: bool = True
) -> list[ScorePart]:
    """Each part's weight times the fraction of its frames that pass, scaled to 100.

    Parts: the course sets, the hidden sets, and gl_Position left as `mc * pv` (all or
    nothing).  A part with no frames (no hidden sets asked for) drops out of the total,
    and so do the positions where the student's shader does not place the vertices.
    """
    outcomes = {
        "course_sets": [f.passed for f in frames if not f.hidden],
        "hidden_sets": [f.passed for f in frames if f.hidden],
        "positions": [all(f.position_error <= position_tolerance for f in frames)]
        if frames and positions_graded
        else [],
    }
    weights = {
        "course_sets": rubric.course_sets,
        "hidden_sets": rubric.hidden_sets,
        "positions": rubric.positions,
    }
    kept = [key for key in outcomes if outcomes[key] and weights[key] > 0]
    possible = sum(weights[key] for key in kept)
    shares = [round(100.0 * weights[key] / possible, 2) for key in kept]
    if shares:  # rounded shares that still add up to 100, so a full pass is 100 exactly
        shares[-1] = round(100.0 - sum(shares[:-1]), 2)
    parts = []
    for key, share in zip(kept, shares, strict=True):
        points = round(share * sum(outcomes[key]) / len(outcomes[key]), 2)
        name = _PART_NAMES[key]
        parts.append(ScorePart(key, name.en, name.ja, points, share))
    return parts


def score_parts_of(report: GradeReport) -> list[ScorePart]:
    """A graded report's rubric parts: those it states, or, for a report stored before
    reports stated them, the parts this rubric gives its frames under the weights and the
    position tolerance its engine config recorded (the defaults where it recorded none).
    Whether the positions were graded is not recorded: the parts are those that add up
    to the stored score, with the positions or without."""
    if report.score_parts or report.status != "graded":
        return list(report.score_parts)
    config = report.engine.get("config")
    config = config if isinstance(config, dict) else {}
    weights = config.get("rubric")
    known = {f.name for f in fields(Rubric)}
    rubric = (
        Rubric(**{k: float(v) for k, v in weights.items() if k in known})
        if isinstance(weights, dict)
        else Rubric()
    )
    tolerance = report.position_tolerance
    if tolerance is None:
        tolerance = float(config.get("position_tolerance", DEFAULT_POSITION_TOLERANCE))
    parts = rubric_parts(report.frames, rubric, tolerance)
    if abs(sum(p.points for p in parts) - report.score) < 0.05:
        return parts
    return rubric_parts(report.frames, rubric, tolerance, positions_graded=False)


def rubric_score(
    frames: list[FrameResult], rubric: Rubric, position_tolerance: float, positions_graded: bool = True
) -> float:
    """The sum of the rubric's parts (`rubric_parts`): 0 to 100."""
    parts = rubric_parts(frames, rubric, position_tolerance, positions_graded)
    return round(sum(p.points for p in parts), 2)
