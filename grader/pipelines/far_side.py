"""Where a failed frame's largest error lies: on the side the camera sees, or behind.

A frame is graded at every vertex, the back of the model too, while its pictures show
only the side turned to the camera: an output clamped at zero is wrong only where the
light's irradiance goes below zero, which on Grace Cathedral is the far side, so the
frame fails (max error 0.0073) with "Yours" and "Reference" alike and a black difference
image.  For each failed course frame this finds the vertex of the largest error, whether
it faces the camera at the graded angle, and the model's turn at which it faces the
camera most, so that the page can say where to look.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from grader.report import FrameResult
from grader.scenes.frames import Frame
from grader.scenes.mesh import Mesh
from grader.scenes.transforms import cofactor_normal_matrix, rotate_y

TURN_STEP_DEG = 5  # the turns tried: finer than any angle a student would set by hand


Array = NDArray[np.float64]


def _facing(model_view: Array, position: Array, normal: Array) -> float:
    """The cosine between the vertex's normal and its direction to the camera (eye space)."""
    eye = model_view @ np.append(position, 1.0)
    towards_camera = -eye[:3] / max(float(np.linalg.norm(eye[:3])), 1e-12)
    turned = cofactor_normal_matrix(model_view)[:3, :3] @ normal
    return float(turned @ towards_camera) / max(float(np.linalg.norm(turned)), 1e-12)


def _facing_turned(view: Array, position: Array, normal: Array, turns: Array) -> Array:
    """`_facing` at each model turn about y, at once: cofactor(view · R) = cofactor(view) · R
    for a rotation R, so the normal matrix is the camera's times the turn (a loop over the
    72 turns' matrices took 5 ms a frame)."""
    c, s = np.cos(turns), np.sin(turns)

    # rotate_y(turn) applied to the vertex's position and normal, every turn in one array
    def turned(v: Array) -> Array:
        return np.stack([c * v[0] + s * v[2], np.full_like(turns, v[1]), -s * v[0] + c * v[2]], axis=1)

    eye = turned(position) @ view[:3, :3].T + view[:3, 3]
    towards_camera = -eye / np.maximum(np.linalg.norm(eye, axis=1, keepdims=True), 1e-12)
    normals = turned(normal) @ cofactor_normal_matrix(view)[:3, :3].T
    lengths = np.maximum(np.linalg.norm(normals, axis=1), 1e-12)
    return np.asarray(np.einsum("ij,ij->i", normals, towards_camera) / lengths)


def worst_vertex_view(
    frame: Frame, mesh: Mesh, output: NDArray[np.floating], reference: NDArray[np.float64]
) -> tuple[bool, float] | None:
    """(whether the vertex of the largest error faces the camera at the frame's angle, the
    model's turn in radians at which it faces it most); None without a finite error."""
    error = np.abs(output.astype(np.float64) - reference).max(axis=1)
    error[~np.isfinite(error)] = -1.0  # a NaN is said by its own diagnosis, not by a place
    vertex = int(np.argmax(error))
    if error[vertex] < 0:
        return None
    position = mesh.positions[vertex].astype(np.float64)
    normal = mesh.normals[vertex].astype(np.float64)
    view = frame.model_view @ rotate_y(-frame.angle)  # the camera alone, the model unturned
    turns = np.radians(np.arange(0, 360, TURN_STEP_DEG))
    facing = _facing_turned(view, position, normal, turns)
    in_view = _facing(frame.model_view, position, normal) > 0.0
    return in_view, float(turns[int(np.argmax(facing))])


def with_worst_views(
    frames: list[Frame],
    results: list[FrameResult],
    mesh: Mesh,
    outputs: NDArray[np.floating],
    reference: NDArray[np.float64],
    rows: list[int],
) -> list[FrameResult]:
    """`results` with where the largest error lies said on each failed course frame;
    `reference[i]` is frame `rows[i]`'s (a hidden frame's errors are never shown)."""
    out = list(results)
    for place, k in enumerate(rows):
        result = results[k]
        if result.passed or result.hidden or result.non_finite:
            continue
        found = worst_vertex_view(frames[k], mesh, outputs[k], reference[place])
        if found is not None:
            out[k] = replace(result, worst_in_view=found[0], worst_turn=found[1])
    return out
