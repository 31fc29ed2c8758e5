"""Say what is wrong with a shader, not only that it is wrong.

Each check compares what the shader computed with one model of a known mistake.  The
probe frames feed the coefficients one at a time (sh[j] = 1, the rest 0) at one fixed
angle, so the shader's response to each coefficient can be fitted onto the nine basis
polynomials of the eye-space normal and compared term by term with the answer.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from grader.report import Diagnosis, FrameResult
from grader.scenes.coefficients import COEFFICIENT_NAMES
from grader.sh.slide import basis_polynomials, expected_term_weights

Array = NDArray[np.float64]

# A mistake model "explains" the output when it leaves less than this RMS residual,
# relative to the reference's RMS: far above float32 noise (1e-6), far below the
# effect of any mistake in the list (10 % and more).
MODEL_MATCH = 0.01
# Term weights are near 1 (2·k2 = 1.02); a wrong term is off by 0.2 or more.
TERM_TOLERANCE = 0.02
POLYNOMIAL_NAMES = ("1", "y", "z", "x", "xy", "yz", "3z²−1", "xz", "x²−y²")


@dataclass
class Evidence:
    """Everything the checks look at, in float64."""

    results: list[FrameResult]
    outputs: Array  # (frames, vertices, 3) from the shader
    reference: Array  # (frames, vertices, 3)
    alternatives: dict[str, Array]  # mistake models, each (frames, vertices, 3)
    # The coefficient probes; None where the scene grades no SH term.
    probe_normals: Array | None  # (vertices, 3) eye-space normals at the probe angle
    probe_zero: Array | None  # (vertices, 3): output with every coefficient 0
    probe_units: Array | None  # (9, vertices, 3): output with sh[j] = (1, 1, 1)
    probe_sh9: Array | None  # output with only sh[9] set; None if sh[9] is not active
    kdiff: Array  # (3,)
    tolerance: float
    position_tolerance: float
    pasted_candidates: dict[str, Array]  # course set name -> reference at the probe angle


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
    template = ev.alternatives.get("template_unchanged")
    if template is not None and _explains(ev.outputs, template, ev.reference):
        return [*found, _MODEL_MESSAGES["template_unchanged"]()]
    ignores = _ignores_sh(ev)
    if ignores:
        return found + ignores
    for code in ("point_light_term", "normal_space"):
        model = ev.alternatives.get(code)
        if model is not None and _explains(ev.outputs, model, ev.reference):
            return [*found, _MODEL_MESSAGES[code]()]
    clamped = ev.alternatives.get("clamped")
    # Clamping changes only the few vertices where the irradiance is negative, so it is
    # judged by the largest error, as frames are, not by the RMS.
    if clamped is not None and np.nanmax(np.abs(ev.outputs - clamped)) <= ev.tolerance:
        return [*found, _MODEL_MESSAGES["clamped"]()]
    scale = _scale(ev)
    if scale:
        return found + scale
    terms = _terms(ev)
    if terms:
        return found + terms
    return [*found, wrong_output(failing, irradiance=ev.probe_zero is not None)]


def wrong_output(failing: list[FrameResult], irradiance: bool = True) -> Diagnosis:
    """The verdict when no mistake model explains the difference (any scene)."""
    worst = max(failing, key=lambda r: r.max_abs_error)
    what, what_ja = ("irradiance", "放射照度") if irradiance else ("colour", "色")
    return Diagnosis(
        "wrong_output", "error",
        f"The output differs from the expected {what} by up to {worst.max_abs_error:.3g} "
        f"(set {worst.set}), and no single known mistake explains it. Check the formula "
        "against the slide term by term.",
        f"出力が期待される{what_ja}と最大 {worst.max_abs_error:.3g} 異なります（{worst.set}）。"
        "既知の誤りのどれにも当てはまりません。スライドの式と項ごとに見比べてください。",
        detail={"max_abs_error": worst.max_abs_error, "set": worst.set},
    )  # fmt: skip


def _non_finite(ev: Evidence) -> list[Diagnosis]:
    bad = ~np.isfinite(ev.outputs).all(axis=2)
    if not bad.any():
        return []
    frame, vertex = (int(i) for i in np.argwhere(bad)[0])
    count = int(bad.sum())
    return [
        Diagnosis(
            "non_finite", "error",
            f"{count} vertex outputs are NaN or infinite (first: vertex {vertex} in set "
            f"{ev.results[frame].set}). Look for a division by zero, normalize() of a zero "
            "vector, or sqrt/pow of a negative number.",
            f"{count} 個の頂点の出力が NaN または無限大です（最初は {ev.results[frame].set} の頂点 "
            f"{vertex}）。0 による除算、零ベクトルの normalize()、負の数の sqrt/pow を"
            "確認してください。",
            detail={"count": count, "frame": frame, "vertex": vertex},
        )
    ]  # fmt: skip


def _position(ev: Evidence) -> list[Diagnosis]:
    worst = max((r.position_error for r in ev.results), default=0.0)
    if worst <= ev.position_tolerance:
        return []
    return [
        Diagnosis(
            "position_changed", "error",
            f"gl_Position differs from mc * pv (relative error {worst:.3g}). Keep "
            "'gl_Position = mc * pv;' from the template.",
            f"gl_Position が mc * pv と異なります（相対誤差 {worst:.3g}）。テンプレートの "
            "'gl_Position = mc * pv;' をそのまま残してください。",
            detail={"position_error": worst},
        )
    ]  # fmt: skip


def _uses_sh9(ev: Evidence) -> list[Diagnosis]:
    if ev.probe_sh9 is None or ev.probe_zero is None:
        return []
    change = float(np.nanmax(np.abs(ev.probe_sh9 - ev.probe_zero)))
    if not change > 1e-6:
        return []
    return [
        Diagnosis(
            "uses_sh9", "error",
            "The output changes when only sh[9] changes. sh[9] is not a coefficient: the "
            "program uploads ten vec3, but only sh[0] to sh[8] are L00 to L22.",
            "sh[9] だけを変えても出力が変わります。sh[9] は係数ではありません。"
            "プログラムは vec3 を 10 個送りますが、L00〜L22 は sh[0]〜sh[8] だけです。",
            detail={"change": change},
        )
    ]  # fmt: skip


def _response(ev: Evidence) -> Array:
    """(9, vertices, 3): how the output moves when each coefficient goes from 0 to 1."""
    assert ev.probe_units is not None and ev.probe_zero is not None
    return ev.probe_units - ev.probe_zero[None]


def _ignores_sh(ev: Evidence) -> list[Diagnosis]:
    if ev.probe_zero is None or float(np.nanmax(np.abs(_response(ev)))) > 1e-6:
        return []
    detail: dict[str, object] = {}
    pasted = ""
    pasted_ja = ""
    for name, reference in ev.pasted_candidates.items():
        if _explains(ev.probe_zero, reference, reference):
            detail["pasted_set"] = name
            pasted = f" It computes the irradiance of '{name}' whatever the coefficients are."
            pasted_ja = f"係数によらず「{name}」の放射照度を計算しています。"
            break
    return [
        Diagnosis(
            "ignores_sh", "error",
            "The output does not follow the coefficients in 'sh': it stays the same when they "
            f"change.{pasted} Read the coefficients from the uniform array sh[0..8] instead of "
            "constants.",
            "出力が 'sh' の係数に従っていません。係数を変えても変化しません。"
            f"{pasted_ja}定数ではなく uniform 配列 sh[0..8] から係数を読んでください。",
            detail=detail,
        )
    ]  # fmt: skip


def _scale(ev: Evidence) -> list[Diagnosis]:
    ref = ev.reference.reshape(-1)
    out = ev.outputs.reshape(-1)
    denominator = float(ref @ ref)
    if denominator <= 0:
        return []
    factor = float(out @ ref) / denominator
    if abs(factor - 1.0) < 1e-3 or not _explains(ev.outputs, factor * ev.reference, ev.reference):
        return []
    hint_en = hint_ja = ""
    if abs(factor - 1.0 / float(np.mean(ev.kdiff))) < 1e-3:
        hint_en = " That is 1/kdiff: multiply the irradiance by kdiff."
        hint_ja = "これは 1/kdiff です。放射照度に kdiff を掛けてください。"
    return [
        Diagnosis(
            "scale", "error",
            f"The output is {factor:.4g} times the expected value.{hint_en}",
            f"出力が期待値の {factor:.4g} 倍になっています。{hint_ja}",
            detail={"factor": factor},
        )
    ]  # fmt: skip


def fit_term_weights(ev: Evidence) -> tuple[Array, float]:
    """Measured weights (9 polynomials × 9 coefficients), divided by kdiff, and the fit's
    relative residual (large when the shader is not linear in the coefficients)."""
    assert ev.probe_normals is not None
    basis = basis_polynomials(ev.probe_normals)
    response = _response(ev) / ev.kdiff[None, None, :]  # (9, n, 3)
    stacked = response.transpose(1, 0, 2).reshape(len(basis), -1)  # (n, 9*3)
    solution, *_ = np.linalg.lstsq(basis, stacked, rcond=None)
    weights = solution.reshape(9, 9, 3).mean(axis=2)
    residual = _rms(basis @ solution - stacked) / max(_rms(stacked), 1e-12)
    return weights, residual


def _terms(ev: Evidence) -> list[Diagnosis]:
    if ev.probe_zero is None or ev.probe_normals is None:
        return []
    weights, residual = fit_term_weights(ev)
    expected = expected_term_weights()
    if residual > 0.05:
        return []
    found = []
    for j in range(9):
        off = np.abs(weights[:, j] - expected[:, j])
        if off.max() <= TERM_TOLERANCE:
            continue
        found.append(_term_message(j, weights[:, j], expected[:, j]))
    return found


def _describe(column: Array) -> str:
    parts = [f"{w:+.4g}·{POLYNOMIAL_NAMES[i]}" for i, w in enumerate(column) if abs(w) > TERM_TOLERANCE]
    return " ".join(parts) if parts else "0 (no effect)"


def _term_message(j: int, measured: Array, expected: Array) -> Diagnosis:
    name = f"sh[{j}] ({COEFFICIENT_NAMES[j]})"
    main = int(np.argmax(np.abs(expected)))
    got_main = measured[main]
    hint_en = hint_ja = ""
    if abs(measured).max() <= TERM_TOLERANCE:
        hint_en = f" It has no effect: {name} is not used."
        hint_ja = f"{name} が使われていません。"
    elif abs(got_main - expected[main] / 2) <= TERM_TOLERANCE and j in (1, 2, 3, 4, 5, 7):
        hint_en = " The factor 2 of this term is missing."
        hint_ja = "この項の係数 2 が抜けています。"
    elif abs(got_main + expected[main]) <= TERM_TOLERANCE:
        hint_en = " Its sign is wrong."
        hint_ja = "符号が逆です。"
    elif j == 6 and abs(measured[0] - (expected[0] + 2 * 0.247708)) <= TERM_TOLERANCE:
        hint_en = " The constant part has the wrong sign: it must be − k5·L20."
        hint_ja = "定数項の符号が逆です。− k5·L20 でなければなりません。"
    elif abs(got_main) <= TERM_TOLERANCE:
        other = int(np.argmax(np.abs(measured)))
        hint_en = (
            f" It drives the {POLYNOMIAL_NAMES[other]} term instead of the {POLYNOMIAL_NAMES[main]} term."
        )
        hint_ja = f"{POLYNOMIAL_NAMES[main]} の項ではなく {POLYNOMIAL_NAMES[other]} の項に掛かっています。"
    return Diagnosis(
        "term_mismatch", "error",
        f"{name}: in your shader it adds {_describe(measured)} to the irradiance E(n) "
        f"(before kdiff); the formula adds {_describe(expected)}.{hint_en}",
        f"{name}: あなたのシェーダでは放射照度 E(n) に {_describe(measured)} を加えていますが"
        f"（kdiff を掛ける前）、式では {_describe(expected)} です。{hint_ja}",
        detail={
            "coefficient": j,
            "measured": [float(v) for v in measured],
            "expected": [float(v) for v in expected],
        },
    )  # fmt: skip


_MODEL_MESSAGES = {
    "template_unchanged": lambda: Diagnosis(
        "template_unchanged", "error",
        "The shader still computes the template's point-light Lambert shading. Replace it "
        "with the SH irradiance E(n) from the coefficients sh[0..8].",
        "テンプレートの点光源によるランバート反射のままです。sh[0..8] の係数による"
        "放射照度 E(n) に置き換えてください。",
    ),
    "point_light_term": lambda: Diagnosis(
        "point_light_term", "error",
        "The output is the SH irradiance times the point light's cosine max(dot(n, l), 0). "
        "The irradiance already contains all incoming light: drop the point-light term.",
        "出力が SH 放射照度に点光源の余弦 max(dot(n, l), 0) を掛けたものになっています。"
        "放射照度はすべての入射光を含んでいるので、点光源の項は取り除いてください。",
    ),
    "clamped": lambda: Diagnosis(
        "clamped", "error",
        "The output is the expected irradiance clamped at zero. The assignment grades the "
        "formula itself, which is slightly negative for some environments and normals "
        "(the order-2 approximation rings): remove the max(..., 0).",
        "出力が期待される放射照度を 0 で打ち切ったものになっています。課題は式そのものを"
        "採点します。2 次までの近似は環境と法線によってはわずかに負になります。"
        "max(..., 0) を取り除いてください。",
    ),
    "normal_space": lambda: Diagnosis(
        "normal_space", "error",
        "The output matches the irradiance computed with the model-space normal nv. Use the "
        "eye-space normal n = normalize((mg * nv).xyz).",
        "出力がモデル座標系の法線 nv で計算した放射照度と一致します。視点座標系の法線 "
        "n = normalize((mg * nv).xyz) を使ってください。",
    ),
}  # fmt: skip
