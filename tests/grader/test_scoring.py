"""The all-frames-at-once scoring path agrees with the careful per-frame one."""

from __future__ import annotations

import numpy as np

from grader.config import GradeConfig
from grader.pipelines.scoring import score_frame, score_frames
from grader.reference.catalog import load_scene
from grader.scenes.coefficients import load_coefficient_sets
from grader.scenes.frames import graded_frames

SCENE = load_scene("ggsample10")
FRAMES = graded_frames(SCENE, load_coefficient_sets(SCENE.folder / SCENE.coefficients))


def test_vectorized_and_per_frame_scores_agree() -> None:
    rng = np.random.default_rng(5)
    count, vertices = len(FRAMES), 300
    reference = rng.normal(size=(count, vertices, 3))
    clip = rng.normal(size=(count, vertices, 4)) + np.array([0, 0, 0, 3.0])
    outputs = (reference + rng.normal(scale=1e-4, size=reference.shape)).astype(np.float32)
    positions = (clip * (1 + 1e-6)).astype(np.float32)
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


def test_a_non_finite_vertex_takes_the_per_frame_path() -> None:
    count, vertices = len(FRAMES), 50
    reference = np.ones((count, vertices, 3))
    clip = np.ones((count, vertices, 4))
    outputs = reference.astype(np.float32)
    outputs[3, 7, 1] = np.nan
    results = score_frames(FRAMES, outputs, clip.astype(np.float32), reference, clip, GradeConfig())
    assert [r.non_finite for r in results] == [0, 0, 0, 1] + [0] * (count - 4)
    assert not results[3].passed and results[2].passed
