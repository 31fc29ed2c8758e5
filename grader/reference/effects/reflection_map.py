"""A mirror reflection of the environment: L_env(r), r = 2 (n·v) n − v."""

from __future__ import annotations

from grader.reference.effects.base import Array, EffectPart, Params, environment_of, register
from grader.reference.effects.inputs import ShadingInputs
from grader.scenes.model import Scene


class ReflectionMapParams(Params):
    pass


def reflection_map(scene: Scene, params: ReflectionMapParams, inputs: ShadingInputs) -> Array:
    return inputs.radiance(environment_of(scene), inputs.reflection_vectors)


REFLECTION_MAP = register(
    EffectPart(
        "reflection_map",
        "L_env(r), the environment map at the reflection vector r = 2(n·v)n − v",
        ReflectionMapParams,
        frozenset({"eye_normals", "eye_positions", "view_vectors", "reflection_vectors", "environment"}),
        reflection_map,
    )
)
