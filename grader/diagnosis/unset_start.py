"""A value the terms are made from that is read before it is set (issue 19, read20b
class 4): `float x, y, z; x = n.x; y = n.y;` and then `k3 * sh[6] * z * z`, or `vec3 m;
m.x = ...; m.y = ...;` and then `m.z` read.  The variable carries no coefficient (the
normal's component), but every term it is a factor of is undefined with it, and Mesa
may fold the whole sum into a constant: the output "ignores sh".  The read is the
error, on the declaration's line (`grader.diagnosis.undefined_start`)."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.reading import Reading
from grader.source.unset_components import unset_component_reads
from grader.text import Text


def feeds_terms(reading: Reading, name: str) -> bool:
    """Whether `name` is a factor of a term that reaches the output, or read by a
    statement writing a value made from the coefficients."""
    word = re.compile(rf"(?<![\w.]){re.escape(name)}\b")
    if any(t.summed and word.search(t.text) for t in reading.terms):
        return True
    return any(
        w.variable in reading.carrying and word.search(w.text.split("=", 1)[-1]) for w in reading.writes
    )


def unset_component(errors: list[Diagnosis], reading: Reading, text: str) -> Diagnosis | None:
    """The first vector component never set that the terms read, as the error."""
    rows = text.split("\n")
    for read in unset_component_reads(text):
        if not feeds_terms(reading, read.name):
            continue
        declaration, used = rows[read.declared - 1].strip(), rows[read.line - 1].strip()
        said = Text(
            f"'{read.name}' is declared without a value (line {read.declared}: {declaration}) and its "
            f"component {read.name}.{read.component} is never set before it is read (line {read.line}: "
            f"{used}): its value is undefined there. The grader's driver made of it something that does "
            "not follow the coefficients, so the output is wrong here, and a GPU may use any other value. "
            f"Set {read.name}.{read.component} too, or give '{read.name}' its whole value where it is "
            "declared.",
            f"'{read.name}' を値なしで宣言し（{read.declared} 行目: {declaration}）、成分 "
            f"{read.name}.{read.component} に値を入れないまま読んでいます（{read.line} 行目: {used}）。"
            "そこでの値は未定義です。採点のドライバでは係数に従わない値になり、出力が誤っています。GPU では"
            f"別の値になることもあります。{read.name}.{read.component} にも値を入れるか、宣言するところで "
            f"'{read.name}' 全体に値を入れてください。",
            read.declared,
        )
        detail = {
            "variable": read.name,
            "component": read.component,
            "declared": read.declared,
            "folded": [d.code for d in errors],
            "expressions": [expression(read.declared, declaration), expression(read.line, used)],
        }
        found = Diagnosis.of("uninitialized_read", "error", said, detail=detail)
        return replace(found, lines=tuple(dict.fromkeys([read.declared, read.line])))
    return None
