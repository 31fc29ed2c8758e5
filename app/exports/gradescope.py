"""Gradescope's results.json for one graded submission."""

from __future__ import annotations

from typing import Any

from app.exports.feedback import feedback_line


def gradescope_results(report: dict[str, Any], rubric: dict[str, float] | None = None) -> dict[str, Any]:
    """Gradescope's results.json: the score and one test per rubric part and per frame."""
    rubric = (
        rubric
        or report.get("engine", {}).get("config", {}).get("rubric")
        or {
            "course_sets": 60.0,
            "hidden_sets": 30.0,
            "positions": 10.0,
        }
    )
    frames = report.get("frames", [])
    course = [f for f in frames if not f.get("hidden")]
    hidden = [f for f in frames if f.get("hidden")]
    score = float(report.get("score") or 0.0)
    tests: list[dict[str, Any]] = []
    compile_problem = [d for d in report.get("diagnoses", []) if d.get("severity") == "error"]
    tests.append(
        {
            "name": "Compiles and links / コンパイルとリンク",
            "score": 0.0,
            "max_score": 0.0,
            "status": "passed" if report.get("status") == "graded" else "failed",
            "output": "\n".join(f"{d['message']}\n{d['message_ja']}" for d in compile_problem) or "OK",
            "visibility": "visible",
        }
    )
    parts = [
        ("Course coefficient sets / 授業の係数セット", rubric.get("course_sets", 0.0), course),
        ("Hidden coefficient sets / 非公開の係数セット", rubric.get("hidden_sets", 0.0), hidden),
    ]
    weights = sum(w for _n, w, fs in parts if fs) + (rubric.get("positions", 0.0) if frames else 0.0)
    scale = 100.0 / weights if weights else 0.0
    for name, weight, part in parts:
        if not part:
            continue
        each = weight * scale / len(part)
        for f in part:
            tests.append(
                {
                    "name": f"{name}: {f['set']}",
                    "score": round(each if f.get("passed") else 0.0, 4),
                    "max_score": round(each, 4),
                    "status": "passed" if f.get("passed") else "failed",
                    "output": "a hidden set: pass or fail only"
                    if f.get("hidden")
                    else f"max |error| {f.get('max_abs_error', 0.0):.3g}, rms {f.get('rms_error', 0.0):.3g}",
                    "visibility": "visible",
                }
            )
    if frames:
        position_weight = rubric.get("positions", 0.0) * scale
        tolerance = float(report.get("engine", {}).get("config", {}).get("position_tolerance", 1e-4))
        ok = all(f.get("position_error", 0.0) <= tolerance for f in frames)
        tests.append(
            {
                "name": "gl_Position = mc * pv",
                "score": round(position_weight if ok else 0.0, 4),
                "max_score": round(position_weight, 4),
                "status": "passed" if ok else "failed",
                "output": "",
                "visibility": "visible",
            }
        )
    return {
        "score": score,
        "output": feedback_line(report),
        "visibility": "visible",
        "stdout_visibility": "hidden",
        "tests": tests,
    }
