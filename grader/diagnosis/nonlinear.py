"""Nonlinear outputs: the right irradiance passed through a function of its own.

When superposition fails, the shader is not linear in the coefficients; the usual
reasons are a function applied to the result: clamped at 0, at 1 or both, a gamma
`pow(x, 1/2.2)` (its exponent is fitted), `abs`, or `normalize` of the colour.  Each is
tried on the reference, either on the output (`f(kdiff·E)`) or on the irradiance
before kdiff (`kdiff·f(E)`), and kept when it reproduces the shader as closely as a
passing shader reproduces the reference: within the grading tolerance at every vertex
of every graded frame.  Pure numpy.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]

KINDS = ("clamp_zero", "clamp_one", "clamp_both", "gamma", "abs", "normalize")
_FUNCTIONS: dict[str, Callable[[Array], Array]] = {
    "clamp_zero": lambda x: np.maximum(x, 0.0),
    "clamp_one": lambda x: np.minimum(x, 1.0),
    "clamp_both": lambda x: np.clip(x, 0.0, 1.0),
    "abs": np.abs,
    "normalize": lambda x: x / np.maximum(np.linalg.norm(x, axis=-1, keepdims=True), 1e-30),
}
# A fitted exponent needs this share of the values positive (pow of a negative is
# undefined in GLSL): the course's and the hidden sets' irradiance is positive nearly
# everywhere.
_POSITIVE_SHARE = 0.9


@dataclass(frozen=True)
class OutputFunction:
    kind: str  # one of KINDS
    applied_to: str  # "output" (f(kdiff·E)) or "irradiance" (kdiff·f(E))
    max_error: float  # largest departure of the shader from the model
    exponent: float | None = None  # for gamma


def _max_error(outputs: Array, model: Array, mask: NDArray[np.bool_] | None = None) -> float:
    difference = np.abs(outputs - model)
    if mask is not None:
        difference = difference[mask]
    finite = difference[np.isfinite(difference)]
    return float(finite.max()) if finite.size == difference.size and finite.size else float("inf")


def _fit_gamma(outputs: Array, values: Array, scale: Array) -> tuple[float, float] | None:
    """The exponent p of outputs = scale·values^p, by least squares on the logarithms,
    and the largest error where values > 0; None if too few values are positive."""
    positive = (values > 1e-6) & (outputs > 1e-9)
    if positive.mean() < _POSITIVE_SHARE:
        return None
    x = np.log(values[positive])
    y = np.log(outputs[positive] / np.broadcast_to(scale, outputs.shape)[positive])
    # Sums, not BLAS dot products: OpenBLAS's threads cost milliseconds on busy cores.
    denominator = float(np.sum(x * x))
    if denominator <= 0:
        return None
    exponent = float(np.sum(x * y)) / denominator
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        model = scale * np.power(np.maximum(values, 0.0), exponent)
    return exponent, _max_error(outputs, model, values > 1e-6)


def _candidates(outputs: Array, reference: Array, kdiff: Array, tolerance: float) -> list[OutputFunction]:
    """Every model that reproduces outputs within `tolerance`, the tightest first."""
    irradiance = reference / kdiff
    found: list[OutputFunction] = []
    for kind, function in _FUNCTIONS.items():
        for applied_to, model in (
            ("output", function(reference)),
            ("irradiance", kdiff * function(irradiance)),
        ):
            error = _max_error(outputs, model)
            if error <= tolerance:
                found.append(OutputFunction(kind, applied_to, error))
    for applied_to, values, scale in (("output", reference, np.ones(3)), ("irradiance", irradiance, kdiff)):
        gamma = _fit_gamma(outputs, values, scale)
        if gamma is not None and gamma[1] <= tolerance and abs(gamma[0] - 1.0) > 1e-3:
            found.append(OutputFunction("gamma", applied_to, gamma[1], exponent=gamma[0]))
    # A clamp that never bites is the identity; prefer the model that explains most tightly.
    return sorted(found, key=lambda f: f.max_error)


def _model(found: OutputFunction, reference: Array, kdiff: Array) -> Array:
    values = reference if found.applied_to == "output" else reference / kdiff
    scale = np.ones(3) if found.applied_to == "output" else kdiff
    if found.kind == "gamma":
        with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
            return scale * np.power(np.maximum(values, 0.0), found.exponent or 1.0)
    return scale * _FUNCTIONS[found.kind](values)


def fit_output_function(
    outputs: Array,
    reference: Array,
    kdiff: Array,
    tolerance: float,
    sample: NDArray[np.int64] | None = None,
) -> OutputFunction | None:
    """The function of the reference that reproduces outputs (frames, vertices, 3) within
    `tolerance`, the closest one if several do; None if none does.

    With `sample` (vertex indices) the models are tried on those vertices of every
    frame, and the tightest is then confirmed on all vertices: a tenth of the work for
    the same answer (a model that fails anywhere is rejected at the confirmation).
    """
    kdiff = np.asarray(kdiff, dtype=np.float64)
    if sample is None:
        found = _candidates(outputs, reference, kdiff, tolerance)
        return found[0] if found else None
    for candidate in _candidates(outputs[:, sample], reference[:, sample], kdiff, tolerance):
        model = _model(candidate, reference, kdiff)
        mask = (
            None
            if candidate.kind != "gamma"
            else (reference if candidate.applied_to == "output" else reference / kdiff) > 1e-6
        )
        error = _max_error(outputs, model, mask)
        if error <= tolerance:
            return OutputFunction(candidate.kind, candidate.applied_to, error, candidate.exponent)
    return None
