"""A sum that starts from an undefined value: the cause of a failing grade.

`vec3 E; for (...) E += Y[i] * sh[i];` reads `E` before anything gives it a value.
GLSL leaves that value undefined, and Mesa's optimizer may turn the whole sum into a
constant: the output then "does not follow the coefficients", and the measured
diagnosis (`ignores_sh`: "read the coefficients from sh instead of constants") sends
the student after constants the program never has.  Where the grade fails with only
such a whole-output finding and a variable made from the coefficients is read
uninitialized (`uninitialized_read`, or Mesa's own "used uninitialized"), that read is
the error, on the declaration's line, and the finding that follows from it is folded in.
"""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.program_terms import expression
from grader.diagnosis.unset_start import feeds_terms, unset_component
from grader.report import Diagnosis
from grader.source.reading import Reading, read_program
from grader.text import Text

# The findings an undefined start value makes of a right formula: the output does not
# follow sh at all, follows it with something added, or with no known mistake.
_CONSEQUENCES = frozenset({"ignores_sh", "wrong_output", "extra_term", "nonlinear"})
_MESA = re.compile(r"[`'\"](\w+)'? used uninitialized")


def _read(d: Diagnosis) -> tuple[str, int | None] | None:
    """The variable an uninitialised-read warning is about, and its declaration's line."""
    if d.code == "uninitialized_read":
        return str(d.detail.get("variable", "")), d.detail.get("declared")
    match = _MESA.search(d.message) if d.code == "compiler_warning" else None
    return (match.group(1), None) if match else None


def _unexplained(d: Diagnosis, reading: Reading, output: str) -> bool:
    """Whether the program contradicts a whole-output finding (or has nothing that
    explains it): the output is made from sh yet ignores it, a constant is measured
    added where the program adds none, no known mistake, no function of the output."""
    if d.code == "ignores_sh":
        return output in reading.carrying
    if d.code == "extra_term":
        return not reading.free
    if d.code == "nonlinear":
        return d.detail.get("kind") == "not_linear"
    return d.code == "wrong_output"


def _declaration(rows: list[str], name: str, before: int) -> int | None:
    pattern = re.compile(rf"\b(?:float|vec[234]|int)\s+(?:\w+\s*(?:=[^,;]*)?,\s*)*{re.escape(name)}\s*[,;]")
    found = [n for n, row in enumerate(rows[:before], 1) if pattern.search(row)]
    return found[-1] if found else None


def undefined_start(diagnoses: list[Diagnosis], text: str, uniform: str, output: str) -> list[Diagnosis]:
    """The diagnoses with an uninitialised sum of the coefficients as the main error,
    where the failing grade's errors are only what follows from it."""
    errors = [d for d in diagnoses if d.severity == "error"]
    if not errors or any(d.code not in _CONSEQUENCES for d in errors):
        return diagnoses
    reads = [(d, r) for d in diagnoses if d.severity == "warning" for r in [_read(d)] if r and r[0]]
    try:
        reading = read_program(text, uniform, output)
    except RecursionError:
        return diagnoses
    carried = reading.carrying
    if not all(_unexplained(d, reading, output) for d in errors):
        return diagnoses  # the program says why (a constant added, a clamp): that is the error
    if not reads:  # a vector's component never set: Mesa does not warn
        unset = unset_component(errors, reading, text)
        return diagnoses if unset is None else [unset] + [d for d in diagnoses if d not in errors]
    rows = text.split("\n")
    for warning, (name, declared) in reads:
        if not (name in carried or feeds_terms(reading, name)) or warning.line is None:
            continue
        declared = declared or _declaration(rows, name, warning.line) or warning.line
        same = [d for d, (n, at) in reads if (at or declared) == declared]
        main = _main(name, int(declared), warning.line, rows, [d.code for d in errors], name in carried)
        return [main] + [d for d in diagnoses if d not in errors and d not in same]
    return diagnoses


def _main(name: str, declared: int, line: int, rows: list[str], folded: list[str], summed: bool) -> Diagnosis:
    declaration = rows[declared - 1].strip()
    read = rows[line - 1].strip()
    text = Text(
        f"'{name}' is declared without a value (line {declared}: {declaration}) and read before every path "
        f"gives it one (line {line}: {read}): its value is undefined there. The grader's driver made of it "
        "something that does not follow the coefficients, so the output is wrong here, and a GPU may use "
        f"any other value. "
        + (
            f"Give '{name}' its start value where it is declared ({name} = 0.0 for a sum, or vec3(0.0) "
            "for a vec3)."
            if summed
            else f"Give '{name}' its value before the terms read it."
        ),
        f"'{name}' を値なしで宣言し（{declared} 行目: {declaration}）、どの経路でも値が入る前に読んでいます"
        f"（{line} 行目: {read}）。そこでの値は未定義です。採点のドライバでは係数に従わない値になり、出力が"
        "誤っています。GPU では別の値になることもあります。"
        + (
            f"宣言するところで初期値を入れてください（和なら {name} = 0.0、vec3 なら vec3(0.0)）。"
            if summed
            else f"項が読む前に '{name}' に値を入れてください。"
        ),
        declared,
    )
    detail = {
        "variable": name,
        "declared": declared,
        "folded": folded,
        "expressions": [expression(declared, declaration), expression(line, read)],
    }
    found = Diagnosis.of("uninitialized_read", "error", text, detail=detail)
    return replace(found, lines=tuple(dict.fromkeys([declared, line])))
