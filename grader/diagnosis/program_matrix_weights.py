"""Off-diagonal entries of the matrix form given the slide's doubled weight.

In E = nᵀ M n each off-diagonal entry is counted twice (M[c][r]·n_r n_c and
M[r][c]·n_c n_r), so the slide's matrix has k1·L2-2 at (x, y) and (y, x), and k2·L1-1
at (y, 1) and (1, y).  A student who writes the slide's 2·k1 there (`const float d1 =
2.0 * c1;` used as `d1 * L2m2`) doubles every such term (heldout6's ng04).  Where the
terms measured 2 times the slide's weight are read by off-diagonal entries that all use
one constant whose value is the slide's 2·k, its definition is the error, the other
findings it explains folded in."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_terms import SLIDE_CONSTANTS, expression
from grader.report import Diagnosis
from grader.source.quadratic_forms import Entry, matrix_entries
from grader.source.reading import Reading, Write
from grader.text import Text

_MATRIX_WEIGHT = {1: "k2", 2: "k2", 3: "k2", 4: "k1", 5: "k1", 7: "k1"}  # each counted twice


def _doubled(d: Diagnosis) -> int | None:
    factor, coefficients = d.detail.get("factor"), d.detail.get("coefficients", [])
    if d.code != "term_mismatch" or d.detail.get("kind") != "factor" or len(coefficients) != 1:
        return None
    if (
        not isinstance(factor, float)
        or abs(factor - 2.0) > 0.02
        or int(coefficients[0]) not in _MATRIX_WEIGHT
    ):
        return None
    return int(coefficients[0])


def _doubling(entries: list[Entry], k: int, reading: Reading) -> Write | None:
    """The one constant every off-diagonal entry reading k uses, valued 2·k."""
    slide = 2.0 * SLIDE_CONSTANTS[_MATRIX_WEIGHT[k]]
    reads = [e for e in entries if e.coefficient == k and e.row != e.column]
    if len(reads) < 2:
        return None
    names = [set(re.findall(r"[A-Za-z_]\w*", e.text)) for e in reads]
    shared = set.intersection(*names)
    found = [
        c for c in reading.constants.values()
        if c.name in shared and c.value is not None and abs(c.value - slide) <= 1e-4 * slide
    ]  # fmt: skip
    return Write(found[0].name, found[0].line, found[0].text) if len(found) == 1 else None


def matrix_doubled(found: list[Diagnosis], reading: Reading, pointers: Pointers) -> list[Diagnosis]:
    """The first doubled off-diagonal finding on the constant that doubles it."""
    if "mat" not in pointers.text:
        return found
    entries = list(matrix_entries(pointers.text, pointers.uniform))
    for i, d in enumerate(found):
        k = _doubled(d)
        constant = _doubling(entries, k, reading) if k is not None else None
        if k is None or constant is None:
            continue
        weight = _MATRIX_WEIGHT[k]
        text = d.text + Text(
            " In nᵀMn each off-diagonal entry is counted twice (at (row, column) and at (column, row)), "
            f"so the slide's matrix has {weight} there, not 2·{weight}: {constant.variable} (line "
            f"{constant.line}: {constant.text}) is 2·{weight}. Use {weight} in the off-diagonal entries.",
            " nᵀMn では対角以外の要素は 2 回数えられる（(行, 列) と (列, 行)）ので、スライドの行列のそこは "
            f"2·{weight} ではなく {weight} です: {constant.variable}（{constant.line} 行目: "
            f"{constant.text}）は 2·{weight} です。対角以外の要素には {weight} を使ってください。",
        )
        lines = list(dict.fromkeys([constant.line, *d.lines]))
        detail = {
            **d.detail,
            "kind": "matrix_doubled",
            "expressions": [expression(constant.line, constant.text)],
        }
        moved = replace(d.with_text(text), line=constant.line, lines=tuple(lines), detail=detail)
        rest = [
            e
            for e in found[i + 1 :]
            if not (_doubled(e) is not None and _doubling(entries, _doubled(e) or 0, reading) == constant)
        ]
        return [*found[:i], moved, *rest]
    return found
