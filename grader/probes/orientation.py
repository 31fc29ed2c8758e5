"""A map's frame: a yaw about +y and an axis remap, turning a map made in another frame
into the course's (envmap.py: +y up, +z the probe's centre, +x to its right).

*Axis remap* ``--axes X,Y,Z``: three signed axis names, saying where the map's own +x,
+y and +z land in the course's frame.  ``x,-z,y`` is a z-up map (Blender's world, many
scanned panoramas): its +z (up) lands on the course's +y and its +y on −z.  A remap of
odd parity (``-x,y,z``, ``x,y,-z``) is a mirror image: that is what a map made in the
other handedness needs (three.js's cube maps, OpenEXR's lat-long frame), and the note
says so.

*Yaw* ``--yaw DEGREES``: then a turn about the course's +y, right-handed, so a positive
yaw carries +z towards +x: what the map showed straight ahead (its centre, +z) is seen
at the longitude +yaw (envmap.py's λ).  Probulator's lat-long files need −90 (measured
on its uffizi.hdr against the course's Uffizi Gallery; docs/sh-toolkit.md).

The matrix acts on directions (course = M · map), so the projection samples each pixel
where it lands; coefficients of a turned map are those of the turned light, exactly.
"""

from __future__ import annotations

import math

import numpy as np

from grader.errors import EnvMapError
from grader.sh.basis import FloatArray
from grader.text import Text

_AXES = {"x": 0, "y": 1, "z": 2}
AXES_HELP = "three signed axes naming where the map's +x, +y, +z land, e.g. x,-z,y for a z-up map"


def parse_axes(text: str) -> FloatArray:
    """The 3×3 matrix whose columns are where the map's +x, +y and +z land."""
    parts = [p.strip().lower() for p in text.split(",")]
    matrix = np.zeros((3, 3))
    used: set[int] = set()
    if len(parts) != 3:
        raise EnvMapError(f"--axes {text!r}: {AXES_HELP}")
    for column, part in enumerate(parts):
        sign = -1.0 if part.startswith("-") else 1.0
        name = part.lstrip("+-")
        if name not in _AXES or _AXES[name] in used or len(part) - len(name) > 1:
            raise EnvMapError(f"--axes {text!r}: {AXES_HELP}; each of x, y, z once")
        used.add(_AXES[name])
        matrix[_AXES[name], column] = sign
    return matrix


def yaw_matrix(degrees: float) -> FloatArray:
    """The right-handed turn about +y by `degrees` (+z towards +x)."""
    if not math.isfinite(degrees):
        raise EnvMapError(f"--yaw must be a finite number of degrees, got {degrees!r}")
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    if degrees % 90.0 == 0.0:  # quarter turns exactly, so a turned map's pixels land on pixels
        c, s = round(c), round(s)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def orientation(
    yaw_degrees: float = 0.0, axes: str | None = None
) -> tuple[FloatArray | None, tuple[Text, ...]]:
    """(course = M · map, or None for the course's own frame; the note saying what was done)."""
    remap = parse_axes(axes) if axes else np.eye(3)
    matrix = yaw_matrix(yaw_degrees) @ remap
    if np.array_equal(matrix, np.eye(3)):
        return None, ()
    said: list[Text] = []
    if axes:
        mirror = np.linalg.det(remap) < 0
        said.append(
            Text(
                f"axes remapped {axes}" + (" (a mirror image: the other handedness)" if mirror else ""),
                f"軸を {axes} に付け替えました" + ("（鏡像: 逆の手系）" if mirror else ""),
            )
        )
    if yaw_degrees:
        turned = Text(f"turned by {yaw_degrees:g}° about +y", f"+y 軸まわりに {yaw_degrees:g}° 回しました")
        said.append(turned)
    first, *rest = said
    for more in rest:
        first = first + Text(", then ", "、その後 ") + more
    return matrix, (Text("frame: ", "座標系: ") + first,)
