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


def test_term_weights_rebuild_the_formula() -> None:
    coefficients = SETS[3].coefficients
    rebuilt = basis_polynomials(NORMALS) @ expected_term_weights() @ coefficients
    assert np.abs(rebuilt - slide_irradiance(NORMALS, coefficients)).max() < 1e-12


def test_zero_normal_stays_finite() -> None:
    n = unit_normals(np.array([[0.0, 0.0, 0.0], [0.0, 2.0, 0.0]]))
    assert np.isfinite(n).all() and n[1].tolist() == [0.0, 1.0, 0.0]
