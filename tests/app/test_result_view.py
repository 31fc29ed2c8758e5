"""The result page's view and the Gradescope export read the engine's typed report: a
report stored before it stated its score parts or tolerance reads as the engine says,
and a hidden set's errors never reach the page or Gradescope."""

from __future__ import annotations

from typing import Any

import pytest

from app.exports.gradescope import gradescope_results
from app.views.result_view import build_view
from grader import DEFAULT_TOLERANCE, GradeReport, score_parts_of


def _frame(name: str, hidden: bool, passed: bool, error: float) -> dict[str, Any]:
    return {
        "set": name, "set_index": 0, "hidden": hidden, "angle": 0.5, "max_abs_error": error,
        "max_abs_error_rgb": [error] * 3, "rms_error": error, "rms_error_rgb": [error] * 3,
        "non_finite": 0, "position_error": 1e-7, "passed": passed,
    }  # fmt: skip


def _first_stored(**changes: Any) -> dict[str, Any]:
    """A graded report as the first release stored it: no score_parts, no tolerances."""
    frames = [
        _frame("Old Town Square", False, True, 1e-6),
        _frame("Grace Cathedral", False, False, 0.2),
        _frame("hidden-1", True, False, 0.37),
    ]
    config = {"tolerance": 1e-3, "position_tolerance": 1e-4}
    data = {"file": "a.vert", "status": "graded", "passed": False, "score": 40.0, "frames": frames,
            "diagnoses": [], "engine": {"config": config}}  # fmt: skip
    return {**data, **changes}


def test_an_old_reports_score_parts_on_the_page_are_the_engines() -> None:
    old = GradeReport.from_dict(_first_stored())
    parts = score_parts_of(old)
    assert [p.points for p in parts] == [30.0, 0.0, 10.0]  # one course frame of two, positions kept
    for lang in ("en", "ja"):
        shown = build_view(old, "", lang).parts
        assert [(p.key, p.name, p.points, p.max_points) for p in shown] == [
            (p.key, p.text.in_language(lang), p.points, p.max_points) for p in parts
        ]


def test_gradescope_gives_an_old_report_the_points_of_its_rubric() -> None:
    """An old report's tests used to be worth 0 each: the parts it did not state."""
    old = GradeReport.from_dict(_first_stored())
    stated = GradeReport.from_dict(_first_stored(score_parts=[p.to_dict() for p in score_parts_of(old)]))
    tests = gradescope_results(old)["tests"]
    assert tests == gradescope_results(stated)["tests"]
    assert sum(t["max_score"] for t in tests) == pytest.approx(100.0)
    assert sum(t["score"] for t in tests) == pytest.approx(old.score)


@pytest.mark.parametrize(
    ("stated", "configured", "shown"),
    [(0.005, 1e-3, 0.005), (None, 2e-3, 2e-3), (None, None, DEFAULT_TOLERANCE)],
)
def test_the_legend_names_the_tolerance_the_frames_were_judged_by(
    stated: float | None, configured: float | None, shown: float
) -> None:
    """A per-pixel scene judges by its own tolerance (and draws its difference pictures
    by it): the legend says that one, not the configured default."""
    config = {} if configured is None else {"tolerance": configured}
    report = GradeReport.from_dict(_first_stored(tolerance=stated, engine={"config": config}))
    assert build_view(report, "", "en").tolerance == shown


def test_a_hidden_sets_error_never_reaches_the_page() -> None:
    view = build_view(GradeReport.from_dict(_first_stored()), "", "en")
    hidden = [card for part in view.parts for card in part.frames if card.hidden]
    assert len(hidden) == 1 and hidden[0].max_error == 0.0 and not hidden[0].has_images
    assert "0.37" not in repr(view)


def test_a_hidden_sets_error_never_reaches_gradescope() -> None:
    tests = gradescope_results(GradeReport.from_dict(_first_stored()))["tests"]
    hidden = [t for t in tests if t["name"].startswith("Hidden")]
    assert len(hidden) == 1 and hidden[0]["output"] == "a hidden set: pass or fail only"
    assert hidden[0]["score"] == 0.0 and hidden[0]["status"] == "failed"
    assert "0.37" not in repr(tests)


def test_a_polynomial_of_several_terms_is_bracketed_in_the_formula() -> None:
    """ "+0.429·L22·x²−y²" read as L22·x² − y²: the polynomial needs its parentheses (issue 22)."""
    from app.views.result_view import _formula

    terms = [
        {"name": "L22", "term": "x²−y²", "student": 0.429, "slide": 0.429, "status": "ok"},
        {"name": "L2-1", "term": "yz", "student": 0.858, "slide": 0.858, "status": "ok"},
        {"name": "L00", "term": "1", "student": 0.886, "slide": 0.886, "status": "ok"},
    ]
    formula = _formula({"formula": {"terms": terms}})
    assert formula is not None
    assert [t.name for t in formula.student] == ["L22·(x²−y²)", "L2-1·yz", "L00"]
