"""Diagnosis = measurement + reading: the measured findings checked against the program.

The transfer model says what the shader computes; `grader.source.reading` says which
expression computes it.  Each measured diagnosis is given the expression(s) it is
about (`detail["expressions"]`, each on the line the diagnosis points at), and where
the program contradicts the cause a measurement alone would state, the program decides:

* a constant measured as 0 (`k2 is 0`) whose value in the program is right: its
  terms are computed but not added to the output, or (where the program says
  neither) "one of these" with each line;
* the output assigned before terms are added to what it reads: the terms after it;
* no measured cause, and the program's constants are the slide's rounded: the
  constants; or its normal is not made from `nv`: the normal's expression.

Loaded with `grader.diagnosis.explain`, for failing grades only.
"""

from __future__ import annotations

import re
from dataclasses import replace
from typing import Any

from grader.diagnosis.observed import located
from grader.diagnosis.pointers import Pointers
from grader.report import Diagnosis
from grader.scenes.coefficients import COEFFICIENT_NAMES
from grader.sh.slide import K1, K2, K3, K4, K5
from grader.source.reading import Reading, Term, Write, read_program
from grader.text import Text

# The slide's term(s) of each coefficient: (polynomial as the reader writes it, weight).
SLIDE_TERMS: dict[int, tuple[tuple[str, float], ...]] = {
    0: (("", K4),), 1: (("y", 2 * K2),), 2: (("z", 2 * K2),), 3: (("x", 2 * K2),),
    4: (("xy", 2 * K1),), 5: (("yz", 2 * K1),), 6: (("zz", K3), ("", -K5)),
    7: (("xz", 2 * K1),), 8: (("xx-yy", K1),),
}  # fmt: skip
SLIDE_CONSTANTS = {"k1": K1, "k2": K2, "k3": K3, "k4": K4, "k5": K5}
# The values a student writes as constants: k1..k5 and the doubled 2·k1, 2·k2.
_SLIDE_VALUES = [(m * v, n if m == 1.0 else f"2·{n}") for n, v in SLIDE_CONSTANTS.items() for m in (1.0, 2.0)]
# A weight the program writes agrees with the slide's to this relative error: the
# slide prints six digits (1e-6); two or three digits are 1e-3 to 1e-2 off.
DIGITS_MATCH = 5e-5
# How far a rounded constant may be from the slide's and still be read as that constant.
ROUNDED_RANGE = 0.03


def read_into(found: list[Diagnosis], pointers: Pointers) -> list[Diagnosis]:
    """The measured diagnoses, decided and located by the program where it can."""
    try:
        reading = read_program(pointers.text, pointers.uniform, pointers.output)
    except RecursionError:  # a pathologically nested source: the measurement stands alone
        return found
    early = _assigned_early(found, reading)
    if early is not None:
        return [early]
    decided: list[Diagnosis] = []
    for d in found:
        decided += _decided(d, reading, pointers)
    if all(d.code == "wrong_output" for d in decided):
        read = _rounded(reading) or _normal(reading)
        if read is not None:
            decided = [read]
    return [_named(d, reading) for d in decided]


def _expression(line: int, text: str) -> dict[str, Any]:
    return {"line": line, "text": re.sub(r"\s+", " ", text).strip()}


def _assigned_early(found: list[Diagnosis], reading: Reading) -> Diagnosis | None:
    """The output written before terms are added to what it reads (a fact of the
    program; the numbers only show what the missing terms cost)."""
    if not reading.late or not reading.outputs or any(d.code in ("nonlinear", "clamped") for d in found):
        return None
    late_terms = [t for t in reading.terms if any(_in(t, w) for w in reading.late)]
    if not late_terms:
        return None
    output = reading.outputs[-1]
    lines = sorted({w.line for w in reading.late})
    variables = sorted({w.variable for w in reading.late})
    named = _lines(lines)
    text = Text(
        f"'{output.text}' (line {output.line}) is assigned before the terms on {named.en} are added to "
        f"{', '.join(variables)}: the output never gets them (GLSL runs the statements in order). "
        f"Move the assignment to {output.variable} after the last term.",
        f"'{output.text}'（{output.line} 行目）が、{named.ja}で {', '.join(variables)} に項を足す前に"
        f"代入されています。出力にはその項が入りません（GLSL は文を順に実行します）。"
        f"{output.variable} への代入を最後の項の後に移してください。",
    )
    detail = {
        "kind": "assigned_early",
        "coefficients": sorted({t.index for t in late_terms}),
        "expressions": [_expression(output.line, output.text)]
        + [_expression(w.line, w.text) for w in reading.late],
    }
    return located("term_mismatch", text, [output.line, *lines], detail)


def _lines(numbers: list[int]) -> Text:
    """"line 3, line 5" in both languages."""
    return Text(", ".join(f"line {n}" for n in numbers), "、".join(f"{n} 行目" for n in numbers))


def _in(term: Term, write: Write) -> bool:
    return term.target == write.variable and write.line <= term.line <= max(write.line, write.end_line)


def _decided(d: Diagnosis, reading: Reading, pointers: Pointers) -> list[Diagnosis]:
    if d.code == "channel_mismatch" and reading.swizzles:
        picked = [w.line for w in reading.swizzles]
        if d.line not in picked:  # the components are picked there, not where the output is written
            ordered = list(dict.fromkeys(picked + list(d.lines)))
            return [replace(d, line=ordered[0], lines=tuple(ordered))]
    if d.code != "term_mismatch":
        return [d]
    kind = d.detail.get("kind")
    coefficients = [int(k) for k in d.detail.get("coefficients", [])]
    if kind == "constant" and abs(float(d.detail.get("factor", 1.0))) <= 0.02:
        return [_zero_constant(d, reading, coefficients)]
    if kind == "missing":
        unsummed = _not_added(reading, coefficients)
        if unsummed:
            return [_not_added_diagnosis(d, unsummed, reading)]
    wrong = [t for k in coefficients for t in reading.terms_of(k) if not _slide_term(t)]
    if wrong and kind in ("wrong_term", "swapped", "other", "factor", "shifted"):
        lines = [t.line for t in wrong]
        ordered = lines + [n for n in d.lines if n not in lines]
        return [replace(d, line=ordered[0], lines=tuple(dict.fromkeys(ordered)))]
    return [d]


def _slide_term(term: Term) -> bool:
    """Whether a term the program writes is one of the slide's, to its six digits."""
    if term.axes is None or term.weight is None:
        return True  # not read: not blamed
    return any(
        term.axes == axes and abs(term.weight - weight) <= DIGITS_MATCH * abs(weight)
        for axes, weight in SLIDE_TERMS.get(term.index, ())
    )


def _not_added(reading: Reading, coefficients: list[int]) -> list[Term]:
    """The terms of `coefficients`, when every one of them is written and none reaches the output."""
    terms = [t for k in coefficients for t in reading.terms_of(k)]
    if not terms or any(t.summed for t in terms) or not all(reading.terms_of(k) for k in coefficients):
        return []
    return terms


def _not_added_diagnosis(d: Diagnosis, terms: list[Term], reading: Reading) -> Diagnosis:
    targets = sorted({t.target for t in terms if t.target})
    lines = list(dict.fromkeys(t.line for t in terms))
    where = _lines(lines)
    names = ", ".join(COEFFICIENT_NAMES[k] for k in sorted({t.index for t in terms}))
    into = "', '".join(targets) or "?"
    text = Text(
        f"The terms of {names} are computed ({where.en}, into '{into}') but never added to the output: "
        f"'{into}' is not used in what {reading.outputs[-1].variable if reading.outputs else 'idiff'} is "
        "computed from. Add it to the sum.",
        f"{names} の項を計算していますが（{where.ja}、'{into}'）、出力に足されていません。"
        f"'{into}' が出力の計算に使われていません。和に加えてください。",
    )
    detail = {
        **d.detail,
        "kind": "not_added",
        "expressions": [_expression(t.line, t.text) for t in terms],
    }
    output_lines = [w.line for w in reading.outputs]
    return located("term_mismatch", text, lines + [n for n in output_lines if n not in lines], detail)


def _constant_named(reading: Reading, name: str) -> list[Write]:
    digit = name[-1]
    found = []
    for letter in "kKcC":
        constant = reading.constants.get(f"{letter}{digit}")
        if constant is not None:
            found.append(Write(constant.name, constant.line, constant.text))
    return found


def _zero_constant(d: Diagnosis, reading: Reading, coefficients: list[int]) -> Diagnosis:
    """`k is 0` measured: the program says whether k is 0, or its terms are not added."""
    name = str(d.detail.get("constant", "k?"))
    unsummed = _not_added(reading, coefficients)
    if unsummed:
        return _not_added_diagnosis(d, unsummed, reading)
    defined = [(w, reading.constants[w.variable].value) for w in _constant_named(reading, name)]
    zero = [w for w, value in defined if value is not None and abs(value) <= 1e-6]
    if zero:  # the program agrees: the constant is 0 where it is defined
        return replace(d, detail={**d.detail, "expressions": [_expression(w.line, w.text) for w in zero]})
    terms = [t for k in coefficients for t in reading.terms_of(k)]
    zero_terms = [t for t in terms if t.weight is not None and abs(t.weight) <= 1e-6]
    if zero_terms:
        return _zero_terms(d, zero_terms)
    candidates = [(w.line, w.text) for w, _ in defined] + [(t.line, t.text) for t in terms]
    if not candidates:
        return d
    where = "; ".join(f"line {n}: {text}" for n, text in candidates)
    right = [w for w, value in defined if value is not None and abs(value - SLIDE_CONSTANTS[name]) <= 1e-4]
    said = (
        Text(
            f"{name} is right where it is defined ({right[0].text}), so o",
            f"{name} の定義（{right[0].text}）は正しく、",
        )
        if right
        else Text("O", "")
    )
    which = ", ".join(COEFFICIENT_NAMES[k] for k in coefficients)
    text = Text(
        f"Every term with {name} ({which}) has no effect on the output. {said.en}ne of these is "
        f"wrong: {where}. Check that {name} is not 0 there (an integer division: 1/2 is 0 in GLSL) and "
        "that these terms reach the output.",
        f"{name} を含む項 ({which}) がすべて出力に効いていません。{said.ja}次のどれかが誤りです: {where}。"
        f"そこで {name} が 0 になっていないか（整数の割り算: GLSL では 1/2 は 0）、これらの項が出力に"
        "届いているかを確認してください。",
    )
    detail = {**d.detail, "kind": "one_of", "expressions": [_expression(n, t) for n, t in candidates]}
    return located("term_mismatch", text, [n for n, _ in candidates], detail)


def _zero_terms(d: Diagnosis, terms: list[Term]) -> Diagnosis:
    where = "; ".join(f"line {t.line}: {t.text}" for t in terms)
    text = Text(
        f"These terms are multiplied by 0: {where}. Check their factors for an integer division: in "
        "GLSL 1/2 and 2/3 are 0; write 1.0/2.0.",
        f"次の項に 0 が掛かっています: {where}。係数に整数の割り算がないか確認してください。"
        "GLSL では 1/2 も 2/3 も 0 です。1.0/2.0 と書いてください。",
    )
    detail = {**d.detail, "kind": "zero_factor", "expressions": [_expression(t.line, t.text) for t in terms]}
    return located("term_mismatch", text, list(dict.fromkeys(t.line for t in terms)), detail)


def _rounded(reading: Reading) -> Diagnosis | None:
    """Constants within a few percent of the slide's, but not to its six digits."""
    named: list[tuple[Write, str, float]] = []
    for constant in reading.constants.values():
        if constant.value is None:
            continue
        value = constant.value
        slide, label = min(_SLIDE_VALUES, key=lambda pair: abs(value - pair[0]))
        if DIGITS_MATCH * slide < abs(constant.value - slide) <= ROUNDED_RANGE * slide:
            named.append((Write(constant.name, constant.line, constant.text), label, slide))
    used = {w.variable for w, _, _ in named}
    inline = [] if named else [
        t for t in reading.terms
        if t.summed and not _slide_term(t) and t.axes is not None and t.weight is not None
        and not (used & set(re.findall(r"\w+", t.text)))
        and any(t.axes == a and abs(t.weight - w) <= ROUNDED_RANGE * abs(w) for a, w in SLIDE_TERMS[t.index])
    ]  # fmt: skip
    if not named and not inline:
        return None
    parts = [(w.line, w.text, f"{label} = {slide:.6g}") for w, label, slide in named] + [
        (t.line, t.text, f"{_slide_weight(t):.6g}") for t in inline
    ]
    listed = "; ".join(f"line {n}: {text} (the slide: {slide})" for n, text, slide in parts)
    text = Text(
        f"These constants are rounded: {listed}. The grading compares to the slide's formula to about "
        "1e-3: write the constants with the slide's six digits.",
        f"次の定数が丸められています: {listed}。採点はスライドの式と 1e-3 程度まで比べます。"
        "スライドの 6 桁で定数を書いてください。",
    )
    detail = {"kind": "rounded", "expressions": [_expression(n, t) for n, t, _ in parts]}
    return located("term_mismatch", text, list(dict.fromkeys(n for n, _, _ in parts)), detail)


def _slide_weight(term: Term) -> float:
    return next(w for a, w in SLIDE_TERMS[term.index] if a == term.axes)


_NOT_NORMALS = (
    (re.compile(r"\breflect\s*\("), Text("the reflection vector", "反射ベクトル")),
    (re.compile(r"\brefract\s*\("), Text("the refraction vector", "屈折ベクトル")),
    (re.compile(r"\bpv\b"), Text("the vertex position pv", "頂点の位置 pv")),
)


def _normal(reading: Reading) -> Diagnosis | None:
    """The vector whose x, y, z the terms use, when the program makes it from something
    other than the normal attribute."""
    normal = reading.normal
    if normal is None:
        return None
    what = next((t for pattern, t in _NOT_NORMALS if pattern.search(normal.text)), None)
    if what is None:
        if re.search(r"\bnv\b", normal.text):
            return None
        what = Text(f"'{normal.text}'", f"'{normal.text}'")
    text = Text(
        f"Your formula's x, y, z are the components of {normal.variable}, made on line {normal.line} as "
        f"'{normal.text}': that is {what.en}, not the surface normal. Use the unit eye-space normal "
        "n = normalize((mg * nv).xyz).",
        f"式の x, y, z は {normal.line} 行目で '{normal.text}' として作った {normal.variable} の成分です。"
        f"これは{what.ja}で、面の法線ではありません。視点座標系の単位法線 n = normalize((mg * nv).xyz) を"
        "使ってください。",
    )
    detail = {
        "kind": "program_normal",
        "vector": normal.text,
        "expressions": [_expression(normal.line, normal.text)],
    }
    return located("normal_vector", text, [normal.line], detail)


def _named(d: Diagnosis, reading: Reading) -> Diagnosis:
    """The diagnosis with the expression(s) on its line that it is about."""
    if d.severity != "error" or d.line is None or "expressions" in d.detail:
        return d
    expressions = [e for e in _about(d, reading) if e["line"] == d.line]
    if not expressions:
        return d
    return replace(d, detail={**d.detail, "expressions": expressions})


def _about(d: Diagnosis, reading: Reading) -> list[dict[str, Any]]:
    """What on the program a diagnosis of this code is about, wherever it is."""
    coefficients = [int(k) for k in d.detail.get("coefficients", [])]
    if d.code == "term_mismatch" and d.detail.get("kind") == "constant":
        name = str(d.detail.get("constant", ""))
        found = [_expression(w.line, w.text) for w in _constant_named(reading, name)]
        return found + [_expression(t.line, t.text) for k in coefficients for t in reading.terms_of(k)]
    if d.code in ("term_mismatch", "uses_sh9"):
        indices = coefficients or ([9] if d.code == "uses_sh9" else [])
        return [_expression(t.line, t.text) for k in indices for t in reading.terms_of(k)]
    if d.code == "channel_mismatch":
        return [_expression(w.line, w.text) for w in reading.swizzles]
    if d.code in ("normal_vector", "normal_space"):
        return [_expression(w.line, w.text) for w in reading.normal_chain]
    if d.code in ("scale", "wrong_output", "template_unchanged", "ignores_sh", "extra_term", "nonlinear"):
        return [_expression(w.line, w.text) for w in reading.outputs]
    return []
