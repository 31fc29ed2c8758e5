"""What an effect is, and the registry the scene's effect list is resolved through.

An effect is a kind name, a pydantic model of its parameters (checked when the scene
is loaded), the inputs it reads (so a scene's cost can be read off its list), and a
float64 function computing its term at every point of `ShadingInputs`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Generic, TypeVar

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, ConfigDict, ValidationError

from grader.errors import SceneError
from grader.meter import count
from grader.reference.effects.inputs import ShadingInputs
from grader.scenes.model import Effect, Environment, Scene, Vec3

Array = NDArray[np.float64]
P = TypeVar("P", bound=BaseModel)

# A colour is a material constant's name ("kdiff") or an RGB triple.
Colour = str | Vec3


class Params(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


@dataclass(frozen=True)
class EffectPart(Generic[P]):
    kind: str
    summary: str
    params: type[P]
    needs: frozenset[str]  # names of ShadingInputs quantities (and "environment")
    compute: Callable[[Scene, P, ShadingInputs], Array]
    children: Callable[[P], tuple[Effect, ...]] = lambda _: ()


EFFECTS: dict[str, EffectPart[Any]] = {}


def register(part: EffectPart[P]) -> EffectPart[P]:
    EFFECTS[part.kind] = part
    return part


def part_of(effect: Effect) -> EffectPart[Any]:
    part = EFFECTS.get(effect.kind)
    if part is None:
        raise SceneError(f"unknown effect {effect.kind!r}; known effects: {', '.join(sorted(EFFECTS))}")
    return part


def parameters(effect: Effect) -> BaseModel:
    part = part_of(effect)
    try:
        return part.params.model_validate(effect.model_dump(exclude={"kind"}))
    except ValidationError as exc:
        raise SceneError(f"effect {effect.kind!r} has invalid parameters: {exc}") from exc


def needs(effect: Effect) -> frozenset[str]:
    """Every input the effect reads, its nested effects' included."""
    part = part_of(effect)
    found = set(part.needs)
    for child in part.children(parameters(effect)):
        found |= needs(child)
    return frozenset(found)


def evaluate(scene: Scene, effect: Effect, inputs: ShadingInputs) -> Array:
    count(f"effect:{effect.kind}")
    return part_of(effect).compute(scene, parameters(effect), inputs)


def colour(scene: Scene, value: Colour) -> Array:
    rgb = scene.material.colour(value) if isinstance(value, str) else value
    return np.asarray(rgb, dtype=np.float64)


def environment_of(scene: Scene) -> Environment:
    if scene.environment is None:
        raise SceneError(f"scene {scene.name}: an environment-map effect needs an 'environment'")
    return scene.environment
