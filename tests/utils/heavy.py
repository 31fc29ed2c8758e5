"""Inputs whose work grows fastest with their size: the worst cases known for the
service's highlighting, diff and similarity (issue 24 item 2)."""

from __future__ import annotations

UNCLOSED_COMMENTS = ("/*x" * 21000).encode()  # 63 KB, no `*/`: pygments' GLSL rule is quadratic on it
# 62 KB of one-character tokens: the most tokens (and so the most lexer steps) a file can have
ONE_CHARACTER_TOKENS = ("x." * 31000).encode()


def near_copies(n: int) -> tuple[list[str], list[str]]:
    """Two files of `n` lines, the second with a variable renamed on every line and a line
    inserted every 50: what a student who copied and disguised a file sends.  Every line
    differs, so difflib.HtmlDiff compared each with every other (22 s for 300 lines)."""
    a = [
        f"  float v{i} = clamp(pow(max(dot(n, light[{i % 8}]), 0.0), shine) * {i % 13}.5, 0.0, 1.0); // {i}"
        for i in range(n)
    ]  # not the template's formula, whose fingerprints the similarity leaves out
    b = []
    for i, line in enumerate(a):
        b.append(line.replace("dot(n,", "dot(normal,"))
        if i % 50 == 49:
            b.append(f"  // added {i}")
    return a, b
