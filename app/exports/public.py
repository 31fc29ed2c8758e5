"""What a report looks like outside: hidden sets' secrets removed, the names of its pictures."""

from __future__ import annotations

import json
from dataclasses import dataclass, replace
from typing import Any

from app.storage.models import STATE_DONE, Submission
from grader import FrameResult, GradeReport, course_pictures

_SECRET_CONFIG_KEYS = ("hidden_seed", "extra_sets")


def _public_engine(engine: dict[str, Any]) -> dict[str, Any]:
    out = dict(engine)
    config = out.get("config")
    if isinstance(config, dict):
        config = {k: v for k, v in config.items() if k not in _SECRET_CONFIG_KEYS}
        if config.get("mesh"):
            config["mesh"] = str(config["mesh"]).replace("\\", "/").rsplit("/", 1)[-1]
        out["config"] = config
    return out


def public_report(report: GradeReport) -> GradeReport:
    """The report without what would let a student compute the hidden sets (the seed,
    the instructor's coefficients, the mesh's path) or read our tracebacks."""
    diagnoses = [
        replace(d, detail={k: v for k, v in d.detail.items() if k != "traceback"}) for d in report.diagnoses
    ]
    return replace(report, engine=_public_engine(report.engine), diagnoses=diagnoses)


@dataclass(frozen=True)
class HiddenFrame:
    """A hidden set's frame as students see it: pass or fail only.  Its errors, over
    repeated uploads, would let a student estimate the hidden coefficients; instructors
    see them in batch results."""

    set: str
    set_index: int
    hidden: bool
    angle: float
    passed: bool


def public_frames(report: GradeReport) -> list[FrameResult | HiddenFrame]:
    """The report's frames, the hidden sets' ones cut to pass or fail."""
    return [
        HiddenFrame(f.set, f.set_index, f.hidden, f.angle, f.passed) if f.hidden else f for f in report.frames
    ]


def image_names(report: GradeReport) -> list[str]:
    """The pictures a grade has, drawn already or on demand (the engine names them; a
    report stored before reports listed them gets the engine's names for its frames)."""
    if report.images:
        return list(report.images)
    if report.pictures:
        return list(report.pictures)
    return course_pictures(report.frames) if report.status == "graded" else []


def graded_report(row: Submission) -> GradeReport | None:
    """The typed report of a graded row (any version stored since the first), else None."""
    if row.state != STATE_DONE or not row.report:
        return None
    return GradeReport.from_dict(json.loads(row.report))
