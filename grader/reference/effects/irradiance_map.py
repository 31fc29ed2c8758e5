"""An irradiance map sampled by the normal: albedo ⊗ E_map(n)."""

from __future__ import annotations

from grader.reference.effects.base import Array, Colour, EffectPart, Params, colour, environment_of, register
from grader.reference.effects.inputs import ShadingInputs
from grader.scenes.model import Scene


class IrradianceMapParams(Params):
    albedo: Colour = "kdiff"


def irradiance_map(scene: Scene, params: IrradianceMapParams, inputs: ShadingInputs) -> Array:
    return colour(scene, params.albedo) * inputs.irradiance(environment_of(scene), inputs.eye_normals)


IRRADIANCE_MAP = register(
    EffectPart(
        "irradiance_map",
        "albedo ⊗ E_map(n), the environment's irradiance map at the normal",
        IrradianceMapParams,
        frozenset({"eye_normals", "environment"}),
        irradiance_map,
    )
)
