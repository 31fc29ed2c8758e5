"""Say what is wrong with a shader, not only that it is wrong.

Whole-output checks first (NaN, gl_Position, sh[9], the template handed in, the
coefficients ignored, the point-light cosine), then the shader is measured (see
docs/grading.md, "Measured diagnosis"): superposition on the graded frame at the
probes' angle decides linear or not; a nonlinear output is matched against output
functions (`grader.nonlinear`); a linear one is fitted into the 27 × 27 transfer map
(`grader.transfer`) and read as the slide would (`grader.linear_mistakes`), or, when
its responses are not polynomials of the true normal, the vector it used is
reconstructed (`grader.normal_vector`).  Every semantic diagnosis points at the
student's lines (`grader.pointers`).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np
from numpy.typing import NDArray

from grader.diagnosis.linear_messages import channel_diagnosis, located, scale_diagnosis, term_diagnoses
from grader.diagnosis.linear_mistakes import analyze_transfer
from grader.diagnosis.models import MISTAKE_MODELS
from grader.diagnosis.nonlinear import fit_output_function
from grader.diagnosis.normal_vector import Candidate, classify_vector, explains, vector_per_vertex
from grader.diagnosis.pointers import Pointers
from grader.diagnosis.transfer import TransferFit, fit_transfer, superposition
from grader.diagnosis.vector_messages import (
    extra_term_diagnosis,
    nonlinear_diagnosis,
    normal_diagnosis,
    not_linear_diagnosis,
)
from grader.report import Diagnosis, FrameResult
from grader.text import Text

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
    """Everything the checks look at, in float64."""

    results: list[FrameResult]
    outputs: Array  # (frames, vertices, 3) from the shader
    reference: Array  # (frames, vertices, 3)
    alternatives: dict[str, Array]  # whole-output mistake models, each (frames, vertices, 3)
    probes: Probes | None  # None where the scene grades no SH term
    kdiff: Array  # (3,)
    tolerance: float
    position_tolerance: float
    pasted_candidates: dict[str, Array]  # course set name -> reference at the probe vertices
    pointers: Pointers = field(default_factory=lambda: Pointers(""))


def _rms(a: Array) -> float:
    finite = a[np.isfinite(a)]
    return float(np.sqrt(np.mean(finite**2))) if finite.size else float("inf")


def _explains(outputs: Array, model: Array, reference: Array) -> bool:
    return _rms(outputs - model) <= MODEL_MATCH * max(_rms(reference), 1e-12)


def diagnose(ev: Evidence) -> list[Diagnosis]:
    found: list[Diagnosis] = []
    # Frames that fail on their colours, not only on gl_Position.
    failing = [r for r in ev.results if not r.passed and r.max_abs_error > ev.tolerance]
    found += _non_finite(ev)
    found += _position(ev)
    found += _uses_sh9(ev)
    if not failing or any(d.code == "non_finite" for d in found):
        return found
    matched = _matched_model(ev)
    if matched:
        return [*found, matched]
    ignores = _ignores_sh(ev)
    if ignores:
        return found + ignores
    measured = _measured(ev) if ev.probes is not None else []
    if measured:
        return found + measured
    unexplained = wrong_output(failing, irradiance=ev.probes is not None)
    lines = ev.pointers.output_lines()
    return [*found, replace(unexplained, line=next(iter(lines), None), lines=tuple(lines))]


def _matched_model(ev: Evidence) -> Diagnosis | None:
    """The first whole-output mistake model (grader.diagnosis.models) that explains the output."""
    for model in MISTAKE_MODELS:
        predicted = ev.alternatives.get(model.code)
        if predicted is not None and _explains(ev.outputs, predicted, ev.reference):
            return located(model.code, model.text, model.lines(ev.pointers), {})
    return None


def _measured(ev: Evidence) -> list[Diagnosis]:
    probes = ev.probes
    assert probes is not None
    units = probes.units if probes.sh9 is None else np.concatenate([probes.units, probes.sh9])
    linear = superposition(probes.zero, units, probes.coefficients, probes.graded)
    if linear.decidable and not linear.holds:
        function = fit_output_function(ev.outputs, ev.reference, ev.kdiff, ev.tolerance, probes.vertices)
        if function is not None:
            return [nonlinear_diagnosis(function, ev.pointers)]
        vertex = int(probes.vertices[linear.worst_vertex])
        return [not_linear_diagnosis(probes.set_name, vertex, linear.worst_error, ev.pointers)]
    fit = fit_transfer(probes.normals, probes.zero, probes.units, ev.kdiff)
    if not fit.decidable:
        return [_undecided(ev, fit)]
    extra = _extra_term(ev)
    if fit.polynomial:
        return _linear(ev, fit) + extra
    return _vector(ev, fit) + extra


def _linear(ev: Evidence, fit: TransferFit) -> list[Diagnosis]:
    analysis = analyze_transfer(fit)
    if analysis.correct:
        return []
    found = []
    if analysis.channels is not None:
        found.append(channel_diagnosis(analysis, fit.transfer, ev.pointers))
    if analysis.scale is not None:
        found.append(scale_diagnosis(analysis, fit.transfer, ev.pointers, ev.kdiff))
    if analysis.vector is not None:
        assert ev.probes is not None
        a, b = analysis.vector
        u = ev.probes.normals @ a.T + b
        finding = classify_vector(u, ev.probes.normals, ev.probes.candidates)
        if finding is not None:
            found.append(normal_diagnosis(finding, ev.pointers, {"matrix": a.round(4).tolist()}))
    found += term_diagnoses(analysis, fit.transfer, ev.pointers)
    # What the map was read from: the fit's residual, under POLYNOMIAL_MATCH by construction.
    return [replace(d, detail={**d.detail, "fit_residual": fit.residual}) for d in found]


def _vector(ev: Evidence, fit: TransferFit) -> list[Diagnosis]:
    """Responses that are not polynomials of n: the vector used, read per vertex."""
    probes = ev.probes
    assert probes is not None
    responses = np.stack(
        [(probes.units[3 * k + c] - probes.zero)[:, c] / ev.kdiff[c] for k in range(9) for c in range(3)]
    )
    per_channel = responses.reshape(9, 3, -1)
    if np.abs(per_channel - per_channel[:, :1]).max() > 1e-3 * max(np.abs(per_channel).max(), 1e-12):
        return []
    mean = per_channel.mean(axis=1)
    u, g = vector_per_vertex(mean)
    if not explains(mean, u, g):
        return []
    if np.abs(g - 1).max() > 1e-3:
        return []  # a factor per vertex: the point-light model above, or nothing known
    finding = classify_vector(u, probes.normals, probes.candidates)
    return [] if finding is None else [normal_diagnosis(finding, ev.pointers, {})]


def _extra_term(ev: Evidence) -> list[Diagnosis]:
    """A zero probe that is not zero: something added that no coefficient drives."""
    probes = ev.probes
    assert probes is not None
    zero = probes.zero
    size = float(np.abs(zero).max())
    if size <= ZERO_TOLERANCE:
        return []
    if probes.lambert is not None:
        lam = probes.lambert / ev.kdiff  # max(n·l, 0)·ldiff
        denominator = float(np.sum(lam * lam))
        factor = float(np.sum(zero * lam) / denominator) if denominator > 0 else 0.0
        if denominator > 0 and _rms(zero - factor * lam) <= MODEL_MATCH * _rms(zero):
            return [extra_term_diagnosis("lambert", zero, factor, ev.pointers)]
    if float(np.abs(zero - zero.mean(axis=0)).max()) <= ZERO_TOLERANCE:
        return [extra_term_diagnosis("constant", zero.mean(axis=0), 1.0, ev.pointers)]
    return [extra_term_diagnosis("other", zero, 1.0, ev.pointers)]


def _undecided(ev: Evidence, fit: TransferFit) -> Diagnosis:
    failing = [r for r in ev.results if not r.passed and r.max_abs_error > ev.tolerance]
    base = wrong_output(failing)
    detail = {**base.detail, "decidable": False, "weight_noise": fit.weight_noise}
    undecided = Text(
        " (The mesh's normals are too few or too alike to measure the formula term by term, so no "
        "term is named.)",
        "（メッシュの法線が少なすぎるか偏りすぎていて、式を項ごとに測れません。そのため項を特定していません。）",
    )
    return located(base.code, base.text + undecided, ev.pointers.output_lines(), detail)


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


def _non_finite(ev: Evidence) -> list[Diagnosis]:
    bad = ~np.isfinite(ev.outputs).all(axis=2)
    if not bad.any():
        return []
    frame, vertex = (int(i) for i in np.argwhere(bad)[0])
    count = int(bad.sum())
    return [
        located(
            "non_finite",
            Text(
                f"{count} vertex outputs are NaN or infinite (first: vertex {vertex} in set "
                f"{ev.results[frame].set}). Look for a division by zero, normalize() of a zero "
                "vector, or sqrt/pow of a negative number.",
                f"{count} 個の頂点の出力が NaN または無限大です（最初は {ev.results[frame].set} の頂点 "
                f"{vertex}）。0 による除算、零ベクトルの normalize()、負の数の sqrt/pow を"
                "確認してください。",
            ),
            ev.pointers.calls("sqrt", "pow", "log", "log2", "inversesqrt", "normalize"),
            {"count": count, "frame": frame, "vertex": vertex},
        )
    ]


def _position(ev: Evidence) -> list[Diagnosis]:
    worst = max((r.position_error for r in ev.results), default=0.0)
    if worst <= ev.position_tolerance:
        return []
    return [
        located(
            "position_changed",
            Text(
                f"gl_Position differs from mc * pv (relative error {worst:.3g}). Keep "
                "'gl_Position = mc * pv;' from the template.",
                f"gl_Position が mc * pv と異なります（相対誤差 {worst:.3g}）。テンプレートの "
                "'gl_Position = mc * pv;' をそのまま残してください。",
            ),
            ev.pointers.writes("gl_Position"),
            {"position_error": worst},
        )
    ]


def _uses_sh9(ev: Evidence) -> list[Diagnosis]:
    if ev.probes is None or ev.probes.sh9 is None:
        return []
    change = float(np.nanmax(np.abs(ev.probes.sh9 - ev.probes.zero[None])))
    if not change > 1e-6:
        return []
    return [
        located(
            "uses_sh9",
            Text(
                "The output changes when only sh[9] changes. sh[9] is not a coefficient: the "
                "program uploads ten vec3, but only sh[0] to sh[8] are L00 to L22.",
                "sh[9] だけを変えても出力が変わります。sh[9] は係数ではありません。"
                "プログラムは vec3 を 10 個送りますが、L00〜L22 は sh[0]〜sh[8] だけです。",
            ),
            ev.pointers.coefficient(9),
            {"change": change},
        )
    ]


def _ignores_sh(ev: Evidence) -> list[Diagnosis]:
    probes = ev.probes
    if probes is None or not (np.isfinite(probes.units).all() and np.isfinite(probes.zero).all()):
        return []
    if float(np.max(np.abs(probes.units - probes.zero[None]))) > 1e-6:
        return []
    detail: dict[str, object] = {}
    pasted = Text("", "")
    for name, reference in ev.pasted_candidates.items():
        if _explains(probes.zero, reference, reference):
            detail["pasted_set"] = name
            pasted = Text(
                f" It computes the irradiance of '{name}' whatever the coefficients are.",
                f"係数によらず「{name}」の放射照度を計算しています。",
            )
            break
    return [
        located(
            "ignores_sh",
            Text(
                "The output does not follow the coefficients in 'sh': it stays the same when they "
                f"change.{pasted.en} Read the coefficients from the uniform array sh[0..8] instead of "
                "constants.",
                "出力が 'sh' の係数に従っていません。係数を変えても変化しません。"
                f"{pasted.ja}定数ではなく uniform 配列 sh[0..8] から係数を読んでください。",
            ),
            ev.pointers.output_lines(),
            detail,
        )
    ]
