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

Mirror-ball photographs (layout `mirrorball`) use the same square, the same u, v and the
same frame (the camera looks along −z at the ball, so the ball's centre reflects +z and
its rim −z), but a mirror reflects: a point at radius r has the normal (u, v, √(1 − r²))
and reflects the view ray to
    d = (2u√(1 − r²), 2v√(1 − r²), 1 − 2r²),   i.e. θ = 2 asin r,
whose Jacobian is a constant: dω = 4 du dv.  A pixel's solid angle is 4 × the area of
its square inside the disc, computed as the flux of F = 2 min(1, 1/r²) (u, v) out of the
square, with each edge split where it crosses the rim (F is not smooth there).  Every
pixel that touches the disc counts, so the whole image adds up to 4π.
"""

from __future__ import annotations

import numpy as np

from grader.sh.basis import FloatArray

_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(8)


def _edge_flux(fixed: FloatArray, lo: FloatArray, hi: FloatArray, mirror: bool = False) -> FloatArray:
    """∫_lo^hi fixed · n(r)/r² ds along lines where one coordinate is `fixed` and the other
    runs from lo to hi (r² = fixed² + s²); broadcasts.  n(r) = 1 − cos(π min(r, 1)) for
    an angular map, 2 min(r², 1) for a mirror ball (whose edges are split at the rim)."""
    if mirror:
        rim = np.sqrt(np.maximum(0.0, 1.0 - fixed * fixed))
        a, b = np.clip(-rim, lo, hi), np.clip(rim, lo, hi)
        return (
            _gauss_flux(fixed, lo, a, True) + _gauss_flux(fixed, a, b, True) + _gauss_flux(fixed, b, hi, True)
        )
    return _gauss_flux(fixed, lo, hi, False)


def _gauss_flux(fixed: FloatArray, lo: FloatArray, hi: FloatArray, mirror: bool) -> FloatArray:
    half = 0.5 * (hi - lo)
    mid = 0.5 * (hi + lo)
    total = np.zeros(np.broadcast_shapes(fixed.shape, lo.shape, hi.shape))
    for node, weight in zip(_GAUSS_NODES, _GAUSS_WEIGHTS, strict=True):
        s = mid + half * node
        r2 = fixed * fixed + s * s
        r = np.sqrt(r2)
        if mirror:
            numerator = 2.0 * np.minimum(r2, 1.0)
        else:  # 1 − cos(πr) = 2 sin²(πr/2): no cancellation near the centre.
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


def angular_solid_angles(size: int, rows: slice, mirror: bool = False) -> FloatArray:
    """Exact solid angle of every pixel of `rows`: an angular map's is 0 where the centre
    is outside the disc, a mirror ball's 4 × the pixel's area inside it."""
    edges = 1.0 - 2.0 * np.arange(size + 1) / size  # v of row edges, top first
    cols = 2.0 * np.arange(size + 1) / size - 1.0  # u of column edges, left first
    row_index = np.arange(size)[rows]
    top, bottom = edges[row_index][:, None], edges[row_index + 1][:, None]
    # Flux in +u through the vertical edges u = cols[k] of each row: (rows, N + 1).
    vertical = _edge_flux(cols[None, :], bottom, top, mirror)
    # Flux in +v through the horizontal edges v = edges[k] of each column: (rows + 1, N).
    boundaries = edges[np.append(row_index, row_index[-1] + 1)] if row_index.size else edges[:0]
    horizontal = _edge_flux(boundaries[:, None], cols[None, :-1], cols[None, 1:], mirror)
    omega = vertical[:, 1:] - vertical[:, :-1] + horizontal[:-1] - horizontal[1:]
    if mirror:
        result_mirror: FloatArray = np.maximum(omega, 0.0)  # pixels clear of the disc: 0 up to rounding
        return result_mirror
    u, v = pixel_centres(size, rows)
    result: FloatArray = np.where(u * u + v * v <= 1.0, omega, 0.0)
    return result


def angular_geometry(size: int, rows: slice) -> tuple[FloatArray, FloatArray]:
    """(directions (n, 3), solid angles (n,)) of the pixels of `rows`, row-major."""
    u, v = pixel_centres(size, rows)
    return angular_directions(u, v).reshape(-1, 3), angular_solid_angles(size, rows).reshape(-1)


def mirrorball_directions(u: FloatArray, v: FloatArray) -> FloatArray:
    """Directions (..., 3) a mirror ball reflects at (u, v); beyond the rim, the rim's (−z)."""
    r2 = np.minimum(u * u + v * v, 1.0)
    scale = np.where(u * u + v * v > 1.0, 0.0, 2.0 * np.sqrt(1.0 - r2))
    return np.stack([scale * u, scale * v, 1.0 - 2.0 * r2], axis=-1)


def mirrorball_geometry(size: int, rows: slice) -> tuple[FloatArray, FloatArray]:
    """(directions (n, 3), solid angles (n,)) of a mirror-ball photograph's `rows`."""
    u, v = pixel_centres(size, rows)
    omega = angular_solid_angles(size, rows, mirror=True)
    return mirrorball_directions(u, v).reshape(-1, 3), omega.reshape(-1)
