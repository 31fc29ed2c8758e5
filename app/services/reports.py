"""What a report looks like outside: hidden sets' secrets removed, links added."""

from __future__ import annotations

import copy
import hashlib
import json
from dataclasses import asdict
from typing import Any

from grader import GradeConfig

_SECRET_CONFIG_KEYS = ("hidden_seed", "extra_sets")


def config_key(config: GradeConfig) -> str:
    """Identifies what a grade depends on (not whether images were drawn): every setting,
    the hidden seed and the instructor sets' coefficients included, so a change of any
    of them is a new key.  Only a hash leaves the process."""
    data = asdict(config)
    data.pop("images", None)
    return hashlib.sha256(json.dumps(data, sort_keys=True, default=str).encode()).hexdigest()[:32]


def public_report(report: dict[str, Any]) -> dict[str, Any]:
    """The report without what would let a student compute the hidden sets."""
    out = copy.deepcopy(report)
    config = out.get("engine", {}).get("config")
    if isinstance(config, dict):
        for key in _SECRET_CONFIG_KEYS:
            config.pop(key, None)
        if config.get("mesh"):
            config["mesh"] = str(config["mesh"]).replace("\\", "/").rsplit("/", 1)[-1]
    for diagnosis in out.get("diagnoses", []):
        detail = diagnosis.get("detail")
        if isinstance(detail, dict):
            detail.pop("traceback", None)
    return out


def image_names(report: dict[str, Any]) -> list[str]:
    """The images a grade has (drawn already or on demand): three per course frame."""
    if report.get("images"):
        return list(report["images"])
    if report.get("status") != "graded":
        return []
    names = []
    for k, frame in enumerate(report.get("frames", [])):
        if not frame.get("hidden"):
            names += [f"student-{k}", f"reference-{k}", f"difference-{k}"]
    return sorted(names)


def feedback_line(report: dict[str, Any] | None, lang: str = "both") -> str:
    """One line for a gradebook: the verdict, the score and the first problem."""
    if report is None:
        return "Not graded yet / 未採点"
    score = float(report.get("score") or 0.0)
    maximum = float(report.get("max_score") or 100.0)
    frames = report.get("frames", [])
    passed = sum(1 for f in frames if f.get("passed"))
    if report.get("passed"):
        en = f"Passed: {score:g}/{maximum:g}, all {len(frames)} frames match the reference."
        ja = f"合格: {score:g}/{maximum:g} 点、{len(frames)} 枚すべて正解と一致しました。"
    else:
        first = next(
            (d for d in report.get("diagnoses", []) if d.get("severity") == "error"),
            next(iter(report.get("diagnoses", [])), None),
        )
        en_reason = first["message"] if first else "the colours differ from the reference."
        ja_reason = first["message_ja"] if first else "色が正解と異なります。"
        where = f" (line {first['line']})" if first and first.get("line") else ""
        where_ja = f"（{first['line']} 行目）" if first and first.get("line") else ""
        en = f"Not passed: {score:g}/{maximum:g}, {passed}/{len(frames)} frames match. {en_reason}{where}"
        ja = f"不合格: {score:g}/{maximum:g} 点、{passed}/{len(frames)} 枚一致。{ja_reason}{where_ja}"
    en, ja = (" ".join(t.split()) for t in (en, ja))
    if lang == "en":
        return en
    if lang == "ja":
        return ja
    return f"{ja} / {en}"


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
                    "output": f"max |error| {f.get('max_abs_error', 0.0):.3g}, "
                    f"rms {f.get('rms_error', 0.0):.3g}",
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
