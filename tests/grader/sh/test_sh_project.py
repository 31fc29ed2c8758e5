"""Projection of maps onto SH: exactness, convergence, chunking, summation, memory."""

from __future__ import annotations

import itertools
import math
import tracemalloc

import numpy as np
from numpy.typing import NDArray

from grader.sh.basis import real_sh, sh_count
from grader.sh.envmap import (
    EnvMap,
    constant_map,
    pixel_directions,
    row_solid_angles,
    sh_map,
    sun_direction,
    sun_map,
)
from grader.sh.project import project
from grader.sh.summation import CompensatedSum


def test_constant_map_projects_to_l00_exactly() -> None:
    for h in (32, 64):
        c = project(constant_map((1.0, 2.0, 0.5), h), 4)
        # The row solid angles add up to 4π to rounding, so L00 = 2√π·L exactly.
        np.testing.assert_allclose(c[0], 2 * math.sqrt(math.pi) * np.array([1.0, 2.0, 0.5]), rtol=1e-14)


def test_constant_map_higher_bands_vanish_at_second_order() -> None:
    """Pixel-centre sampling integrates Y_lm, l > 0, with an O(h²) error, h = π/H:
    doubling the rows divides what is left by four."""
    rows = (32, 64, 128)
    rest = [np.abs(project(constant_map(1.0, h), 4)[1:, 0]).max() for h in rows]
    # Midpoint rule: error ≈ h²/24 · |f''| with |f''| up to about l² ≈ 16 here; measured
    # 0.32 h² (at L4,4).
    for h, r in zip(rows, rest, strict=True):
        assert r < 0.5 * (math.pi / h) ** 2
    for coarse, fine in itertools.pairwise(rest):
        assert 3.5 < coarse / fine < 4.5


def random_coefficients(order: int, seed: int) -> NDArray[np.float64]:
    return np.random.default_rng(seed).normal(size=(sh_count(order), 3))


def test_sh_derived_map_recovers_its_coefficients() -> None:
    c = random_coefficients(4, 7)
    errors = []
    for h in (64, 128):
        back = project(sh_map(c, h), 6)
        expected = np.zeros_like(back)
        expected[: c.shape[0]] = c
        errors.append(np.abs(back - expected).max())
    # Second order in the row height; about 1e-4 of the coefficients' size at H = 128.
    assert errors[1] < 2e-4 * np.abs(c).max()
    assert 3.5 < errors[0] / errors[1] < 4.5


def test_chunking_does_not_change_the_result() -> None:
    env = sh_map(random_coefficients(3, 1), 48)
    whole = project(env, 5, max_chunk_bytes=1 << 30)
    by_row = project(env, 5, max_chunk_bytes=1)  # one row per chunk
    np.testing.assert_allclose(by_row, whole, rtol=0, atol=1e-14)


def test_compensated_sum_keeps_what_plain_addition_loses() -> None:
    total = CompensatedSum((1,))
    plain = 0.0
    for v in (1e16, 1.0, -1e16, 1e-3):
        total.add(np.array([v]))
        plain += v
    assert plain != 1.001  # the naive running sum loses the 1
    assert total.value[0] == 1.001


def test_bright_sun_next_to_dim_sky_loses_nothing() -> None:
    """A sun of radiance 1e5 over a few pixels beside a sky of 0.1: every coefficient
    matches an exactly rounded sum (math.fsum) of the same per-pixel terms to a few
    ulps of the sky's own share."""
    h, w = 48, 96
    env = sun_map(sun_direction(1.0, 0.5), 0.03, 1.0, h, background=0.1)
    sun_pixels = env.pixels[..., 0] > 1.0
    env.pixels[sun_pixels] = 1e5
    assert 0 < sun_pixels.sum() < 20
    order = 2
    c = project(env, order, max_chunk_bytes=8 * w * 20 * 15)  # several chunks
    omega = row_solid_angles(h, w)
    y = real_sh(pixel_directions(h, w).reshape(-1, 3), order)
    terms = env.pixels[..., 0].reshape(-1) * np.repeat(omega, w)
    exact = np.array([math.fsum(terms * y[:, k]) for k in range(sh_count(order))])
    sky_share = 0.1 * 4 * math.pi * 0.2821  # the sky's part of L00
    assert np.abs(c[:, 0] - exact).max() < 1e-14 * sky_share * 100  # sun/sky ≈ 1e2 in L00
    # Linearity: taking the sun away leaves the sky's coefficients.
    sky = EnvMap(np.where(sun_pixels[..., None], 0.1, env.pixels), "sky")
    sun_only = EnvMap(np.where(sun_pixels[..., None], env.pixels - 0.1, 0.0), "sun")
    np.testing.assert_allclose(project(sky, order) + project(sun_only, order), c, rtol=0, atol=1e-12)


def test_delta_sun_at_degree_64_is_finite_and_exact() -> None:
    """A sun smaller than a pixel is one pixel holding all its power P, so its
    projection is exactly P·Y_lm(pixel centre) at every degree."""
    h, w = 32, 64
    env = sun_map(sun_direction(0.7, -2.0), 1e-6, 3.0, h)
    c = project(env, 64)
    assert np.isfinite(c).all()
    row, col = np.unravel_index(np.argmax(env.pixels[..., 0]), (h, w))
    expected = 3.0 * real_sh(pixel_directions(h, w)[row, col], 64)
    np.testing.assert_allclose(c[:, 0], expected, rtol=1e-12, atol=1e-13)


def test_big_map_projection_stays_in_bounded_memory() -> None:
    env = constant_map(1.0, 1024)  # 2048×1024, 48 MiB of pixels made before tracing
    budget = 8 << 20
    tracemalloc.start()
    project(env, 4, max_chunk_bytes=budget)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    # The basis chunk, its directions and a float64 copy of its rows, never the map.
    assert peak < 3 * budget
