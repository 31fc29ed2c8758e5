"""What the per-vertex checks look at (the evidence a grade gathers), and what every
check shares: the match thresholds, the error diagnosis on the student's lines and the
verdict when nothing explains the output.

Kept apart from the checks that fit and name a mistake (`grader.diagnosis.explain`),
which only a failing grade loads.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import cached_property
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from grader.diagnosis.pointers import Pointers
from grader.report import Diagnosis, FrameResult
from grader.text import Text

if TYPE_CHECKING:
    from grader.diagnosis.normal_vector import Candidate

Array = NDArray[np.float64]

# A mistake model "explains" the output when it leaves less than this RMS residual,
# relative to the reference's RMS: far above float32 noise (1e-6), far below the
# effect of any mistake in the list (10 % and more).
MODEL_MATCH = 0.01
# A zero probe (every coefficient 0) must give 0; float32 noise is 1e-7.
ZERO_TOLERANCE = 1e-4


@dataclass
class Probes:
    """The coefficient probes, on the probe vertices, at the first graded frame's angle."""

    normals: Array  # (m, 3) true unit eye-space normals
    zero: Array  # (m, 3): output with every coefficient 0
    units: Array  # (27, m, 3): sh[k] = unit channel c at 3k + c
    sh9: Array | None  # (3, m, 3): sh[9] = unit channel c; None if sh[9] is not active
    graded: Array  # (m, 3): the first graded frame's output at the same vertices
    coefficients: Array  # (9 or 10, 3): that frame's sh[0..8] (and sh[9] where probed)
    set_name: str
    vertices: NDArray[np.int64]  # the probe vertices' indices in the mesh
    candidates: list[Candidate] = field(default_factory=list)  # vectors used in place of n
    lambert: Array | None = None  # (m, 3): the point light's max(n·l, 0)·ldiff


@dataclass
class Evidence:
    """Everything the checks look at, in float64.  The outputs and the reference over all
    frames are made on first use: a passing grade reads neither (on the bunny, widening
    the one and stacking the other cost 4 ms a grade)."""

    results: list[FrameResult]
    captured_outputs: NDArray[np.floating]  # (frames, vertices, 3) from the shader
    reference_of: Callable[[], Array]  # makes the (frames, vertices, 3) reference
    alternatives: dict[str, Array]  # whole-output mistake models, each (frames, vertices, 3)
    probes: Probes | None  # None where the scene grades no SH term
    kdiff: Array  # (3,)
    tolerance: float
    position_tolerance: float
    pasted_candidates: dict[str, Array]  # course set name -> reference at the probe vertices
    pointers: Pointers = field(default_factory=lambda: Pointers(""))

    @cached_property
    def outputs(self) -> Array:
        return self.captured_outputs.astype(np.float64)

    @cached_property
    def reference(self) -> Array:
        return self.reference_of()


def rms(a: Array) -> float:
    finite = a[np.isfinite(a)]
    return float(np.sqrt(np.mean(finite**2))) if finite.size else float("inf")


def model_explains(outputs: Array, model: Array, reference: Array) -> bool:
    return rms(outputs - model) <= MODEL_MATCH * max(rms(reference), 1e-12)


def located(code: str, text: Text, lines: list[int], detail: dict[str, Any]) -> Diagnosis:
    """An error diagnosis on the student's lines (`line` the first of them)."""
    on_line = Text(text.en, text.ja, lines[0] if lines else None)
    return replace(Diagnosis.of(code, "error", on_line, detail=detail), lines=tuple(lines))


def wrong_output(failing: list[FrameResult], irradiance: bool = True) -> Diagnosis:
    """The verdict when no mistake model explains the difference (any scene)."""
    worst = max(failing, key=lambda r: r.max_abs_error)
    what = Text("irradiance", "放射照度") if irradiance else Text("colour", "色")
    said = Text(
        f"The output differs from the expected {what.en} by up to {worst.max_abs_error:.3g} "
        f"(set {worst.set}), and no single known mistake explains it. Check the formula "
        "against the slide term by term.",
        f"出力が期待される{what.ja}と最大 {worst.max_abs_error:.3g} 異なります（{worst.set}）。"
        "既知の誤りのどれにも当てはまりません。スライドの式と項ごとに見比べてください。",
    )
    return Diagnosis.of(
        "wrong_output", "error", said, detail={"max_abs_error": worst.max_abs_error, "set": worst.set}
    )
