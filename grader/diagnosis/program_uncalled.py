"""A helper that computes terms and is never called (issue 19, read20b class 1).

`vec3 band2cross(vec3 n) { return 2.0 * k1 * (...); }` is right by itself; the terms it
computes never reach the output because no statement calls it.  The fix goes where
the other parts are added up, so that statement is the main line: a `+` of at least
two calls of the other helpers (`vec3 e = band0() + band1(n) + band2square(n);`, a
helper's `return dc(v) + lin(v) + squares(v);`), else the last `e += part(n);` of a
chain of them, else the statement on the output's path that sums the most terms
written in place.  The helper's terms follow it.  Applied to the `not_added` findings
only, after the other steps (`grader.diagnosis.program.read_into`)."""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from grader.diagnosis.observed import located
from grader.diagnosis.program_terms import MAX_NAMED, expression, named_lines
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.source.lines import expanded_rows
from grader.source.paths import descendants
from grader.source.reading import Reading, Term, Write
from grader.text import Text


@dataclass(frozen=True)
class Helper:
    name: str
    first: int  # the student's lines it spans
    last: int
    called: bool


@lru_cache(maxsize=16)
def helpers(text: str) -> tuple[Helper, ...]:
    """Every function of the program but `main`, its lines and whether anything calls it."""
    from grader.source.syntax import parse, text_of

    code, numbers = expanded_rows(text)
    root = parse(code).root_node

    def line(row: int) -> int:
        return numbers[row] if row < len(numbers) else row + 1

    called = set()
    for node in descendants(root):
        if node.type == "call_expression":
            function = node.child_by_field_name("function")
            if function is not None:
                called.add(text_of(function).strip())
    found = []
    for node in root.named_children:
        if node.type != "function_definition":
            continue
        declarator = node.child_by_field_name("declarator")
        named = declarator.child_by_field_name("declarator") if declarator is not None else None
        if named is None or text_of(named) == "main":
            continue
        name = text_of(named)
        found.append(Helper(name, line(node.start_point[0]), line(node.end_point[0]), name in called))
    return tuple(found)


def _home(term: Term, found: tuple[Helper, ...]) -> Helper | None:
    return next((h for h in found if h.first <= term.line <= h.last), None)


def _calls(value: str, names: set[str]) -> set[str]:
    return {n for n in names if re.search(rf"(?<![\w.]){re.escape(n)}\s*\(", value)}


def _value(write: Write) -> str:
    text = re.sub(r"^\s*return\b", "", write.text)
    return re.split(r"(?<![=!<>+\-*/])=(?!=)", text, maxsplit=1)[-1]


def _reaches(write: Write, reading: Reading) -> bool:
    """Whether what a statement writes is on the output's path."""
    if write.variable in {w.variable for w in reading.outputs}:
        return True
    return write.variable in reading.carrying or any(
        re.search(rf"\b{re.escape(write.variable)}\b", w.text) for w in reading.outputs
    )


def _where_it_belongs(reading: Reading, parts: set[str], home: Helper) -> Write | None:
    """The statement that adds up the other parts, where the call belongs."""
    outside = [w for w in reading.writes if not home.first <= w.line <= home.last and _reaches(w, reading)]
    sums = [w for w in outside if "+" in _value(w) and len(_calls(_value(w), parts)) >= 2]
    if sums:
        return sums[-1]
    chained = [
        w
        for w in outside
        if _calls(_value(w), parts) and re.match(rf"\s*{re.escape(w.variable)}\s*\+=", w.text)
    ]
    if chained:
        return chained[-1]
    summed = [t for t in reading.terms if t.summed and not home.first <= t.line <= home.last]
    best, count = None, 1
    for w in outside:
        inside = sum(
            1 for t in summed if t.target == w.variable and w.line <= t.line <= max(w.line, w.end_line)
        )
        if inside > count:
            best, count = w, inside
    return best


def uncalled_helper(d: Diagnosis, reading: Reading, text: str) -> Diagnosis:
    """A `not_added` finding whose terms all sit in one helper nothing calls: the
    statement where the call belongs first, then the helper's terms."""
    if d.code != "term_mismatch" or d.detail.get("kind") != "not_added":
        return d
    coefficients = [int(k) for k in d.detail.get("coefficients", [])]
    terms = [t for k in coefficients for t in reading.terms_of(k) if not t.summed]
    found = helpers(text)
    homes = {_home(t, found) for t in terms}
    if not terms or len(homes) != 1:
        return d
    home = homes.pop()
    if home is None or home.called:
        return d
    inside = {t.index for t in reading.terms if home.first <= t.line <= home.last}
    if not inside <= set(coefficients):
        return d  # it also holds terms the output has (an old copy of a helper): not where they go
    parts = {
        h.name
        for h in found
        if h.called and any(t.summed and h.first <= t.line <= h.last for t in reading.terms)
    }
    total = _where_it_belongs(reading, parts, home)
    if total is None:
        return d
    shown = terms[:MAX_NAMED]
    names = ", ".join(COEFFICIENT_NAMES[k] for k in sorted({t.index for t in terms}))
    where = named_lines(list(dict.fromkeys(t.line for t in shown)))
    rows = total.text.split("\n")
    said = rows[0].strip() + (" ..." if len(rows) > 1 else "")
    output = reading.outputs[-1].variable if reading.outputs else "idiff"
    message = Text(
        f"The terms of {names} are computed in {home.name}() ({where.en}), but {home.name}() is never "
        f"called, so they never reach {output}. Line {total.line}: {said} adds up the other parts: "
        f"call {home.name}() there and add its result.",
        f"{names} の項は {home.name}() で計算されていますが（{where.ja}）、{home.name}() がどこからも"
        f"呼ばれていないため {output} に入りません。{total.line} 行目の {said} がほかの部分を足しています。"
        f"そこで {home.name}() を呼び、その結果を加えてください。",
    )
    named = [expression(total.line, total.text)] + [expression(t.line, t.text) for t in shown]
    lines = list(dict.fromkeys([total.line, *(t.line for t in shown), *(w.line for w in reading.outputs)]))
    detail = {**d.detail, "kind": "not_added", "uncalled": home.name, "expressions": named}
    return located("term_mismatch", message, lines, detail)
