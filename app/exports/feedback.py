"""One line of feedback for a gradebook (Moodle's worksheet, results.csv, Gradescope)."""

from __future__ import annotations

from grader import Diagnosis, GradeReport


def _first_problem(report: GradeReport) -> Diagnosis | None:
    errors = [d for d in report.diagnoses if d.severity == "error"]
    if errors:
        return errors[0]
    return report.diagnoses[0] if report.diagnoses else None


def feedback_line(report: GradeReport | None, lang: str = "both") -> str:
    """One line for a gradebook: the verdict, the score and the first problem."""
    if report is None:
        return "Not graded yet / 未採点"
    if report.status == "internal_error":
        en = "Not graded: the service failed on this submission (not the student's mistake)."
        ja = "未採点: サービスがこの提出で失敗しました（学生の誤りではありません）。"
        return en if lang == "en" else ja if lang == "ja" else f"{ja} / {en}"
    score, maximum = report.score, report.max_score
    frames = report.frames
    passed = sum(1 for f in frames if f.passed)
    if report.passed:
        en = f"Passed: {score:g}/{maximum:g}, all {len(frames)} frames match the reference."
        ja = f"合格: {score:g}/{maximum:g} 点、{len(frames)} 枚すべて正解と一致しました。"
    else:
        first = _first_problem(report)
        en_reason = first.message if first else "the colours differ from the reference."
        ja_reason = first.message_ja if first else "色が正解と異なります。"
        where = f" (line {first.line})" if first and first.line else ""
        where_ja = f"（{first.line} 行目）" if first and first.line else ""
        en = f"Not passed: {score:g}/{maximum:g}, {passed}/{len(frames)} frames match. {en_reason}{where}"
        ja = f"不合格: {score:g}/{maximum:g} 点、{passed}/{len(frames)} 枚一致。{ja_reason}{where_ja}"
    en, ja = (" ".join(t.split()) for t in (en, ja))
    if lang == "en":
        return en
    if lang == "ja":
        return ja
    return f"{ja} / {en}"
