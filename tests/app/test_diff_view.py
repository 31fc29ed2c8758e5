"""The instructor's diff (app.views.diff_view): aligned by the lines' longest common
subsequence, changed characters marked, escaped; line by line past its time bound, and
"too large to compare" past its line cap.  The work is bounded by construction, so the
near-copies that froze difflib.HtmlDiff for minutes are aligned here like any pair."""

from __future__ import annotations

import re

from app.views.diff_view import MAX_DIFF_LINES, compared, line_by_line, side_by_side
from tests.utils.heavy import near_copies


def rows(table: str) -> list[str]:
    return re.findall(r"<tr class=\"diff_row[^\"]*\">.*?</tr>", table)


def test_near_copies_are_aligned_with_their_changes_marked() -> None:
    for n in (300, 600, MAX_DIFF_LINES - 100):
        a, b = near_copies(n)
        table, fallback = compared(a, b, "a.vert", "b.vert", bound_s=600.0)  # never reached
        assert fallback == ""
        found = rows(table)
        assert len(found) == len(b)  # every line of b once; a's lines beside their own
        assert all("diff_row changed" in r for r in found)  # every line renamed, some added
        assert "ormal</span>, light[" in table  # the rename marked within its line
        assert '<td class="diff_header"></td><td class="diff_text diff_none"></td>' in table  # an insertion


def test_a_replaced_block_pairs_its_lines_in_order() -> None:
    a, b = ["same", "old one", "old two", "same too"], ["same", "new one", "same too"]
    table = side_by_side(a, b, "a", "b")
    found = rows(table)
    assert len(found) == 4
    assert ">2</td>" in found[1] and "one" in found[1] and "diff_chg" in found[1]
    assert "diff_sub" in found[2] and "old two" in found[2] and "diff_none" in found[2]


def test_text_and_headings_are_escaped() -> None:
    table, _ = compared(["<script>x</script>"], ["<b>y</b>"], "<i>a</i>.vert", "b&c.vert")
    assert "<script>" not in table and "<b>" not in table and "<i>" not in table
    assert "&lt;i&gt;a&lt;/i&gt;.vert" in table and "b&amp;c.vert" in table


def test_past_the_bound_the_lines_are_shown_line_by_line() -> None:
    a, b = near_copies(400)
    table, fallback = compared(a, b, "a", "b", bound_s=0.0)
    assert fallback == "too_slow"
    assert table == line_by_line(a, b, "a", "b")
    assert len(rows(table)) == len(b)  # line k beside line k
    assert "diff_chg" in table and "<span" not in table  # whole lines marked, nothing aligned


def test_past_the_line_cap_nothing_is_compared() -> None:
    a = ["x"] * (MAX_DIFF_LINES + 1)
    assert compared(a, ["x"], "a", "b") == ("", "too_large")
