"""The transfer model, the normal reconstruction and the output functions on arrays.

Shaders are written here as numpy functions of (normals, coefficients), each one a
class of mistake; the probes are what the engine would feed them.  Hypothesis draws
near-degenerate inputs: the fits must either stay right or say they cannot decide.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from grader.diagnosis.linear_mistakes import analyze_transfer
from grader.diagnosis.nonlinear import fit_output_function
from grader.diagnosis.normal_vector import (
    Candidate,
    classify_vector,
    explains,
    vector_from_weights,
    vector_per_vertex,
)
from grader.diagnosis.transfer import fit_transfer, probe_sh, superposition
from grader.sh.slide import K2, K5, slide_irradiance, slide_polynomials, slide_weights

KDIFF = np.array([0.8, 0.8, 0.8])
Shader = Callable[[np.ndarray, np.ndarray], np.ndarray]


def sphere(count: int = 300) -> np.ndarray:
    i = np.arange(count) + 0.5
    z = 1 - 2 * i / count
    r = np.sqrt(1 - z * z)
    phi = np.pi * (1 + 5**0.5) * i
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


NORMALS = sphere()


def correct(n: np.ndarray, sh: np.ndarray) -> np.ndarray:
    return KDIFF * slide_irradiance(n, sh[:9])


def probe(shader: Shader, normals: np.ndarray = NORMALS) -> tuple[np.ndarray, np.ndarray]:
    outputs = np.stack([shader(normals, p) for p in probe_sh(10)])
    return outputs[0], outputs[1:]


def analysis(shader: Shader, normals: np.ndarray = NORMALS):  # type: ignore[no-untyped-def]
    zero, units = probe(shader, normals)
    fit = fit_transfer(normals, zero, units, KDIFF)
    assert fit.decidable and fit.polynomial
    return analyze_transfer(fit)


def test_polynomials_times_slide_weights_is_the_slide_formula() -> None:
    rng = np.random.default_rng(1)
    coefficients = rng.normal(size=(9, 3))
    rebuilt = slide_polynomials(NORMALS) @ slide_weights() @ coefficients
    assert np.allclose(rebuilt, slide_irradiance(NORMALS, coefficients), atol=1e-12)


def test_correct_shader_has_the_slides_map() -> None:
    assert analysis(correct).correct


def test_channels_swapped_red_and_blue() -> None:
    found = analysis(lambda n, sh: correct(n, sh)[:, ::-1])
    assert found.channels is not None and not found.terms
    assert np.allclose(found.channels.matrix, np.eye(3)[::-1])


def test_every_channel_from_the_red_coefficients() -> None:
    found = analysis(lambda n, sh: correct(n, sh[:, [0, 0, 0]]))
    assert found.channels is not None
    assert np.allclose(found.channels.matrix, [[1, 0, 0]] * 3)


def test_one_coefficient_read_from_another_channel_is_named() -> None:
    def shader(n: np.ndarray, sh: np.ndarray) -> np.ndarray:
        mixed = sh.copy()
        mixed[3] = sh[3][[2, 1, 0]]  # sh[3].bgr
        return correct(n, mixed)

    found = analysis(shader)
    assert found.channels is not None and found.channels.coefficients == (3,)
    assert not found.terms


def test_half_length_vector_is_read_as_the_normal_at_length_071() -> None:
    found = analysis(lambda n, sh: correct(n / np.sqrt(2), sh))
    assert found.vector is not None and not found.terms
    a, b = found.vector
    assert np.allclose(a, np.eye(3) / np.sqrt(2), atol=1e-6) and np.allclose(b, 0, atol=1e-6)
    kind = classify_vector(NORMALS @ a.T + b, NORMALS, [])
    assert kind is not None and kind.kind == "not_unit" and kind.length == pytest.approx(0.7071, abs=1e-3)


def test_y_and_z_swapped_in_the_normal_is_a_permutation() -> None:
    found = analysis(lambda n, sh: correct(n[:, [0, 2, 1]], sh))
    assert found.vector is not None
    a, b = found.vector
    kind = classify_vector(NORMALS @ a.T + b, NORMALS, [])
    assert kind is not None and kind.kind == "axes_permuted" and kind.detail["axes"] == ["x", "z", "y"]


def test_swapped_coefficients_are_one_finding() -> None:
    found = analysis(lambda n, sh: correct(n, sh[[0, 1, 2, 3, 4, 7, 6, 5, 8]]))
    assert [(t.kind, set(t.coefficients)) for t in found.terms] == [("swapped", {5, 7})]


def test_integer_division_makes_k2_zero() -> None:
    def shader(n: np.ndarray, sh: np.ndarray) -> np.ndarray:
        cut = sh.copy()
        cut[1:4] = 0
        return correct(n, cut)

    (only,) = analysis(shader).terms
    assert only.kind == "constant" and only.constant == "k2" and only.factor == pytest.approx(0)


def test_missing_k5_term() -> None:
    (only,) = analysis(lambda n, sh: correct(n, sh) + KDIFF * K5 * sh[6]).terms
    assert only.kind == "k5_missing" and only.coefficients == (6,)


def test_factor_two_missing_on_one_term() -> None:
    def shader(n: np.ndarray, sh: np.ndarray) -> np.ndarray:
        return correct(n, sh) - KDIFF * K2 * sh[1] * n[:, 1:2]

    (only,) = analysis(shader).terms
    assert only.kind == "factor" and only.coefficients == (1,) and only.factor == pytest.approx(0.5)


def test_kdiff_left_out_is_a_scale() -> None:
    found = analysis(lambda n, sh: correct(n, sh) / 0.8)
    assert found.scale is not None and np.allclose(found.scale, 1.25)


def test_mistake_in_one_channel_only_names_the_channel() -> None:
    def shader(n: np.ndarray, sh: np.ndarray) -> np.ndarray:
        out = correct(n, sh)
        out[:, 1] -= KDIFF[1] * 2 * K2 * sh[3, 1] * n[:, 0]  # green loses L11
        return out

    (only,) = analysis(shader).terms
    assert only.kind == "missing" and only.coefficients == (3,) and only.channels == (1,)


# -- the vector per vertex, when the responses are not polynomials of n ---------------


def _light(normals: np.ndarray) -> np.ndarray:
    positions = normals * 0.5 + np.array([0.0, 0.0, -2.5])
    direction = np.array([3.0, 4.0, 5.0]) - positions
    return direction / np.linalg.norm(direction, axis=1, keepdims=True)


def test_light_vector_used_as_the_normal_is_recognised() -> None:
    light = _light(NORMALS)
    zero, units = probe(lambda n, sh: correct(light, sh))
    fit = fit_transfer(NORMALS, zero, units, KDIFF)
    assert not fit.polynomial
    responses = np.stack([(units[3 * k] - zero)[:, 0] / KDIFF[0] for k in range(9)])
    u, g = vector_per_vertex(responses)
    assert explains(responses, u, g) and np.allclose(g, 1)
    found = classify_vector(u, NORMALS, [Candidate("light_vector", "l", light)])
    assert found is not None and found.kind == "light_vector"


def test_vector_from_weights_of_the_slide_is_the_identity() -> None:
    a, b = vector_from_weights(slide_weights())
    assert np.allclose(a, np.eye(3)) and np.allclose(b, 0)


# -- superposition and output functions -----------------------------------------------


def _set(seed: int, scale: float = 1.0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    values = rng.normal(scale=0.3, size=(9, 3))
    values[0] = np.abs(values[0]) + 1.5
    return values * scale


def test_superposition_holds_for_linear_and_fails_for_clamped() -> None:
    coefficients = _set(3)
    sh = np.vstack([coefficients, np.zeros((1, 3))])
    for shader, linear in ((correct, True), (lambda n, s: np.maximum(correct(n, s), 0.0), False)):
        zero, units = probe(shader)
        result = superposition(zero, units, coefficients, shader(NORMALS, sh))
        assert result.decidable and result.holds is linear


@pytest.mark.parametrize(
    ("function", "kind"),
    [
        (lambda r: np.clip(r, 0, 1), "clamp_both"),
        (lambda r: np.minimum(r, 1), "clamp_one"),
        (lambda r: np.abs(r), "abs"),
        (lambda r: r / np.linalg.norm(r, axis=-1, keepdims=True), "normalize"),
        (lambda r: np.power(np.maximum(r, 0), 1 / 2.2), "gamma"),
    ],
)
def test_output_functions_are_found(function: Callable[[np.ndarray], np.ndarray], kind: str) -> None:
    coefficients = np.stack([_set(s) for s in range(4)])
    reference = np.stack([correct(NORMALS, c) for c in coefficients])
    reference[0, :5] = -0.05  # a few negative values, as the order-2 approximation rings
    found = fit_output_function(function(reference), reference, KDIFF, 1e-3)
    assert found is not None and found.kind == kind
    if kind == "gamma":
        assert found.exponent == pytest.approx(1 / 2.2, abs=1e-4)


# -- near-degenerate inputs: well-conditioned, or "cannot decide" ---------------------


def _cap(count: int, spread: float, seed: int) -> np.ndarray:
    """Normals within `spread` radians of +z."""
    rng = np.random.default_rng(seed)
    angle = rng.uniform(0, spread, count)
    phi = rng.uniform(0, 2 * np.pi, count)
    return np.stack([np.sin(angle) * np.cos(phi), np.sin(angle) * np.sin(phi), np.cos(angle)], axis=1)


@settings(max_examples=40, deadline=None)
@given(spread=st.floats(1e-4, 1.5), count=st.integers(1, 400), seed=st.integers(0, 2**16))
def test_concentrated_or_few_normals_decide_right_or_not_at_all(spread: float, count: int, seed: int) -> None:
    normals = _cap(count, spread, seed)
    shader = lambda n, sh: correct(n, sh).astype(np.float32).astype(np.float64)  # noqa: E731
    zero, units = probe(shader, normals)
    fit = fit_transfer(normals, zero, units, KDIFF)
    if fit.decidable:
        assert fit.polynomial
        assert analyze_transfer(fit).correct  # a correct shader is never blamed
    mistaken = lambda n, sh: correct(n, sh[[0, 3, 2, 1, 4, 5, 6, 7, 8]])  # noqa: E731
    zero, units = probe(mistaken, normals)
    fit = fit_transfer(normals, zero, units, KDIFF)
    if fit.decidable:
        assert not analyze_transfer(fit).correct


@settings(max_examples=40, deadline=None)
@given(scale=st.sampled_from([1e-30, 1e-12, 1e-6, 1.0, 1e3]), seed=st.integers(0, 2**16))
def test_superposition_at_any_coefficient_scale(scale: float, seed: int) -> None:
    coefficients = _set(seed, scale)
    sh = np.vstack([coefficients, np.zeros((1, 3))])
    as_float32 = lambda n, s: correct(n, s).astype(np.float32).astype(np.float64)  # noqa: E731
    zero, units = probe(as_float32)
    result = superposition(zero, units, coefficients, as_float32(NORMALS, sh))
    assert not result.decidable or result.holds
    clamped = lambda n, s: np.maximum(as_float32(n, s), 0.0)  # noqa: E731
    zero, units = probe(clamped)
    result = superposition(zero, units, coefficients, clamped(NORMALS, sh))
    assert not result.decidable or not result.holds


def test_no_coefficients_at_all_cannot_decide() -> None:
    zero, units = probe(correct)
    result = superposition(zero, units, np.zeros((9, 3)), np.zeros_like(zero))
    assert not result.decidable
