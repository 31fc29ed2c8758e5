"""The typed report: one schema, the field names of the first stored reports, and what a
reader would otherwise restate (tolerances, rubric points, picture names)."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest

from grader import GradeConfig, GradeReport, score_parts_of
from grader.config import Rubric
from grader.engine import Engine
from grader.report import REPORT_SCHEMA, course_pictures

ROOT_FIELDS = {
    "file", "status", "passed", "score", "max_score", "scene", "diagnoses", "frames",
    "compiler_log", "source_sha256", "images", "timings_ms", "engine",
}  # fmt: skip
FRAME_FIELDS = {
    "set", "set_index", "hidden", "angle", "max_abs_error", "max_abs_error_rgb", "rms_error",
    "rms_error_rgb", "non_finite", "position_error", "passed", "image_max_abs_error",
}  # fmt: skip
DIAGNOSIS_FIELDS = {"code", "severity", "message", "message_ja", "line", "column", "detail"}


def _reference(engine: Engine, config: GradeConfig) -> GradeReport:
    from grader import load_scene

    scene = load_scene(config.scene)
    source = scene.read_shader(scene.reference_shader).encode()
    return engine.grade(source, "reference.vert", config).report


@pytest.fixture(scope="module")
def graded(warm_engine: Engine) -> GradeReport:
    return _reference(warm_engine, GradeConfig(images=False, hidden_sets=2))


def test_stored_field_names_stay(graded: GradeReport) -> None:
    data = graded.to_dict()
    assert set(data) >= ROOT_FIELDS
    assert set(data["frames"][0]) >= FRAME_FIELDS
    assert all(set(d) >= DIAGNOSIS_FIELDS for d in data["diagnoses"])


def test_a_stored_report_reads_back_as_the_same_report(graded: GradeReport) -> None:
    stored = json.loads(json.dumps(graded.to_dict()))
    again = GradeReport.from_dict(stored)
    assert json.loads(json.dumps(again.to_dict())) == stored


def test_a_first_version_report_without_the_new_fields_still_reads() -> None:
    old = {"file": "a.vert", "status": "compile_error", "diagnoses": [
        {"code": "compile_error", "severity": "error", "message": "m", "message_ja": "j",
         "line": 3, "column": None, "detail": {}}]}  # fmt: skip
    report = GradeReport.from_dict(old)
    assert report.codes == ["compile_error"] and report.score_parts == [] and report.pictures == []


def test_the_schema_lists_every_field_for_a_web_framework() -> None:
    schema = REPORT_SCHEMA.json_schema()
    assert ROOT_FIELDS | {"tolerance", "position_tolerance", "score_parts", "pictures"} <= set(
        schema["properties"]
    )


def test_the_report_states_its_tolerances_rubric_and_pictures(graded: GradeReport) -> None:
    assert graded.tolerance == GradeConfig().tolerance
    assert graded.position_tolerance == GradeConfig().position_tolerance
    assert [p.key for p in graded.score_parts] == ["course_sets", "hidden_sets", "positions"]
    assert sum(p.points for p in graded.score_parts) == pytest.approx(graded.score) == 100.0
    assert sum(p.max_points for p in graded.score_parts) == pytest.approx(100.0)
    course = [k for k, f in enumerate(graded.frames) if not f.hidden]
    assert graded.pictures == course_pictures(graded.frames) and len(graded.pictures) == 3 * len(course)
    assert not any(
        f"-{k}" in name for name in graded.pictures for k, f in enumerate(graded.frames) if f.hidden
    )


def test_pictures_drawn_are_the_pictures_listed(engine: Engine) -> None:
    report = _reference(engine, GradeConfig(hidden_sets=1))
    assert report.images == report.pictures


def test_rubric_points_follow_the_weights(engine: Engine) -> None:
    config = GradeConfig(
        images=False, hidden_sets=0, rubric=Rubric(course_sets=30, hidden_sets=50, positions=10)
    )
    report = _reference(engine, config)
    assert [p.key for p in report.score_parts] == ["course_sets", "positions"]  # no hidden frames: no part
    assert [round(p.max_points, 6) for p in report.score_parts] == [
        round(100 * 30 / 40, 6),
        round(100 * 10 / 40, 6),
    ]


def test_a_per_pixel_scene_states_its_own_tolerance_and_no_positions(engine: Engine) -> None:
    from grader import load_scene

    pixel = next(n for n in ("irradiance-reflection",) if load_scene(n).grading == "per_pixel")
    report = _reference(engine, replace(GradeConfig(images=False), scene=pixel))
    assert report.status == "graded" and report.tolerance == load_scene(pixel).tolerance
    assert report.position_tolerance is None
    assert "positions" not in [p.key for p in report.score_parts]


def _as_first_stored(report: GradeReport, **changes: object) -> GradeReport:
    """The report as stored before reports stated their score parts and tolerances."""
    data = {
        k: v
        for k, v in report.to_dict().items()
        if k not in ("score_parts", "tolerance", "position_tolerance")
    }
    return GradeReport.from_dict({**data, **changes})


def test_a_report_stored_without_score_parts_gets_the_engines_rubric_parts(graded: GradeReport) -> None:
    assert score_parts_of(graded) == graded.score_parts  # stated: as stated
    assert score_parts_of(_as_first_stored(graded)) == graded.score_parts


def test_an_old_reports_parts_follow_its_frames_and_its_score(graded: GradeReport) -> None:
    moved = [replace(f, position_error=1.0) for f in graded.frames]
    frames = [f.to_dict() for f in moved]
    parts = {p.key: p.points for p in score_parts_of(_as_first_stored(graded, frames=frames, score=90.0))}
    assert parts == {"course_sets": 60.0, "hidden_sets": 30.0, "positions": 0.0}
    # a score that only adds up without the positions: they were not graded
    unplaced = score_parts_of(_as_first_stored(graded, frames=frames, score=100.0))
    assert [p.key for p in unplaced] == ["course_sets", "hidden_sets"]
    assert sum(p.points for p in unplaced) == pytest.approx(100.0)
    assert score_parts_of(replace(_as_first_stored(graded), status="timeout")) == []
