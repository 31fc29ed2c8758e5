"""The gradebook's feedback line and the result page's summary say what failed and
never contradict the verdict: no "0 of 0 frames match" for a shader that never ran (a
compile error, a loop that does not end), no "14 of 14 frames match" beside NOT PASSED
without saying what else failed.  Real grades of the engine."""

from __future__ import annotations

from pathlib import Path

from app.exports.feedback import feedback_line
from app.views.result_view import headline
from grader.config import GradeConfig
from grader.isolation.faults import RUNNING, crash_diagnosis, timeout_diagnosis
from grader.report import failure_report

CORPUS = Path(__file__).parent.parent / "grader" / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)
CORRECT = (CORPUS / "correct_int_literals.vert").read_text(encoding="utf-8")


def grade(engine, text: str):  # type: ignore[no-untyped-def]
    return engine.grade(text.encode(), "s.vert", CONFIG).report


def test_a_compile_error_says_it_does_not_compile_and_counts_no_frames(engine) -> None:  # type: ignore[no-untyped-def]
    report = grade(engine, CORRECT.replace("(x * x - y * y)", "(x ^ 2 - y ^ 2)"))
    for lang, words in (("en", "does not compile"), ("ja", "コンパイルできません")):
        line = feedback_line(report, lang)
        assert words in line and "0/0" not in line and "frames match" not in line and "枚一致" not in line
        assert "22" in line  # the line of the error
    both = feedback_line(report)
    assert "does not compile" in both and "コンパイルできません" in both


def test_a_loop_that_does_not_end_says_so(engine) -> None:  # type: ignore[no-untyped-def]
    text = CORRECT.replace(
        "  idiff = kdiff * e;", "  int k = 1;\n  while (k != 0) { k += 2; }\n  idiff = kdiff * e;"
    )
    report = grade(engine, text)
    assert report.status == "timeout"
    line = feedback_line(report, "en")
    assert "a loop does not end" in line and "(line 26)" in line and "frames match" not in line
    assert "終わらないループ" in feedback_line(report, "ja")


def test_all_frames_matching_beside_a_failed_verdict_says_what_else_failed(engine) -> None:  # type: ignore[no-untyped-def]
    moved = CORRECT.replace("gl_Position = mc * pv;", "gl_Position = mc * (pv + vec4(0.01, 0.0, 0.0, 0.0));")
    report = grade(engine, moved)
    assert report.passed is False and all(f.passed for f in report.frames), report.codes
    total = len(report.frames)
    line = feedback_line(report, "en")
    assert f"the colours of all {total} frames match, but" in line and f"{total}/{total}" not in line
    for lang, words in (("en", "but the first error below"), ("ja", "最初のエラーのため不合格")):
        title, explained = headline(report, lang)
        assert words in explained and title in ("NOT PASSED", "不合格")


def test_a_failed_grade_still_counts_its_matching_frames(engine) -> None:  # type: ignore[no-untyped-def]
    report = grade(engine, CORRECT.replace("k4 * sh[0]", "k4 * sh[0] * 1.5"))
    matched = sum(f.passed for f in report.frames)
    assert not report.passed and matched < len(report.frames)
    assert f"{matched}/{len(report.frames)} frames match" in feedback_line(report, "en")
    assert f"{matched} of {len(report.frames)} frames match" in headline(report, "en")[1]


def test_a_driver_crash_and_a_wall_clock_timeout_say_what_stopped_them() -> None:
    """The reports the worker pool writes when the shader kills the driver or runs past
    the time limit: no frames, and no "0/0 frames match"."""
    data = CORRECT.encode()
    crashed = failure_report(data, "c.vert", CONFIG, "graded", crash_diagnosis([-11, -11]))
    line = feedback_line(crashed, "en")
    assert "the graphics driver stopped on it" in line and "0/0" not in line
    slow = failure_report(data, "t.vert", CONFIG, "timeout", timeout_diagnosis(10.0, RUNNING, data, 1 << 16))
    for lang, words in (("en", "ran past the time limit"), ("ja", "制限時間を超えました")):
        said = feedback_line(slow, lang)
        assert words in said and "0/0" not in said and "frames match" not in said
