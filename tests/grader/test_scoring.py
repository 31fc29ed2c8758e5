"""The all-frames-at-once scoring path agrees with the careful per-frame one."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from grader.config import GradeConfig, Rubric
from grader.pipelines.scoring import rubric_parts, rubric_score, score_frame, score_frames
from grader.reference.catalog import load_scene
from grader.report import FrameResult
from grader.scenes.coefficients import load_coefficient_sets
from grader.scenes.frames import graded_frames

SCENE = load_scene("ggsample10")
FRAMES = graded_frames(SCENE, load_coefficient_sets(SCENE.folder / SCENE.coefficients))


def test_vectorized_and_per_frame_scores_agree() -> None:
    rng = np.random.default_rng(5)
    count, vertices = len(FRAMES), 300
    reference = rng.normal(size=(count, vertices, 3))
    clip = rng.normal(size=(count, vertices, 4)) + np.array([0, 0, 0, 3.0])
    # Captured as transform feedback leaves them: views into one buffer of 7 floats a vertex.
    captured = np.empty((count, vertices, 7), dtype=np.float32)
    captured[:, :, :3] = reference + rng.normal(scale=1e-4, size=reference.shape)
    captured[:, :, 3:] = clip * (1 + 1e-6)
    outputs, positions = captured[:, :, :3], captured[:, :, 3:]
    config = GradeConfig()
    fast = score_frames(FRAMES, outputs, positions, reference, clip, config)
    slow = [
        score_frame(f, outputs[k], positions[k], reference[k], clip[k], config) for k, f in enumerate(FRAMES)
    ]
    for a, b in zip(fast, slow, strict=True):
        assert a.passed == b.passed and a.non_finite == b.non_finite == 0
        np.testing.assert_allclose(a.max_abs_error_rgb, b.max_abs_error_rgb, rtol=1e-12)
        np.testing.assert_allclose(a.rms_error_rgb, b.rms_error_rgb, rtol=1e-9)
        np.testing.assert_allclose(a.position_error, b.position_error, rtol=1e-12)


@pytest.mark.parametrize(
    ("where", "value"), [("output", np.nan), ("output", np.inf), ("position", np.nan), ("position", -np.inf)]
)
def test_a_non_finite_vertex_takes_the_per_frame_path(where: str, value: float) -> None:
    count, vertices = len(FRAMES), 50
    reference = np.ones((count, vertices, 3))
    clip = np.ones((count, vertices, 4))
    outputs, positions = reference.astype(np.float32), clip.astype(np.float32)
    (outputs if where == "output" else positions)[3, 7, 1] = value
    results = score_frames(FRAMES, outputs, positions, reference, clip, GradeConfig())
    assert [r.non_finite for r in results] == [0, 0, 0, 1] + [0] * (count - 4)
    assert not results[3].passed and results[2].passed


def _result(hidden: bool, passed: bool, position_error: float = 0.0) -> FrameResult:
    return FrameResult(
        set="s", set_index=0, hidden=hidden, angle=0.0, max_abs_error=0.0, max_abs_error_rgb=(0.0, 0.0, 0.0),
        rms_error=0.0, rms_error_rgb=(0.0, 0.0, 0.0), non_finite=0, position_error=position_error,
        passed=passed,
    )  # fmt: skip


@given(
    course=st.lists(st.booleans(), min_size=1, max_size=12),
    hidden=st.lists(st.booleans(), max_size=6),
    moved=st.booleans(),
    weights=st.tuples(*[st.sampled_from([0.0, 1.0, 10.0, 30.0, 60.0, 7.5])] * 3),
    positions_graded=st.booleans(),
)
def test_score_parts_add_up_to_the_score_and_their_maxima_to_100(
    course: list[bool],
    hidden: list[bool],
    moved: bool,
    weights: tuple[float, float, float],
    positions_graded: bool,
) -> None:
    frames = [_result(False, p) for p in course] + [_result(True, p) for p in hidden]
    if moved:
        frames[0] = _result(False, course[0], position_error=1.0)
    rubric = Rubric(*weights)
    parts = rubric_parts(frames, rubric, 1e-4, positions_graded)
    score = rubric_score(frames, rubric, 1e-4, positions_graded)
    assert score == pytest.approx(sum(p.points for p in parts), abs=1e-9)
    if parts:
        assert sum(p.max_points for p in parts) == pytest.approx(100.0, abs=0.02)
    for part in parts:
        assert 0.0 <= part.points <= part.max_points + 1e-9 and part.name and part.name_ja
    keys = [p.key for p in parts]
    assert ("hidden_sets" in keys) == (bool(hidden) and weights[1] > 0)
    assert ("positions" in keys) == (positions_graded and weights[2] > 0)
    right = {"course_sets": all(course), "hidden_sets": all(hidden), "positions": not moved}
    assert (score == 100.0) == (bool(parts) and all(right[k] for k in keys))
