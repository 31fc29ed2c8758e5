"""The lecture's blend of diffuse and mirror: (1 − R_spec) ⊗ D + R_spec ⊗ S.

D is a diffuse effect that already carries the albedo (sh_irradiance or
irradiance_map: albedo ⊗ E), S a reflection effect, so the whole is
albedo × (1 − R_spec) × irradiance + R_spec × reflection.
"""

from __future__ import annotations

from grader.reference.effects.base import Array, Colour, EffectPart, Params, colour, evaluate, register
from grader.reference.effects.inputs import ShadingInputs
from grader.scenes.model import Effect, Scene


class BlendParams(Params):
    reflectance: Colour = "kspec"  # R_spec
    diffuse: Effect
    reflection: Effect


def blend(scene: Scene, params: BlendParams, inputs: ShadingInputs) -> Array:
    r = colour(scene, params.reflectance)
    diffuse = evaluate(scene, params.diffuse, inputs)
    return (1.0 - r) * diffuse + r * evaluate(scene, params.reflection, inputs)


BLEND = register(
    EffectPart(
        "blend",
        "albedo × (1 − R_spec) × irradiance + R_spec × reflection",
        BlendParams,
        frozenset(),
        blend,
        children=lambda p: (p.diffuse, p.reflection),
    )
)
