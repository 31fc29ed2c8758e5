"""Light probes synthesized from coefficients, written from docs/sh-toolkit.md's conventions.

Deliberately independent of grader/sh/layouts.py: every direction here is computed from
the written convention pixel by pixel (plain formulas, one face at a time), so a wrong
convention in the library shows up as a failed round trip instead of cancelling out.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from grader.scenes.coefficient_files import environment_sets
from grader.sh.basis import real_sh

Array = NDArray[np.float64]


def grace_cathedral() -> Array:
    sets = dict(environment_sets())
    return np.asarray(sets["Grace Cathedral"], dtype=np.float64)


def radiance(coefficients: Array, directions: Array, offset: float = 0.0) -> Array:
    """Σ L_lm Y_lm(d) + offset for (..., 3) directions (any length)."""
    d = directions.reshape(-1, 3)
    d = d / np.linalg.norm(d, axis=1, keepdims=True)
    values = real_sh(d, 2) @ coefficients[:9] + offset
    result: Array = values.reshape(*directions.shape[:-1], 3)
    return result


def with_offset(coefficients: Array, offset: float) -> Array:
    """The coefficients of radiance + offset: a constant adds 2√π·offset to L00 only."""
    out = coefficients[:9].copy()
    out[0] += 2.0 * math.sqrt(math.pi) * offset
    return out


def angular_probe(coefficients: Array, size: int, offset: float = 0.0) -> Array:
    """prefilter.c's angular map: u right, v up, θ = πr, φ = atan2(v, u); black outside."""
    directions = np.zeros((size, size, 3))
    inside = np.zeros((size, size), dtype=bool)
    for i in range(size):
        v = 1.0 - (2 * i + 1) / size
        for j in range(size):
            u = (2 * j + 1) / size - 1.0
            r = math.hypot(u, v)
            theta, phi = math.pi * r, math.atan2(v, u)
            directions[i, j] = (
                math.sin(theta) * math.cos(phi),
                math.sin(theta) * math.sin(phi),
                math.cos(theta),
            )
            inside[i, j] = r <= 1.0
    directions[~inside] = (0.0, 0.0, 1.0)
    out = radiance(coefficients, directions, offset)  # one batch: the loop is only the convention
    out[~inside] = 0.0
    return out


def face_direction(face: str, sc: Array, tc: Array) -> Array:
    """OpenGL's cube-map table: sc to the right, tc down the face image."""
    one = np.ones_like(sc)
    table = {
        "+X": (one, -tc, -sc),
        "-X": (-one, -tc, sc),
        "+Y": (sc, one, tc),
        "-Y": (sc, -one, -tc),
        "+Z": (sc, -tc, one),
        "-Z": (-sc, -tc, -one),
    }
    return np.stack(table[face], axis=-1)


def face_image(coefficients: Array, face: str, size: int, offset: float, turned: bool = False) -> Array:
    k = (2.0 * np.arange(size) + 1.0) / size - 1.0
    sc, tc = np.meshgrid(k, k)  # sc varies along columns, tc along rows
    image = radiance(coefficients, face_direction(face, sc, tc), offset)
    return image[::-1, ::-1] if turned else image


def cross_probe(coefficients: Array, size: int, vertical: bool, offset: float = 0.0) -> Array:
    """+Y on top, −X +Z +X in the middle row, −Y below; −Z turned under −Y or right of +X."""
    rows, cols = (4, 3) if vertical else (3, 4)
    out = np.zeros((rows * size, cols * size, 3))
    places = {"+Y": (0, 1), "-X": (1, 0), "+Z": (1, 1), "+X": (1, 2), "-Y": (2, 1)}
    places["-Z"] = (3, 1) if vertical else (1, 3)
    for face, (r, c) in places.items():
        tile = face_image(coefficients, face, size, offset, turned=vertical and face == "-Z")
        out[r * size : (r + 1) * size, c * size : (c + 1) * size] = tile
    return out


def strip_probe(coefficients: Array, size: int, horizontal: bool, offset: float = 0.0) -> Array:
    faces = [face_image(coefficients, f, size, offset) for f in ("+X", "-X", "+Y", "-Y", "+Z", "-Z")]
    return np.concatenate(faces, axis=1 if horizontal else 0)


def openexr_latlong(coefficients: Array, height: int, width: int, offset: float = 0.0) -> Array:
    """ImfEnvmap.cpp's LatLongMap::direction for every pixel position."""
    lat = -np.pi * (np.arange(height) / (height - 1) - 0.5)
    lon = -2.0 * np.pi * (np.arange(width) / (width - 1) - 0.5)
    la, lo = np.meshgrid(lat, lon, indexing="ij")
    d = np.stack([np.sin(lo) * np.cos(la), np.sin(la), np.cos(lo) * np.cos(la)], axis=-1)
    return radiance(coefficients, d, offset)


def openexr_cube(coefficients: Array, size: int, offset: float = 0.0) -> Array:
    """ImfEnvmap.cpp's CubeMap: faces +X −X +Y −Y +Z −Z stacked; pixelPosition inverted."""
    directions = np.zeros((6 * size, size, 3))
    p = np.arange(size) / (size - 1) * 2.0 - 1.0
    for face in range(6):
        for row in range(size):
            for col in range(size):
                # Invert CubeMap::pixelPosition: which positionInFace lands on (col, row).
                x, y = [
                    (size - 1 - row, col),
                    (size - 1 - row, size - 1 - col),
                    (col, size - 1 - row),
                    (col, row),
                    (size - 1 - col, size - 1 - row),
                    (col, size - 1 - row),
                ][face]
                a, b = p[x], p[y]
                d = [(1, a, b), (-1, a, b), (a, 1, b), (a, -1, b), (a, b, 1), (a, b, -1)][face]
                directions[face * size + row, col] = d
    return radiance(coefficients, directions, offset)
