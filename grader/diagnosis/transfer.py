"""The transfer model of a shader: what each coefficient's each channel drives.

Pure numpy on arrays, no GL.  The probes feed one coefficient's one channel at a time
(`sh[k]` = unit red, green or blue: 27 probes) and a zero probe, all at one angle.  A
shader that computes any linear formula of the coefficients then answers each probe
with that coefficient's column of its formula, and those columns are fitted onto the
nine polynomials of the slide in the true eye-space normal:

    1, y, z, x, xy, yz, z², xz, x²−y²      (term i, the order of sh[0..8])

giving a 27 × 27 map (term, output channel) × (coefficient, input channel), divided
by kdiff.  The slide fixes its expected form: diagonal in the channels, and per
coefficient the one term of the formula (L20 two: k3·z² and −k5).  Every linear
mistake is then one exact statement about this map.

Whether a map can be trusted is measured, not assumed: `superposition` checks on a
graded frame that the output is affine in the coefficients at all, and
`fit_transfer` says how far float32 noise (1e-6 of the responses) could move a fitted
weight through the normals' conditioning; below `TERM_TOLERANCE / 4` it decides, else
it says it cannot.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from grader.sh.slide import slide_polynomials, slide_weights

Array = NDArray[np.float64]

TERM_NAMES = ("1", "y", "z", "x", "xy", "yz", "z²", "xz", "x²−y²")
CHANNEL_LETTERS = "rgb"
# The slide's constant of each coefficient's term, as it is printed.
SLIDE_CONSTANTS = ("k4", "2·k2", "2·k2", "2·k2", "2·k1", "2·k1", "k3", "2·k1", "k1")

# Thresholds (docs/grading.md, "Transfer model"): a fitted weight is within
# TERM_TOLERANCE of the slide's or it is a mistake; correct shaders sit at 1e-6
# (the constants' rounding), the smallest weight mistake is 0.12 (−k5·L20 missing).
TERM_TOLERANCE = 0.02
# The relative RMS residual under which responses are polynomials of the true normal:
# every polynomial formula of the corpus, right or wrong, fits to 7.7e-8 (float32); the
# light vector used as the normal leaves 6.1e-3 on the course scene (6e-5 on a small
# synthetic model), (mw * nv) with w = 1 2.1e-2 (docs/grading.md).
POLYNOMIAL_MATCH = 1e-5
# Superposition holds when the graded output equals the zero probe plus the sum of
# coefficient-weighted responses to this fraction of the coefficients' contribution:
# the corpus's linear shaders agree to 5.5e-8, clamping, pow or abs miss by 4.6e-2 and more.
LINEAR_MATCH = 1e-4
# float32 arithmetic error of a shader's evaluation, relative to what it adds up.
FLOAT_NOISE = 1e-6
MIN_VERTICES = 18  # twice the nine polynomials: fewer points cannot test a fit


def probe_sh(length: int) -> Array:
    """The uniform `sh` of each probe: (28, length, 3); zero first, then sh[k] = unit
    channel c at index 1 + 3k + c."""
    probes = np.zeros((28, max(length, 9), 3))
    for k in range(9):
        for c in range(3):
            probes[1 + 3 * k + c, k, c] = 1.0
    return probes


def _rms(a: Array) -> float:
    return float(np.sqrt(np.mean(np.square(a)))) if a.size else 0.0


@dataclass(frozen=True)
class Superposition:
    """Whether a graded output equals the zero probe plus the weighted responses."""

    decidable: bool
    holds: bool
    residual: float  # RMS of (observed − predicted), relative to the coefficients' part
    worst_vertex: int
    worst_error: float  # largest absolute departure, at worst_vertex


def superposition(zero: Array, units: Array, coefficients: Array, observed: Array) -> Superposition:
    """zero (m, 3), units (3k, m, 3) at the same angle as observed (m, 3), which was
    drawn with `coefficients` (k, 3): unit probe 3j + c is coefficient j's channel c."""
    if not (np.isfinite(zero).all() and np.isfinite(units).all()):
        # A linear formula of finite inputs is finite: NaN in a probe is nonlinearity.
        return Superposition(True, False, float("inf"), 0, float("inf"))
    responses = units - zero[None]
    weights = np.asarray(coefficients, dtype=np.float64).reshape(-1)
    assert len(weights) == len(responses)
    predicted = zero + np.tensordot(weights, responses, axes=1)
    contribution = float(sum(abs(w) * _rms(r) for w, r in zip(weights, responses, strict=True)))
    noise = FLOAT_NOISE * (contribution + _rms(zero) + _rms(observed))
    error = np.abs(observed - predicted)
    worst = int(np.argmax(error.max(axis=1))) if error.size else 0
    worst_error = float(error.max()) if error.size else 0.0
    if not contribution > 1e-30 or not np.isfinite(contribution):
        return Superposition(False, False, float("nan"), worst, worst_error)
    residual = _rms(observed - predicted) / contribution
    decidable = LINEAR_MATCH * contribution > 10 * noise
    holds = residual <= LINEAR_MATCH or _rms(observed - predicted) <= 10 * noise
    return Superposition(decidable, bool(holds), residual, worst, worst_error)


@dataclass(frozen=True)
class TransferFit:
    """The 27 × 27 map and how far it can be trusted."""

    transfer: Array  # (9 terms, 3 output channels, 9 coefficients, 3 input channels), / kdiff
    residual: float  # relative RMS of the polynomial fit over all responses
    weight_noise: float  # how far float32 noise can move a fitted weight
    decidable: bool  # enough well-spread normals to tell weights TERM_TOLERANCE apart

    @property
    def polynomial(self) -> bool:
        """Whether every response is a polynomial of the true normal."""
        return self.residual <= POLYNOMIAL_MATCH

    def channel_weights(self, out: int, inp: int) -> Array:
        """(9 terms, 9 coefficients): how input channel `inp` of each coefficient drives
        output channel `out`."""
        return self.transfer[:, out, :, inp]


def least_squares(basis: Array, targets: Array) -> tuple[Array, float] | None:
    """Least squares by a QR factorization of the column-scaled basis, and how far unit
    per-point noise moves a solution entry (sqrt of the largest diagonal entry of
    (BᵀB)⁻¹ = R⁻¹R⁻ᵀ); None when the basis is singular.

    Measured here: 0.15 ms against 20 to 35 ms for numpy's lstsq (LAPACK's gelsd with
    OpenBLAS threads on two busy cores).  QR keeps the accuracy the normal equations
    lose on concentrated normals (they square the condition number).
    """
    norms = np.sqrt(np.sum(basis * basis, axis=0))
    if not (norms > 0).all():
        return None
    q, r = np.linalg.qr(basis / norms)
    diagonal = np.abs(np.diag(r))
    if not diagonal.min() > diagonal.max() * 1e-12:
        return None
    r_inverse = np.linalg.inv(r)
    solution = (r_inverse @ (q.T @ targets)) / norms[:, None]
    sensitivity = float(np.sqrt(np.max(np.sum(r_inverse**2, axis=1) / norms**2)))
    return solution, sensitivity


def fit_transfer(normals: Array, zero: Array, units: Array, kdiff: Array) -> TransferFit:
    """Fit every probe's response onto the slide's polynomials of the true normals.

    normals (m, 3) unit eye-space normals; zero (m, 3); units (27, m, 3); kdiff (3,).
    """
    basis = slide_polynomials(np.asarray(normals, dtype=np.float64))
    m = len(basis)
    responses = (units - zero[None]) / np.asarray(kdiff, dtype=np.float64)[None, None, :]
    targets = responses.transpose(1, 0, 2).reshape(m, 81)  # (vertex, coefficient·channel_in·channel_out)
    empty = np.zeros((9, 3, 9, 3))
    if m < MIN_VERTICES or not np.isfinite(targets).all():
        return TransferFit(empty, float("inf"), float("inf"), False)
    solved = least_squares(basis, targets)
    if solved is None:
        return TransferFit(empty, float("inf"), float("inf"), False)
    solution, sensitivity = solved
    fitted = basis @ solution
    scale = _rms(targets)
    residual = _rms(fitted - targets) / scale if scale > 0 else 0.0
    # Decidability is about the normals' spread against float32 noise, not about the
    # fit's residual: a residual that is large says the responses are no polynomials
    # of n (a wrong vector used as the normal), which the vector route reads per vertex.
    weight_noise = sensitivity * FLOAT_NOISE * max(scale, 1e-30)
    transfer = solution.reshape(9, 9, 3, 3).transpose(0, 3, 1, 2)  # (term, out, coefficient, in)
    decidable = bool(weight_noise <= TERM_TOLERANCE / 4)
    return TransferFit(np.ascontiguousarray(transfer), float(residual), float(weight_noise), decidable)


def expected_transfer() -> Array:
    """The slide's map: (9, 3, 9, 3), W on the channel diagonal."""
    out = np.zeros((9, 3, 9, 3))
    for c in range(3):
        out[:, c, :, c] = slide_weights()
    return out
