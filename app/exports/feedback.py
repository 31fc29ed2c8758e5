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
        said = Text(f"Not passed: {score:g}/{maximum:g}", f"不合格: {score:g}/{maximum:g} 点") + _what_failed(
            report, passed
        )
    return _in(Text(" ".join(said.en.split()), " ".join(said.ja.split())), lang)


# What stopped a submission that was not graded frame by frame (no frame counts: "0 of 0
# frames match" would count nothing).
_STOPPED = {
    "compile_error": Text("does not compile", "コンパイルできません"),
    "link_error": Text("does not link with the course program", "授業のプログラムとリンクできません"),
    "rejected": Text("file not accepted", "受け付けられないファイルです"),
    "timeout": Text("stopped: it ran past the time limit", "停止: 制限時間を超えました"),
}


def _what_failed(report: GradeReport, passed: int) -> Text:
    """ ", <what failed>. <the first problem> (line N)": the state for a submission that
    did not run to the end, the frames that match only where they were graded (and never
    "all match" beside a failed verdict without saying what else failed)."""
    first = _first_problem(report)
    reason = first.text if first else Text("the colours differ from the reference.", "色が正解と異なります。")
    where = Text(f" (line {first.line})", f"（{first.line} 行目）") if first and first.line else Text("", "")
    frames = len(report.frames)
    if first is not None and first.code == "loop_limit":
        state = Text("a loop does not end", "終わらないループがあります")
    elif first is not None and first.code == "output_not_written":
        state = Text("the output is not written on every path", "出力がすべての経路で書かれていません")
    elif first is not None and first.code == "driver_crash":
        state = Text("the graphics driver stopped on it", "グラフィックスドライバが停止しました")
    elif report.status != "graded" or not frames:
        state = _STOPPED.get(report.status, Text("not graded", "採点できませんでした"))
    elif passed == frames:
        state = Text(
            f"the colours of all {frames} frames match, but", f"{frames} 枚すべての色は一致していますが、"
        )
    else:
        state = Text(f"{passed}/{frames} frames match", f"{passed}/{frames} 枚一致")
    return Text(f", {state.en}: {reason.en}{where.en}", f"、{state.ja}: {reason.ja}{where.ja}")
