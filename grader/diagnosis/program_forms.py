"""A term whose constant is right and whose polynomial is not the one it goes with.

The slide's L20 term k3·z² − k5 is also k5·(3z² − 1) and k3·(z² − 1/3): each form has
its own constant in front.  A student who keeps k3 in front of (3z² − 1) writes a term 3
times the slide's; the measurement sees only "3 times the weight" and the constant's
definition is right (heldout7's ng07: "check its constant" on `c3 = 0.743125`).  Where
the one wrong term is a product of a slide constant with a bracketed polynomial, the
message says that: the constant is right, the polynomial is the measured factor times
the slide's, and which constant goes in front of that polynomial."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.program_terms import DIGITS_MATCH, SLIDE_CONSTANTS, expression
from grader.report import Diagnosis
from grader.source.reading import Reading, Term
from grader.text import Text

_NUMBER = re.compile(r"(?<![\w.])(\d*\.\d+|\d+\.)(?![\w.])")
_L20 = 6

# The slide constants that go in front of each coefficient's term in one of its forms
# (L20's k3·z² − k5 is also k5·(3z² − 1)).  A constant of another term in front is the
# constant's mistake, not the polynomial's (`c1 = 0.511664`, k2's value, on L22).
_GOES_WITH = {
    0: {"k4"},
    1: {"k2"},
    2: {"k2"},
    3: {"k2"},
    4: {"k1"},
    5: {"k1"},
    6: {"k3", "k5"},
    7: {"k1"},
    8: {"k1"},
}


def _slide_name(value: float) -> str | None:
    return next((k for k, v in SLIDE_CONSTANTS.items() if abs(value - v) <= DIGITS_MATCH * v), None)


def _front(term: Term, reading: Reading) -> tuple[str, float, str] | None:
    """(as written, value, slide name) of the one slide constant written in front of the
    term's bracket, by name or as a literal."""
    head = term.text.split("(", 1)[0]
    names = set(re.findall(r"[A-Za-z_]\w*", head))
    found = [
        (c.name, c.value) for c in reading.constants.values() if c.name in names and c.value is not None
    ] + [(m.group(1), float(m.group(1))) for m in _NUMBER.finditer(head)]
    named = [(w, v, k) for w, v in found if (k := _slide_name(v)) is not None]
    return named[0] if len(named) == 1 else None


def polynomial_form(d: Diagnosis, reading: Reading, terms: list[Term]) -> Diagnosis | None:
    """A coefficient's one term `k * sh[i] * (polynomial)`, whose k is the slide's and
    whose weight the measurement finds `factor` times the slide's: on that term, saying
    so; None otherwise."""
    factor = d.detail.get("factor")
    if d.detail.get("kind") != "factor" or not isinstance(factor, (int, float)) or len(terms) != 1:
        return None
    term = terms[0]
    if abs(factor - 1.0) <= 0.02 or abs(factor) <= 0.02 or "(" not in term.text:
        return None
    front = _front(term, reading)
    if front is None:
        return None
    written, value, k = front
    if k not in _GOES_WITH.get(term.index, set()):
        return None
    shown = written if written[:1].isdigit() or written[:1] == "." else f"{written} (= {value:.6g})"
    need = value / factor
    meant = _slide_name(need)
    said = (
        Text(f"{need:.6g}", f"{need:.6g}")
        if meant is None
        else Text(f"{need:.6g} (the slide's {meant})", f"{need:.6g}（スライドの {meant}）")
    )
    text = Text(
        f"Line {term.line}: {term.text} puts {shown} (the slide's {k}, right as written) in "
        f"front of a polynomial {factor:.4g} times the slide's, so the term is {factor:.4g} times "
        "the slide's: "
        f"in front of that polynomial goes {said.en}.",
        f"{term.line} 行目: {term.text} では {shown}（スライドの {k} で値は正しい）が"
        f"スライドの {factor:.4g} 倍の多項式に掛かっているため、項がスライドの {factor:.4g} 倍です。"
        f"この多項式の前には {said.ja} が入ります。",
    )
    if term.index == _L20:
        text += Text(
            f" The slide's k3·z² − k5 is k5·(3z² − 1) and k3·(z² − 1/3): write the constant that goes "
            f"with the polynomial you use, or keep {written} and use its polynomial.",
            f" スライドの k3·z² − k5 は k5·(3z² − 1) とも k3·(z² − 1/3) とも書けます。使う多項式に合う"
            f"定数を書くか、{written} のままその多項式を使ってください。",
        )
    lines = (term.line, *(n for n in d.lines if n != term.line))
    detail = {**d.detail, "kind": "polynomial_form", "expressions": [expression(term.line, term.text)]}
    return replace(d, line=term.line, lines=lines, detail=detail).with_text(text)
