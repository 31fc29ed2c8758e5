from __future__ import annotations

import numpy as np
import pytest

from grader.errors import SceneError
from grader.scenes.mesh import icosphere, load_obj, parse_obj


def test_course_bunny_loads_as_the_course_program_does(bunny_path) -> None:  # type: ignore[no-untyped-def]
    mesh = load_obj(bunny_path)
    assert mesh.vertex_count == 26037  # distinct (position, normal) pairs of face corners
    assert mesh.triangles.shape == (8679, 3)
    assert np.allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, atol=1e-5)
    assert int(mesh.triangles.max()) == mesh.vertex_count - 1
    # not rescaled: the file's own coordinates
    assert mesh.positions.min() == pytest.approx(-0.401592, abs=1e-6)


def test_quads_negative_indices_and_missing_normals() -> None:
    text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf -4 -3 -2 -1\n"
    mesh = parse_obj(text)
    assert mesh.triangles.tolist() == [[0, 1, 2], [0, 2, 3]]
    assert np.allclose(mesh.normals, [[0, 0, 1]] * 4)  # smooth normals computed


def test_same_position_with_two_normals_is_two_vertices() -> None:
    text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 -1\nf 1//1 2//1 3//1\nf 1//2 3//2 2//2\n"
    assert parse_obj(text).vertex_count == 6


def test_broken_obj_names_the_line() -> None:
    with pytest.raises(SceneError, match="line 2"):
        parse_obj("v 0 0 0\nf 1 2 3\n")


def test_icosphere_spreads_normals_evenly() -> None:
    sphere = icosphere(4, 0.5)
    assert sphere.vertex_count == 10 * 4**4 + 2
    assert np.allclose(np.linalg.norm(sphere.positions, axis=1), 0.5, atol=1e-6)
    # every direction has a vertex normal within 3 degrees
    rng = np.random.default_rng(0)
    probes = rng.normal(size=(500, 3))
    probes /= np.linalg.norm(probes, axis=1, keepdims=True)
    best = (probes @ sphere.normals.T.astype(np.float64)).max(axis=1)
    assert np.degrees(np.arccos(best.min())) < 3.0


def test_default_blob_covers_every_direction_and_is_not_round() -> None:
    from grader.scenes.mesh import blob

    mesh = blob(4, 0.5, 0.12)
    radii = np.linalg.norm(mesh.positions, axis=1)
    assert radii.max() / radii.min() > 1.15  # it visibly turns, unlike a sphere
    rng = np.random.default_rng(3)
    probes = rng.normal(size=(500, 3))
    probes /= np.linalg.norm(probes, axis=1, keepdims=True)
    best = (probes @ mesh.normals.T.astype(np.float64)).max(axis=1)
    assert np.degrees(np.arccos(best.min())) < 6.0
