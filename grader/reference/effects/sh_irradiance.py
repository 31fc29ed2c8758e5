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
    # The albedo folded into the nine weights: one pass over the points, not two.
    weights = (slide_weights() @ inputs.sh_coefficients[:9]) * colour(scene, params.albedo)
    return inputs.slide_polynomials @ weights


SH_IRRADIANCE = register(
    EffectPart(
        "sh_irradiance",
        "albedo ⊗ E(n), order-2 SH irradiance of the frame's coefficient set",
        SHParams,
        frozenset({"eye_normals", "sh_coefficients"}),
        sh_irradiance,
    )
)
