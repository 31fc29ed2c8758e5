"""Light-probe layouts: which layout a map is in, and each pixel's direction and solid angle.

A user names one of `LAYOUT_CHOICES` (or none, and the map's aspect and content decide);
the map then carries one of the concrete layouts below, which `layout_geometry` turns
into the unit direction and the exact solid angle of every pixel, a block of rows at a
time.  The directions are in the course's frame (envmap.py: +y up, +z the probe's centre,
+x to its right); see angular.py and cubemaps.py for those layouts' conventions.

    latlong            2:1, envmap.py's frame (HDRShop's lat-long of a probe)
    angular            1:1 angular map as in prefilter.c (Debevec's *_probe.hdr)
    mirrorball         1:1 photograph of a mirror ball (named only; angular.py)
    vertical-cross     3:4 cross, −Z turned under −Y      (named "cross")
    horizontal-cross   4:3 cross, −Z right of +X          (named "cross")
    strip-6x1/1x6      six faces in OpenGL order           (named "strip")
    openexr-latlong    an EXR tagged envmap=LATLONG: OpenEXR's own frame and sampling
    openexr-cube       an EXR tagged envmap=CUBE

Detection never guesses between readings that differ: a 2:1 map is lat-long (a dark one
with a single light too); a square map is angular only if what lies outside its disc is
dark, a 3:4 or 4:3 map a cross only if its empty tiles are.  "Dark" allows a caption:
Debevec's probes carry a copyright line in a corner (2.3 % of grace_probe.hdr's
outside), his crosses one inside an empty tile (5.5 % of stpeters_cross.hdr's tile),
so a region is empty when at least EMPTY_SHARE of its pixels are black.  Those pixels
get no weight in either layout; a note says they were there.  A square disc on black is
read as angular (what Debevec's probes are), with a note naming `mirrorball` for
photographs of a mirror ball, which look the same.  Anything else raises LayoutUndecided,
in both languages, naming the layouts.  An all-black map, and one too small to resolve
band 2 (`minimum_size`), is refused with the reason.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from grader.errors import EnvMapError
from grader.sh.angular import angular_geometry, mirrorball_geometry, pixel_centres
from grader.sh.basis import FloatArray
from grader.sh.cubemaps import (
    CUBE_LAYOUTS,
    HORIZONTAL_CROSS,
    STRIP_1X6,
    STRIP_6X1,
    VERTICAL_CROSS,
    cube_geometry,
)
from grader.sh.envmap import EnvMap, pixel_directions, row_solid_angles
from grader.text import Text

LAYOUT_CHOICES = ("latlong", "angular", "mirrorball", "cross", "strip")
LATLONG, ANGULAR, MIRRORBALL = "latlong", "angular", "mirrorball"
OPENEXR_LATLONG, OPENEXR_CUBE = "openexr-latlong", "openexr-cube"
LAYOUTS = (LATLONG, ANGULAR, MIRRORBALL, *CUBE_LAYOUTS, OPENEXR_LATLONG)
LAYOUT_HELP = (
    "latlong (2:1), angular (1:1 light probe), mirrorball (1:1 photograph of a mirror ball), "
    "cross (3:4 vertical or 4:3 horizontal), strip (6:1 or 1:6, faces +X -X +Y -Y +Z -Z); "
    "or six face files px nx py ny pz nz"
)
LAYOUT_NAMES = Text(  # the layouts to choose from, in both languages
    LAYOUT_HELP,
    "latlong（2:1 の緯度経度）、angular（1:1 のライトプローブ）、mirrorball（1:1 のミラーボール写真）、"
    "cross（3:4 縦または 4:3 横の十字）、strip（6:1 または 1:6、面の順 +X -X +Y -Y +Z -Z）、"
    "または面ごとの 6 ファイル px nx py ny pz nz",
)
DARK_FRACTION = 1e-3  # a black pixel's largest |channel| is below this share of the map's mean
EMPTY_SHARE = 0.8  # an empty region's share of black pixels: room for a caption (see above)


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
    if layout in (ANGULAR, MIRRORBALL):
        if height != width:
            raise EnvMapError(f"an {layout} map is square, got {width}x{height}")
        return (angular_geometry if layout == ANGULAR else mirrorball_geometry)(width, rows)
    return cube_geometry(CUBE_LAYOUTS[layout], height, width, rows)


def map_geometry(envmap: EnvMap, rows: slice) -> tuple[FloatArray, FloatArray]:
    """`layout_geometry` of a map's `rows`, turned into the course's frame by its orientation."""
    directions, omega = layout_geometry(envmap.layout, envmap.height, envmap.width, rows)
    if envmap.orientation is not None:
        directions = directions @ envmap.orientation.T
    return directions, omega


def layout_pixels(layout: str, height: int, width: int) -> tuple[FloatArray, FloatArray]:
    """Directions (H, W, 3) and solid angles (H, W) of a whole map."""
    d, omega = layout_geometry(layout, height, width, slice(0, height))
    return d.reshape(height, width, 3), omega.reshape(height, width)


# --- how small a map may be --------------------------------------------------------------


# The smallest maps that resolve band L.  Criterion: the course's Grace Cathedral (+ 0.5,
# so it is positive) comes back within 1 % of its largest coefficient, R&H's own accuracy
# figure.  Measured at L = 2: lat-long 20×10 0.94 % (16×8 1.5 %), angular 12 0.83 % (10:
# 1.6 %), cube faces of 3 0.27 % (2: 5.5 %); other orders scale with L + 1.
def minimum_size(layout: str, order: int) -> tuple[int, int]:
    """(width, height) of the smallest map of `layout` that resolves band `order`."""
    check_layout(layout)
    if layout in (LATLONG, OPENEXR_LATLONG):
        height = -(-10 * (order + 1) // 3)
        return 2 * height, height
    if layout in (ANGULAR, MIRRORBALL):
        return 4 * (order + 1), 4 * (order + 1)
    cube = CUBE_LAYOUTS[layout]
    face = max(order + 1, 2 if cube.openexr else 1)
    return cube.tile_cols * face, cube.tile_rows * face


def check_resolves(layout: str, height: int, width: int, order: int) -> None:
    """EnvMapError saying the minimum when the map is too small for band `order`."""
    min_width, min_height = minimum_size(layout, order)
    if width < min_width or height < min_height:
        raise EnvMapError(
            f"{width}x{height} is too small to resolve band {order} of a {layout} map: it needs at "
            f"least {min_width}x{min_height} pixels (smaller maps miss the band by more than 1 %)"
        )


# --- which layout a map is in -----------------------------------------------------------


class LayoutUndecided(EnvMapError):
    """Detection cannot tell the layout: `text` says why, in both languages, and names them."""

    def __init__(self, text: Text) -> None:
        super().__init__(text.en)
        self.text = text


def _undecided(width: int, height: int, why: Text) -> LayoutUndecided:
    return LayoutUndecided(
        Text(
            f"{width}x{height}: {why.en}; name the layout with --layout (the form field 'layout'): "
            f"{LAYOUT_HELP}",
            f"{width}x{height}: {why.ja}。--layout（フォームでは 'layout'）でレイアウトを指定してください: "
            f"{LAYOUT_NAMES.ja}",
        )
    )


def _sparse(region: NDArray[np.floating], budget: int = 1 << 18) -> NDArray[np.floating]:
    """A strided view of at most about `budget` pixels: an empty region is a bulk property."""
    step = max(1, int(np.sqrt(region.shape[0] * region.shape[1] / budget)))
    return region[::step, ::step]


def _black_level(pixels: NDArray[np.floating]) -> float | None:
    """DARK_FRACTION × the mean |value| of every finite value, by blocks of rows (a sparse
    sample could miss the one sun of a dark map); None when there is no finite value."""
    total, count = 0.0, 0
    step = max(1, (1 << 20) // max(1, pixels[0].size))
    for r0 in range(0, pixels.shape[0], step):
        block = np.abs(np.asarray(pixels[r0 : r0 + step], dtype=np.float64))
        finite = np.isfinite(block)
        total += float(block.sum(where=finite))
        count += int(np.count_nonzero(finite))
    return DARK_FRACTION * total / count if count else None


def _black_share(region: NDArray[np.floating], level: float) -> float:
    """The share of a region's (sampled) pixels whose every finite channel is at most `level`."""
    sample = np.abs(np.asarray(_sparse(region), dtype=np.float64)).reshape(-1, 3)
    if not sample.size:
        return 1.0
    lit = np.where(np.isfinite(sample), sample, 0.0).max(axis=1) > level
    return 1.0 - float(np.count_nonzero(lit)) / lit.size


def _disc_parts(pixels: NDArray[np.floating]) -> tuple[NDArray[np.floating], NDArray[np.floating]]:
    """(pixels wholly outside the inscribed disc, pixels inside it), sampled, each (1, n, 3)."""
    size = pixels.shape[0]
    step = max(1, size // 512)
    u, v = pixel_centres(size, slice(0, size, step))
    r = np.hypot(u[:, ::step], v[:, ::step])
    sample = pixels[::step, ::step]
    return sample[r > 1.0 + 1.5 / size][None], sample[r < 1.0][None]


def _disc_has_light(pixels: NDArray[np.floating], level: float) -> bool:
    """Whether any pixel centred inside the inscribed disc is lit, at full resolution (a
    sampled look can miss the one small sun of a dark probe)."""
    size = pixels.shape[0]
    step = max(1, (1 << 20) // max(1, pixels[0].size))
    for r0 in range(0, size, step):
        rows = slice(r0, min(size, r0 + step))
        u, v = pixel_centres(size, rows)
        block = np.abs(np.asarray(pixels[rows], dtype=np.float64))
        lit = np.where(np.isfinite(block), block, 0.0).max(axis=2) > level
        if np.any(lit & (u * u + v * v < 1.0)):
            return True
    return False


def _caption_note(lit_share: float, where: Text) -> tuple[Text, ...]:
    if lit_share <= 0.0:
        return ()
    pct = f"{100.0 * lit_share:.1f} %"
    return (
        Text(
            f"{pct} of the pixels {where.en} are lit (a caption?); the layout gives them no weight",
            f"{where.ja}の画素の {pct} が明るい値です（キャプション？）。"
            "このレイアウトではそれらは使いません",
        ),
    )


MIRRORBALL_HINT = Text(
    "read as an angular map (the layout of Debevec's *_probe.hdr); if this is a photograph of a "
    "mirror ball, project it again with --layout mirrorball (the form field layout=mirrorball)",
    "角度マップ（Debevec の *_probe.hdr の形式）として読みました。ミラーボールを撮った写真なら "
    "--layout mirrorball（フォームでは layout=mirrorball）でもう一度射影してください",
)
_OUTSIDE = Text("outside the disc", "円の外側")


def _square_layout(pixels: NDArray[np.floating], level: float) -> tuple[str, tuple[Text, ...]]:
    size = pixels.shape[0]
    outside, inside = _disc_parts(pixels)
    if not outside.size:
        check_resolves(ANGULAR, size, size, 2)
    black = _black_share(outside, level)
    if black >= EMPTY_SHARE and (_black_share(inside, level) < 1.0 or _disc_has_light(pixels, level)):
        return ANGULAR, (MIRRORBALL_HINT, *_caption_note(1.0 - black, _OUTSIDE))
    if black >= EMPTY_SHARE:  # black inside and out: the only light is a few pixels outside
        raise _undecided(
            size,
            size,
            Text(
                "square and black outside its inscribed disc, but the disc holds no light either: "
                "the map's light lies outside it (a caption?)",
                "正方形で内接円の外側は黒いですが、円の中にも光がありません。"
                "光は円の外側にしかありません（キャプション？）",
            ),
        )
    pct = f"{100.0 * (1.0 - black):.0f} %"
    raise _undecided(
        size,
        size,
        Text(
            f"square, but {pct} of the pixels outside its inscribed disc are lit, where an angular "
            "probe or a mirror ball is black",
            f"正方形ですが、内接円の外側の画素の {pct} が明るく、"
            "角度マップやミラーボールのように黒くありません",
        ),
    )


def _padded_probe_note(pixels: NDArray[np.floating], level: float) -> tuple[Text, ...]:
    """A note when a 2:1 map is a disc on black in its middle square (a padded probe)."""
    height, width = int(pixels.shape[0]), int(pixels.shape[1])
    quarter = width // 4
    sides = (pixels[:, :quarter], pixels[:, width - quarter :])
    if not quarter or any(_black_share(side, level) < EMPTY_SHARE for side in sides):
        return ()
    outside, inside = _disc_parts(pixels[:, quarter : quarter + height])
    if not outside.size or _black_share(outside, level) < EMPTY_SHARE or _black_share(inside, level) > 0.5:
        return ()
    return (
        Text(
            "read as lat-long, as every 2:1 map is; its outer quarters are black and its middle is a "
            "disc on black, like an angular probe padded to 2:1: if it is one, crop the middle "
            "square and pass --layout angular",
            "2:1 のマップなので緯度経度として読みました。左右の 4 分の 1 が黒く中央が黒地の円なので、"
            "2:1 に埋められた角度マップかもしれません。"
            "そうなら中央の正方形を切り出し --layout angular を指定してください",
        ),
    )


def _cross_layout(pixels: NDArray[np.floating], name: str, level: float) -> tuple[str, tuple[Text, ...]]:
    cross = CUBE_LAYOUTS[name]
    size = cross.face_size(pixels.shape[0], pixels.shape[1])
    tiles = [pixels[r * size : (r + 1) * size, c * size : (c + 1) * size] for r, c in cross.empty_tiles()]
    black = [_black_share(tile, level) for tile in tiles]
    if min(black) >= EMPTY_SHARE:
        lit = 1.0 - sum(black) / len(black)
        return name, _caption_note(lit, Text("of the empty tiles", "空のタイル"))
    cols, rows = cross.tile_cols, cross.tile_rows
    raise _undecided(
        int(pixels.shape[1]),
        int(pixels.shape[0]),
        Text(
            f"{cols}:{rows} like a cross, but its empty tiles are not dark",
            f"{cols}:{rows} で十字のようですが、空のはずのタイルが暗くありません",
        ),
    )


def require_light(pixels: NDArray[np.floating]) -> float:
    """The level below which a pixel is black; EnvMapError for a map with no light at all."""
    height, width = int(pixels.shape[0]), int(pixels.shape[1])
    level = _black_level(pixels)
    if level is None:
        raise EnvMapError(f"{width}x{height}: no pixel value is finite (all NaN or infinite)")
    if level == 0.0:
        raise EnvMapError(f"{width}x{height}: every pixel is 0 (black): the map holds no light to project")
    return level


def choose_layout(pixels: NDArray[np.floating], requested: str | None) -> tuple[str, tuple[Text, ...]]:
    """The concrete layout for a user's choice (one of LAYOUT_CHOICES) or None (detect),
    and the notes a reader should see (the mirror-ball hint, a caption ignored...)."""
    height, width = int(pixels.shape[0]), int(pixels.shape[1])
    level = require_light(pixels)
    if requested is not None:
        return _named_layout(height, width, requested), ()
    if width == 2 * height:
        return LATLONG, _padded_probe_note(pixels, level)
    if width == height:
        return _square_layout(pixels, level)
    for cross, (cols, rows) in ((VERTICAL_CROSS.name, (3, 4)), (HORIZONTAL_CROSS.name, (4, 3))):
        if width * rows == height * cols and width % cols == 0:
            return _cross_layout(pixels, cross, level)
    for strip, (cols, rows) in ((STRIP_6X1.name, (6, 1)), (STRIP_1X6.name, (1, 6))):
        if width * rows == height * cols and width % cols == 0:
            return strip, ()
    raise _undecided(
        width, height, Text("not the shape of any supported layout", "どのレイアウトの形にも合いません")
    )


def _named_layout(height: int, width: int, requested: str) -> str:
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


def detect_layout(pixels: NDArray[np.floating]) -> str:
    """The layout a map's aspect and content show, or LayoutUndecided naming the layouts."""
    return choose_layout(pixels, None)[0]


def resolve_layout(pixels: NDArray[np.floating], requested: str | None) -> str:
    """The concrete layout for a user's choice (one of LAYOUT_CHOICES) or None (detect)."""
    return choose_layout(pixels, requested)[0]
