"""Which columns of a grading worksheet are the identifier, the grade, its maximum and the
feedback, in whatever language the teacher's Moodle wrote them.

By name first (Moodle's own strings in every pack we know: app.exports.moodle_strings),
then by what the columns hold, which is the same in every language: the identifier's
values are one word and a number ("Participant 1234", "参加者1234", "Teilnehmer/in 7"),
the maximum grade is the same number on every row, and Moodle always writes the grade
just before it (mod/assign/gradingtable.php).  A site's own identity columns (a
university ID, an e-mail) hold neither shape, so they are never taken for one of these.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass

from app.exports.moodle_strings import every

_IDENTIFIER_VALUE = re.compile(r"^\s*(?P<prefix>\D*?)\s*(?P<number>\d+)\s*$")
_NUMBER = re.compile(r"^\s*-?\d+(?:[.,]\d+)?\s*$")
_TIME = re.compile(r"\d{1,2}:\d{2}")


@dataclass(frozen=True)
class Columns:
    identifier: int | None
    grade: int | None
    maximum: int | None
    feedback: int | None


def participant_number(value: str) -> str | None:
    """The participant's number in an identifier cell ("参加者1234" -> "1234")."""
    match = _IDENTIFIER_VALUE.match(value)
    return match["number"] if match else None


def _named(header: Sequence[str], field: str) -> list[int]:
    names = every(field)
    return [k for k, h in enumerate(header) if h.strip().casefold() in names]


def _cells(rows: Sequence[Sequence[str]], column: int) -> list[str]:
    return [row[column] if column < len(row) else "" for row in rows]


def _holds_identifiers(rows: Sequence[Sequence[str]], column: int) -> bool:
    """Every non-empty cell is one prefix (no digits) and a number, the same prefix on every
    row, and the prefix is a word: "Participant 12" is, "12" (a university ID) is not."""
    prefixes = set()
    filled = 0
    for cell in _cells(rows, column):
        if not cell.strip():
            continue
        match = _IDENTIFIER_VALUE.match(cell)
        if match is None:
            return False
        prefixes.add(match["prefix"].strip().casefold())
        filled += 1
    return filled > 0 and len(prefixes) == 1 and next(iter(prefixes)) != ""


def _numbers_or_empty(rows: Sequence[Sequence[str]], column: int) -> bool:
    return all(not c.strip() or _NUMBER.match(c) for c in _cells(rows, column))


def _one_number(rows: Sequence[Sequence[str]], column: int) -> bool:
    cells = {c.strip() for c in _cells(rows, column)}
    return len(cells) == 1 and bool(_NUMBER.match(next(iter(cells))))


def _identifier(header: Sequence[str], rows: Sequence[Sequence[str]]) -> int | None:
    named = _named(header, "identifier")
    # Named and holding identifiers; then any column holding them (a pack we do not know);
    # then a named column even when empty (a worksheet with no participant yet).
    for candidates in (named, range(len(header))):
        for column in candidates:
            if _holds_identifiers(rows, column):
                return column
    return named[0] if named else None


def _grade_and_maximum(
    header: Sequence[str], rows: Sequence[Sequence[str]], after: int
) -> tuple[int | None, int | None]:
    grade = next(iter(_named(header, "grade")), None)
    maximum = next(iter(_named(header, "maximum")), None)
    if grade is not None:
        return grade, maximum if maximum is not None else None
    if maximum is not None and maximum > 0:
        return maximum - 1, maximum
    # By content: the first column after the identifier with the same number on every row
    # whose left neighbour holds numbers or nothing (grades not given yet are empty).
    if not rows:
        return None, None
    for column in range(after + 2, len(header)):
        if _one_number(rows, column) and _numbers_or_empty(rows, column - 1):
            return column - 1, column
    return None, None


def _feedback(header: Sequence[str], rows: Sequence[Sequence[str]], maximum: int | None) -> int | None:
    """Named; else by place and content: Moodle writes the comments last, after the
    "Last modified (grade)" column, whose cells are "-" or a date and time; a last column
    holding one of those is that column (no comments plugin), not the feedback."""
    named = _named(header, "feedback")
    if named:
        return named[0]
    last = len(header) - 1
    if maximum is None or last <= maximum + 1 or not rows:
        return None
    if any(c.strip() == "-" or _TIME.search(c) for c in _cells(rows, last)):
        return None
    return last


def find_columns(header: Sequence[str], rows: Sequence[Sequence[str]]) -> Columns:
    """The columns of a worksheet whose first row is `header` and data rows `rows`."""
    identifier = _identifier(header, rows)
    grade, maximum = _grade_and_maximum(header, rows, identifier if identifier is not None else -1)
    return Columns(identifier, grade, maximum, _feedback(header, rows, maximum))
