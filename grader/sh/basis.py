"""Real spherical harmonics of any order, in the convention of the assignment.

The basis is the one Ramamoorthi & Hanrahan (2001) print and the slide uses: with the
unit vector n = (x, y, z) and z the polar axis,

    Y00 = 0.282095            Y1-1 = 0.488603 y      Y10 = 0.488603 z   Y11 = 0.488603 x
    Y2-2 = 1.092548 xy        Y2-1 = 1.092548 yz     Y20 = 0.315392 (3z² - 1)
    Y21 = 1.092548 xz         Y22 = 0.546274 (x² - y²)

that is Y_lm = √2 N_lm P_l^m(z) cos(mφ) for m > 0, √2 N_l|m| P_l^|m|(z) sin(|m|φ) for
m < 0, N_l0 P_l(z) for m = 0, with no Condon-Shortley sign.  Coefficients are stored in
index order l(l+1)+m.  "z is the polar axis" is a statement about the formula only: the
course's coefficients are used with eye-space normals whose +y is up (see envmap.py).

How it is evaluated, and why:

* P_l^m(z) / sin^m θ is a polynomial in z; its fully normalised form obeys the usual
  stable three-term recurrence in l with coefficients that are square roots of small
  rationals, so no factorial is ever formed.  sin^m θ cos(mφ) and sin^m θ sin(mφ) are
  the real and imaginary parts of (x + iy)^m, polynomials in x and y, so nothing is
  divided by sin θ and the poles are ordinary points.
* (x + iy)² is seeded as ((x - y)(x + y), 2xy): x - y is exact when x and y are close,
  so Y22 keeps its relative accuracy on the diagonals x ≈ ±y, where x*x - y*y would
  lose it to cancellation.
* The normalised polynomial is largest at the poles, about 10^(0.21 l); it stays far
  from overflow up to `MAX_DEGREE` = 1000, which is enforced.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

MAX_DEGREE = 1000  # the recurrence's pole values reach 1e209 there; overflow is near 1500
Y00 = 0.5 / math.sqrt(math.pi)


def sh_count(lmax: int) -> int:
    """Number of coefficients of order `lmax`: (lmax + 1)²."""
    return (lmax + 1) * (lmax + 1)


def sh_index(l: int, m: int) -> int:  # noqa: E741 - l is the standard name of the degree
    """Position of Y_lm in a coefficient vector: l(l+1)+m."""
    if not -l <= m <= l:
        raise ValueError(f"need -l <= m <= l, got l={l}, m={m}")
    return l * (l + 1) + m


def sh_degrees(lmax: int) -> NDArray[np.int64]:
    """The degree l of every index 0 .. (lmax+1)²-1."""
    return np.repeat(np.arange(lmax + 1), 2 * np.arange(lmax + 1) + 1)


def coefficient_name(index: int) -> str:
    """'L00', 'L1-1', ... the course's names for an index."""
    l = math.isqrt(index)  # noqa: E741
    return f"L{l}{index - l * (l + 1)}"


def _check_lmax(lmax: int) -> None:
    if not 0 <= lmax <= MAX_DEGREE:
        raise ValueError(f"order must be in 0..{MAX_DEGREE}, got {lmax}")


def normalize_directions(directions: ArrayLike) -> tuple[FloatArray, NDArray[np.bool_]]:
    """Unit vectors of (..., 3) directions, and a mask of the degenerate (zero) ones.

    Each vector is first divided by its largest absolute component, so lengths from
    denormals (5e-324) up to 1e308 normalise without underflow or overflow.  A vector
    whose three components are exactly zero has no direction: it comes back as
    (0, 0, 0) with its mask entry True, and the evaluators below give it the spherical
    mean (see `real_sh`).  NaN or infinite components raise ValueError, since no
    direction can be read from them.
    """
    v = np.asarray(directions, dtype=np.float64)
    if v.ndim < 1 or v.shape[-1] != 3:
        raise ValueError(f"directions must have shape (..., 3), got {v.shape}")
    if not np.isfinite(v).all():
        raise ValueError("directions contain NaN or infinite components")
    scale = np.abs(v).max(axis=-1, keepdims=True)
    degenerate = scale[..., 0] == 0.0
    scale[degenerate] = 1.0
    scaled = v / scale
    norm = np.sqrt(np.einsum("...i,...i->...", scaled, scaled))[..., None]
    norm[degenerate] = 1.0  # scaled is (0, 0, 0) there and stays so
    return scaled / norm, degenerate


def _real_sh_unit(x: FloatArray, y: FloatArray, z: FloatArray, lmax: int) -> FloatArray:
    """Basis values for unit vectors given as flat arrays: a (K, N) array."""
    n = x.shape[0]
    out = np.empty((sh_count(lmax), n))
    sqrt2 = math.sqrt(2.0)
    # Azimuthal factors Re/Im (x + iy)^m, advanced one m at a time.
    cos_m = np.ones(n)
    sin_m = np.zeros(n)
    pmm = Y00  # normalised P_m^m / sin^m θ, a constant
    for m in range(lmax + 1):
        if m == 1:
            cos_m, sin_m = x.copy(), y.copy()
        elif m == 2:
            cos_m, sin_m = (x - y) * (x + y), 2.0 * x * y
        elif m > 2:
            cos_m, sin_m = x * cos_m - y * sin_m, x * sin_m + y * cos_m
        if m > 0:
            pmm *= math.sqrt((2 * m + 1) / (2 * m))
        # Normalised P_l^m / sin^m θ for l = m, m+1, ..., lmax.
        p_prev = np.full(n, pmm)
        p_curr = math.sqrt(2 * m + 3) * z * pmm if m < lmax else p_prev
        for l in range(m, lmax + 1):  # noqa: E741
            if l == m:
                p = p_prev
            elif l == m + 1:
                p = p_curr
            else:
                a = math.sqrt((4 * l * l - 1) / (l * l - m * m))
                b = math.sqrt(((l - 1) ** 2 - m * m) / (4 * (l - 1) ** 2 - 1))
                p = a * (z * p_curr - b * p_prev)
                p_prev, p_curr = p_curr, p
            base = l * (l + 1)
            if m == 0:
                out[base] = p
            else:
                out[base + m] = (sqrt2 * p) * cos_m
                out[base - m] = (sqrt2 * p) * sin_m
    return out


def real_sh(directions: ArrayLike, lmax: int) -> FloatArray:
    """Y_lm of (..., 3) directions for l = 0..lmax: an array of shape (..., (lmax+1)²).

    Directions need not be unit length (see `normalize_directions`).  A zero vector
    gets the spherical mean of each function, Y00 for l = 0 and 0 for every other, the
    only value that privileges no direction; it is never NaN.  For (N, 3) input the
    result is an (N, K) view of a (K, N) array: pass it to matrix products as it is.
    """
    _check_lmax(lmax)
    unit, degenerate = normalize_directions(directions)
    lead = unit.shape[:-1]
    flat = unit.reshape(-1, 3)
    values = _real_sh_unit(flat[:, 0], flat[:, 1], flat[:, 2], lmax)
    flat_degenerate = degenerate.reshape(-1)
    if flat_degenerate.any():
        values[:, flat_degenerate] = 0.0
        values[0, flat_degenerate] = Y00
    return values.T.reshape(*lead, values.shape[0])


def real_sh_angles(theta: ArrayLike, phi: ArrayLike, lmax: int) -> FloatArray:
    """Y_lm at polar angle `theta` (from +z) and azimuth `phi` (from +x towards +y)."""
    t = np.asarray(theta, dtype=np.float64)
    f = np.asarray(phi, dtype=np.float64)
    t, f = np.broadcast_arrays(t, f)
    s = np.sin(t)
    directions = np.stack([s * np.cos(f), s * np.sin(f), np.cos(t)], axis=-1)
    return real_sh(directions, lmax)


def clamped_cosine_coefficients(lmax: int) -> FloatArray:
    """A_l of the clamped cosine max(cos γ, 0), l = 0..lmax (Ramamoorthi & Hanrahan eq. 8).

    E_lm = A_l L_lm.  A0 = π, A1 = 2π/3, A_l = 0 for odd l > 1 and, for even l,
    A_l = 2π (-1)^(l/2-1) / ((l+2)(l-1)) · C(l, l/2) / 2^l,
    with C(l, l/2)/2^l formed as the running product of (k-1)/k over even k.
    """
    if lmax < 0:
        raise ValueError(f"order must be >= 0, got {lmax}")
    a = np.zeros(lmax + 1)
    a[0] = math.pi
    if lmax >= 1:
        a[1] = 2.0 * math.pi / 3.0
    central = 1.0  # C(l, l/2) / 2^l
    for l in range(2, lmax + 1, 2):  # noqa: E741
        central *= (l - 1) / l
        sign = -1.0 if (l // 2) % 2 == 0 else 1.0
        a[l] = 2.0 * math.pi * sign / ((l + 2) * (l - 1)) * central
    return a


def kernel_energy_fraction(lmax: int) -> float:
    """Share of the clamped cosine's squared norm carried by degrees 0..lmax.

    The kernel's Legendre coefficients are A_l √((2l+1)/4π) (Funk-Hecke); its squared
    norm over the sphere is ∫ max(cos γ, 0)² dω = 2π/3.
    """
    a = clamped_cosine_coefficients(lmax)
    l = np.arange(lmax + 1)  # noqa: E741
    return float(np.sum(a * a * (2 * l + 1)) / (4.0 * math.pi) / (2.0 * math.pi / 3.0))


def slide_constants() -> dict[str, float]:
    """k1..k5 of the slide, derived from this basis and A_l (unrounded).

    E(n) = k1 L22 (x²-y²) + k3 L20 z² + k4 L00 - k5 L20 + 2k1 (L2-2 xy + L21 xz + L2-1 yz)
         + 2k2 (L11 x + L1-1 y + L10 z), so with the basis's polynomial coefficients
    c22 (of x²-y² in Y22), c20 (of 3z²-1 in Y20), c1 (of x in Y11) and Y00:
    k1 = A2 c22, k2 = A1 c1 / 2, k3 = 3 A2 c20, k4 = A0 Y00, k5 = A2 c20.
    The polynomial coefficients are read off the basis itself at the axes.
    """
    a = clamped_cosine_coefficients(2)
    y_x = real_sh(np.array([1.0, 0.0, 0.0]), 2)
    c22 = float(y_x[sh_index(2, 2)])  # x² - y² = 1 at +x
    c20 = -float(y_x[sh_index(2, 0)])  # 3z² - 1 = -1 at +x
    c1 = float(y_x[sh_index(1, 1)])
    return {
        "k1": a[2] * c22,
        "k2": a[1] * c1 / 2.0,
        "k3": 3.0 * a[2] * c20,
        "k4": a[0] * float(y_x[0]),
        "k5": a[2] * c20,
    }
