"""A part added twice (issue 19): `e += b1;` written a second time, or `b0 + b1 + b2 + b1`.
The terms the measurement finds with twice the slide's weight are the ones that part
carries: the error is on the second addition, which is the one to remove."""

from __future__ import annotations

import re
from typing import Any

from grader.diagnosis.observed import located
from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.reading import Reading
from grader.source.statements import Statement, mentions, statements
from grader.text import Text


def _doubled(found: list[Diagnosis]) -> set[int]:
    """The coefficients whose terms the measurement finds at twice the slide's weight."""
    doubled: set[int] = set()
    for d in found:
        if d.code != "term_mismatch":
            continue
        terms: list[dict[str, Any]] = d.detail.get("formula", {}).get("terms", [])
        for t in terms:
            slide, student = t.get("slide"), t.get("student")
            if not (isinstance(slide, float) and isinstance(student, float) and slide):
                continue
            if abs(student - 2.0 * slide) <= 2e-3 * abs(slide):
                doubled.add(int(t["coefficient"]))
    return doubled


def _squeezed(text: str) -> str:
    return re.sub(r"\s+", "", text)


def _carried(value: str, reading: Reading, uniform: str) -> set[int]:
    names = mentions(value)
    written = {k for k in range(10) if f"{uniform}[{k}]" in _squeezed(value)}
    return written | {t.index for t in reading.terms if t.target and t.target in names}


def _repeats(program: tuple[Statement, ...]) -> list[tuple[Statement, Statement]]:
    """Pairs (first, second): the same value added twice to one variable."""
    pairs = []
    for s in program:
        if s.operator != "+=" or not s.plain:
            continue
        for before in program[: s.index]:
            same = before.function == s.function and before.variable == s.variable and before.plain
            if (
                same
                and before.operator in ("+=", "=", "decl")
                and _squeezed(before.value) == _squeezed(s.value)
            ):
                pairs.append((before, s))
                break
    return pairs


def _summed_twice(program: tuple[Statement, ...]) -> list[tuple[Statement, str]]:
    """Statements whose value adds the same name twice (`b0 + b1 + b2 + b1`)."""
    found = []
    for s in program:
        if not s.variable or "(" in s.value:
            continue
        parts = [_squeezed(p) for p in re.split(r"(?<![eE*/])[+]", s.value)]
        plain = [p for p in parts if re.fullmatch(r"[A-Za-z_]\w*", p)]
        twice = sorted({p for p in plain if plain.count(p) > 1})
        if len(twice) == 1:
            found.append((s, twice[0]))
    return found


def added_twice(found: list[Diagnosis], reading: Reading, pointers: Pointers) -> list[Diagnosis]:
    """The diagnoses with the second addition of a part first, where exactly one part
    added twice carries the doubled terms."""
    doubled = _doubled(found)
    if not doubled:
        return found
    program = statements(pointers.text)
    hits = [(s, s.value, [first]) for first, s in _repeats(program)]
    hits += [(s, name, []) for s, name in _summed_twice(program)]
    hits = [h for h in hits if doubled <= _carried(h[1], reading, pointers.uniform)]
    if len(hits) != 1:
        return found
    s, part, firsts = hits[0]
    said = re.sub(r"\s+", " ", part).strip()
    if firsts:
        text = Text(
            f"'{s.text}' (line {s.line}) adds {said} to {s.variable} a second time (line {firsts[0].line} "
            f"added it already): its terms count twice. Remove one of them.",
            f"'{s.text}'（{s.line} 行目）が {said} を {s.variable} にもう一度足しています（{firsts[0].line} "
            f"行目で足し済み）。その項が二重に数えられます。片方を消してください。",
        )
    else:
        text = Text(
            f"'{s.text}' (line {s.line}) adds {said} twice: its terms count twice. Remove one of them.",
            f"'{s.text}'（{s.line} 行目）が {said} を二度足しています。その項が二重に数えられます。"
            "片方を消してください。",
        )
    rest = [d for d in found if not (d.code == "term_mismatch" and _about(d, doubled))]
    detail = {
        **next((d.detail for d in found if d.code == "term_mismatch"), {}),
        "kind": "added_twice",
        "coefficients": sorted(doubled),
        "expressions": [expression(s.line, s.text)] + [expression(w.line, w.text) for w in firsts],
    }
    lines = list(dict.fromkeys([s.line, *(w.line for w in firsts)]))
    return [located("term_mismatch", text, lines, detail), *rest]


def _about(d: Diagnosis, doubled: set[int]) -> bool:
    coefficients = {int(k) for k in d.detail.get("coefficients", [])}
    return bool(coefficients) and coefficients <= doubled
