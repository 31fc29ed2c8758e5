"""Light-probe layouts: which layout a map is in, and each pixel's direction and solid angle.

A user names one of `LAYOUT_CHOICES` (or none, and the map's aspect and content decide);
the map then carries one of the concrete layouts below, which `layout_geometry` turns
into the unit direction and the exact solid angle of every pixel, a block of rows at a
time.  The directions are in the course's frame (envmap.py: +y up, +z the probe's centre,
+x to its right); see angular.py and cubemaps.py for those layouts' conventions.

    latlong            2:1, envmap.py's frame (HDRShop's lat-long of a probe)
    angular            1:1 mirror-ball/angular map as in prefilter.c
    vertical-cross     3:4 cross, −Z turned under −Y      (named "cross")
    horizontal-cross   4:3 cross, −Z right of +X          (named "cross")
    strip-6x1/1x6      six faces in OpenGL order           (named "strip")
    openexr-latlong    an EXR tagged envmap=LATLONG: OpenEXR's own frame and sampling
    openexr-cube       an EXR tagged envmap=CUBE

Detection never guesses: a square map is angular only if its corners outside the disc
are dark, a 3:4 or 4:3 map is a cross only if its six empty tiles are dark, and a 2:1
map whose outer quarters are black (a padded angular probe) is refused.  Anything else
is an error that names the layouts and their shapes.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from grader.errors import EnvMapError
from grader.sh.angular import angular_geometry, pixel_centres
from grader.sh.basis import FloatArray
from grader.sh.cubemaps import (
    CUBE_LAYOUTS,
    HORIZONTAL_CROSS,
    STRIP_1X6,
    STRIP_6X1,
    VERTICAL_CROSS,
    cube_geometry,
)
from grader.sh.envmap import pixel_directions, row_solid_angles

LAYOUT_CHOICES = ("latlong", "angular", "cross", "strip")
LATLONG, ANGULAR = "latlong", "angular"
OPENEXR_LATLONG, OPENEXR_CUBE = "openexr-latlong", "openexr-cube"
LAYOUTS = (LATLONG, ANGULAR, *CUBE_LAYOUTS, OPENEXR_LATLONG)
LAYOUT_HELP = (
    "latlong (2:1), angular (1:1 light probe), cross (3:4 vertical or 4:3 horizontal), "
    "strip (6:1 or 1:6, faces +X -X +Y -Y +Z -Z)"
)
DARK_FRACTION = 1e-3  # an "empty" region's mean |value| is below this share of the map's


def _latlong_geometry(height: int, width: int, rows: slice) -> tuple[FloatArray, FloatArray]:
    directions = pixel_directions(height, width, rows).reshape(-1, 3)
    omega = np.repeat(row_solid_angles(height, width)[rows], width)
    return directions, omega


def _openexr_latlong_geometry(height: int, width: int, rows: slice) -> tuple[FloatArray, FloatArray]:
    """ImfEnvmap.cpp's LatLongMap: row i at latitude π(½ − i/(H−1)), column j at longitude
    π(1 − 2j/(W−1)), direction (sin λ cos φ, sin φ, cos λ cos φ).  The samples sit on the
    poles and on both sides of the seam, so each owns the cell around it clipped to the
    sphere: half-width columns at the seam, half-height rows at the poles."""
    if height < 2 or width < 2:
        raise EnvMapError(f"an OpenEXR lat-long map needs at least 2x2 pixels, got {width}x{height}")
    i = np.arange(height)[rows].astype(np.float64)
    lat = np.pi * (0.5 - i / (height - 1))
    half_row = 0.5 * np.pi / (height - 1)
    top, bottom = np.minimum(lat + half_row, 0.5 * np.pi), np.maximum(lat - half_row, -0.5 * np.pi)
    band = 2.0 * np.cos(0.5 * (top + bottom)) * np.sin(0.5 * (top - bottom))  # sin top − sin bottom
    lon = np.pi * (1.0 - 2.0 * np.arange(width) / (width - 1))
    cell = np.full(width, 2.0 * np.pi / (width - 1))
    cell[[0, -1]] *= 0.5
    cos_lat = np.cos(lat)[:, None]
    d = np.stack(
        np.broadcast_arrays(np.sin(lon)[None, :] * cos_lat, np.sin(lat)[:, None], np.cos(lon) * cos_lat),
        axis=-1,
    )
    return d.reshape(-1, 3), (band[:, None] * cell[None, :]).reshape(-1)


def check_layout(layout: str) -> None:
    if layout not in LAYOUTS:
        raise EnvMapError(f"unknown layout {layout!r}; the layouts are {LAYOUT_HELP}")


def layout_geometry(layout: str, height: int, width: int, rows: slice) -> tuple[FloatArray, FloatArray]:
    """(unit directions (n, 3), solid angles (n,)) of the pixels of `rows`, row-major."""
    check_layout(layout)
    if layout == LATLONG:
        return _latlong_geometry(height, width, rows)
    if layout == OPENEXR_LATLONG:
        return _openexr_latlong_geometry(height, width, rows)
    if layout == ANGULAR:
        if height != width:
            raise EnvMapError(f"an angular map is square, got {width}x{height}")
        return angular_geometry(width, rows)
    return cube_geometry(CUBE_LAYOUTS[layout], height, width, rows)


def layout_pixels(layout: str, height: int, width: int) -> tuple[FloatArray, FloatArray]:
    """Directions (H, W, 3) and solid angles (H, W) of a whole map."""
    d, omega = layout_geometry(layout, height, width, slice(0, height))
    return d.reshape(height, width, 3), omega.reshape(height, width)


# --- which layout a map is in -----------------------------------------------------------


def _sparse(region: NDArray[np.floating], budget: int = 1 << 18) -> NDArray[np.floating]:
    """A strided view of at most about `budget` pixels: darkness is a bulk property."""
    step = max(1, int(np.sqrt(region.shape[0] * region.shape[1] / budget)))
    return region[::step, ::step]


def _mean_abs(values: NDArray[np.floating]) -> float:
    """Mean |value| over the finite values (a stored inf is reported later, by the projection)."""
    magnitude = np.abs(np.asarray(values, dtype=np.float64))
    finite = magnitude[np.isfinite(magnitude)]
    return float(finite.mean()) if finite.size else 0.0


def _is_dark(region: NDArray[np.floating], whole: NDArray[np.floating]) -> bool:
    return _mean_abs(_sparse(region)) <= DARK_FRACTION * max(_mean_abs(_sparse(whole)), 1e-30)


def _outside_disc(pixels: NDArray[np.floating]) -> NDArray[np.floating]:
    """Pixels whose centre lies more than two pixels outside the inscribed disc (sampled)."""
    size = pixels.shape[0]
    step = max(1, size // 512)
    u, v = pixel_centres(size, slice(0, size, step))
    far = np.hypot(u[:, ::step], v[:, ::step]) > 1.0 + 4.0 / size
    return pixels[::step, ::step][far][None]


def _cross_is_plausible(pixels: NDArray[np.floating], layout_name: str) -> bool:
    cross = CUBE_LAYOUTS[layout_name]
    size = cross.face_size(pixels.shape[0], pixels.shape[1])
    empty = [pixels[r * size : (r + 1) * size, c * size : (c + 1) * size] for r, c in cross.empty_tiles()]
    return all(_is_dark(tile, pixels) for tile in empty)


def _ambiguous(width: int, height: int, why: str) -> EnvMapError:
    return EnvMapError(f"{width}x{height}: {why}; name the layout with --layout ({LAYOUT_HELP})")


def detect_layout(pixels: NDArray[np.floating]) -> str:
    """The layout a map's aspect and content show, or EnvMapError naming the layouts."""
    height, width = int(pixels.shape[0]), int(pixels.shape[1])
    if width == 2 * height:
        quarter = width // 4
        sides = (pixels[:, :quarter], pixels[:, width - quarter :])
        if quarter and all(_is_dark(side, pixels) for side in sides):
            raise _ambiguous(width, height, "2:1 but its left and right quarters are black, "
                             "like an angular probe padded to 2:1; pass the probe itself")  # fmt: skip
        return LATLONG
    if width == height:
        corners = _outside_disc(pixels)
        if corners.size and _is_dark(corners, pixels):
            return ANGULAR
        raise _ambiguous(width, height, "square, but not dark outside its inscribed disc as an angular "
                         "probe is")  # fmt: skip
    for cross, (cols, rows) in ((VERTICAL_CROSS.name, (3, 4)), (HORIZONTAL_CROSS.name, (4, 3))):
        if width * rows == height * cols and width % cols == 0:
            if _cross_is_plausible(pixels, cross):
                return cross
            raise _ambiguous(width, height, f"{cols}:{rows} like a cross, but its empty tiles are not dark")
    for strip, (cols, rows) in ((STRIP_6X1.name, (6, 1)), (STRIP_1X6.name, (1, 6))):
        if width * rows == height * cols and width % cols == 0:
            return strip
    raise EnvMapError(f"{width}x{height} is not the shape of any supported layout: {LAYOUT_HELP}")


def resolve_layout(pixels: NDArray[np.floating], requested: str | None) -> str:
    """The concrete layout for a user's choice (one of LAYOUT_CHOICES) or None (detect)."""
    if requested is None:
        return detect_layout(pixels)
    height, width = int(pixels.shape[0]), int(pixels.shape[1])
    if requested not in LAYOUT_CHOICES:
        raise EnvMapError(f"unknown layout {requested!r}; the layouts are {LAYOUT_HELP}")
    if requested == "cross":
        for cross, (cols, rows) in ((VERTICAL_CROSS.name, (3, 4)), (HORIZONTAL_CROSS.name, (4, 3))):
            if width * rows == height * cols:
                chosen = cross
                break
        else:
            raise EnvMapError(f"{width}x{height} is neither a 3:4 nor a 4:3 cross")
    elif requested == "strip":
        chosen = STRIP_6X1.name if width == 6 * height else STRIP_1X6.name
    else:
        chosen = requested
    layout_geometry(chosen, height, width, slice(0, 0))  # checks the shape
    if chosen == LATLONG and width != 2 * height:
        raise EnvMapError(f"{width}x{height} is not a 2:1 lat-long map")
    return chosen
