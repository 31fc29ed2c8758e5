"""Which of the student's own lines a semantic diagnosis points at.

The source is run through a C preprocessor (pcpp: GLSL's preprocessor is C's), so a
coefficient read through a macro (`#define L22 sh[8]`) is found on the line that uses
the macro, code inside `#if 0` is never blamed, and every expanded line keeps the
number of the student's physical line.  Directives the C preprocessor does not know
(`#version`, `#extension`, `#pragma`) and `#line` (which would renumber the output: a
student's `#line 100` must not move our pointers) are blanked first, keeping the line
count.  If the preprocessor refuses the text, the lines are searched as written.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

_BLANKED = re.compile(r"^\s*#\s*(version|extension|pragma|line)\b.*$", re.MULTILINE)
_LINE_MARKER = re.compile(r'^#line (\d+)(?: "[^"]*")?$')
_COMMENTS = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)


@dataclass(frozen=True)
class CodeLines:
    """(physical line number, expanded code without comments) of every code line."""

    lines: tuple[tuple[int, str], ...]

    def matching(self, pattern: str | re.Pattern[str]) -> list[int]:
        regex = re.compile(pattern) if isinstance(pattern, str) else pattern
        found: list[int] = []
        for number, text in self.lines:
            if regex.search(text) and number not in found:
                found.append(number)
        return found


def _blank_comments(text: str) -> str:
    return _COMMENTS.sub(lambda m: "\n" * m.group(0).count("\n"), text)


def _raw(text: str) -> CodeLines:
    cleaned = _blank_comments(text)
    return CodeLines(tuple((i, t) for i, t in enumerate(cleaned.split("\n"), start=1) if t.strip()))


_MACROS = re.compile(r"^\s*#\s*(define|undef|if|ifdef|ifndef|elif|else|endif)\b", re.MULTILINE)


@lru_cache(maxsize=64)
def code_lines(text: str) -> CodeLines:
    prepared = _BLANKED.sub("", text)
    if not _MACROS.search(prepared):
        # Nothing for a preprocessor to do (most submissions): the same lines, 50 times
        # faster (pcpp takes 1 to 3 ms for a 40-line file on a quiet machine, 80 on a busy one).
        return _raw(prepared)
    from grader.source.preprocessor import preprocessed  # pcpp loads for macros only

    expanded = preprocessed(prepared)
    if expanded is None:
        return _raw(text)
    lines: list[tuple[int, str]] = []
    number = 1
    for row in expanded.split("\n"):
        marker = _LINE_MARKER.match(row.strip())
        if marker:
            number = int(marker.group(1))
            continue
        if row.strip():
            lines.append((number, row))
        number += 1
    return CodeLines(tuple(lines))


def _name(name: str) -> str:
    return rf"(?<![\w.]){re.escape(name)}\b"


def coefficient_lines(code: CodeLines, index: int, uniform: str = "sh") -> list[int]:
    """Lines that read uniform[index]; where none reads it by a literal index (a loop),
    every line that reads the uniform at all."""
    literal = code.matching(rf"{_name(uniform)}\s*\[\s*0*{index}\s*\]")
    if literal:
        return literal
    return code.matching(rf"{_name(uniform)}\s*\[\s*[^\]\d\s][^\]]*\]")


def alias_lines(code: CodeLines, index: int, uniform: str = "sh") -> list[int]:
    """Lines that use a variable assigned from uniform[index] (`vec3 L22 = sh[8];`)."""
    pattern = re.compile(rf"\b(\w+)\s*=\s*{_name(uniform)}\s*\[\s*0*{index}\s*\]\s*(\.\w+)?\s*[;,)]")
    names = {m.group(1) for _, text in code.lines for m in pattern.finditer(text)}
    found: list[int] = []
    for name in sorted(names):
        found += [n for n in code.matching(_name(name)) if n not in found]
    return found


def definition_lines(code: CodeLines, name: str) -> list[int]:
    """Lines that give `name` its value (`const float k2 = ...`, `k2 = ...`)."""
    return code.matching(rf"{_name(name)}\s*=(?!=)")


def uses_of(code: CodeLines, name: str) -> list[int]:
    return code.matching(_name(name))


def assignment_lines(code: CodeLines, variable: str) -> list[int]:
    """Lines that write `variable` (=, +=, *=, ...), not those that compare it."""
    return code.matching(rf"{_name(variable)}\s*(\.\w+\s*)?([-+*/]?=)(?!=)")


def call_lines(code: CodeLines, function: str) -> list[int]:
    return code.matching(rf"{_name(function)}\s*\(")


def swizzle_lines(code: CodeLines, uniform: str = "sh") -> list[int]:
    """Lines that pick colour components: `sh[3].r`, `.bgr`, `e.rrr`, `vec3(e.r)`."""
    return code.matching(r"\.\s*[rgbxyz]{1,4}\b(?!\s*\()")


def variables_assigned_from(code: CodeLines, source: str) -> list[str]:
    """Names declared or assigned from an expression that uses `source`."""
    pattern = re.compile(rf"\b(\w+)\s*(?:\.\w+\s*)?=(?!=)([^;]*){_name(source)}")
    return sorted({m.group(1) for _, text in code.lines for m in pattern.finditer(text)} - {source})


@lru_cache(maxsize=64)
def expanded_rows(text: str) -> tuple[str, tuple[int, ...]]:
    """The code the compiler reads, macros expanded, and each row's physical line.

    The rows a parser is given: the directives the C preprocessor does not know and
    `#line` blanked (as in `code_lines`), comments kept (a parser skips them).  Without
    macros the rows are the student's lines themselves."""
    prepared = _BLANKED.sub("", text)
    if not _MACROS.search(prepared):
        rows = prepared.split("\n")
        return prepared, tuple(range(1, len(rows) + 1))
    from grader.source.preprocessor import preprocessed

    expanded = preprocessed(prepared)
    if expanded is None:
        rows = prepared.split("\n")
        return prepared, tuple(range(1, len(rows) + 1))
    kept: list[str] = []
    numbers: list[int] = []
    number = 1
    for row in expanded.split("\n"):
        marker = _LINE_MARKER.match(row.strip())
        if marker:
            number = int(marker.group(1))
            kept.append("")
            numbers.append(number)
            continue
        kept.append(row)
        numbers.append(number)
        number += 1
    return "\n".join(kept), tuple(numbers)
