"""Gradescope's results.json for one graded submission: the engine's rubric parts as tests."""

from __future__ import annotations

from typing import Any

from app.exports.feedback import feedback_line
from app.exports.release import Hold, withheld_text
from grader import DEFAULT_POSITION_TOLERANCE, FrameResult, GradeReport, public_frames, score_parts_of

_PARTS = {
    "course_sets": "Course coefficient sets / 授業の係数セット",
    "hidden_sets": "Hidden coefficient sets / 非公開の係数セット",
}


def _test(
    name: str, score: float, max_score: float, passed: bool, output: str, visibility: str = "visible"
) -> dict[str, Any]:
    return {
        "name": name,
        "score": round(score, 4),
        "max_score": round(max_score, 4),
        "status": "passed" if passed else "failed",
        "output": output,
        "visibility": visibility,
    }


def _frame_tests(
    report: GradeReport, points: dict[str, float], hidden_visibility: str = "visible"
) -> list[dict[str, Any]]:
    """One test per frame, sharing its rubric part's points equally."""
    tests = []
    for part, title in _PARTS.items():
        # The frames as a student sees them (grader.public_frames): a hidden one has no errors to print.
        frames = [f for f in public_frames(report) if f.hidden == (part == "hidden_sets")]
        each = points.get(part, 0.0) / len(frames) if frames else 0.0
        for f in frames:
            output = (
                f"max |error| {f.max_abs_error:.3g}, rms {f.rms_error:.3g}"
                if isinstance(f, FrameResult)
                else "a hidden set: pass or fail only"
            )
            visibility = hidden_visibility if f.hidden else "visible"
            tests.append(
                _test(f"{title}: {f.set}", each if f.passed else 0.0, each, f.passed, output, visibility)
            )
    return tests


def gradescope_results(report: GradeReport, hidden_after_published: bool = False) -> dict[str, Any]:
    """Gradescope's results.json: the score and one test per rubric part and per frame,
    with the points the engine's rubric gave (`score_parts_of`: a report stored before
    reports stated their parts gets them from the engine too).  `hidden_after_published`:
    the hidden sets are not released yet, so their tests are Gradescope's
    `after_published` (shown when the instructor publishes the grades there)."""
    problems = [d for d in report.diagnoses if d.severity == "error"]
    tests = [
        _test(
            "Compiles and links / コンパイルとリンク",
            0.0,
            0.0,
            report.status == "graded",
            "\n".join(f"{d.text.en}\n{d.text.ja}" for d in problems) or "OK",
        )
    ]
    points = {part.key: part.max_points for part in score_parts_of(report)}
    tests += _frame_tests(report, points, "after_published" if hidden_after_published else "visible")
    if report.frames:
        # (reports stored before they stated their tolerance were judged by the default)
        tolerance = report.position_tolerance
        tolerance = DEFAULT_POSITION_TOLERANCE if tolerance is None else tolerance
        ok = all(f.position_error <= tolerance for f in report.frames)
        weight = points.get("positions", 0.0)
        tests.append(_test("gl_Position = mc * pv", weight if ok else 0.0, weight, ok, ""))
    return {
        "score": report.score,
        "output": feedback_line(report),
        # held: the score and the verdict wait for Gradescope's publishing, the course tests not
        "visibility": "after_published" if hidden_after_published else "visible",
        "stdout_visibility": "hidden",
        "tests": tests,
    }


def gradescope_withheld(report: GradeReport, hold: Hold) -> dict[str, Any]:
    """A student's results.json before the hidden sets' release: `report` is already
    `release.withheld` (no hidden frame); no total score, since it would tell how the
    hidden sets did; the output says when they are shown."""
    results = gradescope_results(report)
    said = withheld_text(hold)
    results["score"] = None
    results["output"] = f"{said.en}\n{said.ja}"  # never "not passed": no verdict before it
    return results
