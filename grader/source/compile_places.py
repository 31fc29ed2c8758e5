"""Where a compile error is written, where Mesa reports it on another line of the same
statement: a bracket left open lines above the `;` that ends the statement, and the
follow-on errors Mesa reports on the statement's first line for a name used lines below."""

from __future__ import annotations

import re

from grader.source.compile_hints import unfinished_above
from grader.text import Text

_OPEN_EXPECTED = re.compile(r"syntax error, unexpected (\S+?),? expecting .*'([)\]])'")
_PAIRS = {")": "(", "]": "["}


def _code(row: str) -> str:
    return row.split("//")[0].rstrip()


def _ends_statement(code: str) -> bool:
    stripped = code.strip()
    return stripped.endswith((";", "{", "}")) or stripped.startswith("#") or stripped.endswith("*/")


def statement_start(lines: list[str], line: int) -> int:
    """The first line of the statement that line `line` (1-based) belongs to: the line
    after the last code line above it that ends a statement, opens or closes a block."""
    start = line
    for number in range(line - 1, 0, -1):
        code = _code(lines[number - 1])
        if not code.strip():
            continue
        if _ends_statement(code):
            break
        start = number
    return start


def same_statement(lines: list[str], first: int, last: int) -> bool:
    """Whether lines `first` to `last` (1-based, first <= last) are one statement."""
    if not 1 <= first <= last <= len(lines):
        return False
    return all(not _ends_statement(_code(lines[n - 1])) for n in range(first, last))


def unclosed_bracket(text: str, line: int | None, lines: list[str]) -> tuple[int, int] | None:
    """(line, column), 1-based, of the bracket a statement leaves open where Mesa reports
    "unexpected ';', expecting ')'" at its end (`(x * x - y * y + k3 * ...` never
    closed, the `;` three lines below); None where that bracket is on Mesa's own line or
    the statement's brackets do not say which one is open."""
    found = _OPEN_EXPECTED.search(text)
    if line is None or found is None or not 1 <= line <= len(lines):
        return None
    wanted = _PAIRS[found.group(2)]
    opened: list[tuple[str, int, int]] = []
    for number in range(statement_start(lines, line), line + 1):
        for column, char in enumerate(_code(lines[number - 1]), start=1):
            if char in "([":
                opened.append((char, number, column))
            elif char in ")]":
                if not opened or opened[-1][0] != _PAIRS[char]:
                    return None  # the brackets do not nest: no single one is open
                opened.pop()
    left = [(n, c) for char, n, c in opened if char == wanted]
    if not left or left[-1][0] == line:
        return None
    return left[-1]


def written_above(text: str, line: int | None, lines: list[str]) -> tuple[int, Text] | None:
    """The line above Mesa's where the edit goes, and what to write there: a statement
    left without its ';' (`unfinished_above`), a bracket left open."""
    above = unfinished_above(text, line, lines)
    if above is not None:
        return above, Text(
            f" Line {above}, before it, does not end its statement: add the ';' (or the ')') "
            "it lacks at its end.",
            f" その前の {above} 行目で文が終わっていません。行末に足りない ';'（または ')'）を"
            "書いてください。",
        )
    bracket = unclosed_bracket(text, line, lines)
    if bracket is None:
        return None
    number, column = bracket
    char = lines[number - 1][column - 1]
    closing = ")" if char == "(" else "]"
    return number, Text(
        f" The '{char}' at line {number}, column {column} is never closed: the statement ends on line "
        f"{line} with it still open. Write the '{closing}' where the part it brackets ends.",
        f" {number} 行目 {column} 文字目の '{char}' が閉じられていません。文は {line} 行目で開いたまま"
        f"終わっています。括弧で囲む部分の終わりに '{closing}' を書いてください。",
    )
