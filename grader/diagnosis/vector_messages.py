"""The words for the normal a shader used, its output functions and its extra terms."""

from __future__ import annotations

from typing import Any

import numpy as np

from grader.diagnosis.nonlinear import OutputFunction
from grader.diagnosis.normal_vector import VectorFinding
from grader.diagnosis.observed import located
from grader.diagnosis.pointers import Pointers
from grader.report import Diagnosis
from grader.text import Text

_USE = Text(
    "Use the unit eye-space normal n = normalize((mg * nv).xyz).",
    "視点座標系の単位法線 n = normalize((mg * nv).xyz) を使ってください。",
)


def normal_diagnosis(finding: VectorFinding, pointers: Pointers, extra: dict[str, Any]) -> Diagnosis:
    detail: dict[str, Any] = {
        "kind": finding.kind, "vector": finding.name, "length_min": finding.length_min,
        "length_max": finding.length_max, **finding.detail, **extra,
    }  # fmt: skip
    if finding.constant_length:
        detail["length"] = finding.length
    said = _normal_words(finding)
    if finding.kind == "light_vector":
        lines = pointers.light_lines() or pointers.normal_lines()
    elif finding.kind == "axes_permuted":
        lines = pointers.axes_lines()
    else:
        lines = pointers.normal_lines()
    code = "normal_space" if finding.kind == "model_space" else "normal_vector"
    return located(code, said, lines or pointers.output_lines(), detail)


def _normal_words(finding: VectorFinding) -> Text:
    if finding.kind == "not_unit":
        if not finding.constant_length:
            return Text(
                f"The vector your shader uses as the normal is not normalized (its length runs from "
                f"{finding.length_min:.2f} to {finding.length_max:.2f}). {_USE.en}",
                f"法線として使っているベクトルが正規化されていません（長さ {finding.length_min:.2f}〜"
                f"{finding.length_max:.2f}）。{_USE.ja}",
            )
        length = finding.length
        if abs(length - 2**-0.5) < 0.01:
            return Text(
                f"The vector your shader uses as the normal has length {length:.2f}, not 1: "
                "normalize(mg * nv) normalizes the vec4 (x, y, z, 1), whose xyz then has length 1/√2. "
                "Normalize the vec3, not the vec4: normalize((mg * nv).xyz).",
                f"法線として使っているベクトルの長さが 1 ではなく {length:.2f} です。normalize(mg * nv) は "
                "vec4 (x, y, z, 1) を正規化するので、xyz の長さは 1/√2 になります。vec4 ではなく vec3 を"
                "正規化してください: normalize((mg * nv).xyz)。",
            )
        return Text(
            f"The vector your shader uses as the normal has length {length:.3g}, not 1. {_USE.en}",
            f"法線として使っているベクトルの長さが 1 ではなく {length:.3g} です。{_USE.ja}",
        )
    if finding.kind == "axes_permuted":
        if finding.name == "vec3(-n.x, -n.y, -n.z)":
            return Text(
                f"Your shader uses the normal negated, −n. {_USE.en}", f"法線の向きが逆 (−n) です。{_USE.ja}"
            )
        return _axes_words(finding)
    if finding.kind == "light_vector":
        return Text(
            "Your shader uses the light vector l (towards the point light) as the normal. The irradiance "
            f"is a function of the surface normal: {_USE.en}",
            "点光源への光線ベクトル l を法線として使っています。放射照度は面の法線の関数です。" + _USE.ja,
        )
    if finding.kind == "model_space":
        return Text(
            "The output matches the irradiance computed with the model-space normal nv. Use the "
            "eye-space normal n = normalize((mg * nv).xyz).",
            "出力がモデル座標系の法線 nv で計算した放射照度と一致します。視点座標系の法線 "
            "n = normalize((mg * nv).xyz) を使ってください。",
        )
    return Text(
        f"Your shader uses {finding.name} as the normal, not the eye-space normal. {_USE.en}",
        f"法線として {finding.name} を使っています（視点座標系の法線ではありません）。{_USE.ja}",
    )


def _axes_words(finding: VectorFinding) -> Text:
    """n's components in another order, copied from another axis, negated, or w taken."""
    raw = finding.detail.get("axes")
    axes = [str(a) for a in raw] if isinstance(raw, list) else []
    letters = [a.lstrip("-") for a in axes]
    take = Text("Take x = n.x, y = n.y, z = n.z.", "x = n.x, y = n.y, z = n.z としてください。")
    if "w" in letters:
        what = Text(
            f"one of its components is the w component (1 for nv), not the normal's: your shader's "
            f"(x, y, z) is {finding.name}.",
            f"成分の一つが法線ではなく w 成分（nv では 1）です。あなたのシェーダの (x, y, z) は "
            f"{finding.name} です。",
        )
        return Text(
            f"The normal is picked wrongly: {what.en} Use (mg * nv).xyz.",
            f"法線の成分の選び方が誤っています。{what.ja}(mg * nv).xyz を使ってください。",
        )
    if letters and sorted(letters) != ["x", "y", "z"]:
        return Text(
            f"One of the normal's components is copied from another axis: your shader's (x, y, z) is "
            f"{finding.name}. {take.en}",
            f"法線の成分の一つが別の軸からコピーされています。あなたのシェーダの (x, y, z) は "
            f"{finding.name} です。{take.ja}",
        )
    if letters == ["x", "y", "z"]:
        return Text(
            f"A component of the normal has the wrong sign: your shader's (x, y, z) is {finding.name}. "
            + take.en,
            f"法線の成分の符号が逆です。あなたのシェーダの (x, y, z) は {finding.name} です。{take.ja}",
        )
    return Text(
        f"The normal's axes are permuted: your shader's (x, y, z) is {finding.name}. {take.en}",
        f"法線の軸が入れ替わっています。あなたのシェーダの (x, y, z) は {finding.name} です。{take.ja}",
    )


_FUNCTION_WORDS = {
    "clamp_zero": (Text("clamped at 0", "0 で打ち切った"), ("max", "clamp")),
    "clamp_one": (Text("clamped at 1", "1 で打ち切った"), ("min", "clamp")),
    "clamp_both": (Text("clamped to [0, 1]", "[0, 1] に打ち切った"), ("clamp", "min", "max")),
    "abs": (Text("taken as its absolute value (abs)", "絶対値 (abs) にした"), ("abs",)),
    "normalize": (
        Text("normalized as a vector (normalize)", "ベクトルとして正規化 (normalize) した"),
        ("normalize",),
    ),
    "gamma": (Text("raised to the power", "べき乗した"), ("pow", "sqrt", "exp")),
}


def nonlinear_diagnosis(found: OutputFunction, pointers: Pointers) -> Diagnosis:
    what, functions = _FUNCTION_WORDS[found.kind]
    where = (
        Text(" (before kdiff)", "（kdiff を掛ける前）") if found.applied_to == "irradiance" else Text("", "")
    )
    detail: dict[str, Any] = {
        "kind": found.kind,
        "applied_to": found.applied_to,
        "max_error": found.max_error,
    }
    hint = Text("", "")
    if found.exponent is not None:
        detail["exponent"] = found.exponent
        what = Text(f"{what.en} {found.exponent:.4g}", f"{found.exponent:.4g} 乗した")
        if abs(1 / found.exponent - 2.2) < 0.05:
            hint = Text(" That is 1/2.2, a gamma correction.", "1/2.2 はガンマ補正です。")
        elif abs(found.exponent - 0.5) < 1e-3:
            hint = Text(" That is a square root.", "平方根です。")
    lines = pointers.calls(*functions)
    if found.kind == "clamp_zero":
        return located(
            "clamped",
            Text(
                "The output is the expected irradiance clamped at zero. The assignment grades the formula "
                "itself, which is slightly negative for some environments and normals (the order-2 "
                "approximation rings): remove the max(..., 0).",
                "出力が期待される放射照度を 0 で打ち切ったものになっています。課題は式そのものを採点します。"
                "2 次までの近似は環境と法線によってはわずかに負になります。"
                "max(..., 0) を取り除いてください。",
            ),
            lines,
            detail,
        )
    return located(
        "nonlinear",
        Text(
            f"The output is the expected value {what.en}{where.en}.{hint.en} The formula is linear in the "
            "coefficients and the fixed fragment shader shows the values as they are: remove it.",
            f"出力が期待値を{what.ja}ものになっています{where.ja}。{hint.ja}式は係数について線形で、固定の"
            "フラグメントシェーダは値をそのまま表示します。取り除いてください。",
        ),
        lines,
        detail,
    )


def not_linear_diagnosis(set_name: str, vertex: int, departure: float, pointers: Pointers) -> Diagnosis:
    return located(
        "nonlinear",
        Text(
            f"The output is not linear in the coefficients: with the coefficients of '{set_name}' it differs "
            f"by up to {departure:.3g} (vertex {vertex}) from the sum of what each coefficient does alone. "
            "E(n) is a sum of coefficients times polynomials of n: look for a function (max, min, pow, "
            "clamp, normalize, a division by E) applied to the result or to the coefficients.",
            f"出力が係数について線形ではありません。「{set_name}」の係数では、各係数が単独で与える効果の和と"
            f"最大 {departure:.3g}（頂点 {vertex}）異なります。E(n) は係数と n の多項式の積の和です。"
            "結果や係数に掛けた関数 (max, min, pow, clamp, normalize, E による割り算) を探してください。",
        ),
        pointers.output_lines(),
        {"kind": "not_linear", "set": set_name, "vertex": vertex, "max_departure": departure},
    )


def extra_term_diagnosis(kind: str, value: np.ndarray, factor: float, pointers: Pointers) -> Diagnosis:
    detail: dict[str, Any] = {"kind": kind}
    if kind == "lambert":
        detail["factor"] = factor
        times = (
            " times kdiff"
            if abs(factor - 0.8) < 1e-3
            else ""
            if abs(factor - 1) < 1e-3
            else f" times {factor:.3g}"
        )
        return located(
            "extra_term",
            Text(
                f"The output adds the point light's Lambert term max(dot(n, l), 0)·ldiff{times} to the "
                "irradiance. The irradiance already contains all incoming light: "
                "remove the point-light term.",
                "出力が放射照度に点光源のランバート項 max(dot(n, l), 0)·ldiff を足したものになっています。"
                "放射照度はすべての入射光を含んでいるので、点光源の項を取り除いてください。",
            ),
            pointers.calls("dot"),
            detail,
        )
    if kind == "constant":
        shown = ", ".join(f"{v:.4g}" for v in value)
        detail["value"] = [float(v) for v in value]
        return located(
            "extra_term",
            Text(
                f"The output adds a constant ({shown}) to the irradiance, whatever the coefficients are. The "
                "environment's light, ambient included, is all in the coefficients: remove the constant.",
                f"係数によらず、出力に定数 ({shown}) が足されています。環境の光は環境光も含めてすべて係数に"
                "入っているので、定数を取り除いてください。",
            ),
            pointers.additions(),
            detail,
        )
    detail["max"] = float(np.max(np.abs(value)))
    return located(
        "extra_term",
        Text(
            f"The output has a part that does not depend on the coefficients (up to {detail['max']:.3g}): "
            "with every coefficient 0 it must be 0. Remove what is added to kdiff * E.",
            f"出力に係数によらない部分があります（最大 {detail['max']:.3g}）。係数がすべて 0 なら出力も 0 の"
            "はずです。kdiff * E に足しているものを取り除いてください。",
        ),
        pointers.output_lines(),
        detail,
    )
