"""Angular (light-probe) maps: where each pixel looks and the exact solid angle it covers.

The convention is prefilter.c's for Debevec's `*_probe` images.  An N×N map has pixel
centres (u, v) ∈ [−1, 1]², u growing to the right, v growing upwards (row 0 is the top):
    u = (2j + 1)/N − 1,   v = 1 − (2i + 1)/N,   r = √(u² + v²),
    θ = πr,  φ = atan2(v, u),  d = (sin θ cos φ, sin θ sin φ, cos θ).
The centre looks along +z, the right edge's middle along +x, the top's middle along +y,
and the rim of the disc (r = 1) is −z.  Pixels whose centre lies outside the disc are
ignored (weight 0).

Solid angles.  The map is an area-to-sphere mapping with dω = π sin(πr)/r du dv.  Its
integral over a pixel square has no closed form, so it is turned into a flux through the
square's four edges (divergence theorem): with the radial field
    F(u, v) = g(r) (u, v)/r,   g(r) = (1 − cos(π min(r, 1)))/r,
div F = π sin(πr)/r inside the disc and 0 outside, so a pixel's solid angle is the flux
of F out of its square.  Each edge's flux is a smooth one-dimensional integral,
computed with 8-point Gauss–Legendre (exact to rounding for the interior pixels); the
fluxes of shared edges cancel, so the whole image adds up to the flux through its border,
4π, and the only thing not counted is the sliver of the disc inside pixels whose centre
lies outside it (about 0.4/N² of the sphere, all next to −z).
"""

from __future__ import annotations

import numpy as np

from grader.sh.basis import FloatArray

_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(8)


def _edge_flux(fixed: FloatArray, lo: FloatArray, hi: FloatArray) -> FloatArray:
    """∫_lo^hi fixed · (1 − cos(π min(r, 1)))/r² ds along lines where one coordinate is
    `fixed` and the other runs from lo to hi (r² = fixed² + s²); broadcasts."""
    half = 0.5 * (hi - lo)
    mid = 0.5 * (hi + lo)
    total = np.zeros(np.broadcast_shapes(fixed.shape, lo.shape, hi.shape))
    for node, weight in zip(_GAUSS_NODES, _GAUSS_WEIGHTS, strict=True):
        s = mid + half * node
        r2 = fixed * fixed + s * s
        r = np.sqrt(r2)
        # 1 − cos(πr) = 2 sin²(πr/2): no cancellation near the centre.
        numerator = 2.0 * np.sin(0.5 * np.pi * np.minimum(r, 1.0)) ** 2
        with np.errstate(invalid="ignore", divide="ignore"):
            value = np.where(r2 > 0.0, fixed * numerator / r2, 0.0)
        total = total + weight * value
    result: FloatArray = total * half
    return result


def pixel_centres(size: int, rows: slice) -> tuple[FloatArray, FloatArray]:
    """(u, v) of the pixel centres of `rows`, each (rows, N)."""
    u = (2.0 * np.arange(size) + 1.0) / size - 1.0
    v = 1.0 - (2.0 * np.arange(size)[rows] + 1.0) / size
    return np.broadcast_to(u[None, :], (v.size, size)), np.broadcast_to(v[:, None], (v.size, size))


def angular_directions(u: FloatArray, v: FloatArray) -> FloatArray:
    """Directions (..., 3) of angular-map points; sin(πr)/r = π sinc(r) keeps r = 0 regular."""
    r = np.hypot(u, v)
    radial = np.pi * np.sinc(r)
    return np.stack([radial * u, radial * v, np.cos(np.pi * r)], axis=-1)


def angular_solid_angles(size: int, rows: slice) -> FloatArray:
    """Exact solid angle of every pixel of `rows` (0 where the centre is outside the disc)."""
    edges = 1.0 - 2.0 * np.arange(size + 1) / size  # v of row edges, top first
    cols = 2.0 * np.arange(size + 1) / size - 1.0  # u of column edges, left first
    row_index = np.arange(size)[rows]
    top, bottom = edges[row_index][:, None], edges[row_index + 1][:, None]
    # Flux in +u through the vertical edges u = cols[k] of each row: (rows, N + 1).
    vertical = _edge_flux(cols[None, :], bottom, top)
    # Flux in +v through the horizontal edges v = edges[k] of each column: (rows + 1, N).
    boundaries = edges[np.append(row_index, row_index[-1] + 1)] if row_index.size else edges[:0]
    horizontal = _edge_flux(boundaries[:, None], cols[None, :-1], cols[None, 1:])
    omega = vertical[:, 1:] - vertical[:, :-1] + horizontal[:-1] - horizontal[1:]
    u, v = pixel_centres(size, rows)
    result: FloatArray = np.where(u * u + v * v <= 1.0, omega, 0.0)
    return result


def angular_geometry(size: int, rows: slice) -> tuple[FloatArray, FloatArray]:
    """(directions (n, 3), solid angles (n,)) of the pixels of `rows`, row-major."""
    u, v = pixel_centres(size, rows)
    return angular_directions(u, v).reshape(-1, 3), angular_solid_angles(size, rows).reshape(-1)
