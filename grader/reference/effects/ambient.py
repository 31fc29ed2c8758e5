"""Ambient light: c_amb ⊗ L_A, the same at every point."""

from __future__ import annotations

import numpy as np

from grader.reference.effects.base import Array, Colour, EffectPart, Params, colour, register
from grader.reference.effects.inputs import ShadingInputs
from grader.scenes.model import Scene, Vec3


class AmbientParams(Params):
    albedo: Colour = "kamb"  # c_amb
    light: Vec3  # L_A


def ambient(scene: Scene, params: AmbientParams, inputs: ShadingInputs) -> Array:
    term = colour(scene, params.albedo) * np.asarray(params.light, dtype=np.float64)
    return np.broadcast_to(term, (inputs.count, 3)).copy()


AMBIENT = register(EffectPart("ambient", "c_amb ⊗ L_A", AmbientParams, frozenset(), ambient))
