"""What a report looks like outside: hidden sets' secrets removed (the engine's rule,
grader.public_config and grader.public_frames), no server paths or tracebacks, the
names of its pictures."""

from __future__ import annotations

import json
from dataclasses import replace
from typing import Any

from app.storage.models import STATE_DONE, Submission
from grader import GradeReport, course_pictures, public_config


def _public_engine(engine: dict[str, Any]) -> dict[str, Any]:
    out = dict(engine)
    config = out.get("config")
    if isinstance(config, dict):
        config = public_config(config)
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
