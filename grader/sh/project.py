"""Projection of a map onto real SH: L_lm = ∫ L(ω) Y_lm(ω) dω.

The integral is the sum over pixels of radiance × Y_lm(pixel direction) × the pixel's
exact solid angle, all in float64, for whatever layout the map is in (layouts.py gives
both: envmap.row_solid_angles for lat-long maps, the per-pixel formulas of angular.py
and cubemaps.py for the others).  The solid angles add up to 4π (to rounding; an angular
map misses a sliver at its rim), so a constant map projects to L00 = 2√π·L with no
discretisation error; smooth maps converge at second order in the pixel size.

Rows are processed in chunks that keep the basis values under `max_chunk_bytes`, so a
4096×2048 map needs the map itself plus a few tens of MiB.  Within a chunk the sum is a
BLAS matrix product over at most a few 10⁴ pixels; the chunks' partial sums are added
with compensated summation, so a 1e5 sun next to a 0.1 sky loses nothing to rounding.
"""

from __future__ import annotations

import numpy as np

from grader.sh.basis import FloatArray, real_sh, sh_count
from grader.sh.envmap import EnvMap, require_finite
from grader.sh.layouts import check_resolves, map_geometry
from grader.sh.summation import CompensatedSum

DEFAULT_CHUNK_BYTES = 32 << 20


def rows_per_chunk(width: int, lmax: int, max_chunk_bytes: int = DEFAULT_CHUNK_BYTES) -> int:
    """How many map rows fit the budget: basis values are 8 bytes × K per pixel."""
    per_row = 8 * width * (sh_count(lmax) + 6)  # + directions and weighted radiance
    return max(1, max_chunk_bytes // per_row)


def project(envmap: EnvMap, lmax: int, *, max_chunk_bytes: int = DEFAULT_CHUNK_BYTES) -> FloatArray:
    """SH coefficients ((lmax+1)², 3) of the map's radiance, index order l(l+1)+m.

    Raises NonFiniteMapError (with counts and the first bad pixel) for NaN/inf pixels, and
    EnvMapError, saying the minimum, for a map too small to resolve band `lmax`.
    """
    require_finite(envmap)
    height, width = envmap.height, envmap.width
    check_resolves(envmap.layout, height, width, min(lmax, 2))  # band 2: the course's order
    step = rows_per_chunk(width, lmax, max_chunk_bytes)
    total = CompensatedSum((sh_count(lmax), 3))
    for r0 in range(0, height, step):
        rows = slice(r0, min(height, r0 + step))
        directions, omega = map_geometry(envmap, rows)
        weighted = envmap.pixels[rows].reshape(-1, 3).astype(np.float64) * omega[:, None]
        basis = real_sh(directions, lmax)  # (n, K), a view of a (K, n) array
        total.add(basis.T @ weighted)
    return total.value
