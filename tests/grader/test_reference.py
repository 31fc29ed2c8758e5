"""The slide's formula against an independent route to the same irradiance."""

from __future__ import annotations

import numpy as np
import pytest

from grader.config import SHADERS_DIR
from grader.scenes.coefficients import load_coefficient_sets
from grader.sh.slide import (
    K1,
    K2,
    K3,
    K4,
    K5,
    basis_polynomials,
    convolved_irradiance,
    expected_term_weights,
    slide_irradiance,
    unit_normals,
)  # fmt: skip

SETS = load_coefficient_sets(SHADERS_DIR / "ggsample10" / "shcoeff.json")
NORMALS = unit_normals(np.random.default_rng(7).normal(size=(20000, 3)))


@pytest.mark.parametrize("index", range(10))
def test_slide_formula_equals_clamped_cosine_convolution(index: int) -> None:
    coefficients = SETS[index].coefficients
    slide = slide_irradiance(NORMALS, coefficients)
    exact = convolved_irradiance(NORMALS, coefficients)
    # The slide's k1..k5 are rounded to 6 digits: relative rounding <= 1.3e-6 each,
    # coefficients below 1 in size, nine terms: the sum stays below 5e-6.
    assert np.abs(slide - exact).max() < 5e-6
    assert np.abs(slide - exact).max() > 1e-9  # ...but the rounding is really there


def test_exact_constants_match_the_slide_to_its_rounding() -> None:
    pi = np.pi
    exact = {
        K1: pi / 16 * np.sqrt(15 / pi),
        K2: pi / 3 * np.sqrt(3 / (4 * pi)),
        K3: 3 * pi / 16 * np.sqrt(5 / pi),
        K4: np.sqrt(pi) / 2,
        K5: pi / 16 * np.sqrt(5 / pi),
    }
    # Printed with six decimals; k2 and k3 are off by a little more than half a unit
    # of the last digit (6.5e-7 and 1.1e-6), so the bound is 1.5e-6, not 5e-7.
    for printed, value in exact.items():
        assert abs(printed - value) < 1.5e-6
    assert abs(K3 - 3 * K5) == pytest.approx(1e-6, abs=2e-7)


@pytest.mark.parametrize("index", [0, 4, 9])
def test_polynomials_times_weights_is_the_slide_written_out(index: int) -> None:
    """`slide_irradiance` is a product of polynomials and weights; the slide as printed,
    term by term, gives the same irradiance to float64 rounding (a dropped, doubled or
    misplaced constant moves it by 0.1 or more)."""
    L = SETS[index].coefficients
    x, y, z = (NORMALS[:, i : i + 1] for i in range(3))
    printed = (
        K1 * L[8] * (x * x - y * y) + K3 * L[6] * z * z + K4 * L[0] - K5 * L[6]
        + 2 * K1 * (L[4] * x * y + L[7] * x * z + L[5] * y * z)
        + 2 * K2 * (L[3] * x + L[1] * y + L[2] * z)
    )  # fmt: skip
    assert np.abs(slide_irradiance(NORMALS, L) - printed).max() < 1e-13


def test_term_weights_rebuild_the_formula() -> None:
    coefficients = SETS[3].coefficients
    rebuilt = basis_polynomials(NORMALS) @ expected_term_weights() @ coefficients
    assert np.abs(rebuilt - slide_irradiance(NORMALS, coefficients)).max() < 1e-12


def test_zero_normal_stays_finite() -> None:
    n = unit_normals(np.array([[0.0, 0.0, 0.0], [0.0, 2.0, 0.0]]))
    assert np.isfinite(n).all() and n[1].tolist() == [0.0, 1.0, 0.0]
