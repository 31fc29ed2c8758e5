"""Irradiance from SH and by direct integration: closed forms, the slide, ringing."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.typing import NDArray

from grader.scenes.coefficient_files import environment_sets
from grader.sh.basis import Y00, real_sh, sh_count, slide_constants
from grader.sh.envmap import EnvMap, NonFiniteMapError, constant_map, sun_direction, sun_map
from grader.sh.irradiance import (
    direct_irradiance,
    fibonacci_directions,
    find_negative_irradiance,
    irradiance_minimum,
    sh_irradiance,
)
from grader.sh.project import project

SLIDE = {"k1": 0.429043, "k2": 0.511664, "k3": 0.743125, "k4": 0.886227, "k5": 0.247708}


def slide_formula(n: NDArray[np.float64], c: NDArray[np.float64], k: dict[str, float]) -> NDArray[np.float64]:
    """The lecture slide's E(n), written exactly as the assignment prints it."""
    x, y, z = (n[:, i : i + 1] for i in range(3))
    k1, k2, k3, k4, k5 = (k[name] for name in ("k1", "k2", "k3", "k4", "k5"))
    return (
        k1 * c[8] * (x * x - y * y) + k3 * c[6] * z * z + k4 * c[0] - k5 * c[6]
        + 2 * k1 * (c[4] * x * y + c[7] * x * z + c[5] * y * z)
        + 2 * k2 * (c[3] * x + c[1] * y + c[2] * z)
    )  # fmt: skip


def test_order_two_irradiance_is_the_slides_formula() -> None:
    n = fibonacci_directions(500)
    for _, c in environment_sets():
        ours = sh_irradiance(c, n)
        np.testing.assert_allclose(ours, slide_formula(n, c, slide_constants()), atol=1e-14)
        # The printed constants are within 1.2e-6 of the exact ones (test_sh_basis), so
        # the slide with them differs by at most 1.2e-6 × 4 Σ|L| (|x|,|y|,|z| ≤ 1).
        bound = 1.2e-6 * 4 * np.abs(c).sum(axis=0)
        assert np.all(np.abs(ours - slide_formula(n, c, SLIDE)) <= bound)


def test_constant_radiance_gives_pi_times_radiance() -> None:
    n = np.vstack([fibonacci_directions(200), np.eye(3), -np.eye(3)])
    c = np.zeros((sh_count(4), 3))
    c[0] = 2 * math.sqrt(math.pi) * np.array([1.0, 0.5, 2.0])  # L00 of radiance L
    np.testing.assert_allclose(sh_irradiance(c, n), math.pi * np.array([1.0, 0.5, 2.0]) + 0 * n, rtol=1e-15)
    # Directly over a map the midpoint sum converges at second order; measured
    # max |E/π - 1| = 0.12 (π/H)² (largest for n = ±y, where rows meet the terminator
    # edge-on).
    errors = [np.abs(direct_irradiance(constant_map(1.0, h), n)[:, 0] / math.pi - 1).max() for h in (64, 128)]
    assert errors[0] < 0.2 * (math.pi / 64) ** 2
    assert errors[1] < 0.2 * (math.pi / 128) ** 2
    assert 3.5 < errors[0] / errors[1] < 4.5


def test_small_sun_gives_its_power_times_the_clamped_cosine() -> None:
    radius, power = 0.02, 7.0
    s = sun_direction(1.1, 2.5)
    env = sun_map(s, radius, power, 256)
    n = np.vstack([fibonacci_directions(1500), s[None, :]])
    e = direct_irradiance(env, n)[:, 0]
    # Every sun pixel's centre is within `radius` of s, so |n·ω - n·s| ≤ |ω - s| ≤
    # 2 sin(r/2), and max(·, 0) is 1-Lipschitz; Σ L dω is exactly the power.
    bound = power * 2 * math.sin(radius / 2)
    assert np.all(np.abs(e - power * np.maximum(n @ s, 0.0)) <= bound * (1 + 1e-12))
    assert power * math.cos(radius) <= e[-1] <= power
    assert np.all(e[n @ s < -math.sin(radius) - 1e-9] == 0.0)


def test_sh_irradiance_of_a_sun_approaches_the_truth_with_order() -> None:
    s = sun_direction(0.8, -1.0)
    env = sun_map(s, 0.1, 1.0, 128)
    n = fibonacci_directions(800)
    truth = direct_irradiance(env, n)[:, 0]
    c = project(env, 16)
    worst = [np.abs(sh_irradiance(c, n, lmax=order)[:, 0] - truth).max() for order in (2, 4, 8, 16)]
    assert worst == sorted(worst, reverse=True)
    # At order 2 a near-delta light is off by up to 3/32 of its power (at the terminator).
    assert 0.06 < worst[0] < 3 / 32 + 0.005


def delta_light(direction: NDArray[np.float64], power: float, order: int = 2) -> NDArray[np.float64]:
    """Coefficients of a delta light of ∫L dω = power: L_lm = power · Y_lm(direction)."""
    return power * real_sh(direction, order)[:, None]


def test_delta_light_order_two_profile() -> None:
    """E₂(γ) = P (3/32 + cos γ / 2 + 15 cos² γ / 32), from A0..A2 and the addition theorem."""
    s = np.array([0.3, -0.5, 0.8]) / math.sqrt(0.98)
    n = fibonacci_directions(300)
    c = n @ s
    e = sh_irradiance(delta_light(s, 2.0), n)[:, 0]
    np.testing.assert_allclose(e, 2.0 * (3 / 32 + c / 2 + 15 * c * c / 32), atol=1e-14)


def test_negative_irradiance_is_located() -> None:
    s = np.array([0.0, 1.0, 0.0])
    found = find_negative_irradiance(delta_light(s, 1.0))
    assert found is not None and found.negative
    # The minimum of 3/32 + c/2 + 15c²/32 is -19/480 at c = -8/15, on a ring around -s.
    assert found.value == pytest.approx(-19 / 480, abs=1e-12)
    angle = math.acos(float(np.dot(found.direction, s)))
    assert angle == pytest.approx(math.acos(-8 / 15), abs=1e-5)
    assert 0.1 < found.negative_fraction < 0.5
    assert "negative" in found.describe()
    flat = np.zeros((9, 3))
    flat[0] = 1.0
    assert find_negative_irradiance(flat) is None
    assert irradiance_minimum(flat).value == pytest.approx(math.pi * Y00, rel=1e-14)


def test_zero_normal_gets_the_mean_irradiance() -> None:
    env = sun_map(sun_direction(0.4, 0.4), 0.3, 2.0, 64, background=0.5)
    c = project(env, 2)
    zero = np.zeros((1, 3))
    mean_sh = sh_irradiance(c, zero)
    mean_direct = direct_irradiance(env, zero)
    assert np.isfinite(mean_sh).all() and np.isfinite(mean_direct).all()
    np.testing.assert_allclose(mean_sh[0], math.pi * Y00 * c[0], rtol=1e-15)
    # ¼ Σ L dω on both routes: A0 L00 Y00 = π (Σ L dω Y00) Y00 = Σ L dω / 4.
    np.testing.assert_allclose(mean_sh, mean_direct, rtol=1e-13)


def test_direct_irradiance_refuses_non_finite_maps() -> None:
    pixels = np.ones((8, 16, 3))
    pixels[4, 4, 2] = np.nan
    with pytest.raises(NonFiniteMapError, match="1 NaN"):
        direct_irradiance(EnvMap(pixels), np.eye(3))


def test_coefficient_checks() -> None:
    with pytest.raises(ValueError):
        sh_irradiance(np.ones((5, 3)), np.eye(3))
    with pytest.raises(ValueError):
        sh_irradiance(np.full((9, 3), np.nan), np.eye(3))
    with pytest.raises(ValueError):
        sh_irradiance(np.ones((9, 3)), np.eye(3), lmax=3)
