"""Terms computed but never added (issue 19): the error is where they should be added.

`vec3 b1 = 2.0 * k2 * (...); idiff = kdiff * (b0 + b2);`: the line computing b1 is
right by itself; the fix ("add b1 to the sum") goes into the sum of the other parts,
so that sum is the main line, the computing line after it.  Where the program has no
such sum (the output reads one part, a helper's result is kept aside, a second sum
is never used), the computing line stays first."""

from __future__ import annotations

import re

from grader.diagnosis.observed import located
from grader.diagnosis.program_terms import MAX_NAMED, expression, named_lines
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.source.reading import Reading, Term, Write
from grader.text import Text


def _mentions(name: str, text: str) -> bool:
    return re.search(rf"(?<![\w.]){re.escape(name)}(?![\w])(?!\s*\()", text) is not None


def _value(write: Write) -> str:
    """What a write reads: the text after its `=` (a return's expression)."""
    text = re.sub(r"^\s*return\b", "", write.text)
    parts = re.split(r"(?<![=!<>+\-*/])=(?!=)", text, maxsplit=1)
    return parts[-1]


def sum_of_parts(reading: Reading, targets: list[str]) -> Write | None:
    """The statement on the output's path that adds up the program's other parts
    (`b0 + b2`, `band0 + band2 + cross`) and not the unsummed ones: where they belong."""
    parts = sorted({t.target for t in reading.terms if t.summed and t.target and t.target not in targets})
    outputs = [w.text for w in reading.outputs]
    for write in reading.writes:
        value = _value(write)
        if "+" not in value or any(_mentions(t, value) for t in targets):
            continue
        if sum(1 for p in parts if p != write.variable and _mentions(p, value)) < 2:
            continue
        used = write.variable in {w.variable for w in reading.outputs} or any(
            re.search(rf"\b{re.escape(write.variable)}\b", o) for o in outputs
        )
        if used:
            return write
    return None


def _says(names: str, into: str, where: Text, output: str, calls: list[Write]) -> Text:
    if calls:  # a helper's result, kept in a variable the output does not read
        kept = "', '".join(sorted({w.variable for w in calls}))
        at = named_lines(list(dict.fromkeys(w.line for w in calls)))
        return Text(
            f"The terms of {names} are computed in {into}() ({where.en}), but its result '{kept}' ({at.en}) "
            f"is never added to the output: '{kept}' is not used in what {output} is computed from. "
            "Add it to the sum.",
            f"{names} の項を {into}() で計算していますが（{where.ja}）、その結果 '{kept}'（{at.ja}）が出力に"
            f"足されていません。'{kept}' が {output} の計算に使われていません。和に加えてください。",
        )
    return Text(
        f"The terms of {names} are computed ({where.en}, into '{into}') but never added to the output: "
        f"'{into}' is not used in what {output} is computed from. Add it to the sum.",
        f"{names} の項を計算していますが（{where.ja}、'{into}'）、出力に足されていません。"
        f"'{into}' が出力の計算に使われていません。和に加えてください。",
    )


def not_added_diagnosis(d: Diagnosis, terms: list[Term], reading: Reading) -> Diagnosis:
    targets = sorted({t.target for t in terms if t.target})
    terms = terms[:MAX_NAMED]
    lines = list(dict.fromkeys(t.line for t in terms))
    outputs = {o.variable for o in reading.outputs}
    calls = [
        w for w in reading.writes
        if w.variable not in targets and w.variable not in outputs
        and any(re.search(rf"\b{re.escape(f)}\s*\(", w.text) for f in targets)
    ]  # fmt: skip
    names = ", ".join(COEFFICIENT_NAMES[k] for k in sorted({t.index for t in terms}))
    output = reading.outputs[-1].variable if reading.outputs else "idiff"
    into = "', '".join(targets) or "?"
    text = _says(names, into, named_lines(lines), output, calls)
    named = [expression(w.line, w.text) for w in calls] + [expression(t.line, t.text) for t in terms]
    first = list(dict.fromkeys([w.line for w in calls] + lines))
    total = None if calls else sum_of_parts(reading, targets)
    if total is not None:  # the sum it belongs in: the fix goes there
        said = re.sub(r"\s+", " ", total.text).strip()
        text = text + Text(
            f" Line {total.line}: {said} adds up the other parts: add '{into}' there.",
            f" {total.line} 行目の {said} がほかの部分を足しています。そこに '{into}' を加えてください。",
        )
        named = [expression(total.line, total.text), *named]
        first = [total.line, *(n for n in first if n != total.line)]
    detail = {**d.detail, "kind": "not_added", "expressions": named}
    output_lines = [w.line for w in reading.outputs]
    return located("term_mismatch", text, first + [n for n in output_lines if n not in first], detail)
