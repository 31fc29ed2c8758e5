"""Which frames a grade looks at, and the matrices and uniforms of each.

The course program shows set k during second k of its 10-second period while the
model turns two full turns, so a set is graded at the angle shown mid-second.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from grader.scenes.coefficients import CoefficientSet
from grader.scenes.model import Scene
from grader.scenes.transforms import cofactor_normal_matrix, look_at, perspective, rotate_y

Array = NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class Frame:
    label: str  # the set's public name ("hidden #2" for a hidden set)
    set_index: int
    hidden: bool
    angle: float
    sh: Array  # (sh_uniform_length, 3): nine coefficients, then what follows in memory
    model_view: Array
    projection: Array

    @cached_property
    def mvp(self) -> Array:
        return self.projection @ self.model_view

    @cached_property
    def normal_matrix(self) -> Array:
        return cofactor_normal_matrix(self.model_view)

    @property
    def coefficients(self) -> Array:
        return self.sh[:9]


def view_matrix(scene: Scene) -> Array:
    cam = scene.camera
    return look_at(list(cam.eye), list(cam.target), list(cam.up))


def projection_matrix(scene: Scene, size: tuple[int, int] | None = None) -> Array:
    width, height = size or scene.viewport
    p = scene.projection
    return perspective(p.fovy, width / height, p.near, p.far)


def angle_at(scene: Scene, seconds: float) -> float:
    anim = scene.animation
    t = (seconds % anim.period_s) / anim.period_s
    return float(2.0 * np.pi * anim.turns_per_period * t)


def set_shown_at(scene: Scene, seconds: float) -> int:
    anim = scene.animation
    t = (seconds % anim.period_s) / anim.period_s
    return int(np.floor(anim.sets_per_period * t)) % anim.sets_per_period


def sh_uniform(scene: Scene, coefficients: Array, following: Array) -> Array:
    """The ten vec3 the course program uploads: nine coefficients, then the next set's L00.

    The program uploads as many vec3 as there are sets, so sh[9] is whatever follows
    the set in memory: the next set's first coefficient.
    """
    out = np.zeros((max(scene.sh_uniform_length, 9), 3))
    out[:9] = coefficients
    if scene.sh_uniform_length > 9:
        out[9] = following
    return out


def frame_at(
    scene: Scene,
    seconds: float,
    sets: tuple[CoefficientSet, ...],
    size: tuple[int, int] | None = None,
) -> Frame:
    """The frame the course program shows at a moment of its animation."""
    index = set_shown_at(scene, seconds) % len(sets)
    return make_frame(scene, sets, index, angle_at(scene, seconds), size)


def make_frame(
    scene: Scene,
    sets: tuple[CoefficientSet, ...],
    index: int,
    angle: float,
    size: tuple[int, int] | None = None,
    sh_override: Array | None = None,
    camera: tuple[Array, Array] | None = None,
) -> Frame:
    """Set `index` at `angle`; `camera` is the scene's (view, projection) when the caller
    made them already (the same matrices: look_at alone took most of a frame's time)."""
    chosen = sets[index]
    following = sets[(index + 1) % len(sets)].coefficients[0]
    sh = sh_override if sh_override is not None else sh_uniform(scene, chosen.coefficients, following)
    view, projection = camera if camera is not None else (view_matrix(scene), projection_matrix(scene, size))
    return Frame(
        label=chosen.public_name(index - sum(1 for s in sets[:index] if not s.hidden)),
        set_index=index,
        hidden=chosen.hidden,
        angle=angle,
        sh=sh,
        model_view=view @ rotate_y(angle),
        projection=projection,
    )


def graded_frames(
    scene: Scene,
    sets: tuple[CoefficientSet, ...],
    extra_angles: tuple[float, ...] = (),
    size: tuple[int, int] | None = None,
) -> list[Frame]:
    """Each set at its mid-second angle; course sets again at each extra angle."""
    anim = scene.animation
    camera = (view_matrix(scene), projection_matrix(scene, size))
    frames = []
    for index in range(len(sets)):
        second = (index % anim.sets_per_period) + 0.5
        frames.append(make_frame(scene, sets, index, angle_at(scene, second), size, camera=camera))
    for angle in extra_angles:
        frames.extend(
            make_frame(scene, sets, index, angle, size, camera=camera)
            for index, s in enumerate(sets)
            if not s.hidden
        )
    return frames
