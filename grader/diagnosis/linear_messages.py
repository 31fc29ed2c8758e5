"""The words for what the transfer model found: the slide's terms, in both languages.

Each finding of `grader.linear_mistakes` becomes one diagnosis carrying the
reconstructed formula (the student's and the slide's, term by term) in
`detail["formula"]` and the student's lines (`line`, `lines`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from grader.diagnosis.linear_mistakes import (
    CONSTANT_OF,
    CONSTANT_VALUES,
    ChannelFinding,
    LinearAnalysis,
    TermFinding,
)
from grader.diagnosis.observed import located
from grader.diagnosis.pointers import Pointers
from grader.diagnosis.transfer import (
    CHANNEL_LETTERS,
    TERM_NAMES,
    TERM_TOLERANCE,
)
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.sh.slide import slide_weights
from grader.text import Text

Array = NDArray[np.float64]
CHANNELS = (Text("red", "赤"), Text("green", "緑"), Text("blue", "青"))
SLIDE_FORMULA = (
    "E(n) = k1·L22·(x²−y²) + k3·L20·z² + k4·L00 − k5·L20 + 2·k1·(L2-2·xy + L21·xz + L2-1·yz) "
    "+ 2·k2·(L11·x + L1-1·y + L10·z)"
)
SLIDE_TERMS = (
    "k4·L00", "2·k2·L1-1·y", "2·k2·L10·z", "2·k2·L11·x", "2·k1·L2-2·xy", "2·k1·L2-1·yz",
    "k3·L20·z² − k5·L20", "2·k1·L21·xz", "k1·L22·(x²−y²)",
)  # fmt: skip


def _channel_names(channels: Sequence[int]) -> Text:
    """The channels' names joined, as in "red and blue", "赤と青"."""
    return Text(" and ".join(CHANNELS[c].en for c in channels), "と".join(CHANNELS[c].ja for c in channels))


def _name(k: int) -> str:
    return f"sh[{k}] ({COEFFICIENT_NAMES[k]})"


def _poly(i: int) -> str:
    return "1" if i == 0 else TERM_NAMES[i]


def _written(weights: Array, suffix: str = "") -> str:
    parts = []
    for k in range(9):
        for i in np.flatnonzero(np.abs(weights[:, k]) > TERM_TOLERANCE):
            poly = "" if i == 0 else f"·{'(x²−y²)' if i == 8 else TERM_NAMES[i]}"
            parts.append(f"{weights[i, k]:+.4f}·{COEFFICIENT_NAMES[k]}{suffix}{poly}")
    text = " ".join(parts).lstrip("+") if parts else "0"
    return text.replace(" +", " + ").replace(" -", " − ")


def formula(analysis: LinearAnalysis, transfer: Array) -> dict[str, Any]:
    """The student's formula and the slide's, term by term (docs/grading.md)."""
    expected = slide_weights()
    terms: list[dict[str, Any]] = []
    if analysis.channels is None and analysis.uniform:
        measured = analysis.weights.mean(axis=0)
        student = f"E(n) = {_written(measured)}"
        blocks = [("rgb", "rgb", measured, expected)]
    else:
        student = "; ".join(
            f"E_{CHANNEL_LETTERS[o]}(n) = "
            + " + ".join(_written(transfer[:, o, :, i], f".{CHANNEL_LETTERS[i]}") for i in range(3)
                         if np.abs(transfer[:, o, :, i]).max() > TERM_TOLERANCE)
            for o in range(3)
        )  # fmt: skip
        blocks = [
            (CHANNEL_LETTERS[i], CHANNEL_LETTERS[o], transfer[:, o, :, i], expected * float(i == o))
            for o in range(3) for i in range(3)
        ]  # fmt: skip
    for channel_in, channel_out, measured, slide in blocks:
        for k in range(9):
            for i in range(9):
                s, m = float(slide[i, k]), float(measured[i, k])
                if abs(s) <= 1e-9 and abs(m) <= TERM_TOLERANCE:
                    continue
                status = (
                    "ok" if abs(m - s) <= TERM_TOLERANCE
                    else "missing" if abs(m) <= TERM_TOLERANCE
                    else "extra" if abs(s) <= 1e-9 else "wrong"
                )  # fmt: skip
                terms.append({
                    "coefficient": k, "name": COEFFICIENT_NAMES[k], "channel_in": channel_in,
                    "channel_out": channel_out, "term": _poly(i), "slide": s, "student": m, "status": status,
                })  # fmt: skip
    return {"slide": SLIDE_FORMULA, "student": student.replace("  ", " "), "terms": terms}


def _channel_text(finding: ChannelFinding) -> Text:
    c = np.round(finding.matrix, 3)
    if np.allclose(c, c.round()) and set(np.unique(c.round())) <= {0.0, 1.0}:
        picks = [int(np.argmax(row)) if row.max() > 0 else None for row in c.round()]
        zero = [o for o, p in enumerate(picks) if p is None]
        if zero:
            names = _channel_names(zero)
            return Text(f"the {names.en} channel is always 0", f"{names.ja}のチャンネルが常に 0 です")
        if len(set(picks)) == 1:
            p = picks[0]
            assert p is not None
            return Text(
                f"every channel is computed from the {CHANNELS[p].en} components of the coefficients",
                f"すべてのチャンネルが係数の{CHANNELS[p].ja}の成分から計算されています",
            )
        moved = [o for o, p in enumerate(picks) if p != o]
        if len(moved) == 1:
            o, p = moved[0], picks[moved[0]]
            assert p is not None
            return Text(
                f"the {CHANNELS[o].en} channel is computed from the {CHANNELS[p].en} components of "
                "the coefficients",
                f"{CHANNELS[o].ja}のチャンネルが係数の{CHANNELS[p].ja}の成分から計算されています",
            )
        if len(moved) == 2 and sorted(p for p in picks if p is not None) == [0, 1, 2]:
            a, b = moved
            return Text(
                f"the {CHANNELS[a].en} and {CHANNELS[b].en} channels are swapped",
                f"{CHANNELS[a].ja}と{CHANNELS[b].ja}のチャンネルが入れ替わっています",
            )
        moves = [(CHANNELS[o], CHANNELS[p]) for o, p in enumerate(picks) if p is not None]
        pairs = Text(
            ", ".join(f"{to.en} takes {source.en}" for to, source in moves),
            "、".join(f"{to.ja}に{source.ja}" for to, source in moves),
        )
        return Text(f"the channels are moved: {pairs.en}", f"チャンネルがずれています（{pairs.ja}）")
    if np.allclose(c, c[0:1]):
        grey = " + ".join(f"{c[0, i]:.3g}·{CHANNELS[i].en}" for i in range(3) if c[0, i])
        return Text(
            f"every channel is the same grey value {grey} of the coefficients' channels",
            f"すべてのチャンネルが係数のチャンネルの同じ灰色の値 {grey} になっています",
        )
    rows = "; ".join(
        f"{CHANNELS[o].en} = " + " + ".join(f"{c[o, i]:.3g}·{CHANNELS[i].en}" for i in range(3) if c[o, i])
        for o in range(3)
    )
    return Text(f"the channels are mixed ({rows})", f"チャンネルが混ざっています（{rows}）")


def channel_diagnosis(analysis: LinearAnalysis, transfer: Array, pointers: Pointers) -> Diagnosis:
    finding = analysis.channels
    assert finding is not None
    what = _channel_text(finding)
    every = finding.coefficients == tuple(range(9))
    whose = Text("", "")
    if not every:
        named = [_name(k) for k in finding.coefficients]
        whose = Text(" for " + ", ".join(named), "（" + "、".join(named) + "）")
    said = Text(
        f"The colour channels are mixed up{whose.en}: {what.en}. Each channel of E(n) must use the same "
        "channel of every coefficient: compute with the vec3 values (sh[k] * x), with no swizzle "
        "such as .bgr or .r.",
        f"色のチャンネルが正しくありません{whose.ja}: {what.ja}。E(n) の各チャンネルには各係数の同じ"
        "チャンネルを使います。vec3 のまま (sh[k] * x) 計算し、.bgr や .r のような成分の指定をしないで"
        "ください。",
    )
    return located(
        "channel_mismatch",
        said,
        pointers.channels(finding.coefficients),
        {
            "kind": "channels",
            "matrix": finding.matrix.round(4).tolist(),
            "coefficients": list(finding.coefficients),
            "formula": formula(analysis, transfer),
        },
    )


def scale_diagnosis(
    analysis: LinearAnalysis, transfer: Array, pointers: Pointers, kdiff: Array, added: bool = False
) -> Diagnosis:
    """The output a multiple of the expected one; `added`: a constant is added to it too,
    so only the part that follows the coefficients is that multiple."""
    assert analysis.scale is not None
    factor = float(np.mean(analysis.scale))
    hint = Text("", "")
    if abs(factor - 1.0 / float(np.mean(kdiff))) < 1e-3:
        hint = Text(
            " That is 1/kdiff: multiply the irradiance by kdiff.",
            "これは 1/kdiff です。放射照度に kdiff を掛けてください。",
        )
    elif abs(factor - float(np.mean(kdiff))) < 1e-3:
        hint = Text(
            " That is kdiff: kdiff is multiplied twice.", "これは kdiff です。kdiff を 2 回掛けています。"
        )
    times = (
        Text(
            f"Apart from the constant added, the output follows the coefficients {factor:.4g} times as "
            "strongly as expected.",
            f"足されている定数を除くと、出力は係数に対して期待の {factor:.4g} 倍の強さで変化しています。",
        )
        if added
        else Text(
            f"The output is {factor:.4g} times the expected value.",
            f"出力が期待値の {factor:.4g} 倍になっています。",
        )
    )
    return located(
        "scale",
        times + hint,
        pointers.output_lines(),
        {
            "factor": factor,
            "factors": analysis.scale.round(6).tolist(),
            "formula": formula(analysis, transfer),
        },
    )


def term_diagnoses(analysis: LinearAnalysis, transfer: Array, pointers: Pointers) -> list[Diagnosis]:
    shown = formula(analysis, transfer)
    return [_term(f, analysis.weights, shown, pointers) for f in analysis.terms]


def _in_channels(finding: TermFinding) -> Text:
    if finding.channels == (0, 1, 2):
        return Text("", "")
    names = _channel_names(finding.channels)
    return Text(f"In the {names.en} channel: ", f"{names.ja}のチャンネルで: ")


def _term(finding: TermFinding, weights: Array, shown: dict[str, Any], pointers: Pointers) -> Diagnosis:
    said, lines = _term_words(finding, weights[finding.channels[0]], pointers)
    detail: dict[str, Any] = {
        "kind": finding.kind, "coefficients": list(finding.coefficients), "formula": shown,
        "coefficient": finding.coefficients[0],
        "measured": [float(v) for v in weights[finding.channels[0]][:, finding.coefficients[0]]],
        "expected": [float(v) for v in slide_weights()[:, finding.coefficients[0]]],
        "channels": [CHANNEL_LETTERS[c] for c in finding.channels],
    }  # fmt: skip
    if finding.constant:
        detail["constant"] = finding.constant
    if finding.factor is not None:
        detail["factor"] = finding.factor
    return located("term_mismatch", _in_channels(finding) + said, lines, detail)


def _term_words(finding: TermFinding, measured: Array, pointers: Pointers) -> tuple[Text, list[int]]:
    k = finding.coefficients[0]
    lines = pointers.coefficient(*finding.coefficients)
    term = SLIDE_TERMS[k]
    if finding.kind == "constant":
        return _constant_words(finding, pointers)
    if finding.kind == "shifted":
        off = "sh[k+1]" if (finding.factor or 1) > 0 else "sh[k-1]"
        return (
            Text(
                f"The coefficients are read one index off: {off} is used where the slide has L_k (the "
                "coefficients are sh[0] = L00 to sh[8] = L22, indices from 0).",
                f"係数の添字が 1 つずれています。L_k に {off} を使っています（係数は sh[0] = L00 から "
                "sh[8] = L22 で、添字は 0 から始まります）。",
            ),
            pointers.coefficient(*range(10)),
        )
    if finding.kind == "missing":
        group = [j for j in range(9) if CONSTANT_OF.get((_main(j), j), ("", 0))[0] == _constant(k)]
        return (
            Text(
                f"The term {term} is missing: {_name(k)} is not used (it has no effect).",
                f"項 {term} がありません。{_name(k)} が使われていません（効果がありません）。",
            ),
            lines or pointers.coefficient(*group) or pointers.any_coefficient(),
        )
    if finding.kind == "swapped":
        a, b = finding.coefficients
        return (
            Text(
                f"{COEFFICIENT_NAMES[a]} and {COEFFICIENT_NAMES[b]} are swapped: sh[{a}] drives "
                f"{_poly(_main(b))} and sh[{b}] drives {_poly(_main(a))}. On the slide, {SLIDE_TERMS[a]} and "
                f"{SLIDE_TERMS[b]}.",
                f"{COEFFICIENT_NAMES[a]} と {COEFFICIENT_NAMES[b]} が入れ替わっています。sh[{a}] が "
                f"{_poly(_main(b))} に、sh[{b}] が {_poly(_main(a))} に掛かっています。スライドでは "
                f"{SLIDE_TERMS[a]} と {SLIDE_TERMS[b]} です。",
            ),
            lines,
        )
    if finding.kind == "wrong_term":
        other = _poly(finding.drives[0])
        return (
            Text(
                f"{_name(k)} drives the {other} term instead of the {_poly(_main(k))} term: "
                f"the slide has {term}.",
                f"{_name(k)} が {_poly(_main(k))} の項ではなく {other} の項に掛かっています。"
                f"スライドでは {term} です。",
            ),
            lines,
        )
    if finding.kind in ("k5_missing", "k5_sign", "k3_missing"):
        constant = "k3" if finding.kind == "k3_missing" else "k5"
        divided = [n for n in pointers.constant(constant, ()) if n not in lines]
        return _l20_words(finding.kind, divided[:1] + lines if finding.kind == "k3_missing" else lines)
    if finding.kind == "factor" and finding.factor is not None:
        return _factor_words(k, finding.factor, term), lines
    shown = _written(_column(measured, k))
    return (
        Text(
            f"{_name(k)}: in your shader it adds {shown} to E(n) (before kdiff); the slide adds {term}.",
            f"{_name(k)}: あなたのシェーダでは E(n) に {shown} を加えています（kdiff の前）。"
            f"スライドでは {term} です。",
        ),
        lines,
    )


def _column(measured: Array, k: int) -> Array:
    out = np.zeros_like(measured)
    out[:, k] = measured[:, k]
    return out


def _main(k: int) -> int:
    w = slide_weights()[:, k].copy()
    if k == 6:
        w[0] = 0
    return int(np.argmax(np.abs(w)))


def _constant(k: int) -> str:
    return CONSTANT_OF[(_main(k), k)][0]


def _factor_words(k: int, factor: float, term: str) -> Text:
    doubled = CONSTANT_OF.get((_main(k), k), ("", 1.0))[1] == 2.0
    if abs(factor - 0.5) <= 0.02 and doubled:
        return Text(
            f"The factor 2 of the term {term} is missing ({_name(k)}).",
            f"項 {term} の係数 2 が抜けています（{_name(k)}）。",
        )
    if abs(factor + 1) <= 0.02:
        return Text(
            f"The sign of the term {term} is wrong ({_name(k)}).",
            f"項 {term} の符号が逆です（{_name(k)}）。",
        )
    return Text(
        f"The term {term} has {factor:.4g} times the slide's weight ({_name(k)}): check its constant.",
        f"項 {term} の重みがスライドの {factor:.4g} 倍です（{_name(k)}）。定数を確認してください。",
    )


def _constant_words(finding: TermFinding, pointers: Pointers) -> tuple[Text, list[int]]:
    name, factor = finding.constant or "k?", finding.factor or 0.0
    value = CONSTANT_VALUES.get(name, 0.0)
    which = ", ".join(COEFFICIENT_NAMES[k] for k in finding.coefficients)
    lines = pointers.constant(name, finding.coefficients)
    doubled = all(CONSTANT_OF[(_main(k), k)][1] == 2.0 for k in finding.coefficients)
    if abs(factor - 0.5) <= 0.02 and doubled:
        terms = ", ".join(SLIDE_TERMS[k] for k in finding.coefficients)
        return (
            Text(
                f"The factor 2 of the terms {terms} is missing (or {name} is half its value, "
                f"{0.5 * value:.6g}).",
                f"項 {terms} の係数 2 が抜けています（または {name} が半分の {0.5 * value:.6g} です）。",
            ),
            lines,
        )
    if abs(factor) <= 0.02:
        return (
            Text(
                f"{name} is 0: every term with {name} ({which}) is missing. Check for an integer division: "
                f"in GLSL 1/4 is 0 and 2/3 is 0; write 1.0/4.0.",
                f"{name} が 0 です。{name} を含む項 ({which}) がすべてありません。"
                "整数の割り算を確認してください。"
                "GLSL では 1/4 も 2/3 も 0 です。1.0/4.0 と書いてください。",
            ),
            lines,
        )
    return (
        Text(
            f"{name} is {factor * value:.6g} instead of {value} ({factor:.4g} times) in every term with it "
            f"({which}).",
            f"{name} が {value} ではなく {factor * value:.6g}（{factor:.4g} 倍）です（{which} の項）。",
        ),
        lines,
    )


def _l20_words(kind: str, lines: list[int]) -> tuple[Text, list[int]]:
    words = {
        "k5_missing": Text("The term −k5·L20 is missing (sh[6]).", "項 −k5·L20 がありません (sh[6])。"),
        "k5_sign": Text(
            "The term −k5·L20 has the wrong sign: it must be − k5·L20, not + k5·L20 (sh[6]).",
            "項 −k5·L20 の符号が逆です。+ k5·L20 ではなく − k5·L20 です (sh[6])。",
        ),
        "k3_missing": Text(
            "The term k3·L20·z² is missing (sh[6]); if k3 is computed, check for an integer division.",
            "項 k3·L20·z² がありません (sh[6])。k3 を計算しているなら整数の割り算を確認してください。",
        ),
    }
    return words[kind], lines
