from __future__ import annotations

import numpy as np
import pytest

from grader.pipelines.hidden_sets import CHECK_NORMALS, hidden_sets, min_irradiance
from grader.reference.catalog import load_scene
from grader.scenes.catalog import scene_files
from grader.scenes.coefficients import load_coefficient_sets
from grader.scenes.frames import angle_at, frame_at, graded_frames, set_shown_at
from grader.scenes.transforms import cofactor_normal_matrix, look_at, perspective, rotate_y
from grader.sh.slide import K4, sh_basis_order2, slide_irradiance, unit_normals

SCENE = load_scene("ggsample10")
SETS = load_coefficient_sets(SCENE.folder / SCENE.coefficients)
SPHERE = unit_normals(np.random.default_rng(11).normal(size=(100_000, 3)))


def test_scene_file_describes_the_course_program() -> None:
    assert SCENE.viewport == (640, 480)
    assert SCENE.clear_color == (0.1, 0.2, 0.3, 0.0)
    assert SCENE.camera.eye == (0.0, 1.0, 2.3)
    assert SCENE.projection.fovy == 0.5 and SCENE.projection.near == 1.0
    assert [e.kind for e in SCENE.effects] == ["sh_irradiance"]
    assert "ggsample10" in scene_files()


def test_timeline_two_turns_and_one_set_per_second() -> None:
    assert set_shown_at(SCENE, 0.99) == 0 and set_shown_at(SCENE, 1.0) == 1
    assert set_shown_at(SCENE, 19.5) == 9
    assert angle_at(SCENE, 5.0) == pytest.approx(2 * np.pi)  # one turn in 5 s
    frames = graded_frames(SCENE, SETS)
    assert [f.set_index for f in frames] == list(range(10))
    assert frames[3].angle == pytest.approx(4 * np.pi * 0.35)  # mid-second of set 3
    assert frame_at(SCENE, 3.5, SETS).angle == pytest.approx(frames[3].angle)


def test_sh9_is_what_follows_in_memory() -> None:
    frames = graded_frames(SCENE, SETS)
    assert frames[0].sh.shape == (10, 3)
    assert np.array_equal(frames[0].sh[9], SETS[1].coefficients[0])
    assert np.array_equal(frames[9].sh[9], SETS[0].coefficients[0])


def test_matrices() -> None:
    view = look_at([0, 1, 2.3], [0, 0, 0], [0, 1, 0])
    eye_origin = view @ np.array([0, 1, 2.3, 1.0])
    assert np.allclose(eye_origin, [0, 0, 0, 1])
    target = view @ np.array([0, 0, 0, 1.0])
    assert target[0] == pytest.approx(0) and target[1] == pytest.approx(0) and target[2] < 0
    p = perspective(0.5, 4 / 3, 1, 15)
    near_point = p @ np.array([0, 0, -1, 1.0])
    assert near_point[2] / near_point[3] == pytest.approx(-1.0)
    mw = view @ rotate_y(0.7)
    assert np.allclose(cofactor_normal_matrix(mw)[:3, :3], mw[:3, :3])  # rigid: the rotation
    scaled = mw @ np.diag([2.0, 2.0, 2.0, 1.0])
    cof = cofactor_normal_matrix(scaled)[:3, :3]
    assert np.allclose(cof, np.linalg.det(scaled[:3, :3]) * np.linalg.inv(scaled[:3, :3]).T)


def test_normal_matrix_columns_are_numpys_cross_products_to_the_bit() -> None:
    """The reference and the uniforms use these matrices: written on floats for speed,
    they must be the very numbers np.cross gives (det · inverse transposed, the same
    cofactors by another route, differs in the last bits for all 500 of these)."""
    rng = np.random.default_rng(4)
    for _ in range(500):
        mw = rng.normal(size=(4, 4)) * rng.choice([1e-3, 1.0, 1e3])
        c0, c1, c2 = mw[:3, 0], mw[:3, 1], mw[:3, 2]
        expected = np.stack([np.cross(c1, c2), np.cross(c2, c0), np.cross(c0, c1)], axis=1)
        assert np.array_equal(cofactor_normal_matrix(mw)[:3, :3], expected)


def test_hidden_sets_are_seeded_plausible_and_unlike_the_course() -> None:
    a, b = hidden_sets(4, 123), hidden_sets(4, 123)
    assert all(np.array_equal(x.coefficients, y.coefficients) for x, y in zip(a, b, strict=True))
    c = hidden_sets(4, 124)
    assert not np.allclose(a[0].coefficients, c[0].coefficients)
    for s in hidden_sets(50, 9):
        floor = min_irradiance(s.coefficients)
        assert floor >= 0.0  # physically plausible: lit from every direction
        assert s.hidden and np.isfinite(s.coefficients).all()
        assert min(np.abs(s.coefficients - course.coefficients).max() for course in SETS) > 0.05
        # The brightest direction in the course probes' range, the darkest at 2 % of it,
        # measured on other normals than the ones the sets were checked on.
        irradiance = slide_irradiance(SPHERE, s.coefficients)
        assert 0.8 * 0.99 < irradiance.max() <= 2.2 * 1.01
        assert irradiance.min() >= 0.02 * irradiance.max() * 0.9


def _hidden_sets_measured_twice(count: int, seed: int) -> list[np.ndarray]:
    """The hidden sets as first written: the irradiance measured again after the lift."""
    rng, made = np.random.default_rng(seed), []
    for _ in range(count):
        coefficients = np.zeros((9, 3))
        coefficients[0] = rng.uniform(0.05, 0.6, size=3) * 2.0 * np.sqrt(np.pi)
        for _ in range(rng.integers(2, 5)):
            direction = rng.normal(size=3)
            direction /= np.linalg.norm(direction)
            power = rng.uniform(0.2, 2.0) * rng.dirichlet([2.0, 2.0, 2.0]) * 3.0
            coefficients += np.outer(sh_basis_order2(direction[None, :])[0], power)
        irradiance = slide_irradiance(CHECK_NORMALS, coefficients)
        shortfall = 0.02 * irradiance.max() - irradiance.min()
        if shortfall > 0:
            coefficients[0] += shortfall / K4
        coefficients *= rng.uniform(0.8, 2.2) / slide_irradiance(CHECK_NORMALS, coefficients).max()
        made.append(coefficients)
    return made


def test_hidden_sets_scale_their_lifted_peak_without_measuring_it_again() -> None:
    """The lift adds k4·L00 = the shortfall in every direction, so the peak after it is
    the peak before plus the shortfall: the same sets as measuring again, to rounding."""
    for seed in (9, 20240610, 77):
        again = _hidden_sets_measured_twice(12, seed)
        for made, expected in zip(hidden_sets(12, seed), again, strict=True):
            assert np.allclose(made.coefficients, expected, rtol=1e-12, atol=1e-15)
