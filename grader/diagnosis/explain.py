"""Why a failing shader fails: the whole-output mistake models, the coefficients
ignored, then the shader measured (superposition, the output functions, the transfer
map read as the slide would, the vector used in place of the normal).

Loaded by `grader.diagnosis.per_vertex.diagnose` when a grade first fails.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from grader.diagnosis.linear_messages import channel_diagnosis, scale_diagnosis, term_diagnoses
from grader.diagnosis.linear_mistakes import analyze_transfer
from grader.diagnosis.models import MISTAKE_MODELS
from grader.diagnosis.nonlinear import fit_output_function
from grader.diagnosis.normal_vector import (
    DIRECTION_MATCH,
    classify_vector,
    direction_error,
    explains,
    vector_per_vertex,
)
from grader.diagnosis.observed import (
    MODEL_MATCH,
    ZERO_TOLERANCE,
    Evidence,
    located,
    model_explains,
    rms,
    wrong_output,
)
from grader.diagnosis.transfer import TransferFit, fit_transfer, superposition
from grader.diagnosis.vector_messages import (
    extra_term_diagnosis,
    nonlinear_diagnosis,
    normal_diagnosis,
    not_linear_diagnosis,
)
from grader.report import Diagnosis, FrameResult
from grader.text import Text


def explain(ev: Evidence, failing: list[FrameResult]) -> list[Diagnosis]:
    """What is wrong with a shader whose colours fail: the first finding that holds."""
    matched = _matched_model(ev)
    if matched:
        return [matched]
    ignores = _ignores_sh(ev)
    if ignores:
        return ignores
    measured = _measured(ev) if ev.probes is not None else []
    if measured:
        return measured
    clipped = _beyond_the_probes(ev)
    if clipped:
        return clipped
    unexplained = wrong_output(failing, irradiance=ev.probes is not None)
    unexplained = replace(unexplained, detail={**unexplained.detail, **_partly_right(ev)})
    lines = ev.pointers.output_lines()
    return [replace(unexplained, line=next(iter(lines), None), lines=tuple(lines))]


# The probes read the slide's formula at n times a factor per vertex that spreads by more
# than this (a constant factor is a scale).
VERTEX_FACTOR_SPREAD = 0.05


def _partly_right(ev: Evidence) -> dict[str, object]:
    """What an unexplained output still says: the share of graded vertices it gets right,
    and whether the probes read the slide's formula at n times a factor of the vertex
    (`* max(n.z, 0.0)`, `* step(0.0, n.y)`: 0 on part of them)."""
    with np.errstate(invalid="ignore"):
        right = np.abs(ev.outputs - ev.reference).max(axis=-1) <= ev.tolerance
    found: dict[str, object] = {"right_share": float(right.mean())}
    mean = _mean_responses(ev) if ev.probes is not None else None
    if mean is None or ev.probes is None:
        return found
    u, g = vector_per_vertex(mean)
    scale = float(np.abs(mean).max())
    lit = np.abs(g) > 1e-6
    dark = np.abs(mean[:, ~lit]).max(initial=0.0) <= 1e-6 * max(scale, 1e-12)
    if lit.sum() < 3 or not dark or not explains(mean[:, lit], u[lit], g[lit]):
        return found
    spread = float(g.max() - g.min())
    if direction_error(u[lit], ev.probes.normals[lit]) <= DIRECTION_MATCH and spread > VERTEX_FACTOR_SPREAD:
        found["vertex_factor"] = [round(float(g.min()), 4), round(float(g.max()), 4)]
    return found


def _mean_responses(ev: Evidence) -> np.ndarray | None:
    """The (9, m) responses to each coefficient divided by kdiff, the same in every
    channel; None where the channels differ."""
    probes = ev.probes
    assert probes is not None
    responses = np.stack(
        [(probes.units[3 * k + c] - probes.zero)[:, c] / ev.kdiff[c] for k in range(9) for c in range(3)]
    )
    per_channel = responses.reshape(9, 3, -1)
    if np.abs(per_channel - per_channel[:, :1]).max() > 1e-3 * max(np.abs(per_channel).max(), 1e-12):
        return None
    mean: np.ndarray = per_channel.mean(axis=1)
    return mean


def _beyond_the_probes(ev: Evidence) -> list[Diagnosis]:
    """A function of the right output that the probes do not reach: a clamp at 1 bites only
    where a bright set exceeds 1, on part of the model, while the unit probes stay under
    it and measure the slide's formula.  Kept only where it reproduces every vertex of
    every graded frame (`fit_output_function`), so the clipped values are a clip at 1."""
    sample = ev.probes.vertices if ev.probes is not None else None
    function = fit_output_function(ev.outputs, ev.reference, ev.kdiff, ev.tolerance, sample)
    return [] if function is None else [nonlinear_diagnosis(function, ev.pointers)]


def output_function_of_nan(ev: Evidence) -> list[Diagnosis]:
    """The output function (a gamma, a square root) that reproduces the shader wherever
    it is finite, when every vertex it is not finite on has a negative irradiance there:
    the NaN is pow or sqrt of that negative value."""
    finite = np.isfinite(ev.outputs).all(axis=2)
    if finite.all() or not finite.any():
        return []
    sample = ev.probes.vertices if ev.probes is not None else None
    function = fit_output_function(ev.outputs, ev.reference, ev.kdiff, ev.tolerance, sample)
    if function is None or function.kind != "gamma":
        return []
    values = ev.reference if function.applied_to == "output" else ev.reference / ev.kdiff
    if not (values[~finite] < 1e-6).any(axis=-1).all():
        return []  # a NaN where the irradiance is positive: something else
    found = nonlinear_diagnosis(function, ev.pointers)
    count = int((~finite).sum())
    said = Text(
        f" Where the irradiance is negative ({count} vertex outputs) the power of it is not defined: "
        "the output is NaN there (black or garbage on a GPU).",
        f"放射照度が負のところ（{count} 個の頂点出力）ではそのべき乗が定義されず、出力が NaN に"
        "なっています（GPU では黒や不定の色）。",
    )
    detail = {**found.detail, "folded": ["non_finite"], "non_finite": count}
    return [replace(found.with_text(found.text + said), detail=detail)]


def _matched_model(ev: Evidence) -> Diagnosis | None:
    """The first whole-output mistake model (grader.diagnosis.models) that explains the output."""
    for model in MISTAKE_MODELS:
        predicted = ev.alternatives.get(model.code)
        if predicted is not None and model_explains(ev.outputs, predicted, ev.reference):
            return located(model.code, model.text, model.lines(ev.pointers), {})
    return None


def _ignores_sh(ev: Evidence) -> list[Diagnosis]:
    probes = ev.probes
    if probes is None or not (np.isfinite(probes.units).all() and np.isfinite(probes.zero).all()):
        return []
    if float(np.max(np.abs(probes.units - probes.zero[None]))) > 1e-6:
        return []
    detail: dict[str, object] = {}
    pasted = Text("", "")
    for name, reference in ev.pasted_candidates.items():
        if model_explains(probes.zero, reference, reference):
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
    found = _linear(ev, fit, added=bool(extra)) if fit.polynomial else _vector(ev, fit)
    return _added_first(found, extra, ev.kdiff)


def _added_first(found: list[Diagnosis], extra: list[Diagnosis], kdiff: np.ndarray) -> list[Diagnosis]:
    """A constant added beside a scale: the output is then no multiple of the expected one,
    so the addition is the main error; kdiff added where it should multiply says so."""
    scaled = [d for d in found if d.code == "scale"]
    if not extra or not scaled:
        return found + extra
    added, factor = extra[0], float(scaled[0].detail.get("factor", 1.0))
    value = added.detail.get("value")
    inverse = abs(factor - 1.0 / float(np.mean(kdiff))) < 1e-3
    if value is not None and inverse and np.allclose(value, kdiff, atol=1e-3):
        shown = ", ".join(f"{v:.4g}" for v in value)
        added = added.with_text(
            Text(
                f"The output adds a constant ({shown}) to the irradiance, whatever the coefficients are, "
                "and the irradiance is not multiplied by kdiff: that constant is kdiff, added where it "
                "should multiply. Write kdiff * E(n), not kdiff + E(n).",
                f"係数によらず、出力に定数 ({shown}) が足され、放射照度には kdiff が掛かっていません。"
                "その定数は kdiff で、掛けるところで足しています。kdiff + E(n) ではなく kdiff * E(n) と"
                "書いてください。",
            )
        )
    return [added, *found, *extra[1:]]


def _linear(ev: Evidence, fit: TransferFit, added: bool = False) -> list[Diagnosis]:
    analysis = analyze_transfer(fit)
    if analysis.correct:
        return []
    found = []
    if analysis.channels is not None:
        found.append(channel_diagnosis(analysis, fit.transfer, ev.pointers))
    if analysis.scale is not None:
        found.append(scale_diagnosis(analysis, fit.transfer, ev.pointers, ev.kdiff, added))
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
    mean = _mean_responses(ev)
    if mean is None:
        return []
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
        if denominator > 0 and rms(zero - factor * lam) <= MODEL_MATCH * rms(zero):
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
