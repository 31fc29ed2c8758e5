"""The output assigned before terms are added to what it reads: a fact of the program
(GLSL runs the statements in order); the numbers only show what the late terms cost.
Terms read by a literal index, by a loop's index, or a sum made from the coefficients
elsewhere (`idiff = kdiff * e; e = e + band2;`) all count."""

from __future__ import annotations

import re

from grader.diagnosis.observed import located
from grader.diagnosis.program_terms import expression, named_lines
from grader.report import Diagnosis
from grader.source.reading import Reading, Term, Write
from grader.text import Text


def assigned_early(found: list[Diagnosis], reading: Reading) -> Diagnosis | None:
    """The output written before terms are added to what it reads (a fact of the
    program; the numbers only show what the missing terms cost)."""
    if not reading.late or not reading.outputs or any(d.code in ("nonlinear", "clamped") for d in found):
        return None
    late_terms = [t for t in reading.terms if any(_in(t, w) for w in reading.late)]
    # a coefficient read by a loop's index after the output (`idiff = ...; acc += w[i] * sh[i];`)
    indexed = [
        r for r in reading.indexed if any(w.line <= r.line <= max(w.line, w.end_line) for w in reading.late)
    ]
    # or a sum made from the coefficients elsewhere (`idiff = kdiff * e; e = e + band2;`)
    carried = [w for w in reading.late if _reads_carrying(w, reading)]
    if not late_terms and not indexed and not carried:
        return None
    output = reading.outputs[-1]
    lines = sorted({w.line for w in reading.late})
    variables = sorted({w.variable for w in reading.late})
    named = named_lines(lines)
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
        "coefficients": sorted({t.index for t in late_terms})
        or sorted(
            {int(k) for d in found if d.code == "term_mismatch" for k in d.detail.get("coefficients", [])}
        ),
        "expressions": [expression(output.line, output.text)]
        + [expression(w.line, w.text) for w in reading.late],
    }
    return located("term_mismatch", text, [output.line, *lines], detail)


def _reads_carrying(write: Write, reading: Reading) -> bool:
    """Whether a write adds something made from the coefficients other than its own variable."""
    read = set(re.findall(r"[A-Za-z_]\w*", write.text.split("=", 1)[-1])) - {write.variable}
    return bool(read & reading.carrying)


def _in(term: Term, write: Write) -> bool:
    return term.target == write.variable and write.line <= term.line <= max(write.line, write.end_line)
