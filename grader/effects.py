"""The reference renderer's effects: each computes one term of the shading in float64.

A scene lists the effects it calls for; the reference is the sum of those terms and
nothing else, so a scene pays only for what it grades.  Each effect declares the
inputs it needs, and `VertexInputs` computes an input only when an effect asks.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from grader.frames import Frame
from grader.mesh import Mesh
from grader.reference import slide_irradiance, unit_normals
from grader.scene import Effect, Scene

Array = NDArray[np.float64]


@dataclass
class VertexInputs:
    """Per-vertex quantities of one frame, each computed on first use and counted."""

    mesh: Mesh
    frame: Frame
    touched: Counter[str] = field(default_factory=Counter)

    @cached_property
    def eye_positions(self) -> Array:
        self.touched["eye_positions"] += 1
        p = np.hstack([self.mesh.positions.astype(np.float64), np.ones((self.mesh.vertex_count, 1))])
        return p @ self.frame.model_view.T

    @cached_property
    def eye_normals(self) -> Array:
        self.touched["eye_normals"] += 1
        return unit_normals(self.mesh.normals.astype(np.float64) @ self.frame.normal_matrix[:3, :3].T)

    @cached_property
    def model_normals(self) -> Array:
        self.touched["model_normals"] += 1
        return unit_normals(self.mesh.normals.astype(np.float64))

    @cached_property
    def clip_positions(self) -> Array:
        self.touched["clip_positions"] += 1
        p = np.hstack([self.mesh.positions.astype(np.float64), np.ones((self.mesh.vertex_count, 1))])
        return p @ self.frame.mvp.T


EffectFunction = Callable[[Scene, Effect, VertexInputs], Array]


def _material(scene: Scene, name: str) -> Array:
    return np.asarray(getattr(scene.material, name), dtype=np.float64)


def sh_irradiance(scene: Scene, effect: Effect, inputs: VertexInputs) -> Array:
    """albedo ⊗ E(n): order-2 SH irradiance at the eye-space normal (the homework)."""
    albedo = _material(scene, str(getattr(effect, "albedo", "kdiff")))
    return albedo * slide_irradiance(inputs.eye_normals, inputs.frame.coefficients)


def lambert_point(scene: Scene, effect: Effect, inputs: VertexInputs) -> Array:
    """kdiff ⊗ ldiff · max(n·l, 0) for the scene's point light (the template)."""
    light = np.asarray(scene.material.light_position, dtype=np.float64)
    p = inputs.eye_positions
    to_light = light[None, :3] * p[:, 3:4] - p[:, :3] * light[3]
    cosine = np.einsum("ij,ij->i", inputs.eye_normals, unit_normals(to_light))
    return np.maximum(cosine, 0.0)[:, None] * _material(scene, "kdiff") * _material(scene, "ldiff")


EFFECTS: dict[str, EffectFunction] = {
    "sh_irradiance": sh_irradiance,
    "lambert_point": lambert_point,
}


def reference_colours(scene: Scene, inputs: VertexInputs) -> Array:
    total = np.zeros((inputs.mesh.vertex_count, 3))
    for effect in scene.effects:
        inputs.touched[f"effect:{effect.kind}"] += 1
        total += EFFECTS[effect.kind](scene, effect, inputs)
    return total
