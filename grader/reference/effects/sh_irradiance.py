"""Irradiance from the environment by order-2 spherical harmonics (the homework)."""

from __future__ import annotations

from grader.reference.effects.base import Array, Colour, EffectPart, Params, colour, register
from grader.reference.effects.inputs import ShadingInputs
from grader.scenes.model import Scene
from grader.sh.slide import slide_weights


class SHParams(Params):
    albedo: Colour = "kdiff"


def sh_irradiance(scene: Scene, params: SHParams, inputs: ShadingInputs) -> Array:
    """albedo ⊗ E(n), E from the slide's formula at the eye-space normal (its
    polynomials times its weights, as `grader.sh.slide.slide_irradiance` is)."""
    irradiance = inputs.slide_polynomials @ slide_weights(inputs.sh_coefficients)
    return colour(scene, params.albedo) * irradiance


SH_IRRADIANCE = register(
    EffectPart(
        "sh_irradiance",
        "albedo ⊗ E(n), order-2 SH irradiance of the frame's coefficient set",
        SHParams,
        frozenset({"eye_normals", "sh_coefficients"}),
        sh_irradiance,
    )
)
