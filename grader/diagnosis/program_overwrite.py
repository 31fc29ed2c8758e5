"""An assignment that replaces what it should add to (issue 19): `e = w[i] * sh[i];` in a
loop that should accumulate, or `e =+ band2;` (an `=` and a unary plus) after lines
that add to e.  The terms measured missing are the ones written into the variable
before it: the error is on the assignment that drops them, with `+=` as the fix."""

from __future__ import annotations

from typing import Any

from grader.diagnosis.observed import located
from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_terms import expression, named_lines
from grader.report import Diagnosis
from grader.source.reading import Reading
from grader.source.statements import Statement, mentions, statements
from grader.text import Text

_MISSING = frozenset({"missing", "k5_missing", "k3_missing", "one_of"})


def missing_coefficients(found: list[Diagnosis]) -> set[int]:
    """The coefficients the measurement finds with no effect on the output."""
    missing: set[int] = set()
    for d in found:
        if d.code == "term_mismatch":
            terms: list[dict[str, Any]] = d.detail.get("formula", {}).get("terms", [])
            missing |= {int(t["coefficient"]) for t in terms if t.get("status") == "missing"}
    return missing


def _replacing(s: Statement) -> bool:
    return s.operator == "=" and s.plain and bool(s.variable) and s.variable not in mentions(s.value)


def _lost(s: Statement, program: tuple[Statement, ...]) -> list[Statement] | None:
    """The writes to s's variable whose value s replaces unread (None where one is read)."""
    lost: list[Statement] = []
    for before in reversed(program[: s.index]):
        if before.function != s.function or s.variable not in before.mentions:
            continue
        if before.variable == s.variable and before.plain and before.operator in ("+=", "-="):
            lost.append(before)
            continue
        if before.variable == s.variable and before.plain and before.operator in ("=", "decl"):
            if before.loops != s.loops or before.block != s.block:
                return None
            return [before, *reversed(lost)] if lost or mentions(before.value) - {"vec3", "float"} else None
        return None  # the value is read (or written in part) before s replaces it
    return None


def _in_loop(s: Statement, program: tuple[Statement, ...]) -> bool:
    """A loop's body replacing a variable made outside the loop, with nothing else in the
    loop reading it: only the last iteration's value is left."""
    if not s.loops:
        return False
    loop = s.loops[-1]
    inside = [t for t in program if t.function == s.function and loop in t.loops and t.index != s.index]
    declared = [
        t for t in program if t.function == s.function and t.variable == s.variable and t.operator == "decl"
    ]
    if not declared or any(loop in t.loops for t in declared):
        return False
    return all(s.variable not in t.mentions for t in inside)


def _read_after(s: Statement, program: tuple[Statement, ...], output: str) -> bool:
    return s.variable == output or any(
        s.variable in t.mentions and t.function == s.function for t in program[s.index + 1 :]
    )


def overwritten(found: list[Diagnosis], reading: Reading, pointers: Pointers) -> list[Diagnosis]:
    """The diagnoses with the assignment that drops the missing terms first, where there
    is exactly one such assignment."""
    missing = missing_coefficients(found)
    if not missing:
        return found
    program = statements(pointers.text)
    hits: list[tuple[Statement, list[Statement]]] = []
    for s in program:
        if not _replacing(s) or not _read_after(s, program, pointers.output):
            continue
        if _in_loop(s, program):
            hits.append((s, []))
            continue
        lost = _lost(s, program)
        if lost and _drops(lost, missing, reading, pointers.uniform):
            hits.append((s, lost))
    if len(hits) != 1:
        return found
    s, lost = hits[0]
    rest = [d for d in found if not (d.code == "term_mismatch" and explained(d, missing))]
    return [_said(s, lost, found, missing), *rest]


def explained(d: Diagnosis, missing: set[int]) -> bool:
    """A finding about coefficients that are all among the missing ones (the same mistake)."""
    coefficients = {int(k) for k in d.detail.get("coefficients", [])}
    return d.detail.get("kind") in _MISSING or (bool(coefficients) and coefficients <= missing)


def _drops(lost: list[Statement], missing: set[int], reading: Reading, uniform: str) -> bool:
    """Whether the replaced writes carry a coefficient measured missing (as written, or
    through a variable whose terms they read)."""
    names = frozenset().union(*(w.mentions for w in lost))
    lines = {w.line for w in lost}
    carried = {t.index for t in reading.terms if t.line in lines or (t.target in names and t.target)}
    written = {k for k in range(10) for w in lost if f"{uniform}[{k}]" in w.text.replace(" ", "")}
    return bool((carried | written) & missing)


def _said(s: Statement, lost: list[Statement], found: list[Diagnosis], missing: set[int]) -> Diagnosis:
    v = s.variable
    typo = s.value.lstrip().startswith("+")
    if lost:
        at = named_lines([w.line for w in lost])
        text = Text(
            f"'{s.text}' (line {s.line}) replaces what {v} holds: what {at.en} put in {v} is lost, so those "
            f"terms never reach the output. Add to it: {v} += ...",
            f"'{s.text}'（{s.line} 行目）が {v} の値を置き換えています。{at.ja}で {v} に入れた値が失われ、"
            f"その項が出力に届きません。{v} += ... と足してください。",
        )
    else:
        text = Text(
            f"'{s.text}' (line {s.line}) inside the loop replaces {v} on every pass: only the last pass's "
            f"term is left in it. Add to it: {v} += ...",
            f"ループ内の '{s.text}'（{s.line} 行目）が毎回 {v} を置き換えるので、最後の回の項しか残り"
            f"ません。{v} += ... と足してください。",
        )
    if typo:
        text += Text(
            " ('=+' is '=' followed by a unary plus, not '+='.)",
            "（'=+' は '=' と単項の + で、'+=' ではありません。）",
        )
    coefficients = sorted(missing)
    detail = {
        **next((d.detail for d in found if d.code == "term_mismatch"), {}),
        "kind": "overwritten",
        "coefficients": coefficients,
        "expressions": [expression(s.line, s.text)] + [expression(w.line, w.text) for w in lost],
    }
    return located("term_mismatch", text, list(dict.fromkeys([s.line, *(w.line for w in lost)])), detail)
