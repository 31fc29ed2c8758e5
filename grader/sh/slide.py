"""The float64 reference: diffuse shading by order-2 SH irradiance.

`slide_irradiance` is the formula on the lecture slide with its rounded constants
k1..k5; `convolved_irradiance` reaches the same irradiance independently, as the
clamped-cosine convolution sum A_l L_lm Y_lm(n).  Tests hold the two together to the
constants' rounding (about 1e-6).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

K1, K2, K3, K4, K5 = 0.429043, 0.511664, 0.743125, 0.886227, 0.247708

Array = NDArray[np.float64]


def unit_normals(normals: Array) -> Array:
    """Normalise rows; a zero row stays zero instead of becoming NaN."""
    n = np.asarray(normals, dtype=np.float64)
    length = np.linalg.norm(n, axis=-1, keepdims=True)
    return np.divide(n, length, out=np.zeros_like(n), where=length > 0)


def sh_basis_order2(normals: Array) -> Array:
    """The nine real SH basis functions at unit normals, in sh[0..8] order: (n, 9)."""
    x, y, z = (normals[:, i] for i in range(3))
    c0 = 0.5 * np.sqrt(1.0 / np.pi)
    c1 = np.sqrt(3.0 / (4.0 * np.pi))
    c2 = 0.5 * np.sqrt(15.0 / np.pi)
    c20 = 0.25 * np.sqrt(5.0 / np.pi)
    return np.stack(
        [
            np.full_like(x, c0),
            c1 * y,
            c1 * z,
            c1 * x,
            c2 * x * y,
            c2 * y * z,
            c20 * (3.0 * z * z - 1.0),
            c2 * x * z,
            0.5 * c2 * (x * x - y * y),
        ],
        axis=1,
    )


def slide_irradiance(normals: Array, coefficients: Array) -> Array:
    """E(n) per RGB channel, from the slide's formula: (n, 3)."""
    return slide_polynomials(normals) @ (slide_weights() @ coefficients[:9])


def slide_polynomials(normals: Array) -> Array:
    """The slide's nine polynomials of (m, 3) unit normals, (m, 9), in sh order:
    1, y, z, x, xy, yz, z², xz, x²−y².

    The slide's E(n) is these times `slide_weights` times the coefficients: written so,
    one frame's polynomials serve every coefficient set shaded on its normals (the hidden
    sets), and a product of (n, 9) by (9, 3) costs 0.15 ms on 35,000 normals where the
    slide's expression evaluated term by term costs 4.8 ms (the two agree to a few ulp).
    The diagnosis fits a shader's responses onto the same polynomials.
    """
    x, y, z = (normals[:, i] for i in range(3))
    return np.stack([np.ones_like(x), y, z, x, x * y, y * z, z * z, x * z, x * x - y * y], axis=1)


def slide_weights() -> Array:
    """W[i, k]: the weight the slide's E(n) puts on polynomial i for coefficient k,

    E(n) = k1 L22 (x²−y²) + k3 L20 z² + k4 L00 − k5 L20
         + 2 k1 (L2−2 xy + L21 xz + L2−1 yz) + 2 k2 (L11 x + L1−1 y + L10 z)
    """
    w = np.zeros((9, 9))
    w[0, 0] = K4
    w[1, 1] = w[2, 2] = w[3, 3] = 2 * K2
    w[4, 4] = w[5, 5] = w[7, 7] = 2 * K1
    w[6, 6] = K3
    w[0, 6] = -K5
    w[8, 8] = K1
    return w


CLAMPED_COSINE_ORDER2 = np.array([np.pi, 2.0 * np.pi / 3.0, np.pi / 4.0])
_BAND = np.array([0, 1, 1, 1, 2, 2, 2, 2, 2])


def convolved_irradiance(normals: Array, coefficients: Array) -> Array:
    """E(n) = sum over l, m of A_l L_lm Y_lm(n), with exact A_l: (n, 3)."""
    weights = CLAMPED_COSINE_ORDER2[_BAND][:, None] * coefficients
    return sh_basis_order2(normals) @ weights


def basis_polynomials(normals: Array) -> Array:
    """The nine polynomials the diagnosis fits onto, in sh[0..8] order: (n, 9).

    1, y, z, x, xy, yz, 3z²−1, xz, x²−y²: each coefficient of the answer drives
    exactly one of them (up to the constants' rounding).
    """
    x, y, z = (normals[:, i] for i in range(3))
    return np.stack([np.ones_like(x), y, z, x, x * y, y * z, 3 * z * z - 1, x * z, x * x - y * y], axis=1)


def expected_term_weights() -> Array:
    """What weight sh[j] puts on polynomial i in the slide's formula: (9 terms, 9 coefficients)."""
    w = np.zeros((9, 9))
    w[0, 0] = K4
    w[1, 1] = w[2, 2] = w[3, 3] = 2 * K2
    w[4, 4] = w[5, 5] = w[7, 7] = 2 * K1
    w[6, 6] = K3 / 3.0
    w[0, 6] = K3 / 3.0 - K5  # about 1e-6: the constants' rounding
    w[8, 8] = K1
    return w
