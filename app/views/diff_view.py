"""Two submissions side by side, the lines that differ marked (the instructor's diff).

`difflib.HtmlDiff` compares every line of a changed block with every other to find the
most alike (quadratic in the block's lines, each comparison quadratic in characters),
on top of SequenceMatcher's own worst case: two 300-line near-copies took it 22 s on
the event loop, 600 lines over 250 s, and near-copies are what the similar pairs invite
an instructor to open.  Here:

- the lines are aligned by their longest common subsequence, rapidfuzz's bit-parallel
  Indel opcodes on whole lines: O(⌈n/64⌉·m) whatever the lines are (5000 near-copy
  lines: 10 ms; difflib.SequenceMatcher took 2.9 s on them);
- a changed block pairs its lines in order, the k-th with the k-th, never all with all;
- the characters of a pair are compared the same way when both lines are at most
  `_INTRALINE` characters long, else the whole line is marked.

So the work is bounded by construction once the input is capped (`MAX_DIFF_LINES`:
past it, "too large to compare").  The rows are drawn in a thread (app.http.bounded_work
.off_loop) that checks a deadline (`DIFF_BOUND_S`) between blocks and changed lines; past it, `line_by_line`
(line k beside line k, linear) is shown with the reason.
"""

from __future__ import annotations

import hashlib
import time
from collections import OrderedDict
from html import escape
from itertools import zip_longest
from threading import Lock
from typing import Literal

from rapidfuzz.distance import Indel

DIFF_BOUND_S = 5.0
MAX_DIFF_LINES = 5000  # a course shader has 60 to 300 lines; 64 KiB of newlines has 65 536
_INTRALINE = 1000  # characters: longer lines are marked whole
DiffFallback = Literal["", "too_slow", "too_large"]
Block = tuple[str, int, int, int, int]


class _Late(Exception):
    """The deadline passed while the rows were drawn."""


def _cell(number: int | None, html: str, kind: str) -> str:
    if number is None:
        return '<td class="diff_header"></td><td class="diff_text diff_none"></td>'
    mark = f" diff_{kind}" if kind else ""
    return f'<td class="diff_header">{number}</td><td class="diff_text{mark}">{html}</td>'


def _row(left: tuple[int | None, str, str], right: tuple[int | None, str, str]) -> str:
    changed = " changed" if left[2] or right[2] else ""
    return f'<tr class="diff_row{changed}">{_cell(*left)}{_cell(*right)}</tr>'


def _marked_pair(a: str, b: str) -> tuple[str, str]:
    """The two lines' HTML with the differing characters marked (long lines whole)."""
    if len(a) > _INTRALINE or len(b) > _INTRALINE:
        return escape(a), escape(b)
    left: list[str] = []
    right: list[str] = []
    for tag, i1, i2, j1, j2 in _merged(Indel.opcodes(a, b).as_list()):
        if tag == "equal":
            left.append(escape(a[i1:i2]))
            right.append(escape(b[j1:j2]))
            continue
        if i2 > i1:
            left.append(f'<span class="diff_chg">{escape(a[i1:i2])}</span>')
        if j2 > j1:
            right.append(f'<span class="diff_chg">{escape(b[j1:j2])}</span>')
    return "".join(left), "".join(right)


def _merged(opcodes: list[tuple[str, int, int, int, int]]) -> list[Block]:
    """The opcodes with each run of deletions and insertions joined into one change."""
    out: list[Block] = []
    for tag, i1, i2, j1, j2 in opcodes:
        if tag != "equal" and out and out[-1][0] == "change":
            out[-1] = ("change", out[-1][1], i2, out[-1][3], j2)
        else:
            out.append((tag if tag == "equal" else "change", i1, i2, j1, j2))
    return out


def _table(heading_a: str, heading_b: str, rows: list[str]) -> str:
    return (
        '<table class="diff"><colgroup><col class="diff_number"><col class="diff_side">'
        '<col class="diff_number"><col class="diff_side"></colgroup>'
        f'<thead><tr><th scope="col" class="diff_header">#</th><th scope="col">{escape(heading_a)}</th>'
        f'<th scope="col" class="diff_header">#</th><th scope="col">{escape(heading_b)}</th></tr></thead>'
        f"<tbody>{''.join(rows)}</tbody></table>"
    )


def _changed_block(a: list[str], b: list[str], block: Block, deadline: float) -> list[str]:
    _tag, i1, i2, j1, j2 = block
    rows = []
    for k in range(max(i2 - i1, j2 - j1)):
        if time.monotonic() > deadline:
            raise _Late()
        i, j = i1 + k, j1 + k
        if i < i2 and j < j2:
            left, right = _marked_pair(a[i], b[j])
            rows.append(_row((i + 1, left, "chg"), (j + 1, right, "chg")))
        elif i < i2:
            rows.append(_row((i + 1, escape(a[i]), "sub"), (None, "", "")))
        else:
            rows.append(_row((None, "", ""), (j + 1, escape(b[j]), "add")))
    return rows


def side_by_side(
    a: list[str], b: list[str], heading_a: str, heading_b: str, deadline: float = float("inf")
) -> str:
    """The aligned diff as an HTML table; _Late past `deadline` (time.monotonic())."""
    rows: list[str] = []
    for block in _merged(Indel.opcodes(a, b).as_list()):
        if time.monotonic() > deadline:
            raise _Late()
        _tag, i1, i2, j1, j2 = block
        if block[0] == "equal":
            rows += [_row((i + 1, escape(a[i]), ""), (j + 1, escape(b[j]), "")) for i, j in
                     zip(range(i1, i2), range(j1, j2), strict=True)]  # fmt: skip
        else:
            rows += _changed_block(a, b, block, deadline)
    return _table(heading_a, heading_b, rows)


def line_by_line(a: list[str], b: list[str], heading_a: str, heading_b: str) -> str:
    """Line k beside line k, those that differ marked whole: linear, the fallback."""
    rows = []
    for k, (left, right) in enumerate(zip_longest(a, b), start=1):
        kind = "" if left == right else "chg"
        rows.append(
            _row(
                (None, "", "") if left is None else (k, escape(left), kind),
                (None, "", "") if right is None else (k, escape(right), kind),
            )
        )
    return _table(heading_a, heading_b, rows)


_cache: OrderedDict[str, str] = OrderedDict()
_cache_lock = Lock()
_CACHED = 32


def compared(
    a: list[str], b: list[str], heading_a: str, heading_b: str, bound_s: float = DIFF_BOUND_S
) -> tuple[str, DiffFallback]:
    """The diff's HTML and why it is not the aligned one ("" when it is); the aligned
    ones cached.  Up to `bound_s` of work: call it from a thread."""
    if max(len(a), len(b)) > MAX_DIFF_LINES:
        return "", "too_large"
    key = hashlib.sha256(repr((a, b, heading_a, heading_b)).encode("utf-8", "surrogatepass")).hexdigest()
    with _cache_lock:
        if key in _cache:
            _cache.move_to_end(key)
            return _cache[key], ""
    try:
        table = side_by_side(a, b, heading_a, heading_b, time.monotonic() + bound_s)
    except _Late:  # not cached: on a quieter machine it may fit its bound
        return line_by_line(a, b, heading_a, heading_b), "too_slow"
    with _cache_lock:
        _cache[key] = table
        while len(_cache) > _CACHED:
            _cache.popitem(last=False)
    return table, ""
