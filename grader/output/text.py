"""The text report `python -m grader grade` prints: one verdict line, one per frame, one per diagnosis."""

from __future__ import annotations

from grader.report import GradeReport


def format_report(report: GradeReport) -> str:
    verdict = "PASSED" if report.passed else "FAILED"
    total = report.timings_ms.get("total", 0.0)
    lines = [
        f"{report.file}: {verdict}  score {report.score:g}/{report.max_score:g}  "
        f"(status {report.status}, {len(report.frames)} frames, {total:.0f} ms)"
    ]
    for frame in report.frames:
        mark = "ok  " if frame.passed else "FAIL"
        lines.append(
            f"  {mark} {frame.set:<24} max error {frame.max_abs_error:9.3g}  "
            f"rms {frame.rms_error:9.3g}  non-finite {frame.non_finite}"
        )
    for d in report.diagnoses:
        where = f" (line {d.line})" if d.line else ""
        lines.append(f"  [{d.severity}] {d.code}{where}: {d.message}")
        excerpt = d.detail.get("excerpt")
        if isinstance(excerpt, str) and "\n" in excerpt:
            lines += ["      " + row for row in excerpt.split("\n")[1:]]
    return "\n".join(lines)
