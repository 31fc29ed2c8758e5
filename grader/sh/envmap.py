"""Environment maps: the lat-long frame, procedural maps, bad-pixel checks.

Files are read and written by grader/probes/mapfiles.py; other layouts (angular, crosses, strips)
are described in layouts.py, in this same frame.

Orientation, in the frame of the course's coefficients (the frame of the eye-space
normals the shader uses, right-handed, +y up):

* Row 0 is the top of the image and looks straight up, +y.  The last row looks down,
  -y.  Pixel row i spans the polar angle θ (measured from +y) from πi/H to π(i+1)/H.
* The longitude λ of column j's centre is 2π((j + ½)/W − ½), so λ runs from -π at the
  left edge to +π at the right edge, and a direction is
      d = (sin θ sin λ, cos θ, sin θ cos λ).
  The centre column (λ = 0) looks along +z, the column at three quarters of the width
  along +x, the one at a quarter along -x, and both edges along -z.

Why this frame: the ten coefficient sets of the course come from Debevec's light probes
as projected by Ramamoorthi's prefilter.c, whose angular maps put +z at the centre of
the image, +x to its right and +y at its top.  A lat-long map of the same probe with the
same centre and the same left and right (what HDRShop's conversion writes) therefore
projects to coefficients in the course's frame.  OpenEXR's own ENVMAP_LATLONG attribute
describes the mirror image (its +x is at a quarter of the width): a file that carries
that tag is read in OpenEXR's frame automatically (layouts.py, `openexr-latlong`), and
`EnvMap.mirrored()` converts an untagged map made for that convention.

Pixels are linear radiance, three channels.  NaN and infinite pixels are never averaged
away: `inspect_pixels` counts them and names the first, `require_finite` raises
`NonFiniteMapError` with that report.  Negative pixels are counted too but allowed,
since a band-limited (SH-derived) radiance can dip below zero.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import ArrayLike, NDArray

from grader.errors import EnvMapError as EnvMapError  # re-exported: the toolkit's callers catch it here
from grader.sh.basis import FloatArray, normalize_directions, real_sh
from grader.text import Text

RGB = ArrayLike  # a scalar or an RGB triple


@dataclass(frozen=True)
class PixelReport:
    """What is wrong with a map's pixel values, if anything."""

    pixels: int  # height × width × channels values inspected
    nan: int
    posinf: int
    neginf: int
    negative: int
    first_nonfinite: tuple[int, int, int] | None  # (row, column, channel), row-major order

    @property
    def finite(self) -> bool:
        return self.nan == 0 and self.posinf == 0 and self.neginf == 0

    def describe(self) -> str:
        if self.finite:
            return f"all {self.pixels} values finite ({self.negative} negative)"
        row, col, ch = self.first_nonfinite or (0, 0, 0)
        return (
            f"{self.nan} NaN, {self.posinf} +inf and {self.neginf} -inf values among "
            f"{self.pixels}; the first at row {row}, column {col}, channel {ch}"
        )


class NonFiniteMapError(EnvMapError):
    """A map has NaN or infinite pixels; `report` says how many and where the first is."""

    def __init__(self, name: str, report: PixelReport) -> None:
        super().__init__(f"environment map {name!r}: {report.describe()}")
        self.report = report


@dataclass(frozen=True, eq=False)
class EnvMap:
    """A map: `pixels` is (H, W, 3) linear radiance, row 0 at the top, in `layout`
    (equirectangular unless a reader says otherwise; grader/sh/layouts.py).  `orientation`
    (grader/probes/orientation.py) turns the layout's directions into the course's frame, when the map
    was made in another; `notes` are what a reader said about the file (layout hints...)."""

    pixels: NDArray[np.floating]
    name: str = "map"
    meta: dict[str, str] = field(default_factory=dict)
    layout: str = "latlong"  # one of layouts.LAYOUTS: where each pixel looks
    orientation: FloatArray | None = None  # 3×3: course direction = orientation @ layout direction
    notes: tuple[Text, ...] = ()

    def __post_init__(self) -> None:
        p = self.pixels
        if p.ndim != 3 or p.shape[2] != 3 or p.shape[0] < 1 or p.shape[1] < 1:
            raise EnvMapError(f"{self.name}: pixels must have shape (H, W, 3), got {p.shape}")
        if not np.issubdtype(p.dtype, np.floating):
            raise EnvMapError(f"{self.name}: pixels must be floating point, got {p.dtype}")

    @property
    def height(self) -> int:
        return int(self.pixels.shape[0])

    @property
    def width(self) -> int:
        return int(self.pixels.shape[1])

    def mirrored(self) -> EnvMap:
        """The map flipped left-right: converts between this module's and OpenEXR's
        lat-long conventions (column j ↔ W-1-j maps λ to -λ, i.e. x to -x).  Only for
        lat-long maps: other layouts, and EXRs whose envmap tag fixed their frame, are
        already in the course's frame."""
        if self.layout != "latlong":
            raise EnvMapError(
                f"{self.name}: mirroring is for plain lat-long maps; this map is read as "
                f"{self.layout}, whose frame is already the course's"
            )
        return replace(
            self, pixels=self.pixels[:, ::-1].copy(), name=f"{self.name} (mirrored)", meta=dict(self.meta)
        )


def inspect_pixels(pixels: NDArray[np.floating]) -> PixelReport:
    """Counts of NaN, ±inf and negative values, and the first non-finite one.

    Works through (H, W, C) pixels a block of rows at a time, so checking a 4096×2048
    map needs a few MiB of masks rather than four full-size ones.
    """
    height = pixels.shape[0]
    step = max(1, (1 << 20) // max(1, pixels[0].size))
    nan = posinf = neginf = negative = 0
    first: tuple[int, int, int] | None = None
    for r0 in range(0, height, step):
        block = pixels[r0 : r0 + step]
        block_nan = int(np.count_nonzero(np.isnan(block)))
        block_pos = int(np.count_nonzero(np.isposinf(block)))
        block_neg = int(np.count_nonzero(np.isneginf(block)))
        nan, posinf, neginf = nan + block_nan, posinf + block_pos, neginf + block_neg
        with np.errstate(invalid="ignore"):
            negative += int(np.count_nonzero(block < 0))
        if first is None and block_nan + block_pos + block_neg:
            flat = int(np.argmax(~np.isfinite(block).reshape(-1)))
            r, c, ch = np.unravel_index(flat, block.shape)
            first = (int(r) + r0, int(c), int(ch))
    return PixelReport(int(pixels.size), nan, posinf, neginf, negative, first)


def require_finite(envmap: EnvMap) -> PixelReport:
    """The map's pixel report; raises NonFiniteMapError if any value is NaN or infinite."""
    report = inspect_pixels(envmap.pixels)
    if not report.finite:
        raise NonFiniteMapError(envmap.name, report)
    return report


def replace_posinf(envmap: EnvMap, value: float) -> tuple[EnvMap, int]:
    """The map with +inf values replaced by `value`, and how many there were.

    For a half-float EXR whose sun overflowed (half floats end at 65504): the sun's
    true power is lost, and the replacement gives a lower bound that can be projected.
    NaN and -inf are left as they are (and refused later): they have no such reading.
    """
    if not math.isfinite(value):
        raise EnvMapError(f"the replacement for +inf must be finite, got {value}")
    infinite = np.isposinf(envmap.pixels)
    count = int(np.count_nonzero(infinite))
    if not count:
        return envmap, 0
    pixels = np.where(infinite, np.asarray(value, dtype=envmap.pixels.dtype), envmap.pixels)
    return replace(envmap, pixels=pixels, meta=dict(envmap.meta)), count


# --- geometry --------------------------------------------------------------------------


def row_polar_angles(height: int) -> FloatArray:
    """θ (from +y) of the H+1 row edges; row i spans edges i and i+1."""
    return np.pi * np.arange(height + 1) / height


def column_longitudes(width: int) -> FloatArray:
    """λ of the W column centres, from -π(1 - 1/W) to π(1 - 1/W)."""
    return np.pi * (2.0 * np.arange(width) + 1.0 - width) / width


def row_solid_angles(height: int, width: int) -> FloatArray:
    """Exact solid angle of one pixel of each row: (2π/W)(cos θ0 - cos θ1).

    Written as 2 sin((θ0+θ1)/2) sin((θ1-θ0)/2) so the rows next to the poles, where the
    two cosines are nearly equal, keep full relative precision.  The H values times W
    add up to 4π.
    """
    edges = row_polar_angles(height)
    t0, t1 = edges[:-1], edges[1:]
    band = 2.0 * np.sin(0.5 * (t0 + t1)) * np.sin(0.5 * (t1 - t0))
    return (2.0 * np.pi / width) * band


def map_directions(theta: ArrayLike, longitude: ArrayLike) -> FloatArray:
    """Unit directions (..., 3) of map angles: θ from +y, λ from +z towards +x."""
    t = np.asarray(theta, dtype=np.float64)
    lam = np.asarray(longitude, dtype=np.float64)
    t, lam = np.broadcast_arrays(t, lam)
    s = np.sin(t)
    return np.stack([s * np.sin(lam), np.cos(t), s * np.cos(lam)], axis=-1)


def pixel_directions(height: int, width: int, rows: slice | None = None) -> FloatArray:
    """Directions of pixel centres, shape (rows, W, 3)."""
    centres = (np.arange(height) + 0.5) * (np.pi / height)
    if rows is not None:
        centres = centres[rows]
    return map_directions(centres[:, None], column_longitudes(width)[None, :])


def direction_to_map_angles(directions: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """(θ from +y, λ in (-π, π]) of directions (..., 3); zero vectors give (0, 0)."""
    unit, _ = normalize_directions(directions)
    x, y, z = unit[..., 0], unit[..., 1], unit[..., 2]
    theta = np.arctan2(np.hypot(x, z), y)
    return theta, np.arctan2(x, z)


def direction_to_pixel(
    directions: ArrayLike, height: int, width: int
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """(row, column) of the pixel that contains each direction."""
    theta, lam = direction_to_map_angles(directions)
    row = np.clip(np.floor(theta / np.pi * height), 0, height - 1).astype(np.int64)
    col = np.floor((lam / (2.0 * np.pi) + 0.5) * width).astype(np.int64) % width
    return row, col


# --- procedural maps -------------------------------------------------------------------


def _rgb(value: RGB) -> FloatArray:
    v = np.asarray(value, dtype=np.float64).reshape(-1)
    if v.size == 1:
        v = np.repeat(v, 3)
    if v.size != 3 or not np.isfinite(v).all():
        raise EnvMapError(f"expected a finite scalar or RGB triple, got {value!r}")
    return v


def _from_function(
    height: int,
    width: int,
    name: str,
    radiance: Callable[[FloatArray], FloatArray],
    chunk_pixels: int = 1 << 18,
) -> EnvMap:
    """A map whose pixel centres get `radiance((rows, W, 3) directions) -> (rows, W, 3)`.

    Rows are filled `chunk_pixels` at a time so temporaries stay bounded for big maps.
    """
    if height < 1 or width < 1:
        raise EnvMapError(f"map size must be positive, got {width}x{height}")
    pixels = np.empty((height, width, 3))
    step = max(1, chunk_pixels // width)
    for r0 in range(0, height, step):
        rows = slice(r0, min(height, r0 + step))
        pixels[rows] = radiance(pixel_directions(height, width, rows))
    return EnvMap(pixels, name)


def constant_map(value: RGB, height: int = 128, width: int | None = None) -> EnvMap:
    c = _rgb(value)
    w = 2 * height if width is None else width
    return _from_function(height, w, "constant", lambda d: np.broadcast_to(c, d.shape).copy())


def sun_direction(theta: float, phi: float) -> FloatArray:
    """The direction of map angles (θ from +y, λ = phi from +z towards +x)."""
    return map_directions(theta, phi)


def _sun_mask(
    height: int, width: int, direction: FloatArray, radius: float
) -> tuple[NDArray[np.bool_], float]:
    """Pixels whose centre lies within `radius` of `direction`, and their solid angle.

    A sun smaller than the pixels around it still gets one pixel, the one containing
    its direction, so a delta-like sun keeps its power.
    """
    d = pixel_directions(height, width)
    cos_radius = math.cos(radius)
    mask = d @ direction >= cos_radius
    if not mask.any():
        row, col = direction_to_pixel(direction, height, width)
        mask[int(row), int(col)] = True
    omega = row_solid_angles(height, width)
    solid = float(np.sum(mask * omega[:, None]))
    return mask, solid


def sun_map(
    direction: ArrayLike,
    radius: float,
    power: RGB,
    height: int = 128,
    width: int | None = None,
    background: RGB = 0.0,
) -> EnvMap:
    """A uniform disc of angular `radius` around `direction` on a constant background.

    `power` is the disc's ∫ L dω, the irradiance it gives a surface facing it: its
    radiance is power over the discrete solid angle of its pixels, so the map's sum
    Σ L dω over the disc is `power` exactly, whatever the resolution.
    """
    w = 2 * height if width is None else width
    unit, degenerate = normalize_directions(direction)
    if bool(np.any(degenerate)) or radius < 0:
        raise EnvMapError("a sun needs a non-zero direction and a radius >= 0")
    mask, solid = _sun_mask(height, w, unit.reshape(3), radius)
    pixels = np.broadcast_to(_rgb(background), (height, w, 3)).copy()
    pixels[mask] = pixels[mask] + _rgb(power) / solid
    return EnvMap(pixels, "sun", {"sun_solid_angle": repr(solid)})


def sky_map(
    height: int = 128,
    width: int | None = None,
    *,
    zenith: RGB = (0.25, 0.45, 0.9),
    horizon: RGB = (0.8, 0.85, 0.9),
    ground: RGB = (0.25, 0.2, 0.15),
    glow_direction: ArrayLike = (0.6, 0.5, 0.62),
    glow_power: RGB = (0.0, 0.0, 0.0),
    glow_exponent: float = 8.0,
    sun_direction: ArrayLike = (0.6, 0.5, 0.62),
    sun_radius: float = 0.02,
    sun_power: RGB = (0.0, 0.0, 0.0),
) -> EnvMap:
    """Sky gradient over a constant ground, an optional soft glow and an optional sun.

    Sky: horizon·(1-y) + zenith·y for y >= 0; ground below.  The glow is a cosine lobe
    max(cos γ, 0)^e scaled by (e+1)/2π so its ∫ L dω is `glow_power`; the sun is a disc
    as in `sun_map`.
    """
    w = 2 * height if width is None else width
    zen, hor, gnd = _rgb(zenith), _rgb(horizon), _rgb(ground)
    gpow = _rgb(glow_power)
    gdir = normalize_directions(glow_direction)[0].reshape(3)

    def radiance(d: FloatArray) -> FloatArray:
        y = d[..., 1:2]
        sky = np.where(y >= 0.0, hor * (1.0 - y) + zen * y, gnd)
        lobe = np.maximum(d @ gdir, 0.0)[..., None] ** glow_exponent
        result: FloatArray = sky + gpow * (glow_exponent + 1.0) / (2.0 * np.pi) * lobe
        return result

    base = _from_function(height, w, "sky", radiance)
    spow = _rgb(sun_power)
    if np.any(spow != 0.0):
        sdir = normalize_directions(sun_direction)[0].reshape(3)
        mask, solid = _sun_mask(height, w, sdir, sun_radius)
        base.pixels[mask] += spow / solid
    return base


def sh_map(coefficients: ArrayLike, height: int = 128, width: int | None = None) -> EnvMap:
    """The radiance Σ L_lm Y_lm of a (K, 3) coefficient set, sampled at pixel centres."""
    c = np.asarray(coefficients, dtype=np.float64)
    if c.ndim == 1:
        c = c[:, None].repeat(3, axis=1)
    lmax = math.isqrt(c.shape[0]) - 1
    if c.ndim != 2 or c.shape[1] != 3 or (lmax + 1) ** 2 != c.shape[0]:
        raise EnvMapError(f"coefficients must be ((L+1)², 3), got {c.shape}")
    w = 2 * height if width is None else width

    def radiance(d: FloatArray) -> FloatArray:
        y = real_sh(d.reshape(-1, 3), lmax)
        result: FloatArray = (y @ c).reshape(d.shape)
        return result

    chunk = max(1, (32 << 20) // (8 * c.shape[0]))  # about 32 MiB of basis values
    return _from_function(height, w, f"SH order {lmax}", radiance, chunk)
