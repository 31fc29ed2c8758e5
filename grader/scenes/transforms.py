"""The course program's matrices, in float64, column vectors (OpenGL's convention)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Matrix = NDArray[np.float64]


def look_at(eye: list[float], target: list[float], up: list[float]) -> Matrix:
    e, t, u = (np.asarray(v, dtype=np.float64) for v in (eye, target, up))
    forward = t - e
    forward /= np.linalg.norm(forward)
    side = np.cross(forward, u)
    side /= np.linalg.norm(side)
    true_up = np.cross(side, forward)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = side, true_up, -forward
    m[:3, 3] = -m[:3, :3] @ e
    return m


def perspective(fovy: float, aspect: float, near: float, far: float) -> Matrix:
    f = 1.0 / np.tan(fovy / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2.0 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def rotate_y(angle: float) -> Matrix:
    c, s = np.cos(angle), np.sin(angle)
    m = np.eye(4)
    m[0, 0], m[0, 2], m[2, 0], m[2, 2] = c, s, -s, c
    return m


def cofactor_normal_matrix(model_view: Matrix) -> Matrix:
    """The course's normal matrix: the cofactor matrix of mw's upper 3x3, padded with a 1.

    Not divided by the determinant and not normalised; for a rigid mw it equals the
    rotation part.
    """
    c0, c1, c2 = model_view[:3, :3].T.tolist()
    m = np.eye(4)
    # The cofactor matrix's columns are cross products of the other two columns.
    m[:3, 0], m[:3, 1], m[:3, 2] = _cross(c1, c2), _cross(c2, c0), _cross(c0, c1)
    return m


def _cross(u: list[float], v: list[float]) -> list[float]:
    """np.cross of two 3-vectors, the same products in the same order, on floats: a
    grade makes 15 normal matrices, and np.cross's checks of its arguments took ten
    times its arithmetic (2.3 ms a grade)."""
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
