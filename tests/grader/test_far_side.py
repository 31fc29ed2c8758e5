"""Where a failed frame's largest error lies (issue 22): an output clamped at zero fails
Grace Cathedral on vertices the camera does not see, its pictures alike; the report says
that the worst vertex faces away and the turn at which it faces the camera."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from grader import GradeConfig, load_scene
from grader.engine import Engine
from grader.pipelines.far_side import _facing, _facing_turned, worst_vertex_view
from grader.scenes.coefficients import load_coefficient_sets
from grader.scenes.frames import graded_frames
from grader.scenes.mesh import scene_mesh
from grader.scenes.transforms import rotate_y

CORPUS = Path(__file__).resolve().parent / "corpus"
CONFIG = GradeConfig(hidden_sets=0, diagnose=False, strict_compiler=False)


def test_a_clamped_output_fails_behind_the_model_and_says_where(engine: Engine) -> None:
    report = engine.grade((CORPUS / "clamped_output.vert").read_bytes(), "a.vert", CONFIG).report
    failed = [f for f in report.frames if not f.passed]
    assert [f.set for f in failed] == ["Grace Cathedral"]
    frame = failed[0]
    tolerance = report.tolerance or 0.0
    # the pictures show no difference, yet the vertices' largest error fails the frame
    assert frame.image_max_abs_error is not None and frame.image_max_abs_error <= tolerance
    assert frame.max_abs_error > tolerance
    assert frame.worst_in_view is False and frame.worst_turn is not None
    turned = round(math.degrees(frame.worst_turn)) % 360
    shown = round(math.degrees(frame.angle)) % 360
    assert abs((turned - shown + 180) % 360 - 180) > 45  # well round from the graded view
    # passed frames say nothing
    assert all(f.worst_in_view is None and f.worst_turn is None for f in report.frames if f.passed)


def test_the_worst_vertex_is_found_in_view_or_behind_with_the_turn_that_shows_it() -> None:
    scene = load_scene("ggsample10")
    sets = load_coefficient_sets(scene.folder / scene.coefficients)
    frame = graded_frames(scene, sets)[0]
    mesh = scene_mesh(scene)
    reference = np.zeros((mesh.vertex_count, 3))
    facing = np.array(
        [
            _facing(frame.model_view, p.astype(float), n.astype(float))
            for p, n in zip(mesh.positions, mesh.normals, strict=True)
        ]
    )
    for vertex, expect_in_view in ((int(np.argmax(facing)), True), (int(np.argmin(facing)), False)):
        output = reference.copy()
        output[vertex] = 0.5  # the one wrong vertex
        found = worst_vertex_view(frame, mesh, output, reference)
        assert found is not None and found[0] is expect_in_view
        view = frame.model_view @ rotate_y(-frame.angle)
        p, n = mesh.positions[vertex].astype(float), mesh.normals[vertex].astype(float)
        every = [_facing(view @ rotate_y(math.radians(d)), p, n) for d in range(360)]
        best = _facing(view @ rotate_y(found[1]), p, n)
        assert best > 0 and best >= max(every) - 0.01  # turned there, it faces the camera most
    nan = reference.copy()
    nan[:] = np.nan
    assert worst_vertex_view(frame, mesh, nan, reference) is None


def test_the_turns_at_once_agree_with_each_turns_own_matrices() -> None:
    scene = load_scene("ggsample10")
    frame = graded_frames(scene, load_coefficient_sets(scene.folder / scene.coefficients))[3]
    view = frame.model_view @ rotate_y(-frame.angle)
    turns = np.radians(np.arange(0, 360, 7.5))
    p, n = np.array([0.3, -0.2, 0.9]), np.array([0.6, 0.0, -0.8])
    each = [_facing(view @ rotate_y(float(turn)), p, n) for turn in turns]
    assert np.allclose(_facing_turned(view, p, n, turns), each, atol=1e-12)
