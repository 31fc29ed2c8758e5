"""Whether a captured value is one of the quantities the lecture's formula is made of.

Every quantity of the formula is linear in the coefficients and a polynomial of degree
at most 2 in the unit normal, so a value captured over F coefficient sets and V
vertices is first fitted, in float64, as

    value[f, v, c] = Σ_s Σ_p A[s, p] · S_s[f, c] · p(n_v)

with S_0 = 1 and S_{1+i} = sh[i] (channel c), and p the nine polynomials of the terms
in the formula's order (1, y, z, x, xy, yz, 3z² − 1, xz, x² − y²: on the unit sphere
every polynomial of degree 2 is one combination of them).  A value the fit leaves a
residual on (a square root of the normal, a position, a clamp) is unexplained.  The
fitted A is explained when it is

* a part of the formula, whole terms and partial sums, a coefficient without its
  polynomial (`k1 * sh[8]`, `sh[3]`), times one factor λ common to every term in it:
  1 or kdiff, times 1/f for f a factor all its terms share (a term's weight, its band
  weight π, 2π/3, π/4, its normalisation 0.282095, 0.488603, 1.092548, 0.315392,
  0.546274, the 2 of 2k1 and 2k2): `k1 * sh[8] * (x*x - y*y)`,
  `sh[4] * x * y` (the inside of `2.0 * k1 * (...)`), `L00 * Y00` (the band weight
  left out); L20's term may be split as the slide writes it, `k3 L20 z²` and `- k5 L20`;
* or, with no coefficient in it, a polynomial of the normal (x, y, z, a term's
  polynomial, x², y², z²) times 1, its normalisation, its weight or a factor of it;
* or a constant of the lecture: k1..k5 and their doubles, π, 2π/3, π/4, the
  normalisations, √π, √(q/π), √(q/4π), √q (q = 3, 5, 15), 1/2, 1/3, 1/4, 2, 3, 4, kdiff
  (a step of a derivation such as `sqrt(15.0 / PI)` is explained).

A vector is fitted with its components as the three channels first (a colour), then
component by component (the normal, `vec3(x, y, z)`), component j against channel j; a
scalar against every channel.

Tolerances.  float32 carries 24 bits (6e-8 relative per operation); a statement of the
formula takes some tens of operations, so its value is within about 1e-6 of its float64
counterpart: the fit's residual may be 1e-4 of the value's size (100 times that).  A
constant may be written with three significant digits (0.511 for 0.511664 is 1.3e-3
off, 0.248 for 0.247708 1.2e-3), so a factor matches within 3e-3; a digit dropped
(0.51664) is 1 % off and does not."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

Array = NDArray[np.float64]
K1, K2, K3, K4, K5 = 0.429043, 0.511664, 0.743125, 0.886227, 0.247708
NORMS = (0.282095, 0.488603, 1.092548, 0.315392, 0.546274)
# Term i (the coefficient sh[i]): its weight on its polynomial, and the factors of it.
WEIGHTS = (K4, 2 * K2, 2 * K2, 2 * K2, 2 * K1, 2 * K1, K5, 2 * K1, K1)
_BAND1 = (2 * K2, K2, 2.0, 2 * math.pi / 3, NORMS[1])
_BAND2 = (2 * K1, K1, 2.0, math.pi / 4, NORMS[2])
FACTORS = (
    (K4, math.pi, NORMS[0]), _BAND1, _BAND1, _BAND1, _BAND2, _BAND2,
    (K5, math.pi / 4, NORMS[3]), _BAND2, (K1, math.pi / 4, NORMS[4]),
)  # fmt: skip
RESIDUAL = 1e-4  # the fit's residual, as a share of the value's RMS
MATCH = 3e-3  # a factor's relative tolerance
_TINY = 1e-7  # below this RMS a value is zero


def polynomials(n: Array) -> Array:
    """(V, 9): the terms' polynomials of the unit normals `n` (V, 3)."""
    x, y, z = n[:, 0], n[:, 1], n[:, 2]
    one = np.ones_like(x)
    return np.stack([one, y, z, x, x * y, y * z, 3 * z * z - 1, x * z, x * x - y * y], axis=1)


def _constants(kdiff: float) -> tuple[float, ...]:
    roots = [math.sqrt(q / d) for q in (3.0, 5.0, 15.0) for d in (1.0, math.pi, 4 * math.pi)]
    pieces = [*(K1, K2, K3, K4, K5), *(2 * k for k in (K1, K2, K3, K4, K5)), *NORMS, *roots,
              math.pi, 2 * math.pi / 3, math.pi / 4, 1 / math.pi, math.sqrt(math.pi),
              1 / math.sqrt(math.pi), 0.5, 1 / 3, 0.25, 1.0, 2.0, 3.0, 4.0, kdiff]  # fmt: skip
    return tuple(pieces)


# Geometric quantities: a polynomial's coordinates in `polynomials` and its scalings.
_THIRD = np.array([1 / 3, 0, 0, 0, 0, 0, 0, 0, 0])
_X2 = _THIRD + np.array([0, 0, 0, 0, 0, 0, -1 / 6, 0, 0.5])
_Y2 = _THIRD + np.array([0, 0, 0, 0, 0, 0, -1 / 6, 0, -0.5])
_Z2 = _THIRD + np.array([0, 0, 0, 0, 0, 0, 1 / 3, 0, 0])


def _geometric() -> list[tuple[str, Array, tuple[float, ...]]]:
    names = ("1", "y", "z", "x", "xy", "yz", "3z²-1", "xz", "x²-y²")
    made: list[tuple[str, Array, tuple[float, ...]]] = []
    for i in range(1, 9):
        scalings = {1.0, WEIGHTS[i], *(WEIGHTS[i] / f for f in FACTORS[i])}
        if i == 6:
            scalings |= {1 / 3, K3 / 3}
        made.append((names[i], np.eye(9)[i], tuple(sorted(scalings))))
    made.append(("x²", _X2, (1.0, K1, NORMS[4])))
    made.append(("y²", _Y2, (1.0, K1, NORMS[4])))
    made.append(("z²", _Z2, (1.0, 3.0, K3, 3 * NORMS[3])))
    made.append(("k3 z²-k5", K3 * _Z2 - K5 * np.eye(9)[0], (1.0,)))
    return made


GEOMETRIC = _geometric()


@dataclass(frozen=True)
class Verdict:
    explained: bool
    label: str  # what it is ("k1 L22 (x²-y²)", "constant 0.5"), or why not
    # unexplained: "unfit", "constant", "scale" (the formula's shape, a wrong factor),
    # "placed" (a coefficient on another polynomial), "shape" (anything else)
    kind: str = ""
    whole: bool = False  # explained as all nine terms, each whole (the output's form)
    deferred: bool = False  # a part of the formula with a factor left for later (`k2 * (...)`)


def _near(value: float, choices: tuple[float, ...] | list[float]) -> float | None:
    return next((c for c in choices if abs(value - c) <= MATCH * max(abs(c), 1e-12)), None)


@dataclass(frozen=True)
class Basis:
    """The fit's two sides for one sample: the sets' coefficients and the vertices' polynomials."""

    sh: Array  # (F, 9, 3)
    polys: Array  # (V, 9)
    kdiff: float

    def rows(self, channels: tuple[int, ...]) -> Array:
        """(F * len(channels), 10): [1, sh[0..8][c]] per set and channel."""
        blocks = [np.concatenate([np.ones((len(self.sh), 1)), self.sh[:, :9, c]], axis=1) for c in channels]
        return np.stack(blocks, axis=1).reshape(-1, 10)


def fit(basis: Basis, value: Array, channels: tuple[int, ...]) -> tuple[Array, float]:
    """A (10, 9) and the residual's share of the value's RMS; `value` is (F, V, len(channels))."""
    rows = basis.rows(channels)
    stacked = np.transpose(value, (0, 2, 1)).reshape(-1, value.shape[1])  # (F * C, V)
    a = np.linalg.lstsq(rows, stacked, rcond=None)[0]
    a = np.linalg.lstsq(basis.polys, a.T, rcond=None)[0].T
    residual = stacked - rows @ a @ basis.polys.T
    size = float(np.sqrt(np.mean(stacked**2)))
    if size < _TINY:
        return np.zeros((10, 9)), 0.0
    return a, float(np.sqrt(np.mean(residual**2))) / size


def _term_ratio(row: Array, i: int) -> tuple[float, tuple[float, ...]] | None:
    """Row i+1 of A as one term's part: (its ratio to the formula's, the factors allowed)."""
    scale = float(np.max(np.abs(row)))
    others = [p for p in range(9) if p not in (0, i)]
    if np.max(np.abs(row[others])) > MATCH * scale:
        return None
    own, constant = float(row[i]), float(row[0])
    if i not in (0, 6) and abs(own) <= MATCH * scale:
        return constant / WEIGHTS[i], FACTORS[i]  # the coefficient without its polynomial: `k1 * sh[8]`
    if i == 0:
        return own / WEIGHTS[0], FACTORS[0]
    if i != 6:
        return (own / WEIGHTS[i], FACTORS[i]) if abs(constant) <= MATCH * scale else None
    if abs(constant) <= MATCH * scale:
        return own / K5, FACTORS[6]
    if abs(own) <= MATCH * scale:
        return -constant / K5, (K5, -1.0, -K5)  # `- k5 L20`, also written `+ k5 * L20` to subtract
    if abs(own - constant) <= MATCH * scale:
        return own / (K3 / 3), (K3,)  # `k3 L20 z²`
    return None


def explain_sum(a: Array, kdiff: float) -> Verdict:
    """A fit with coefficients in it: a part of the formula times an allowed λ."""
    scale = float(np.max(np.abs(a)))
    if np.max(np.abs(a[0])) > MATCH * scale:
        return Verdict(False, "coefficients and a polynomial of the normal added", "shape")
    terms = [i for i in range(9) if np.max(np.abs(a[1 + i])) > MATCH * scale]
    ratios: list[float] = []
    shared: set[float] | None = None
    names: list[str] = []
    for i in terms:
        found = _term_ratio(a[1 + i], i)
        if found is None:  # no constant puts a coefficient on another polynomial, except L20's two
            return Verdict(False, f"sh[{i}] with another polynomial", "shape" if i == 6 else "placed")
        ratios.append(found[0])
        bare = i != 0 and abs(float(a[1 + i, i])) <= MATCH * scale  # L20's `k5 L20` part is one too
        names.append(f"L{i}-coefficient" if bare else f"L{i}" if found[1] == FACTORS[i] else f"L{i}-part")
        mine = {round(f, 4) for f in found[1]}
        shared = mine if shared is None else shared & mine
    ratio = ratios[0]
    if any(abs(r - ratio) > MATCH * abs(ratio) for r in ratios):
        return Verdict(False, "terms with different factors", "scale")
    allowed = [s * g for s in (1.0, kdiff) for g in [1.0, *(1 / f for f in shared or set())]]
    named = " + ".join(names)
    whole = len(terms) == 9 and "part" not in named
    if _near(ratio, allowed) is None:
        return Verdict(False, f"{named} times {ratio:.6g} of the formula's", "scale", whole)
    deferred = _near(ratio, (1.0, kdiff)) is None
    return Verdict(True, f"{named} ({ratio:.6g} of the formula's)", whole=whole, deferred=deferred)


def explain_geometric(row: Array, kdiff: float) -> Verdict:
    scale = float(np.max(np.abs(row)))
    if scale < _TINY:
        return Verdict(True, "0")
    if np.max(np.abs(row[1:])) <= MATCH * scale:
        constant = float(row[0])
        if _near(constant, _constants(kdiff)) is not None:
            return Verdict(True, f"constant {constant:.6g}")
        return Verdict(False, f"constant {constant:.6g}", "constant")
    for name, g, scalings in GEOMETRIC:
        c = float(row @ g / (g @ g))
        if np.max(np.abs(row - c * g)) <= MATCH * scale:
            if _near(c, scalings) is not None:
                return Verdict(True, f"{c:.6g} {name}")
            return Verdict(False, f"{c:.6g} {name}", "scale")
    return Verdict(False, "a polynomial of the normal not in the formula", "shape")


def explain_fit(a: Array, kdiff: float) -> Verdict:
    if np.max(np.abs(a[1:])) <= MATCH * max(float(np.max(np.abs(a))), _TINY):
        return explain_geometric(a[0], kdiff)
    return explain_sum(a, kdiff)


def _part(basis: Basis, value: Array, channels: tuple[int, ...]) -> Verdict:
    a, residual = fit(basis, value, channels)
    if residual > RESIDUAL:
        return Verdict(False, "not linear in the coefficients nor quadratic in the normal", "unfit")
    return explain_fit(a, basis.kdiff)


def explain(basis: Basis, value: Array) -> Verdict:
    """A captured value (F, V, size) against the library (see the module)."""
    size = value.shape[2]
    if size >= 3:
        colour = _part(basis, value[:, :, :3], (0, 1, 2))
        rest = [_scalar(basis, value[:, :, j : j + 1]) for j in range(3, size)]
        if colour.explained and all(r.explained for r in rest):
            return replace(colour, label="; ".join([colour.label, *(r.label for r in rest)]))
    if size == 1:
        return _scalar(basis, value)
    parts = [_part(basis, value[:, :, j : j + 1], (min(j, 2),)) for j in range(size)]
    wrong = next((p for p in parts if not p.explained), None)
    if wrong is not None:
        return colour if size >= 3 and colour.kind in ("scale", "shape") else wrong
    return Verdict(True, "(" + ", ".join(p.label for p in parts) + ")")


def _scalar(basis: Basis, value: Array) -> Verdict:
    tried = [_part(basis, value, (c,)) for c in (0, 1, 2)]
    return next((t for t in tried if t.explained), tried[0])
