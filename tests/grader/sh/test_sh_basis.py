"""Real SH basis: convention, orthonormality, scipy cross-check, A_l and k1..k5."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.typing import NDArray
from scipy.special import eval_legendre, sph_harm_y

from grader.sh.basis import (
    MAX_DEGREE,
    Y00,
    clamped_cosine_coefficients,
    coefficient_name,
    kernel_energy_fraction,
    normalize_directions,
    real_sh,
    real_sh_angles,
    sh_count,
    sh_degrees,
    sh_index,
    slide_constants,
)

SLIDE = {"k1": 0.429043, "k2": 0.511664, "k3": 0.743125, "k4": 0.886227, "k5": 0.247708}


def random_unit(count: int, seed: int = 0) -> NDArray[np.float64]:
    v = np.random.default_rng(seed).normal(size=(count, 3))
    return v / np.linalg.norm(v, axis=1, keepdims=True)


def gauss_grid(lmax: int) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Directions and weights exact for polynomials of degree 2·lmax on the sphere:
    Gauss-Legendre in cos θ (lmax+1 nodes: exact to degree 2lmax+1) times 2lmax+1
    uniform azimuths (exact for trigonometric degree 2lmax)."""
    t, wt = np.polynomial.legendre.leggauss(lmax + 1)
    nphi = 2 * lmax + 1
    phi = 2.0 * np.pi * np.arange(nphi) / nphi
    ct, ph = np.meshgrid(t, phi, indexing="ij")
    st = np.sqrt(1.0 - ct * ct)
    d = np.stack([st * np.cos(ph), st * np.sin(ph), ct], axis=-1).reshape(-1, 3)
    w = (wt[:, None] * np.full(nphi, 2.0 * np.pi / nphi)[None, :]).reshape(-1)
    return d, w


def test_index_layout() -> None:
    assert sh_count(2) == 9
    assert [sh_index(1, -1), sh_index(1, 0), sh_index(1, 1), sh_index(2, -2)] == [1, 2, 3, 4]
    assert [coefficient_name(i) for i in range(9)] == [
        "L00", "L1-1", "L10", "L11", "L2-2", "L2-1", "L20", "L21", "L22",
    ]  # fmt: skip
    assert sh_degrees(2).tolist() == [0, 1, 1, 1, 2, 2, 2, 2, 2]
    with pytest.raises(ValueError):
        sh_index(1, 2)


def test_order_two_matches_the_papers_polynomials() -> None:
    n = random_unit(200)
    x, y, z = n.T
    # The exact constants behind the printed 0.282095, 0.488603, 1.092548, 0.315392,
    # 0.546274; the printed ones agree with them to their last digit.
    c0, c1 = 0.5 / math.sqrt(math.pi), math.sqrt(3 / (4 * math.pi))
    c2, c20 = math.sqrt(15 / (4 * math.pi)), math.sqrt(5 / (16 * math.pi))
    c22 = 0.5 * c2
    for exact, printed in [(c0, 0.282095), (c1, 0.488603), (c2, 1.092548), (c20, 0.315392)]:
        assert abs(exact - printed) <= 5e-7
    assert abs(c22 - 0.546274) <= 5e-7
    expected = np.stack(
        [
            np.full_like(x, c0), c1 * y, c1 * z, c1 * x,
            c2 * x * y, c2 * y * z, c20 * (3 * z * z - 1), c2 * x * z, c22 * (x * x - y * y),
        ],
        axis=1,
    )  # fmt: skip
    # Both sides are a few float64 roundings of O(1) values.
    np.testing.assert_allclose(real_sh(n, 2), expected, rtol=0, atol=1e-15)


def test_orthonormal_by_exact_quadrature_to_degree_24() -> None:
    d, w = gauss_grid(24)
    y = real_sh(d, 24)
    gram = (y * w[:, None]).T @ y
    # 1326 nodes: each Gram entry is a sum of O(1) terms, rounding ~1e-15 each.
    assert np.abs(gram - np.eye(sh_count(24))).max() < 1e-12


def test_orthonormal_at_degree_64() -> None:
    d, w = gauss_grid(64)
    y = real_sh(d, 64)
    top = slice(sh_index(60, -60), sh_count(64))  # degrees 60..64 against all 4225
    gram = (y[:, top] * w[:, None]).T @ y
    expected = np.eye(sh_count(64))[top]
    # Measured 4e-14; the values at the poles reach 1e12 times sin^m θ, so allow more.
    assert np.abs(gram - expected).max() < 1e-10


def test_addition_theorem_to_degree_64() -> None:
    """Σ_m Y_lm(a) Y_lm(b) = (2l+1)/4π P_l(a·b): checks every m of a degree at once."""
    a, b = random_unit(40, 1), random_unit(40, 2)
    ya, yb = real_sh(a, 64), real_sh(b, 64)
    cos_ab = np.sum(a * b, axis=1)
    for l in (1, 2, 7, 30, 64):  # noqa: E741
        s = slice(sh_index(l, -l), sh_index(l, l) + 1)
        lhs = np.sum(ya[:, s] * yb[:, s], axis=1)
        rhs = (2 * l + 1) / (4 * math.pi) * eval_legendre(l, cos_ab)
        # Values are O((2l+1)/4π); rounding accumulates over 2l+1 terms.
        np.testing.assert_allclose(lhs, rhs, rtol=0, atol=1e-13 * (2 * l + 1))


def scipy_real_sh(
    deg: int, m: int, theta: NDArray[np.float64], phi: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Real basis from scipy's complex one: sph_harm_y(n, m, polar, azimuth) includes
    the Condon-Shortley phase (-1)^m, which the assignment's real basis does not."""
    c = sph_harm_y(deg, abs(m), theta, phi)
    sign = (-1.0) ** abs(m)
    if m > 0:
        return np.asarray(math.sqrt(2) * sign * c.real)
    if m < 0:
        return np.asarray(math.sqrt(2) * sign * c.imag)
    return np.asarray(c.real)


def test_matches_scipy_to_degree_30() -> None:
    rng = np.random.default_rng(3)
    theta = np.concatenate([rng.uniform(0, np.pi, 60), [0.0, np.pi, 1e-9, np.pi / 2]])
    phi = np.concatenate([rng.uniform(0, 2 * np.pi, 60), [0.3, 2.0, 1.0, 0.0]])
    ours = real_sh_angles(theta, phi, 30)
    worst = 0.0
    for l in range(31):  # noqa: E741
        for m in range(-l, l + 1):
            worst = max(
                worst,
                float(np.abs(ours[:, sh_index(l, m)] - scipy_real_sh(l, m, theta, phi)).max()),
            )
    # Values are at most sqrt((2l+1)/4π) ≈ 1.6; measured 8e-14.
    assert worst < 1e-11


def test_poles_are_finite_and_exact_to_high_degree() -> None:
    lmax = 300
    y = real_sh(np.array([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]]), lmax)
    assert np.isfinite(y).all()
    degrees = sh_degrees(lmax)
    m = np.arange(sh_count(lmax)) - degrees * (degrees + 1)
    assert np.all(y[:, m != 0] == 0.0)  # sin^m θ is exactly 0 there
    l = np.arange(lmax + 1)  # noqa: E741
    zonal = np.sqrt((2 * l + 1) / (4 * math.pi))
    # The recurrence's rounding grows about linearly with l: measured 1.6e-13 at l = 300.
    np.testing.assert_allclose(y[0, m == 0], zonal, rtol=1e-12)
    np.testing.assert_allclose(y[1, m == 0], zonal * (-1.0) ** l, rtol=1e-12)


def test_degree_limit() -> None:
    with pytest.raises(ValueError):
        real_sh(np.array([0.0, 0.0, 1.0]), MAX_DEGREE + 1)
    with pytest.raises(ValueError):
        real_sh(np.array([0.0, 0.0, 1.0]), -1)


def test_clamped_cosine_coefficients_closed_forms() -> None:
    a = clamped_cosine_coefficients(10)
    expected = [math.pi, 2 * math.pi / 3, math.pi / 4, 0.0, -math.pi / 24, 0.0, math.pi / 64]
    np.testing.assert_allclose(a[:7], expected, rtol=1e-15, atol=0)
    assert np.all(a[3::2] == 0.0)


def test_clamped_cosine_coefficients_by_quadrature() -> None:
    """Funk-Hecke: A_l = 2π ∫_0^1 t P_l(t) dt, integrated exactly by Gauss-Legendre."""
    lmax = 40
    t, w = np.polynomial.legendre.leggauss(40)
    t, w = 0.5 * (t + 1.0), 0.5 * w  # onto [0, 1]
    numeric = [2 * math.pi * float(np.sum(w * t * eval_legendre(deg, t))) for deg in range(lmax + 1)]
    np.testing.assert_allclose(clamped_cosine_coefficients(lmax), numeric, rtol=0, atol=1e-13)


def test_kernel_energy_fraction() -> None:
    # 3/8 + 1/2 + 15/128 = 127/128: the "99%" of Ramamoorthi & Hanrahan, exactly.
    assert kernel_energy_fraction(2) == pytest.approx(127 / 128, abs=1e-15)
    assert kernel_energy_fraction(0) == pytest.approx(3 / 8, abs=1e-15)
    assert kernel_energy_fraction(200) == pytest.approx(1.0, abs=1e-5)


def test_slide_constants() -> None:
    """k1..k5 from A_l and this basis.

    Derived exactly, k1 = 0.4290428, k2 = 0.5116634, k3 = 0.7431239, k4 = 0.8862269,
    k5 = 0.2477080: k1, k4, k5 round to the printed six decimals, k2 and k3 are one
    unit of the sixth decimal off.  The printed k2 and k3 are what A_l times the basis
    constants already rounded to six digits (0.488603, 0.315392) give; that route in turn
    misses k4 (π·0.282095 = 0.8862276).  Every printed constant is within 1.2e-6 of the
    exact one, the "about 1e-6" the assignment speaks of.
    """
    k = slide_constants()
    for name in ("k1", "k4", "k5"):
        assert round(k[name], 6) == SLIDE[name]
    for name in SLIDE:
        assert abs(k[name] - SLIDE[name]) < 1.2e-6
    a0, a1, a2 = clamped_cosine_coefficients(2)
    rounded = {
        "k1": a2 * 0.546274, "k2": a1 * 0.488603 / 2, "k3": 3 * a2 * 0.315392, "k5": a2 * 0.315392,
    }  # fmt: skip
    for name, value in rounded.items():
        assert round(value, 6) == SLIDE[name]
    assert round(a0 * 0.282095, 6) != SLIDE["k4"]
    # The relations the assignment states: 2k1 = A2·1.092548 (to rounding), k3 ≠ 3k5 at 1e-6.
    assert abs(2 * k["k1"] - a2 * math.sqrt(15 / (4 * math.pi))) < 1e-15
    assert abs(SLIDE["k3"] - 3 * SLIDE["k5"]) > 1e-7


def test_zero_direction_gets_the_spherical_mean() -> None:
    unit, degenerate = normalize_directions(np.array([[0.0, 0.0, 0.0], [0.0, -0.0, 2.0]]))
    assert unit.tolist() == [[0.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
    assert degenerate.tolist() == [True, False]
    y = real_sh(np.zeros((2, 3)), 4)
    assert np.isfinite(y).all()
    assert np.all(y[:, 0] == Y00)
    assert np.all(y[:, 1:] == 0.0)


def test_non_finite_direction_is_refused() -> None:
    with pytest.raises(ValueError):
        real_sh(np.array([[np.nan, 0.0, 1.0]]), 2)
    with pytest.raises(ValueError):
        real_sh(np.array([[np.inf, 0.0, 1.0]]), 2)
    with pytest.raises(ValueError):
        real_sh(np.zeros((3, 2)), 2)
