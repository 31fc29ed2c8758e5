"""Point lights with Lambert's cosine law: Σ kdiff ⊗ ldiff · max(n·l, 0).

With no `lights` listed, the scene material's single light (the course template's
pl and ldiff) is used, so the homework's template scene needs no parameters.
"""

from __future__ import annotations

import numpy as np

from grader.reference.effects.base import Array, Colour, EffectPart, Params, colour, register
from grader.reference.effects.inputs import ShadingInputs
from grader.scenes.model import Scene, Vec3
from grader.sh.slide import unit_normals


class PointLight(Params):
    position: tuple[float, float, float, float]  # eye space, homogeneous (w = 0: directional)
    colour: Vec3 = (1.0, 1.0, 1.0)


class PointLightParams(Params):
    albedo: Colour = "kdiff"
    lights: tuple[PointLight, ...] = ()


def lights_of(scene: Scene, params: PointLightParams) -> tuple[PointLight, ...]:
    if params.lights:
        return params.lights
    return (PointLight(position=scene.material.light_position, colour=scene.material.ldiff),)


def lambert_point(scene: Scene, params: PointLightParams, inputs: ShadingInputs) -> Array:
    p = inputs.eye_positions
    n = inputs.eye_normals
    total = np.zeros((inputs.count, 3))
    for light in lights_of(scene, params):
        pl = np.asarray(light.position, dtype=np.float64)
        # The template's l = normalize((pl * p.w - p * pl.w).xyz): right for w = 0 too.
        to_light = unit_normals(pl[None, :3] * p[:, 3:4] - p[:, :3] * pl[3])
        cosine = np.maximum(np.einsum("ij,ij->i", n, to_light), 0.0)
        total += cosine[:, None] * np.asarray(light.colour, dtype=np.float64)
    return total * colour(scene, params.albedo)


LAMBERT_POINT = register(
    EffectPart(
        "lambert_point",
        "Σ kdiff ⊗ ldiff · max(n·l, 0) over point lights",
        PointLightParams,
        frozenset({"eye_normals", "eye_positions"}),
        lambert_point,
    )
)
