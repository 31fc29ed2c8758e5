"""Hidden sets are drawn per submission from the installation's secret and the source's
hash (issue 11, item 10): the same source gets the same sets, another source others."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from grader.config import GradeConfig
from grader.pipelines.hidden_sets import HiddenFrame, public_config, public_frames
from grader.pipelines.sets import coefficient_sets
from grader.reference.catalog import load_scene
from grader.reference.effects import VertexInputs, reference_colours
from grader.report import FrameResult
from grader.scenes.frames import graded_frames
from grader.scenes.mesh import scene_mesh

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)
SCENE = load_scene("ggsample10")


def hidden(sha: str, seed: int = 20240610) -> list[bytes]:
    sets = coefficient_sets(SCENE, GradeConfig(hidden_seed=seed), sha)
    return [s.coefficients.tobytes() for s in sets if s.hidden]


def test_the_same_source_and_secret_draw_the_same_sets_and_others_differ() -> None:
    assert hidden("a" * 64) == hidden("a" * 64)
    assert len(hidden("a" * 64)) == 4
    assert hidden("a" * 64) != hidden("b" * 64)
    assert hidden("a" * 64) != hidden("a" * 64, seed=1)  # another installation


def test_a_regrade_is_reproducible_and_a_changed_comment_moves_the_hidden_sets(engine) -> None:  # type: ignore[no-untyped-def]
    wrong = (CORPUS / "term_swapped_x_y.vert").read_bytes()
    first = engine.grade(wrong, "w.vert", CONFIG).report
    again = engine.grade(wrong, "w.vert", CONFIG).report
    moved = engine.grade(wrong + b"\n// resubmitted\n", "w.vert", CONFIG).report

    def errors(report) -> list[float]:  # type: ignore[no-untyped-def]
        return [f.max_abs_error for f in report.frames if f.hidden]

    assert errors(first) == errors(again) and first.score == again.score
    assert errors(first) != errors(moved)  # other hidden sets: no fixed target to estimate
    course = [f.max_abs_error for f in first.frames if not f.hidden]
    assert course == [f.max_abs_error for f in moved.frames if not f.hidden]


def test_the_course_reference_is_computed_once_across_sources_and_verdicts_do_not_change(engine) -> None:  # type: ignore[no-untyped-def]
    """Each source draws its own hidden sets; only their frames' reference is computed
    for it, and a cached course reference grades exactly as one computed anew."""
    config = replace(CONFIG, images=True)
    sources = [(CORPUS / "term_swapped_x_y.vert").read_bytes() + f"\n// {k}\n".encode() for k in range(3)]
    engine.forget_references()
    engine.grade(sources[0], "w.vert", config)
    assert engine.touched["reference:course"] == 1 and engine.touched["effect:sh_irradiance"] == 14
    warm = []
    for data in sources[1:]:
        warm.append(engine.grade(data, "w.vert", config))
        touched = engine.touched
        assert "reference:course" not in touched and touched["reference:cached"] == 1
        assert touched["reference:hidden_frames"] == 4 and touched["effect:sh_irradiance"] == 4
    for data, kept in zip(sources[1:], warm, strict=True):
        engine.forget_references()
        cold = engine.grade(data, "w.vert", config)
        assert engine.touched["reference:course"] == 1
        assert [f.to_dict() for f in cold.report.frames] == [f.to_dict() for f in kept.report.frames]
        assert (cold.report.score, cold.report.codes) == (kept.report.score, kept.report.codes)
        assert cold.images == kept.images


def test_a_hidden_frame_shares_the_course_geometry_and_its_reference_is_the_same_numbers() -> None:
    sets = coefficient_sets(SCENE, CONFIG, "c" * 64)
    frames = graded_frames(SCENE, sets)
    mesh = scene_mesh(SCENE)
    course = [VertexInputs(mesh, f) for f in frames if not f.hidden]
    for inputs in course:
        reference_colours(SCENE, inputs)
    for frame in (f for f in frames if f.hidden):
        twin = next(i for i in course if i.frame.angle == frame.angle).shaded_with(frame)
        alone = VertexInputs(mesh, frame)
        assert "eye_normals" in twin.__dict__  # shared, not computed again
        assert np.array_equal(reference_colours(SCENE, twin), reference_colours(SCENE, alone))
        assert np.array_equal(twin.clip_positions, alone.clip_positions)


def test_what_a_student_sees_of_a_grade_gives_no_hidden_set_away(engine) -> None:  # type: ignore[no-untyped-def]
    """The seed, the draw and the instructor's sets leave the recorded configuration,
    also of a report stored with them (its config written whole, as asdict writes it),
    and a hidden frame is its pass or fail only."""
    extra = (("mine", tuple((0.1, 0.2, 0.3) for _ in range(9))),)
    config = replace(CONFIG, hidden_draw="participant 7", extra_sets=extra)
    report = engine.grade((CORPUS / "term_swapped_x_y.vert").read_bytes(), "w.vert", config).report
    recorded = {**report.engine["config"], "hidden_seed": config.hidden_seed, "hidden_draw": "participant 7"}
    shown = public_config(recorded)
    assert not {"hidden_seed", "hidden_draw", "extra_sets"} & set(shown)
    assert shown["scene"] == "ggsample10" and shown["hidden_sets"] == 4
    frames = public_frames(report)
    assert [f.set for f in frames] == [f.set for f in report.frames]
    cut = [f for f in frames if f.hidden]
    assert len(cut) == 4 and all(isinstance(f, HiddenFrame) and not hasattr(f, "max_abs_error") for f in cut)
    assert all(isinstance(f, FrameResult) for f in frames if not f.hidden)
