"""The slide's formula as the program reader writes it, and the small pieces every
part of `grader.diagnosis.program` shares (an expression, a constant's writes)."""

from __future__ import annotations

import re
from typing import Any

from grader.diagnosis.observed import located
from grader.report import Diagnosis
from grader.sh.slide import K1, K2, K3, K4, K5
from grader.source.reading import Reading, Term, Write
from grader.text import Text

# The slide's term(s) of each coefficient: (polynomial as the reader writes it, weight).
SLIDE_TERMS: dict[int, tuple[tuple[str, float], ...]] = {
    0: (("", K4),), 1: (("y", 2 * K2),), 2: (("z", 2 * K2),), 3: (("x", 2 * K2),),
    4: (("xy", 2 * K1),), 5: (("yz", 2 * K1),), 6: (("zz", K3), ("", -K5)),
    7: (("xz", 2 * K1),), 8: (("xx-yy", K1),),
}  # fmt: skip


SLIDE_CONSTANTS = {"k1": K1, "k2": K2, "k3": K3, "k4": K4, "k5": K5}


# The values a student writes as constants: k1..k5 and the doubled 2·k1, 2·k2.
SLIDE_VALUES = [(m * v, n if m == 1.0 else f"2·{n}") for n, v in SLIDE_CONSTANTS.items() for m in (1.0, 2.0)]


# A weight the program writes agrees with the slide's to this relative error: the
# slide prints six digits (1e-6); two or three digits are 1e-3 to 1e-2 off.
DIGITS_MATCH = 5e-5


# How far a rounded constant may be from the slide's and still be read as that constant.
ROUNDED_RANGE = 0.03


# The most expressions one diagnosis lists (a student reads a few; a generated source
# with thousands of terms must not make the diagnosis quadratic or its message a page).
MAX_NAMED = 12


def expression(line: int, text: str) -> dict[str, Any]:
    return {"line": line, "text": re.sub(r"\s+", " ", text).strip()}


def named_lines(numbers: list[int]) -> Text:
    """ "line 3, line 5" in both languages."""
    return Text(", ".join(f"line {n}" for n in numbers), "、".join(f"{n} 行目" for n in numbers))


def slide_term(term: Term) -> bool:
    """Whether a term the program writes is one of the slide's, to its six digits."""
    if term.axes is None or term.weight is None:
        return True  # not read: not blamed
    return any(
        term.axes == axes and abs(term.weight - weight) <= DIGITS_MATCH * abs(weight)
        for axes, weight in SLIDE_TERMS.get(term.index, ())
    )


def constant_named(reading: Reading, name: str) -> list[Write]:
    digit = name[-1]
    found = []
    for letter in "kKcC":
        constant = reading.constants.get(f"{letter}{digit}")
        if constant is not None:
            found.append(Write(constant.name, constant.line, constant.text))
    return found


def is_slide(reading: Reading, write: Write, name: str) -> bool:
    """Whether the program's constant is the slide's `name` (to 1e-3: a rounded one is not blamed here)."""
    value, slide = reading.constants[write.variable].value, SLIDE_CONSTANTS[name]
    return value is not None and abs(value - slide) <= DIGITS_MATCH * slide * 20


def slide_weight(term: Term) -> float:
    return next(w for a, w in SLIDE_TERMS[term.index] if a == term.axes)


def uses_of(reading: Reading, name: str, skip: set[int]) -> list[Write]:
    """The statements other than its definition that read `name`, off the lines in
    `skip`, each narrowed to the call that passes it where there is one (a constant
    passed to a helper: `band1(n, k2)`)."""
    pattern = re.compile(rf"(?<![\w.]){re.escape(name)}\b")
    call = re.compile(rf"\b\w+\s*\([^()]*(?<![\w.]){re.escape(name)}\b[^()]*\)")
    found = []
    for w in reading.writes:
        if w.line in skip or w.variable == name or not pattern.search(w.text.split("=", 1)[-1]):
            continue
        passed = call.search(w.text)
        found.append(Write(w.variable, w.line, passed.group(0)) if passed else w)
    return found


# `1 / 3`, `(1/4)`: a division of two int literals, 0 in GLSL where the student means 1/3.
INT_DIVISION = re.compile(r"(?<![\w.])\d+\s*/\s*\d+(?![\w.])")


def as_floats(division: str) -> str:
    """`1 / 3` written as the student meant it: `1.0 / 3.0`."""
    return re.sub(r"\d+", lambda m: m.group(0) + ".0", division)


def divided_terms(d: Diagnosis, terms: list[Term]) -> Diagnosis | None:
    """A term measured as missing whose own text divides two integers (`k3 * L20 *
    (z * z - 1 / 3)`): that division, on its line, is why (None: no such term)."""
    found = [(t, m.group(0)) for t in terms for m in [INT_DIVISION.search(t.text)] if m]
    if not found:
        return None
    term, division = found[0]
    text = d.text + Text(
        f" Line {term.line}: {division} in {term.text} divides two integers, which is 0 in GLSL "
        f"(1/2 and 2/3 are 0 too), so that part of the term is lost. Write {as_floats(division)}.",
        f" {term.line} 行目: {term.text} の {division} は整数どうしの割り算で、GLSL では 0 になり"
        f"（1/2 も 2/3 も 0）、項のその部分が消えます。{as_floats(division)} と書いてください。",
    )
    named = [expression(t.line, t.text) for t, _ in found]
    detail = {**d.detail, "kind": "integer_division", "expressions": named}
    return located("term_mismatch", text, list(dict.fromkeys(t.line for t, _ in found)), detail)


def not_added(reading: Reading, coefficients: list[int]) -> list[Term]:
    """The terms of `coefficients`, when every one of them is written and none reaches the output."""
    terms = [t for k in coefficients for t in reading.terms_of(k)]
    if not terms or any(t.summed for t in terms) or not all(reading.terms_of(k) for k in coefficients):
        return []
    return terms


# The part of L20's terms a k3/k5 finding measures as missing, as the reader writes it.
_L20_PART = {"k3_missing": "zz", "k5_missing": ""}


def part_not_added(reading: Reading, kind: object, coefficients: list[int]) -> list[Term]:
    """L20's z² (or constant) term, written but into what the output never reads."""
    part = _L20_PART.get(str(kind))
    if part is None or coefficients != [6]:
        return []
    return [t for t in reading.terms_of(6) if not t.summed and t.target and t.axes == part]


def unsummed_targets(d: Diagnosis, reading: Reading) -> set[str]:
    coefficients = [int(k) for k in d.detail.get("coefficients", [])]
    return {t.target or "" for k in coefficients for t in reading.terms_of(k) if not t.summed}
