"""The reference renderer's effects, one module each, and the sum a scene asks for.

A scene lists its effects; the reference is the sum of those terms and nothing else.
Each effect declares the inputs it reads, and `ShadingInputs` computes an input only
when an effect asks for it, so a scene pays only for what it grades.
"""

from __future__ import annotations

import numpy as np

from grader.reference.effects import (
    ambient,
    blend,
    irradiance_map,
    point_lights,
    reflection_map,
    sh_irradiance,
)
from grader.reference.effects.base import EFFECTS, Array, EffectPart, evaluate, needs, parameters, part_of
from grader.reference.effects.inputs import PixelInputs, ShadingInputs, VertexInputs
from grader.scenes.model import Effect, Scene

__all__ = [
    "EFFECTS",
    "EffectPart",
    "PixelInputs",
    "ShadingInputs",
    "VertexInputs",
    "check_effects",
    "evaluate",
    "lambert_point",
    "needs",
    "parameters",
    "part_of",
    "reference_colours",
    "scene_needs",
]
# Keep the modules referenced: importing them is what registers the effects.
_PARTS = (ambient, blend, irradiance_map, point_lights, reflection_map, sh_irradiance)


def lambert_point(scene: Scene, effect: Effect, inputs: ShadingInputs) -> Array:
    """The template's point-light term for `effect`, as the diagnosis's mistake model."""
    return evaluate(scene, effect, inputs)


def check_effects(scene: Scene) -> None:
    """Every effect is known and its parameters valid: raises SceneError otherwise."""
    for effect in scene.effects:
        needs(effect)


def scene_needs(scene: Scene) -> frozenset[str]:
    return frozenset().union(*(needs(e) for e in scene.effects))


def reference_colours(scene: Scene, inputs: ShadingInputs) -> Array:
    """The sum of the scene's effects at every point, (n, 3).  The sum is built in the
    first term's array (copied only if it is a view or read-only): no pass over zeros."""
    total: Array | None = None
    for effect in scene.effects:
        term = evaluate(scene, effect, inputs)
        if total is None:
            total = np.require(term, dtype=np.float64, requirements=["W", "O"])
        else:
            total += term
    return np.zeros((inputs.count, 3)) if total is None else total
