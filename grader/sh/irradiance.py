"""Irradiance: from SH coefficients (any order), and by direct integration over a map.

    E(n) = ∫ L(ω) max(n·ω, 0) dω = Σ_lm A_l L_lm Y_lm(n)          (Ramamoorthi & Hanrahan)

`sh_irradiance` is the right-hand side truncated at the coefficients' order;
`direct_irradiance` is the left-hand side on the map's pixels (centre directions, exact
solid angles), the ground truth an SH approximation of that map is measured against.
Truncated, the clamped cosine's kink makes the band-limited irradiance ring below zero
opposite a bright light: `irradiance_minimum` finds where and how far.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from grader.sh.basis import (
    FloatArray,
    clamped_cosine_coefficients,
    normalize_directions,
    real_sh,
    sh_degrees,
)
from grader.sh.envmap import EnvMap, require_finite
from grader.sh.layouts import layout_geometry, map_geometry
from grader.sh.summation import CompensatedSum

DEFAULT_CHUNK_BYTES = 32 << 20


def _coefficient_matrix(coefficients: ArrayLike) -> tuple[FloatArray, int]:
    c = np.asarray(coefficients, dtype=np.float64)
    if c.ndim == 1:
        c = c[:, None]
    lmax = math.isqrt(c.shape[0]) - 1
    if c.ndim != 2 or (lmax + 1) ** 2 != c.shape[0]:
        raise ValueError(f"coefficients must be ((L+1)², channels), got {c.shape}")
    if not np.isfinite(c).all():
        raise ValueError("coefficients contain NaN or infinite values")
    return c, lmax


def irradiance_coefficients(coefficients: ArrayLike) -> FloatArray:
    """E_lm = A_l L_lm for a ((L+1)², C) coefficient array."""
    c, lmax = _coefficient_matrix(coefficients)
    a = clamped_cosine_coefficients(lmax)[sh_degrees(lmax)]
    result: FloatArray = c * a[:, None]
    return result


def sh_irradiance(
    coefficients: ArrayLike,
    normals: ArrayLike,
    *,
    lmax: int | None = None,
    max_chunk_bytes: int = DEFAULT_CHUNK_BYTES,
) -> FloatArray:
    """E(n) for (N, 3) normals from ((L+1)², C) radiance coefficients: (N, C).

    `lmax` truncates the coefficients to a lower order.  Normals need not be unit; a
    zero normal gets the spherical mean A0 L00 Y00 (see basis.real_sh).
    """
    c, order = _coefficient_matrix(coefficients)
    if lmax is not None:
        if not 0 <= lmax <= order:
            raise ValueError(f"lmax must be in 0..{order}, got {lmax}")
        order = lmax
        c = c[: (order + 1) ** 2]
    e = irradiance_coefficients(c)
    n = np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    step = max(1, max_chunk_bytes // (8 * e.shape[0]))
    out = np.empty((n.shape[0], c.shape[1]))
    for i in range(0, n.shape[0], step):
        out[i : i + step] = real_sh(n[i : i + step], order) @ e
    return out


def direct_irradiance(
    envmap: EnvMap, normals: ArrayLike, *, max_chunk_bytes: int = DEFAULT_CHUNK_BYTES
) -> FloatArray:
    """Ground truth: Σ_pixels L · max(n·ω, 0) · dω for (N, 3) normals: (N, 3), float64.

    Costs O(N × pixels); chunked over normals and rows so the cosine matrix stays under
    `max_chunk_bytes`.  A zero normal gets the spherical mean of E, ¼ Σ L dω, the same
    value `sh_irradiance` gives it.  Raises NonFiniteMapError for NaN/inf pixels.
    """
    require_finite(envmap)
    unit, degenerate = normalize_directions(np.asarray(normals, dtype=np.float64).reshape(-1, 3))
    height, width = envmap.height, envmap.width
    n_total = unit.shape[0]
    normal_step = max(1, min(n_total, 4096))
    row_step = max(1, max_chunk_bytes // (8 * width * normal_step))
    out = np.empty((n_total, 3))
    for i in range(0, n_total, normal_step):
        block = unit[i : i + normal_step]
        total = CompensatedSum((block.shape[0], 3))
        for r0 in range(0, height, row_step):
            rows = slice(r0, min(height, r0 + row_step))
            d, omega = map_geometry(envmap, rows)
            weighted = envmap.pixels[rows].reshape(-1, 3).astype(np.float64) * omega[:, None]
            cosine = np.maximum(block @ d.T, 0.0)  # (normals, pixels)
            total.add(cosine @ weighted)
        out[i : i + normal_step] = total.value
    if degenerate.any():
        out[degenerate] = 0.25 * _power(envmap)
    return out


def _power(envmap: EnvMap) -> FloatArray:
    """Σ L dω over the whole map, per channel."""
    total = CompensatedSum((3,))
    for r in range(envmap.height):
        _, omega = layout_geometry(envmap.layout, envmap.height, envmap.width, slice(r, r + 1))
        total.add(omega @ envmap.pixels[r].astype(np.float64))
    return total.value


def fibonacci_directions(count: int) -> FloatArray:
    """`count` nearly uniform unit directions (a Fibonacci lattice), deterministic."""
    i = np.arange(count) + 0.5
    z = 1.0 - 2.0 * i / count
    r = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    phi = np.pi * (1.0 + math.sqrt(5.0)) * i
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


@dataclass(frozen=True)
class IrradianceMinimum:
    """The lowest band-limited irradiance over the sphere, and where it is."""

    value: float  # min over directions and channels
    channel: int
    direction: tuple[float, float, float]
    negative_fraction: float  # share of the sample directions with some channel < 0
    samples: int

    @property
    def negative(self) -> bool:
        return self.value < 0.0

    def describe(self) -> str:
        x, y, z = self.direction
        state = "negative" if self.negative else "non-negative"
        return (
            f"irradiance is {state}: minimum {self.value:.6g} in channel {self.channel} "
            f"at n = ({x:.4f}, {y:.4f}, {z:.4f}); {100 * self.negative_fraction:.2f}% "
            f"of {self.samples} directions have a negative channel"
        )


def _cap_directions(centre: FloatArray, radius: float, count: int) -> FloatArray:
    """`count` directions spread over the spherical cap of `radius` around `centre`."""
    i = np.arange(count) + 0.5
    cos_t = 1.0 - (1.0 - math.cos(radius)) * i / count
    sin_t = np.sqrt(np.maximum(0.0, 1.0 - cos_t * cos_t))
    phi = np.pi * (1.0 + math.sqrt(5.0)) * i
    helper = np.array([1.0, 0.0, 0.0]) if abs(centre[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(centre, helper)
    u /= np.linalg.norm(u)
    v = np.cross(centre, u)
    local = (sin_t * np.cos(phi))[:, None] * u + (sin_t * np.sin(phi))[:, None] * v
    return np.vstack([centre[None, :], local + cos_t[:, None] * centre])


def irradiance_minimum(
    coefficients: ArrayLike, *, samples: int = 20000, refine_rounds: int = 6
) -> IrradianceMinimum:
    """Lowest E over the sphere: a Fibonacci lattice, then shrinking caps around the best.

    Each refining round samples 400 directions in a cap around the best so far and
    shrinks the cap fourfold, so the located minimum is good to about 1e-6 rad
    after the default rounds; the value can only decrease from the lattice's.
    """
    c, _ = _coefficient_matrix(coefficients)
    directions = fibonacci_directions(samples)
    e = sh_irradiance(c, directions)
    negative_fraction = float(np.mean((e < 0.0).any(axis=1)))
    flat = int(np.argmin(e))
    best_index, channel = divmod(flat, e.shape[1])
    best_dir = directions[best_index]
    best_val = float(e[best_index, channel])
    radius = 4.0 * math.sqrt(4.0 * math.pi / samples)  # a few lattice spacings
    for _ in range(refine_rounds):
        cap = _cap_directions(best_dir, radius, 400)
        values = sh_irradiance(c[:, channel : channel + 1], cap)[:, 0]
        k = int(np.argmin(values))
        if values[k] <= best_val:
            best_val, best_dir = float(values[k]), cap[k] / np.linalg.norm(cap[k])
        radius /= 4.0
    d = (float(best_dir[0]), float(best_dir[1]), float(best_dir[2]))
    return IrradianceMinimum(best_val, int(channel), d, negative_fraction, samples)


def find_negative_irradiance(coefficients: ArrayLike, *, samples: int = 20000) -> IrradianceMinimum | None:
    """The minimum report if the band-limited irradiance goes below zero, else None."""
    minimum = irradiance_minimum(coefficients, samples=samples)
    return minimum if minimum.negative else None
