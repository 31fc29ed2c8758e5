"""Two entries of a weight table exchanged: one error, not one per coefficient.

`const float w[9] = float[9](k4, ..., k1, 2.0 * k1, k3)` gives L20 the weight k1 and
L22 the weight k3; the table step (`grader.diagnosis.program_tables`) already puts
each of the two term findings on the table's line.  Where each of the two entries is
the slide's weight of the other coefficient, it is one mistake, said once with both
entries ("exchange them"), the second finding folded in.

Loaded with `grader.diagnosis.program`, for failing grades only.
"""

from __future__ import annotations

from dataclasses import replace

from grader.diagnosis.program_tables import Table, tables
from grader.diagnosis.program_terms import SLIDE_CONSTANTS, SLIDE_TERMS
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.source.reading import Reading
from grader.text import Text

_MATCH = 1e-4


def _weight(k: int) -> float:
    """The slide's weight of coefficient k's polynomial (z² for L20)."""
    return SLIDE_TERMS[k][0][1]


def _holds(value: float | None, k: int) -> bool:
    """`value` is k's slide weight, or half it (`2.0 * w[i]` written beside the table)."""
    return value is not None and any(
        abs(m * value - _weight(k)) <= _MATCH * abs(_weight(k)) for m in (1.0, 2.0)
    )


def exchanged_entries(found: list[Diagnosis], reading: Reading, source: str) -> list[Diagnosis]:
    """The two table findings whose entries are each other's weights, as one error."""
    found = _constants_exchanged(found, reading, source)
    on_table = [d for d in found if d.code == "term_mismatch" and d.detail.get("table")]
    for i, a in enumerate(on_table):
        for b in on_table[i + 1 :]:
            pair = _pair(a, b, reading, source)
            if pair is not None:
                merged = _merged(a, b, *pair, source)
                return [merged if d is a else d for d in found if d is not b]
    return found


def _pair(a: Diagnosis, b: Diagnosis, reading: Reading, source: str) -> tuple[Table, int, int] | None:
    if a.detail["table"] != b.detail["table"] or a.line != b.line:
        return None
    ka, kb = int(a.detail.get("coefficient", -1)), int(b.detail.get("coefficient", -1))
    table = next(
        (t for t in tables(source, reading) if t.name == a.detail["table"] and t.line == a.line), None
    )
    if table is None or len(table.values) != 9 or not (0 <= ka < 9 and 0 <= kb < 9) or ka == kb:
        return None
    if _holds(table.values[ka], kb) and _holds(table.values[kb], ka):
        return table, ka, kb
    return None


def _merged(a: Diagnosis, b: Diagnosis, table: Table, ka: int, kb: int, source: str = "") -> Diagnosis:
    first, second = sorted((ka, kb))
    name = table.name
    va, vb = table.values[first], table.values[second]
    text = Text(
        f"The table {name} (line {table.line}: {table.text}) has the weights of {COEFFICIENT_NAMES[first]} "
        f"and {COEFFICIENT_NAMES[second]} exchanged: {name}[{first}] is {va:g}, the slide's weight of "
        f"{COEFFICIENT_NAMES[second]}, and {name}[{second}] is {vb:g}, that of {COEFFICIENT_NAMES[first]}. "
        "Exchange the two entries.",
        f"表 {name}（{table.line} 行目: {table.text}）で {COEFFICIENT_NAMES[first]} と "
        f"{COEFFICIENT_NAMES[second]} の重みが入れ替わっています。{name}[{first}] は {va:g} で "
        f"{COEFFICIENT_NAMES[second]} の重み、{name}[{second}] は {vb:g} で {COEFFICIENT_NAMES[first]} の"
        "重みです。2 つの要素を入れ替えてください。",
    )
    lines = list(dict.fromkeys([*a.lines, *b.lines]))
    expressions = list(
        {(e["line"], e["text"]): e for d in (a, b) for e in d.detail.get("expressions", [])}.values()
    )
    at = {table.row_of(first), table.row_of(second)}
    if len(at) == 1 and table.line not in at and source:  # both entries on a later line of the table
        entry = at.pop()
        lines = list(dict.fromkeys([entry, *lines]))
        code = " ".join(source.split("\n")[entry - 1].split("//")[0].split())
        expressions = [{"line": entry, "text": code}, *expressions]
    detail = {
        **a.detail, "kind": "exchanged", "coefficients": [first, second], "folded": [b.code],
        "expressions": expressions,
    }  # fmt: skip
    return replace(a.with_text(text), line=lines[0], lines=tuple(lines), detail=detail)


def _constant_pair(table: Table) -> tuple[int, int] | None:
    """The two entries of a table of k1..k5 (in that order) that hold each other's value."""
    slide = list(SLIDE_CONSTANTS.values())
    values = table.values
    if len(values) != 5 or any(v is None for v in values):
        return None
    off = [i for i, v in enumerate(values) if abs(float(v or 0.0) - slide[i]) > _MATCH * slide[i]]
    if len(off) != 2:
        return None
    i, j = off
    if abs(float(values[i] or 0.0) - slide[j]) <= _MATCH * slide[j] and (
        abs(float(values[j] or 0.0) - slide[i]) <= _MATCH * slide[i]
    ):
        return i, j
    return None


def _constants_exchanged(found: list[Diagnosis], reading: Reading, source: str) -> list[Diagnosis]:
    """A table of the five constants with two of them exchanged: the findings put on its
    line are that one mistake."""
    for table in tables(source, reading):
        pair = _constant_pair(table)
        on_it = [d for d in found if d.code == "term_mismatch" and d.line == table.line]
        if pair is None or not on_it:
            continue
        i, j = pair
        ki, kj = f"k{i + 1}", f"k{j + 1}"
        text = Text(
            f"The table {table.name} (line {table.line}: {table.text}) has {ki} and {kj} exchanged: "
            f"{table.name}[{i}] is {table.values[i]:g} (the slide's {kj}) and {table.name}[{j}] is "
            f"{table.values[j]:g} (the slide's {ki}), so every term weighted with them is off. "
            "Exchange the two entries.",
            f"表 {table.name}（{table.line} 行目: {table.text}）で {ki} と {kj} が入れ替わっています。"
            f"{table.name}[{i}] は {table.values[i]:g}（スライドの {kj}）、{table.name}[{j}] は "
            f"{table.values[j]:g}（スライドの {ki}）で、これらで重みを付けた項がすべてずれています。"
            "2 つの要素を入れ替えてください。",
        )
        first = on_it[0]
        coefficients = sorted({int(k) for d in on_it for k in d.detail.get("coefficients", [])})
        lines = list(dict.fromkeys(n for d in on_it for n in d.lines))
        detail = {
            **first.detail, "kind": "exchanged", "table": table.name, "coefficients": coefficients,
            "folded": [d.code for d in on_it[1:]],
            "expressions": [{"line": table.line, "text": table.text}],
        }  # fmt: skip
        merged = replace(first.with_text(text), lines=tuple(lines), detail=detail)
        return [merged if d is first else d for d in found if d is first or d not in on_it]
    return found
