"""Cells that a spreadsheet will not run: OWASP's rule against CSV (formula) injection.

A Moodle folder or a file name is chosen by a student; Excel, LibreOffice and Google
Sheets run a cell that begins with `=`, `+`, `-` or `@` as a formula (`=HYPERLINK(...)`,
`+cmd|...`), and a leading tab or carriage return can hide such a start.  Prefixing a
single quote makes the spreadsheet show the text as text; a program reading the CSV sees
the quote, which is the price OWASP accepts.
"""

from __future__ import annotations

FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")


def safe_cell(value: str) -> str:
    """`value`, with a `'` in front when a spreadsheet would read it as a formula."""
    return "'" + value if value.startswith(FORMULA_STARTS) else value
