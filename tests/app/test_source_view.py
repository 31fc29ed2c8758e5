"""The student's source on the result page (app.views.source_view): highlighted in one
linear pass whatever the file holds (pygments' own GLSL rule is quadratic on an
unclosed `/*`), plain escaped text with the reason past the time bound or the line cap."""

from __future__ import annotations

from app.views.source_view import MAX_LINES, highlighted


def test_an_unclosed_comment_runs_to_the_end_of_the_file() -> None:
    """63 KB of `/*x` with no `*/`: pygments' rule took 28 s on it; this one is one token
    (no deadline needed: the bound is far from reached, so it is highlighted)."""
    text = "void main() {}\n" + "/*x" * 21000
    shown = highlighted(text, bound_s=60.0)
    assert shown.plain == ""
    assert len(shown.lines) == 2
    assert shown.lines[1] == f'<span class="cm">{"/*x" * 21000}</span>'
    assert '<span class="kt">void</span>' in shown.lines[0]


def test_a_closed_comment_is_still_one_comment_across_lines() -> None:
    shown = highlighted("/* a\n * b */ float x;\n", bound_s=60.0)
    assert shown.lines[0] == '<span class="cm">/* a</span>'
    assert shown.lines[1].startswith('<span class="cm"> * b */</span>')
    assert '<span class="kt">float</span>' in shown.lines[1]


def test_past_the_bound_the_lines_are_plain_escaped_text() -> None:
    text = "float a<b;\n" * 10 + "@" * 20000 + "\n"
    shown = highlighted(text, bound_s=0.0)
    assert shown.plain == "too_slow"
    assert len(shown.lines) == 11 and shown.lines[0] == "float a&lt;b;"
    assert "<span" not in "".join(shown.lines)


def test_past_the_line_cap_the_lines_are_plain() -> None:
    shown = highlighted("x<1;\n" * (MAX_LINES + 1), bound_s=60.0)
    assert shown.plain == "too_long"
    assert len(shown.lines) == MAX_LINES + 1 and shown.lines[0] == "x&lt;1;"
