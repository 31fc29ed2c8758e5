"""How much text the preprocessor makes of a shader's macros, estimated without expanding.

A "preprocessor bomb" (`#define A1 A0 A0 A0 ...`, each level ten times the last) makes
the driver's compiler run for minutes inside its preprocessor.  When a grade times out
while compiling, this estimate says whether the time went into preprocessing, so the
student is told to look at the macros, not at a loop.

The estimate counts tokens: a macro's size is the sum of its body's tokens, each macro
name in it counted as that macro's size (a name inside its own expansion stays a name,
as the preprocessor does).  Arguments of function-like macros are counted as written,
so the estimate is a lower bound for macros that repeat their arguments.  pcpp (used
by grader.source.lines) would expand the bomb too; counting is linear in the source.
"""

from __future__ import annotations

import re

from grader.source.loops import blank_comments

_DEFINE = re.compile(r"^[ \t]*#[ \t]*define[ \t]+(\w+)(\([^)]*\))?(.*)$", re.MULTILINE)
_TOKEN = re.compile(r"\w+|\S")
PREPROCESSOR_BOMB_TOKENS = 1_000_000  # far above any real shader (the template is ~300)


def _joined(text: str) -> str:
    """Backslash-newline continuations joined, each replaced by a space and kept as a
    newline at the end of the directive so line numbers stay put elsewhere."""
    return re.sub(r"\\\n", " ", blank_comments(text))


def expanded_tokens(text: str) -> int:
    """The number of tokens the code outside directives expands to (an estimate)."""
    code = _joined(text)
    bodies = {m.group(1): _TOKEN.findall(m.group(3)) for m in _DEFINE.finditer(code)}
    sizes: dict[str, int] = {}

    def size(name: str, open_names: frozenset[str]) -> int:
        if name in sizes:
            return sizes[name]
        inner = open_names | {name}
        total = sum(
            size(token, inner) if token in bodies and token not in inner else 1 for token in bodies[name]
        )
        sizes[name] = total
        return total

    total = 0
    for line in code.split("\n"):
        if line.lstrip().startswith("#"):
            continue
        for token in _TOKEN.findall(line):
            total += size(token, frozenset()) if token in bodies else 1
    return total


def is_preprocessor_bomb(text: str) -> bool:
    try:
        return expanded_tokens(text) > PREPROCESSOR_BOMB_TOKENS
    except RecursionError:  # macros nested deeper than Python's stack: a bomb by any measure
        return True
