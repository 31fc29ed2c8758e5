"""Read a fitted transfer map as the slide would: channels, scale, normal, terms.

`analyze_transfer` turns the 27 × 27 map of `grader.diagnosis.transfer` into findings, in the
order a careful instructor would look: are the colour channels kept apart, is it the
slide's formula times a constant, is it the slide's formula at another vector than
the unit normal, and else which coefficient drives which term with what weight.
Findings are data; the diagnosis room words them.  Pure numpy.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from grader.diagnosis.normal_vector import vector_from_weights, weights_for_vector
from grader.diagnosis.transfer import TERM_TOLERANCE, TransferFit
from grader.sh.slide import K1, K2, K3, K4, K5, slide_weights

Array = NDArray[np.float64]

# Which constant each expected weight carries (term, coefficient) -> (constant, factor).
CONSTANT_OF: dict[tuple[int, int], tuple[str, float]] = {
    (0, 0): ("k4", 1.0),
    (1, 1): ("k2", 2.0), (2, 2): ("k2", 2.0), (3, 3): ("k2", 2.0),
    (4, 4): ("k1", 2.0), (5, 5): ("k1", 2.0), (7, 7): ("k1", 2.0), (8, 8): ("k1", 1.0),
    (6, 6): ("k3", 1.0), (0, 6): ("k5", -1.0),
}  # fmt: skip
# Weights are one factor times the slide's to this (absolute, on weights of about 1):
# correct shaders and a scaled output agree to 1e-6, the smallest term slip is 0.02.
SCALE_MATCH = 2e-3
CONSTANT_VALUES = {"k1": K1, "k2": K2, "k3": K3, "k4": K4, "k5": K5}


@dataclass(frozen=True)
class ChannelFinding:
    """Output channel o takes matrix[o, i] of input channel i of the coefficients named."""

    matrix: Array  # (3, 3)
    coefficients: tuple[int, ...]


@dataclass(frozen=True)
class TermFinding:
    """One statement about the terms.

    kind: shifted (every coefficient read one index off: sh[k+1] for L_k), missing (a
    coefficient has no effect), swapped (two coefficients drive each
    other's term), wrong_term (drives another coefficient's term), factor (its term has
    the right polynomial and a wrong weight), constant (every term of one constant
    k1..k5 is off by the same factor, 0 included), k5_missing, k5_sign, k3_missing (the
    two parts of L20), other.
    """

    kind: str
    coefficients: tuple[int, ...]
    factor: float | None = None
    constant: str | None = None
    drives: tuple[int, ...] = ()  # the terms it drives instead
    channels: tuple[int, ...] = (0, 1, 2)  # the output channels where it is so


@dataclass
class LinearAnalysis:
    weights: Array  # (3 channels, 9 terms, 9 coefficients): each output channel's formula
    channels: ChannelFinding | None = None
    scale: Array | None = None  # (3,) factors per channel, when it is the slide's times those
    vector: tuple[Array, Array] | None = None  # (A, b) when it is the slide at u = A·n + b
    terms: list[TermFinding] = field(default_factory=list)

    @property
    def uniform(self) -> bool:
        """Whether the three channels compute the same formula."""
        return bool(np.abs(self.weights - self.weights[0:1]).max() <= TERM_TOLERANCE)

    @property
    def correct(self) -> bool:
        return self.channels is None and self.scale is None and self.vector is None and not self.terms


def _channel_energy(transfer: Array) -> Array:
    """(9 coefficients, 3 out, 3 in): size of each coefficient's input-to-output block."""
    return np.sqrt(np.sum(transfer**2, axis=0)).transpose(1, 0, 2)


def _channels(transfer: Array) -> tuple[ChannelFinding | None, Array]:
    """Whether channels are kept apart, and each output channel's formula, reading each
    coefficient from the input channel that drives it most."""
    energy = _channel_energy(transfer)
    off = energy * (1 - np.eye(3))[None]
    weights = np.zeros((3, 9, 9))
    source = np.argmax(energy, axis=2)  # (coefficient, out)
    for k in range(9):
        for out in range(3):
            weights[out, :, k] = transfer[:, out, k, source[k, out]]
    mixed = tuple(k for k in range(9) if off[k].max() > TERM_TOLERANCE)
    if not mixed:
        return None, np.stack([transfer[:, c, :, c] for c in range(3)])
    w = slide_weights()
    norm = float(np.sum(w[:, list(mixed)] ** 2))
    matrix = np.einsum("iokc,ik->oc", transfer[:, :, list(mixed), :], w[:, list(mixed)]) / norm
    return ChannelFinding(matrix, mixed), weights


def _separable(transfer: Array, channels: ChannelFinding) -> bool:
    """Whether the map is the slide's with the coefficients' channels mixed by the
    finding's matrix (for the coefficients it names) and kept apart elsewhere."""
    model = np.zeros_like(transfer)
    w = slide_weights()
    for k in range(9):
        mix = channels.matrix if k in channels.coefficients else np.eye(3)
        model[:, :, k, :] = w[:, k][:, None, None] * mix[None, :, :]
    return bool(np.abs(model - transfer).max() <= TERM_TOLERANCE)


def _scale(weights: Array) -> Array | None:
    w = slide_weights()
    factors = np.array([float(np.sum(weights[c] * w) / np.sum(w * w)) for c in range(3)])
    if np.abs(factors - 1).max() <= 1e-3:
        return None
    # One factor for every term, to float32 and six-digit noise: a factor that fits only
    # to TERM_TOLERANCE would hide two terms' weights 2 % off (1.0 for 2·k2 = 1.023328,
    # a precedence slip) behind a global 0.9931.
    if all(np.abs(weights[c] - f * w).max() <= SCALE_MATCH * max(1.0, abs(f)) for c, f in enumerate(factors)):
        return factors
    return None


def _vector(weights: Array) -> tuple[Array, Array] | None:
    """(A, b) when the formula is the slide's at u = A·n + b with (A, b) not (I, 0)."""
    a, b = vector_from_weights(weights)
    if np.abs(a - np.eye(3)).max() <= TERM_TOLERANCE and np.abs(b).max() <= TERM_TOLERANCE:
        return None
    if np.abs(weights_for_vector(a, b) - weights).max() <= TERM_TOLERANCE:
        return a, b
    return None


def analyze_transfer(fit: TransferFit) -> LinearAnalysis:
    channels, weights = _channels(fit.transfer)
    analysis = LinearAnalysis(weights=weights, channels=channels)
    if channels is not None and _separable(fit.transfer, channels):
        return analysis  # the slide's formula, its channels mixed by one matrix
    if channels is None:
        analysis.scale = _scale(weights)
        if analysis.scale is None and analysis.uniform:
            analysis.vector = _vector(weights.mean(axis=0))
        if analysis.scale is not None or analysis.vector is not None:
            return analysis
    if analysis.uniform:
        analysis.terms = term_findings(weights.mean(axis=0))
        return analysis
    merged: dict[tuple[object, ...], TermFinding] = {}
    for c in range(3):
        for f in term_findings(weights[c]):
            key = (
                f.kind,
                f.coefficients,
                None if f.factor is None else round(f.factor, 2),
                f.constant,
                f.drives,
            )
            seen = merged.get(key)
            merged[key] = replace(f, channels=(*seen.channels, c) if seen else (c,))
    analysis.terms = list(merged.values())
    return analysis


def _close(a: Array, b: Array) -> bool:
    return bool(np.abs(a - b).max() <= TERM_TOLERANCE)


def term_findings(measured: Array) -> list[TermFinding]:
    """Each wrong coefficient of one channel's (9, 9) weights, said the slide's way."""
    expected = slide_weights()
    wrong = [k for k in range(9) if not _close(measured[:, k], expected[:, k])]
    for shift in (1, -1):
        others = [k for k in range(9) if 0 <= k - shift < 9]
        if len(wrong) >= 4 and all(_close(measured[:, k], expected[:, k - shift]) for k in others):
            return [TermFinding("shifted", tuple(wrong), factor=float(shift))]
    found: list[TermFinding] = _constants(measured, expected, wrong)
    explained = {k for f in found for k in f.coefficients}
    for k in wrong:
        if k in explained:
            continue
        finding = _coefficient(measured, expected, k, wrong)
        explained.update(finding.coefficients)
        found.append(finding)
    return found


def _constants(measured: Array, expected: Array, wrong: list[int]) -> list[TermFinding]:
    """A constant k1..k5 whose every term is off by one factor (an integer division
    makes it 0; a wrong derivation makes it another number)."""
    found = []
    for name in ("k1", "k2"):  # the constants shared by several coefficients
        cells = [cell for cell, (c, _) in CONSTANT_OF.items() if c == name]
        coefficients = tuple(sorted({k for _, k in cells}))
        if not set(coefficients) <= set(wrong):
            continue
        ratios = [measured[i, k] / expected[i, k] for i, k in cells]
        factor = float(np.mean(ratios))
        # Everything else these coefficients drive, the other cells of the constant's own
        # rows included: sh[1..3] read in another order leave the k2 cells 0 too, and drive
        # y, z, x where the slide has them on another coefficient.
        others = measured[:, list(coefficients)].copy()
        for i, k in cells:
            others[i, coefficients.index(k)] = 0.0
        if (
            max(abs(r - factor) for r in ratios) * K1 <= TERM_TOLERANCE
            and np.abs(others).max() <= TERM_TOLERANCE
        ):
            found.append(TermFinding("constant", coefficients, factor=factor, constant=name))
    return found


def _coefficient(measured: Array, expected: Array, k: int, wrong: list[int]) -> TermFinding:
    column, want = measured[:, k], expected[:, k]
    if np.abs(column).max() <= TERM_TOLERANCE:
        return TermFinding("missing", (k,))
    for other in wrong:
        if other != k and _close(column, expected[:, other]):
            if _close(measured[:, other], want):
                return TermFinding("swapped", (k, other), drives=(_main(other),))
            return TermFinding("wrong_term", (k,), drives=(_main(other),))
    if k == 6:
        return _l20(column)
    main = _main(k)
    rest = np.delete(column, main)
    if np.abs(rest).max() <= TERM_TOLERANCE and abs(want[main]) > 0:
        return TermFinding("factor", (k,), factor=float(column[main] / want[main]))
    drives = tuple(int(i) for i in np.flatnonzero(np.abs(column) > TERM_TOLERANCE))
    return TermFinding("other", (k,), drives=drives)


def _main(k: int) -> int:
    return int(np.argmax(np.abs(slide_weights()[:, k]) * (np.arange(9) != 0 if k == 6 else 1)))


def _l20(column: Array) -> TermFinding:
    """L20 has two parts on the slide: k3·L20·z² and −k5·L20."""
    z2, constant = column[6], column[0]
    rest = np.delete(column, [0, 6])
    if np.abs(rest).max() > TERM_TOLERANCE:
        drives = tuple(int(i) for i in np.flatnonzero(np.abs(column) > TERM_TOLERANCE))
        return TermFinding("other", (6,), drives=drives)
    if abs(z2 - K3) <= TERM_TOLERANCE:
        if abs(constant) <= TERM_TOLERANCE:
            return TermFinding("k5_missing", (6,))
        if abs(constant - K5) <= TERM_TOLERANCE:
            return TermFinding("k5_sign", (6,))
    if abs(z2) <= TERM_TOLERANCE and abs(constant + K5) <= TERM_TOLERANCE:
        return TermFinding("k3_missing", (6,))
    if abs(constant + K5 * z2 / K3) <= TERM_TOLERANCE and abs(z2) > TERM_TOLERANCE:
        return TermFinding("factor", (6,), factor=float(z2 / K3))
    return TermFinding("other", (6,), drives=(0, 6))
