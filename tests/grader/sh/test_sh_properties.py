"""Property tests for the hard cases: poles, axes, tiny and denormal normals, extreme
coefficients, cancellation in x² - y², delta suns at degree 64, bad pixels, ringing."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from numpy.typing import NDArray

from grader.sh.basis import normalize_directions, real_sh, sh_index
from grader.sh.envmap import (
    EnvMap,
    NonFiniteMapError,
    inspect_pixels,
    pixel_directions,
    sun_direction,
    sun_map,
)
from grader.sh.irradiance import find_negative_irradiance, sh_irradiance
from grader.sh.project import project

FAST = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
SLOW = settings(max_examples=6, deadline=None)

components = st.floats(-1.0, 1.0, allow_nan=False, allow_infinity=False)
nonzero_vectors = st.tuples(components, components, components).filter(
    lambda v: max(abs(c) for c in v) > 1e-3
)
AXES = [
    (1.0, 0.0, 0.0), (-1.0, 0.0, 0.0), (0.0, 1.0, 0.0),
    (0.0, -1.0, 0.0), (0.0, 0.0, 1.0), (0.0, 0.0, -1.0),
]  # fmt: skip


def order_two(v: NDArray[np.float64]) -> NDArray[np.float64]:
    x, y, z = v
    c1, c2 = math.sqrt(3 / (4 * math.pi)), math.sqrt(15 / (4 * math.pi))
    c20 = math.sqrt(5 / (16 * math.pi))
    return np.array([
        0.5 / math.sqrt(math.pi), c1 * y, c1 * z, c1 * x,
        c2 * x * y, c2 * y * z, c20 * (3 * z * z - 1), c2 * x * z, c2 / 2 * (x * x - y * y),
    ])  # fmt: skip


@FAST
@given(axis=st.sampled_from(AXES), scale=st.sampled_from([1.0, 1e-20, 1e-300, 5e-324, 1e300]))
def test_axes_and_poles_at_any_length(axis: tuple[float, float, float], scale: float) -> None:
    v = np.array(axis) * scale
    y = real_sh(v, 16)
    assert np.isfinite(y).all()
    np.testing.assert_allclose(y[:9], order_two(np.array(axis)), rtol=0, atol=1e-15)
    # On an axis every basis function is exactly what the unit axis gives.
    assert np.array_equal(y, real_sh(np.array(axis), 16))


@FAST
@given(v=nonzero_vectors, exponent=st.integers(-320, -20))
def test_tiny_normals_have_the_direction_of_their_components(
    v: tuple[float, float, float], exponent: int
) -> None:
    """A normal of length 1e-20 or a denormal one gives the basis of its direction.

    Scaling by a power of two is exact until the components turn denormal; below that
    each component keeps only its leading bits, so the check is against the direction
    of the scaled floats themselves (what the shader would be given)."""
    scaled = np.ldexp(np.array(v), int(exponent * 3.32))  # 2^k ≈ 10^exponent
    if not np.any(scaled):
        return
    y = real_sh(scaled, 8)
    assert np.isfinite(y).all()
    exact_dir = np.array([float(Fraction(c)) for c in scaled])
    reference = real_sh(exact_dir / np.abs(exact_dir).max(), 8)
    np.testing.assert_allclose(y, reference, rtol=0, atol=1e-13)


@FAST
@given(k=st.tuples(*[st.integers(-1000, 1000)] * 3).filter(any))
def test_denormal_normals(k: tuple[int, int, int]) -> None:
    """Integer multiples of the smallest denormal are exact: (k·2^-1074) ∥ k."""
    tiny = np.array(k, dtype=np.float64) * 5e-324
    assert np.all(tiny == np.array(k) * np.nextafter(0.0, 1.0))
    y = real_sh(tiny, 6)
    np.testing.assert_allclose(y, real_sh(np.array(k, dtype=np.float64), 6), rtol=0, atol=1e-14)


@FAST
@given(
    x=st.floats(0.05, 0.7),
    rel=st.floats(1e-15, 1e-5),
    sign=st.sampled_from([1.0, -1.0]),
    z=st.floats(-0.99, 0.99),
)
def test_x_squared_minus_y_squared_keeps_relative_accuracy(
    x: float, rel: float, sign: float, z: float
) -> None:
    """Y22 = c (x² - y²) on the diagonals x ≈ ±y, compared with exact rational
    arithmetic on the very floats the evaluator uses (its normalised direction)."""
    v = np.array([x, sign * x * (1.0 + rel), z])
    unit, _ = normalize_directions(v)  # exactly what real_sh(v) works with
    ux, uy = Fraction(float(unit[0])), Fraction(float(unit[1]))
    exact_poly = ux * ux - uy * uy
    if exact_poly == 0:
        return
    c22 = math.sqrt(15 / (16 * math.pi))
    value = real_sh(v, 2)[sh_index(2, 2)]
    relative = abs(Fraction(float(value)) - Fraction(c22) * exact_poly) / abs(Fraction(c22) * exact_poly)
    # (x - y) is exact (Sterbenz), (x + y) and the products round once each, and the
    # constant c22 carries a few roundings of its own: well under 1e-14.  x*x - y*y would
    # be off by up to ulp(x²)/(x² - y²), i.e. ~1e-16 / rel (1e-1 at rel = 1e-15).
    assert relative < 1e-14


@FAST
@given(
    scale=st.sampled_from([0.0, 1e-12, 1.0, 1e6]),
    seed=st.integers(0, 2**16),
    normal=nonzero_vectors,
)
def test_irradiance_scales_with_coefficients(
    scale: float, seed: int, normal: tuple[float, float, float]
) -> None:
    c = np.random.default_rng(seed).normal(size=(25, 3))
    n = np.array([normal])
    base = sh_irradiance(c, n)
    scaled = sh_irradiance(c * scale, n)
    assert np.isfinite(scaled).all()
    if scale == 0.0:
        assert np.all(scaled == 0.0)
    else:
        # Linear in the coefficients: only the rounding of c·scale differs.
        bound = 1e-14 * scale * np.abs(c).sum(axis=0) * 4
        assert np.all(np.abs(scaled - scale * base) <= bound)


@SLOW
@given(theta=st.floats(0.0, math.pi), phi=st.floats(-math.pi, math.pi))
def test_delta_sun_projects_at_degree_64(theta: float, phi: float) -> None:
    """A sun far below a pixel's size, anywhere including the poles: finite, and
    exactly its power times Y_lm of the pixel it lands in."""
    h, w = 24, 48
    env = sun_map(sun_direction(theta, phi), 1e-9, 1.0, h)
    c = project(env, 64)
    assert np.isfinite(c).all()
    row, col = np.unravel_index(np.argmax(env.pixels[..., 0]), (h, w))
    expected = real_sh(pixel_directions(h, w)[row, col], 64)
    np.testing.assert_allclose(c[:, 0], expected, rtol=1e-12, atol=1e-13)


@FAST
@given(
    bad=st.lists(
        st.tuples(
            st.integers(0, 7),
            st.integers(0, 15),
            st.integers(0, 2),
            st.sampled_from([math.nan, math.inf, -math.inf]),
        ),
        min_size=1,
        max_size=10,
    )
)
def test_bad_pixels_are_counted_and_the_first_is_named(
    bad: list[tuple[int, int, int, float]],
) -> None:
    pixels = np.ones((8, 16, 3))
    for r, c, ch, v in bad:
        pixels[r, c, ch] = v
    report = inspect_pixels(pixels)
    assert report.nan == int(np.isnan(pixels).sum())
    assert report.posinf == int(np.isposinf(pixels).sum())
    assert report.neginf == int(np.isneginf(pixels).sum())
    assert report.first_nonfinite == min((r, c, ch) for r, c, ch, _ in bad)
    try:
        project(EnvMap(pixels), 2)
    except NonFiniteMapError as exc:
        assert exc.report == report
    else:
        raise AssertionError("a map with non-finite pixels was projected")


@FAST
@given(v=nonzero_vectors, power=st.floats(1e-6, 1e6))
def test_ringing_of_any_delta_light_is_found(v: tuple[float, float, float], power: float) -> None:
    """Order-2 irradiance of a delta light has minimum -19/480 of its power, at
    cos γ = -8/15 from the light, whichever way the light points."""
    s = normalize_directions(np.array(v))[0]
    found = find_negative_irradiance(power * real_sh(s, 2)[:, None], samples=4000)
    assert found is not None
    assert abs(found.value / power + 19 / 480) < 1e-9
    assert abs(float(np.dot(found.direction, s)) + 8 / 15) < 1e-4
