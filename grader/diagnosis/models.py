"""Mistakes a whole output can be matched against: each one a model and its message, here.

A model says what a shader with that one mistake would output at every graded vertex,
from what a grade already has (the reference, the template's point-light term); the
diagnosis compares the student's output with each model in this order, and the first
that explains it (to within `MODEL_MATCH` of the reference's RMS) is the diagnosis,
pointed at the student's lines the model names.  Adding a mistake means adding one
`MistakeModel` to `MISTAKE_MODELS`: nothing else changes.

Mistakes that are not a whole output of their own (a wrong term, a swapped channel, a
wrong normal) are measured from the probes instead (`per_vertex._measured`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from grader.diagnosis.pointers import Pointers
from grader.text import Text

Array = NDArray[np.float64]


@dataclass(frozen=True)
class ModelInputs:
    """What the models are computed from, (frames, vertices, 3) each; kdiff is (3,)."""

    reference: Array
    lambert: Array  # the template's point light: kdiff · max(n·l, 0) · ldiff
    kdiff: Array


@dataclass(frozen=True)
class MistakeModel:
    code: str
    text: Text
    predict: Callable[[ModelInputs], Array]  # what the mistaken shader outputs
    lines: Callable[[Pointers], list[int]]  # where in the student's file it shows


MISTAKE_MODELS: tuple[MistakeModel, ...] = (
    MistakeModel(
        "template_unchanged",
        Text(
            "The shader still computes the template's point-light Lambert shading. Replace it "
            "with the SH irradiance E(n) from the coefficients sh[0..8].",
            "テンプレートの点光源によるランバート反射のままです。sh[0..8] の係数による"
            "放射照度 E(n) に置き換えてください。",
        ),
        lambda m: m.lambert,
        lambda pointers: pointers.output_lines(),
    ),
    MistakeModel(
        "point_light_term",
        Text(
            "The output is the SH irradiance times the point light's cosine max(dot(n, l), 0). "
            "The irradiance already contains all incoming light: drop the point-light term.",
            "出力が SH 放射照度に点光源の余弦 max(dot(n, l), 0) を掛けたものになっています。"
            "放射照度はすべての入射光を含んでいるので、点光源の項は取り除いてください。",
        ),
        lambda m: m.reference * (m.lambert / m.kdiff),  # times max(n·l, 0)·ldiff
        lambda pointers: pointers.calls("dot"),
    ),
)
MODELS_BY_CODE = {model.code: model for model in MISTAKE_MODELS}


def predictions(inputs: ModelInputs) -> dict[str, Array]:
    """Every model's output, by code, in the order they are tried."""
    return {model.code: model.predict(inputs) for model in MISTAKE_MODELS}
