"""Cube-map layouts: vertical and horizontal crosses, 6:1 and 1:6 strips, OpenEXR's cube.

A face is an S×S image.  Within a face, column a and row b (row 0 at the top) have the
face coordinates sc = (2a + 1)/S − 1 (right) and tc = (2b + 1)/S − 1 (down), and look
along M_face · (sc, tc, 1), with OpenGL's cube-map table (the RenderMan convention):

    +X: ( 1, −tc, −sc)   −X: (−1, −tc,  sc)   +Y: (sc,  1,  tc)
    −Y: (sc, −1, −tc)    +Z: (sc, −tc,  1)    −Z: (−sc, −tc, −1)

In the course's frame (+y up, +z the probe's centre, +x to its right) this puts the faces
of a cross exactly where a panorama continues them: −X, +Z, +X left to right in the
middle row with +Y above and −Y below +Z.  The vertical cross (3 wide, 4 high) puts −Z
under −Y, turned by 180° so that its top edge meets −Y's bottom edge; the horizontal
cross (4 wide, 3 high) puts −Z right of +X, unturned.  Strips hold the faces in OpenGL's
order +X, −X, +Y, −Y, +Z, −Z, left to right (6:1) or top to bottom (1:6), unturned.

OpenEXR's CUBE (ImfEnvmap.cpp) is a 1:6 strip in its own frame, the mirror image of the
course's (x → −x), and measures face positions centre to centre: pixel k of S sits at
p = 2k/(S − 1) − 1, so the border pixels lie on the cube's edges, and its cell is
clipped to the face.  Directions per face, with c the column and r the row:

    +X: ( 1, −p(r),  p(c))   −X: (−1, −p(r), −p(c))   +Y: (p(c),  1, −p(r))
    −Y: (p(c), −1,  p(r))    +Z: (−p(c), −p(r),  1)   −Z: (p(c), −p(r), −1)

Solid angles are exact: the rectangle [0, x] × [0, y] of a face at distance 1 covers
atan2(xy, √(x² + y² + 1)), and a pixel is the inclusion–exclusion of its four corners.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from grader.errors import EnvMapError
from grader.sh.basis import FloatArray

FACE_NAMES = ("+X", "-X", "+Y", "-Y", "+Z", "-Z")

# Rows give x, y, z as combinations of (sc, tc, 1).
_OPENGL = np.array(
    [
        [[0, 0, 1], [0, -1, 0], [-1, 0, 0]],
        [[0, 0, -1], [0, -1, 0], [1, 0, 0]],
        [[1, 0, 0], [0, 0, 1], [0, 1, 0]],
        [[1, 0, 0], [0, 0, -1], [0, -1, 0]],
        [[1, 0, 0], [0, -1, 0], [0, 0, 1]],
        [[-1, 0, 0], [0, -1, 0], [0, 0, -1]],
    ],
    dtype=np.float64,
)
# Rows give x, y, z as combinations of (p(c), p(r), 1).
_OPENEXR = np.array(
    [
        [[0, 0, 1], [0, -1, 0], [1, 0, 0]],
        [[0, 0, -1], [0, -1, 0], [-1, 0, 0]],
        [[1, 0, 0], [0, 0, 1], [0, -1, 0]],
        [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
        [[-1, 0, 0], [0, -1, 0], [0, 0, 1]],
        [[1, 0, 0], [0, -1, 0], [0, 0, -1]],
    ],
    dtype=np.float64,
)


@dataclass(frozen=True)
class CubeLayout:
    """Where the six faces sit: `tiles[r][c]` is a face index (−1: empty), turned if in `turned`."""

    name: str
    tiles: tuple[tuple[int, ...], ...]
    turned: frozenset[int] = frozenset()
    openexr: bool = False

    @property
    def tile_rows(self) -> int:
        return len(self.tiles)

    @property
    def tile_cols(self) -> int:
        return len(self.tiles[0])

    def face_size(self, height: int, width: int) -> int:
        """S, or EnvMapError if the image is not tile_cols·S × tile_rows·S."""
        size = width // self.tile_cols
        smallest = 2 if self.openexr else 1
        if size < smallest or width != size * self.tile_cols or height != size * self.tile_rows:
            raise EnvMapError(
                f"{width}x{height} is not a {self.name} ({self.tile_cols}:{self.tile_rows} "
                f"tiles of square faces)"
            )
        return size

    def empty_tiles(self) -> list[tuple[int, int]]:
        return [(r, c) for r, row in enumerate(self.tiles) for c, f in enumerate(row) if f < 0]


_ = -1
VERTICAL_CROSS = CubeLayout(
    "vertical-cross", ((_, 2, _), (1, 4, 0), (_, 3, _), (_, 5, _)), turned=frozenset({5})
)
HORIZONTAL_CROSS = CubeLayout("horizontal-cross", ((_, 2, _, _), (1, 4, 0, 5), (_, 3, _, _)))
STRIP_6X1 = CubeLayout("strip-6x1", ((0, 1, 2, 3, 4, 5),))
STRIP_1X6 = CubeLayout("strip-1x6", ((0,), (1,), (2,), (3,), (4,), (5,)))
OPENEXR_CUBE = CubeLayout("openexr-cube", ((0,), (1,), (2,), (3,), (4,), (5,)), openexr=True)
CUBE_LAYOUTS = {c.name: c for c in (VERTICAL_CROSS, HORIZONTAL_CROSS, STRIP_6X1, STRIP_1X6, OPENEXR_CUBE)}


def _rectangle(x: FloatArray, y: FloatArray) -> FloatArray:
    """Solid angle of [0, x] × [0, y] on the face plane at distance 1 (signed)."""
    result: FloatArray = np.arctan2(x * y, np.sqrt(x * x + y * y + 1.0))
    return result


def _cells(index: NDArray[np.int64], size: int, openexr: bool) -> tuple[FloatArray, ...]:
    """(centre, low edge, high edge) face coordinates of pixel indices along one axis."""
    k = index.astype(np.float64)
    if openexr:
        centre = 2.0 * k / (size - 1) - 1.0
        half = 1.0 / (size - 1)
        return centre, np.maximum(centre - half, -1.0), np.minimum(centre + half, 1.0)
    return (2.0 * k + 1.0) / size - 1.0, 2.0 * k / size - 1.0, 2.0 * (k + 1.0) / size - 1.0


def cube_geometry(layout: CubeLayout, height: int, width: int, rows: slice) -> tuple[FloatArray, FloatArray]:
    """(unit directions (n, 3), exact solid angles (n,)) of the pixels of `rows`, row-major;
    pixels of empty tiles get weight 0 (and the direction +z, never used)."""
    size = layout.face_size(height, width)
    i = np.arange(height)[rows][:, None]
    j = np.arange(width)[None, :]
    table = np.array(layout.tiles)
    face = table[i // size, j // size]
    a = np.broadcast_to(j % size, face.shape)
    b = np.broadcast_to(i % size, face.shape)
    turned = np.isin(face, list(layout.turned))
    a = np.where(turned, size - 1 - a, a)
    b = np.where(turned, size - 1 - b, b)
    sc, sc0, sc1 = _cells(a, size, layout.openexr)
    tc, tc0, tc1 = _cells(b, size, layout.openexr)
    omega = _rectangle(sc1, tc1) - _rectangle(sc0, tc1) - _rectangle(sc1, tc0) + _rectangle(sc0, tc0)
    matrices = (_OPENEXR if layout.openexr else _OPENGL)[np.maximum(face, 0)]
    d = matrices[..., 0] * sc[..., None] + matrices[..., 1] * tc[..., None] + matrices[..., 2]
    d /= np.sqrt(np.einsum("...i,...i->...", d, d))[..., None]
    empty = face < 0
    d[empty] = (0.0, 0.0, 1.0)
    omega[empty] = 0.0
    return d.reshape(-1, 3), omega.reshape(-1)
