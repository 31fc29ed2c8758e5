"""Constants the measurement blames, checked against the program: a constant the
program defines right puts the blame on the terms written with it, or on the vector
they read; constants written with two or three digits are named as rounded."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.observed import located
from grader.diagnosis.program_terms import (
    DIGITS_MATCH,
    INT_DIVISION,
    MAX_NAMED,
    ROUNDED_RANGE,
    SLIDE_CONSTANTS,
    SLIDE_TERMS,
    SLIDE_VALUES,
    as_floats,
    constant_named,
    expression,
    is_slide,
    slide_term,
    slide_weight,
    uses_of,
)
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.source.number_macros import number_macros
from grader.source.reading import Reading, Term, Write
from grader.text import Text


def off_constant(d: Diagnosis, reading: Reading, coefficients: list[int], source: str = "") -> Diagnosis:
    """`k is f times` measured: the program says whether k is off where it is defined,
    or the terms carry the factor, or (the terms being the slide's) the vector they read."""
    name = str(d.detail.get("constant", "k?"))
    factor = float(d.detail.get("factor", 1.0))
    named = constant_named(reading, name) or _valued(reading, name, factor)
    named = named or _macro_valued(source, name, factor)
    defined = [
        w for w in named
        if w.variable[-1:] == name[-1] and w.variable in reading.constants and is_slide(reading, w, name)
    ]  # fmt: skip
    if not defined:
        if named:  # the program's own value is off: the measured statement stands, on its line
            lines = [w.line for w in named] + [n for n in d.lines if n not in {w.line for w in named}]
            detail = {**d.detail, "expressions": [expression(w.line, w.text) for w in named]}
            return replace(
                _in_own_name(d, name, named[0].variable), line=lines[0], lines=tuple(lines), detail=detail
            )
        return d
    terms = [t for k in coefficients for t in reading.terms_of(k)]
    constant = defined[0]
    which = ", ".join(COEFFICIENT_NAMES[k] for k in coefficients)
    if terms and all(t.weight is not None and t.axes is not None for t in terms):
        off = [t for t in terms if not slide_term(t)][:MAX_NAMED]
        if off:
            return _factor_in_terms(d, off, constant, which)
        vector = _vector_terms(d, terms, reading, constant, which)
        if vector is not None:
            return vector
    # k is right: where it is used beside the terms, the terms, the normal they read
    used = uses_of(reading, constant.variable, {t.line for t in terms} | {constant.line})
    candidates = [(w.line, w.text) for w in used] + [(t.line, t.text) for t in terms]
    candidates = (candidates + [(w.line, w.text) for w in reading.normal_chain])[:MAX_NAMED]
    where = "; ".join(f"line {n}: {text}" for n, text in candidates)
    text = Text(
        f"Every term with {name} ({which}) has {factor:.4g} times the slide's weight, and {name} is right "
        f"where it is defined ({constant.text}): one of these is wrong: {where}.",
        f"{name} を含む項 ({which}) の重みがスライドの {factor:.4g} 倍ですが、"
        f"{name} の定義（{constant.text}）は正しい値です。次のどれかが誤りです: {where}。",
    )
    detail = {**d.detail, "kind": "one_of", "expressions": [expression(n, t) for n, t in candidates]}
    return located("term_mismatch", text, list(dict.fromkeys(n for n, _ in candidates)), detail)


def _in_own_name(d: Diagnosis, name: str, own: str) -> Diagnosis:
    """`k1 is 0.492043 ...` said of the program's own constant by its name (`kB (the
    slide's k1) is ...`): never a name the program does not have."""
    if own == name:
        return d
    start = re.compile(rf"^{re.escape(name)}\b")
    said = d.text
    if own.lower() == name:  # `K1 is 0.492043 ...`: the same name, as the program spells it
        return d.with_text(Text(start.sub(own, said.en, count=1), start.sub(own, said.ja, count=1)))
    return d.with_text(
        Text(
            start.sub(f"{own} (the slide's {name})", said.en, count=1),
            start.sub(f"{own}（スライドの {name}）", said.ja, count=1),
        )
    )


def _valued(reading: Reading, name: str, factor: float) -> list[Write]:
    """The program's constants, whatever their names, whose value is the slide's `name`
    (or twice it) times the measured factor: where the program's k is."""
    found = []
    for constant in reading.constants.values():
        value = constant.value
        if value is None or factor == 0:
            continue
        for slide, label in SLIDE_VALUES:
            if label in (name, f"2·{name}") and abs(value / slide - factor) <= 1e-3 * abs(factor):
                found.append(Write(constant.name, constant.line, constant.text))
                break
    return found


def _macro_valued(source: str, name: str, factor: float) -> list[Write]:
    """The number macros whose value is the slide's `name` (or twice it) times the
    measured factor (`#define K1 0.492043` for k1 measured 1.147 times): the #define is
    where the program's k is off; a macro that is the slide's value is never named."""
    if "define" not in source or factor == 0:
        return []
    found = []
    for write, value in _defined(source):
        for slide, label in SLIDE_VALUES:
            if label in (name, f"2·{name}") and abs(value / slide - factor) <= 1e-3 * abs(factor):
                found.append(write)
                break
    return found


def _factor_in_terms(d: Diagnosis, off: list[Term], constant: Write, which: str) -> Diagnosis:
    """k is right, and the terms written with it have the measured factor: those terms."""
    name, factor = str(d.detail.get("constant", "k?")), float(d.detail.get("factor", 1.0))
    where = "; ".join(f"line {t.line}: {t.text}" for t in off)
    if abs(factor - 0.5) <= 0.02:
        said = Text("the factor 2 is missing in them", "その係数 2 が抜けています")
    else:
        said = Text(
            f"they have {factor:.4g} times the slide's weight", f"重みがスライドの {factor:.4g} 倍です"
        )
    text = Text(
        f"{name} is right ({constant.text}, line {constant.line}), but the terms with it ({which}) are not "
        f"the slide's: {said.en} ({where}). Write them as on the slide.",
        f"{name} は正しい値です（{constant.text}、{constant.line} 行目）が、{name} を含む項 ({which}) が"
        f"スライドと違います: {said.ja}（{where}）。スライドの通りに書いてください。",
    )
    detail = {**d.detail, "kind": "terms_factor", "expressions": [expression(t.line, t.text) for t in off]}
    return located("term_mismatch", text, list(dict.fromkeys(t.line for t in off)), detail)


def _vector_terms(
    d: Diagnosis, terms: list[Term], reading: Reading, constant: Write, which: str
) -> Diagnosis | None:
    """The terms are the slide's and k is right: the factor is the length of the vector
    whose components they read, when that is not the normal."""
    name, factor = str(d.detail.get("constant", "k?")), float(d.detail.get("factor", 1.0))
    # the normal: what the other coefficients' terms read (else the most read vector)
    others = [v for t in reading.terms if t.index not in {u.index for u in terms} for v in t.vectors]
    normal = max(set(others), key=others.count) if others else None
    normal = normal or (reading.normal.variable if reading.normal else None)
    vectors = sorted({v for t in terms for v in t.vectors} - set(others) - {normal}) if normal else []
    made = reading.writes_of(vectors)
    if not made or factor <= 0:
        return None
    length = factor**0.5 if name in ("k1", "k3") else factor
    places = "; ".join(f"line {w.line}: {w.text}" for w in made)
    text = Text(
        f"The terms with {name} ({which}) have {factor:.4g} times the slide's weight, but {name} is right "
        f"({constant.text}, line {constant.line}): they read the components of {', '.join(vectors)}, not of "
        f"the normal {normal} ({places}), a vector of length {length:.3g}. Use the unit eye-space normal "
        "n = normalize((mg * nv).xyz) in every term.",
        f"{name} を含む項 ({which}) の重みがスライドの {factor:.4g} 倍ですが、{name} は正しい値です"
        f"（{constant.text}、{constant.line} 行目）。これらの項は法線 {normal} ではなく "
        f"{', '.join(vectors)} の成分を使っています（{places}）。その長さは {length:.3g} です。"
        "すべての項で視点座標系の単位法線 n = normalize((mg * nv).xyz) を使ってください。",
    )
    named = [expression(w.line, w.text) for w in made] + [expression(t.line, t.text) for t in terms]
    detail = {**d.detail, "kind": "vector_terms", "vectors": vectors, "expressions": named}
    lines = list(dict.fromkeys([w.line for w in made] + [t.line for t in terms]))
    return located("normal_vector", text, lines, detail)


def off_constants(reading: Reading, terms: list[Term], source: str = "") -> list[tuple[Write, float, str]]:
    """The constants a wrong term is written with (named k1..k5 or not, `const`, a local
    `float` or a `#define`) whose value is not the slide's, and whose ratio to a slide
    constant is the term's: the term is right, the constant's value is not (a transposed
    `#define K3 0.473125`); each with its value and the slide constant it stands for."""
    macros = _defined(source) if "define" in source else []
    written = [
        (Write(c.name, c.line, c.text), c.value) for c in reading.constants.values() if c.value is not None
    ] + macros
    rows = source.split("\n")
    found: list[tuple[Write, float, str]] = []
    for term in terms:
        slide = [w for a, w in SLIDE_TERMS.get(term.index, ()) if a == term.axes]
        if term.weight is None or not slide or term.weight == 0:
            continue
        ratio, names = term.weight / slide[0], set(re.findall(r"[A-Za-z_]\w*", term.text))
        if macros:  # a macro's name is on the student's line, its expansion in the term's text
            names |= set(re.findall(r"[A-Za-z_]\w*", rows[term.line - 1] if term.line <= len(rows) else ""))
        for write, value in written:
            literal = re.search(rf"(?<![\w.]){re.escape(f'{value:g}')}", term.text)
            if write.variable not in names and not literal:
                continue  # not in the term
            meant = [k for k, v in SLIDE_CONSTANTS.items() if abs(value / v - ratio) <= 1e-3 * abs(ratio)]
            if any(abs(value - v) <= DIGITS_MATCH * v for v, _ in SLIDE_VALUES):
                # a slide value itself: its name is what is wrong (`2.0 * k1` for k2), unless the
                # name says the constant it is off from (`k4 = sqrt(PI)` is 2·k4, not k4)
                own = _slide_name(write.variable)
                off = own in meant and abs(value - SLIDE_CONSTANTS[own]) > DIGITS_MATCH * value
                meant = [own] if off else []
            if meant:
                found.append((write, value, meant[0]))
    return list(dict.fromkeys(found))


def _slide_name(name: str) -> str:
    """The slide constant a program's name says (`k4`, `K4`, `c4`), else ""."""
    match = re.fullmatch(r"[kKcC]_?([1-5])", name)
    return f"k{match.group(1)}" if match else ""


def _defined(text: str) -> list[tuple[Write, float]]:
    """The float macros a source defines and uses (`#define K4 0.89`, `#define K4
    (sqrt(PI) / 2.0)`), with their values: the reader sees only their uses' values."""
    return [(Write(m.name, m.line, m.text), m.value) for m in number_macros(text) if not m.integer]


def _off(item: tuple[Write, str, float], values: list[tuple[Write, float]], text: str) -> float:
    """How far a rounded constant is from the slide's, relatively."""
    write, _, slide = item
    every = values + (_defined(text) if "define" in text else [])
    value = next((v for w, v in every if w == write), slide)
    return abs(value - slide) / slide


def rounded(reading: Reading, source: str = "") -> Diagnosis | None:
    """Constants within a few percent of the slide's, but not to its six digits."""
    named: list[tuple[Write, str, float]] = []
    values = [
        (Write(c.name, c.line, c.text), c.value) for c in reading.constants.values() if c.value is not None
    ]
    for write, value in values + (_defined(source) if "define" in source else []):
        slide, label = min(SLIDE_VALUES, key=lambda pair: abs(value - pair[0]))
        if DIGITS_MATCH * slide < abs(value - slide) <= ROUNDED_RANGE * slide:
            named.append((write, label, slide))
    named.sort(key=lambda item: -_off(item, values, source))
    used = {w.variable for w, _, _ in named}
    inline = [] if named else [
        t for t in reading.terms
        if t.summed and not slide_term(t) and t.axes is not None and t.weight is not None
        and not (used & set(re.findall(r"\w+", t.text)))
        and any(t.axes == a and abs(t.weight - w) <= ROUNDED_RANGE * abs(w) for a, w in SLIDE_TERMS[t.index])
    ]  # fmt: skip
    if not named and not inline:
        return None
    parts = [(w.line, w.text, f"{label} = {slide:.6g}") for w, label, slide in named] + [
        (t.line, t.text, f"{slide_weight(t):.6g}") for t in inline
    ]
    listed = "; ".join(f"line {n}: {text} (the slide: {slide})" for n, text, slide in parts)
    text = Text(
        f"These constants are rounded: {listed}. The grading compares to the slide's formula to about "
        "1e-3: write the constants with the slide's six digits.",
        f"次の定数が丸められています: {listed}。採点はスライドの式と 1e-3 程度まで比べます。"
        "スライドの 6 桁で定数を書いてください。",
    )
    detail = {"kind": "rounded", "expressions": [expression(n, t) for n, t, _ in parts]}
    return located("term_mismatch", text, list(dict.fromkeys(n for n, _, _ in parts)), detail)


def divided_to_zero(d: Diagnosis, reading: Reading, coefficients: list[int]) -> Diagnosis | None:
    """`k1 is 0` measured where the program has no k1 (`float a2 = 1 / 4 * pi;` in the
    Y_lm form): its own constants that an integer division makes 0 and that it uses, by
    their names, on the line where each is defined, never a name it does not have."""
    zeros = [
        c for c in reading.constants.values()
        if c.integer_division and c.value is not None and abs(c.value) <= 1e-9
        and uses_of(reading, c.name, {c.line})
    ]  # fmt: skip
    if not zeros:
        return None
    first = zeros[0]
    found = INT_DIVISION.search(first.text)
    division = found.group(0) if found else "1/2"
    used = uses_of(reading, first.name, {c.line for c in zeros})[: MAX_NAMED - len(zeros)]
    parts = [(c.line, c.text) for c in zeros] + [(w.line, w.text) for w in used]
    which = ", ".join(COEFFICIENT_NAMES[k] for k in coefficients)
    where = "; ".join(f"line {n}: {text}" for n, text in parts)
    text = Text(
        f"{first.name} is 0 (line {first.line}: {first.text}): {division} is an integer division, 0 in GLSL "
        f"(1/2 and 2/3 are 0 too), so the terms of {which} have no effect on the output ({where}). "
        f"Write {as_floats(division)}.",
        f"{first.name} が 0 です（{first.line} 行目: {first.text}）。{division} は整数の割り算で、GLSL では "
        f"0 です（1/2 も 2/3 も 0）。そのため {which} の項が出力に効いていません（{where}）。"
        f"{as_floats(division)} と書いてください。",
    )
    detail = {
        **d.detail, "kind": "zero_factor", "coefficients": coefficients, "zero_constant": first.name,
        "expressions": [expression(n, t) for n, t in parts],
    }  # fmt: skip
    return located("term_mismatch", text, list(dict.fromkeys(n for n, _ in parts)), detail)


_DEGREE = {0: 0, 1: 1, 2: 1, 3: 1, 4: 2, 5: 2, 6: 2, 7: 2, 8: 2}  # each coefficient's band l


def fold_zero_band(found: list[Diagnosis], reading: Reading) -> list[Diagnosis]:
    """Terms of the same band measured missing beside the program's constant made 0 by a
    division follow from it (`a2 = 1 / 4 * pi` is L20's factor too): one cause, one error."""
    zero = next((d for d in found if "zero_constant" in d.detail), None)
    if zero is None:
        return found
    degrees = {_DEGREE.get(int(k)) for k in zero.detail.get("coefficients", [])}
    follows = [
        d for d in found
        if d is not zero and d.code == "term_mismatch" and d.detail.get("kind") in _MISSING_KINDS
        and {_DEGREE.get(int(k)) for k in d.detail.get("coefficients", [])} <= degrees
    ]  # fmt: skip
    if not follows:
        return found
    merged = sorted({int(k) for d in [zero, *follows] for k in d.detail.get("coefficients", [])})
    again = divided_to_zero(zero, reading, merged) or zero
    return [again if d is zero else d for d in found if d not in follows]


_MISSING_KINDS = frozenset({"missing", "k3_missing", "k5_missing"})
