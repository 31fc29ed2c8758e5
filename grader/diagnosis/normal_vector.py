"""The vector a shader really used as its normal, reconstructed from the probes.

If a shader evaluates the slide's formula at some vector u instead of the unit
eye-space normal n, its probe responses say what u is: the linear terms' responses
are 2·k2·u_x, 2·k2·u_y, 2·k2·u_z and the constant's is k4, so u can be read per
vertex, and the quadratic terms' responses confirm it (they must equal the formula
at that u).  Two routes:

* `vector_from_weights`: the responses are polynomials of n (the transfer fit holds),
  so u = A·n + b with A, b read off the linear columns of the fitted weights;
  `weights_for_vector(A, b)` gives the weights the formula would have at that u.
* `vector_per_vertex`: they are not (u depends on the position: the light vector, an
  affine transform normalized), so u is read at each vertex from the responses.

`classify_vector` then says what u is: n at another length, a known vector (the light
vector, the model-space normal, the normal through another matrix), or n with its
axes permuted.  Pure numpy.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from grader.diagnosis.transfer import least_squares
from grader.sh.slide import K2, K4, slide_polynomials, slide_weights

Array = NDArray[np.float64]

# Directions agree when the RMS distance of the unit vectors is under this: 0.01 is
# 0.6 degrees, far above float32 noise (1e-6), far below any other candidate (the
# closest pair tried, n and n through the transpose, differ by 0.3 and more).
DIRECTION_MATCH = 0.01
# Lengths count as one constant when they spread by less than this fraction.
LENGTH_SPREAD = 0.01
# Responses are "the formula at u" when they agree to this relative RMS.
VECTOR_MATCH = 1e-3
AXES = "xyz"


def _fibonacci(count: int = 96) -> Array:
    i = np.arange(count) + 0.5
    z = 1 - 2 * i / count
    r = np.sqrt(1 - z * z)
    phi = np.pi * (1 + 5**0.5) * i
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], axis=1)


_SPHERE = _fibonacci()


def vector_from_weights(weights: Array) -> tuple[Array, Array]:
    """A (3, 3), b (3,) with u = A·n + b, read off the columns of sh[3], sh[1], sh[2]
    (which drive x, y and z with weight 2·k2 on the slide)."""
    a = np.zeros((3, 3))
    b = np.zeros(3)
    for axis, k in enumerate((3, 1, 2)):  # the coefficients of x, y, z
        column = weights[:, k] / (2 * K2)
        a[axis] = (column[3], column[1], column[2])  # its x, y, z terms
        b[axis] = column[0]
    return a, b


def weights_for_vector(a: Array, b: Array) -> Array:
    """The (9, 9) weights on the polynomials of n of the slide's formula evaluated at
    u = A·n + b (degree 2 in n: exactly representable)."""
    u = _SPHERE @ a.T + b
    values = slide_polynomials(u) @ slide_weights()  # (points, coefficients)
    solved = least_squares(slide_polynomials(_SPHERE), values)
    assert solved is not None  # the sphere's points are spread: never singular
    return solved[0]


def vector_per_vertex(responses: Array) -> tuple[Array, Array]:
    """u (m, 3) and the common factor g (m,) from (9, m) responses divided by kdiff,
    read as g·E(u): g from the constant's k4, u from the linear terms."""
    g = responses[0] / K4
    safe = np.where(np.abs(g) > 1e-12, g, np.nan)
    u = np.stack([responses[3], responses[1], responses[2]], axis=1) / (2 * K2 * safe[:, None])
    return u, g


def formula_at(u: Array, g: Array) -> Array:
    """(9, m): the slide's responses at vectors u, times g."""
    return (slide_polynomials(u) @ slide_weights()).T * g[None, :]


def explains(responses: Array, u: Array, g: Array) -> bool:
    """Whether g·E(u) reproduces all nine responses (the quadratic ones confirm u)."""
    predicted = formula_at(u, g)
    if not np.isfinite(predicted).all():
        return False
    scale = float(np.sqrt(np.mean(responses**2)))
    return bool(scale > 0 and np.sqrt(np.mean((predicted - responses) ** 2)) <= VECTOR_MATCH * scale)


@dataclass(frozen=True)
class Candidate:
    """A vector a student may have used as the normal, at the probe vertices."""

    kind: str  # the detail.kind it means: model_space, light_vector, wrong_transform
    name: str  # how the shader would write it, for the message
    vectors: Array  # (m, 3)
    detail: dict[str, object] = field(default_factory=dict)


@dataclass(frozen=True)
class VectorFinding:
    kind: str  # not_unit, light_vector, model_space, wrong_transform, axes_permuted
    name: str  # what u is, in GLSL
    length_min: float
    length_max: float
    detail: dict[str, object] = field(default_factory=dict)

    @property
    def length(self) -> float:
        return 0.5 * (self.length_min + self.length_max)

    @property
    def constant_length(self) -> bool:
        return self.length_max - self.length_min <= LENGTH_SPREAD * max(self.length_max, 1e-12)


def _unit(v: Array) -> Array:
    length = np.linalg.norm(v, axis=1, keepdims=True)
    return np.divide(v, length, out=np.zeros_like(v), where=length > 0)


def direction_error(a: Array, b: Array) -> float:
    """RMS distance of the unit vectors of a and b, row by row."""
    return float(np.sqrt(np.mean(np.sum((_unit(a) - _unit(b)) ** 2, axis=1))))


def _same_direction(a: Array, b: Array) -> bool:
    return direction_error(a, b) <= DIRECTION_MATCH


def _signed_permutations() -> list[tuple[Array, str]]:
    found = []
    for order in itertools.permutations(range(3)):
        for signs in itertools.product((1.0, -1.0), repeat=3):
            p = np.zeros((3, 3))
            for row, (col, sign) in enumerate(zip(order, signs, strict=True)):
                p[row, col] = sign
            if np.array_equal(p, np.eye(3)):
                continue
            name = ", ".join(f"{'-' if s < 0 else ''}n.{AXES[c]}" for c, s in zip(order, signs, strict=True))
            found.append((p, f"vec3({name})"))
    return found


_PERMUTATIONS = _signed_permutations()


def classify_vector(u: Array, normals: Array, candidates: list[Candidate]) -> VectorFinding | None:
    """What the vector u (m, 3) used as the normal is; None when it is the unit normal."""
    if not np.isfinite(u).all() or len(u) == 0:
        return None
    found = _classify(u, normals, candidates)
    if found is None or (found.kind == "wrong_transform" and found.name == "M·n"):
        return found
    return replace(
        found,
        detail={
            **found.detail,
            "direction_error": direction_error(u, _vector_of(found, normals, candidates)),
        },
    )


def _vector_of(found: VectorFinding, normals: Array, candidates: list[Candidate]) -> Array:
    for candidate in candidates:
        if candidate.name == found.name:
            return candidate.vectors
    for p, name in _PERMUTATIONS:
        if name == found.name:
            return normals @ p.T
    axes = found.detail.get("axes")
    if isinstance(axes, list) and all(str(a).lstrip("-") in AXES for a in axes):  # a component copied
        columns = [AXES.index(str(a).lstrip("-")) for a in axes]
        return normals[:, columns] * np.array([-1.0 if str(a).startswith("-") else 1.0 for a in axes])
    return normals


def _classify(u: Array, normals: Array, candidates: list[Candidate]) -> VectorFinding | None:
    lengths = np.linalg.norm(u, axis=1)
    low, high = float(lengths.min()), float(lengths.max())
    if _same_direction(u, normals):
        if high - low <= LENGTH_SPREAD * high and abs(0.5 * (low + high) - 1.0) <= 0.02:
            return None
        return VectorFinding("not_unit", "n", low, high)
    for candidate in candidates:
        if _same_direction(u, candidate.vectors):
            return VectorFinding(candidate.kind, candidate.name, low, high, dict(candidate.detail))
    for p, name in _PERMUTATIONS:
        if _same_direction(u, normals @ p.T):
            axes = [("-" if p[r].sum() < 0 else "") + AXES[int(np.argmax(np.abs(p[r])))] for r in range(3)]
            return VectorFinding("axes_permuted", name, low, high, {"axes": axes})
    return _linear_map(u, normals, low, high)


def _linear_map(u: Array, normals: Array, low: float, high: float) -> VectorFinding | None:
    """u = A·n + b for some A, b: another matrix applied to the normal."""
    design = np.hstack([normals, np.ones((len(normals), 1))])
    solved = least_squares(design, u)
    if solved is None:
        return None
    solution = solved[0]
    residual = float(np.sqrt(np.mean((design @ solution - u) ** 2)))
    if residual > DIRECTION_MATCH * max(float(np.sqrt(np.mean(u**2))), 1e-12):
        return None
    matrix = solution[:3].T
    axes = _component_axes(matrix, solution[3])
    if axes is not None:  # each component one of n's, one copied or negated: `float z = n.x`
        name = "vec3(" + ", ".join(f"{a[:-1]}n.{a[-1]}" for a in axes) + ")"
        return VectorFinding("axes_permuted", name, low, high, {"axes": axes})
    return VectorFinding(
        "wrong_transform", "M·n", low, high,
        {"matrix": matrix.round(4).tolist(), "offset": solution[3].round(4).tolist()},
    )  # fmt: skip


# A fitted row is "one of n's components" when it is within this of a signed unit row.
COMPONENT_MATCH = 1e-3


def _component_axes(matrix: Array, offset: Array) -> list[str] | None:
    """["x", "y", "x"] where each row of A is one of n's components (signed) and b is 0:
    a component copied from the wrong axis, which no permutation matches."""
    if np.abs(offset).max() > COMPONENT_MATCH:
        return None
    axes = []
    for row in matrix:
        column = int(np.argmax(np.abs(row)))
        unit = np.zeros(3)
        unit[column] = np.sign(row[column])
        if np.abs(row - unit).max() > COMPONENT_MATCH:
            return None
        axes.append(("-" if unit[column] < 0 else "") + AXES[column])
    return axes


def known_vectors(
    model_normals: Array,
    eye_positions: Array,
    model_view: Array,
    normal_matrix: Array,
    mvp: Array,
    light_position: Array,
) -> list[Candidate]:
    """The vectors students use in place of n, at the probe vertices, as GLSL computes
    them (nv has w = 1: the program feeds three components)."""
    nv = np.hstack([model_normals, np.ones((len(model_normals), 1))])
    p = eye_positions
    pl = np.asarray(light_position, dtype=np.float64)
    light = pl[None, :3] * p[:, 3:4] - p[:, :3] * pl[3]
    return [
        Candidate("model_space", "nv.xyz (the model-space normal)", model_normals),
        Candidate("light_vector", "l (the vector towards the point light)", light),
        Candidate(
            "wrong_transform",
            "(mw * nv).xyz with nv.w = 1 (mw's translation added)",
            (nv @ model_view.T)[:, :3],
        ),
        Candidate("wrong_transform", "(nv * mg).xyz (the transpose of mg)", (nv @ normal_matrix)[:, :3]),
        Candidate("wrong_transform", "(mc * nv).xyz (through the projection)", (nv @ mvp.T)[:, :3]),
        Candidate(
            "wrong_transform",
            "(mc * vec4(nv.xyz, 0)).xyz (through the projection)",
            (nv[:, :3] @ mvp[:3, :3].T),
        ),
        *_with_w(nv @ normal_matrix.T),
    ]


def _with_w(eye: Array) -> list[Candidate]:
    """(mg * nv).xyw and every other pick of three of its components that takes w (1 with
    nv.w = 1): a swizzle typo, not a polynomial of n."""
    found = []
    for letters in itertools.product("xyzw", repeat=3):
        if "w" in letters:
            columns = ["xyzw".index(c) for c in letters]
            name = "(mg * nv)." + "".join(letters)
            found.append(Candidate("axes_permuted", name, eye[:, columns], {"axes": list(letters)}))
    return found
