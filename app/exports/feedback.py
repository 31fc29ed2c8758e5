"""One line of feedback for a gradebook (Moodle's worksheet, results.csv, Gradescope)."""

from __future__ import annotations

from grader import Diagnosis, GradeReport, Text


def _first_problem(report: GradeReport) -> Diagnosis | None:
    errors = [d for d in report.diagnoses if d.severity == "error"]
    if errors:
        return errors[0]
    return report.diagnoses[0] if report.diagnoses else None


def _in(text: Text, lang: str) -> str:
    """One language, or both ("ja / en") for a gradebook both kinds of reader use."""
    return text.in_language(lang) if lang in ("en", "ja") else f"{text.ja} / {text.en}"


def feedback_line(report: GradeReport | None, lang: str = "both") -> str:
    """One line for a gradebook: the verdict, the score and the first problem."""
    if report is None:
        return "Not graded yet / 未採点"
    if report.status == "internal_error":
        return _in(
            Text(
                "Not graded: the service failed on this submission (not the student's mistake).",
                "未採点: サービスがこの提出で失敗しました（学生の誤りではありません）。",
            ),
            lang,
        )
    score, maximum = report.score, report.max_score
    frames = report.frames
    passed = sum(1 for f in frames if f.passed)
    if report.passed:
        said = Text(
            f"Passed: {score:g}/{maximum:g}, all {len(frames)} frames match the reference.",
            f"合格: {score:g}/{maximum:g} 点、{len(frames)} 枚すべて正解と一致しました。",
        )
    else:
        first = _first_problem(report)
        reason = (
            first.text if first else Text("the colours differ from the reference.", "色が正解と異なります。")
        )
        where = (
            Text(f" (line {first.line})", f"（{first.line} 行目）") if first and first.line else Text("", "")
        )
        said = Text(
            f"Not passed: {score:g}/{maximum:g}, {passed}/{len(frames)} frames match. {reason.en}{where.en}",
            f"不合格: {score:g}/{maximum:g} 点、{passed}/{len(frames)} 枚一致。{reason.ja}{where.ja}",
        )
    return _in(Text(" ".join(said.en.split()), " ".join(said.ja.split())), lang)
