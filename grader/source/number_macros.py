"""Object-like macros that stand for a number (`#define K1 0.492043`, `#define K4
(sqrt(PI) / 2.0)`), with their values, for a diagnosis that names a constant where it
is defined: the expanded code the reader sees shows only the value in the macro's place.

A body is evaluated as GLSL folds it (`grader.source.constants`), the macros defined
above it put in by their values; a body that is not a constant expression (`sh[7]`, a
function-like macro, a variable) has no value and is not listed.  Only macros the
source uses after their definition are listed.  Read for failing grades only.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from grader.source.constants import Evaluator
from grader.source.paths import descendants
from grader.source.syntax import parse

_DEFINE = re.compile(r"^[ \t]*#[ \t]*define[ \t]+([A-Za-z_]\w*)[ \t]+(.+?)[ \t]*(?://.*)?$")
_SAFE = re.compile(r"[\w\s.+\-*/(),]*")  # a body the evaluator may read: no subscript, no `;`


@dataclass(frozen=True)
class NumberMacro:
    name: str
    value: float
    line: int  # the student's line of the #define
    text: str  # the directive as written, stripped
    integer: bool  # an int (`#define N 9`), not a float
    integer_division: bool  # an int / int in its body (0 in GLSL where 0.5 was meant)
    expansion: str = ""  # its body as the preprocessor expands it (the macros above put in)


def fold(body: str) -> tuple[float, bool, bool] | None:
    """The value of a macro body folded as GLSL would, whether it is an int, and whether
    an int division is in it (None: not a constant)."""
    if not _SAFE.fullmatch(body) or len(body) > 200:
        return None
    tree = parse(f"const float macro_value = ({body});\n")
    declarator = next((n for n in descendants(tree.root_node) if n.type == "init_declarator"), None)
    value = declarator.child_by_field_name("value") if declarator is not None else None
    if value is None or tree.root_node.has_error:
        return None
    evaluator = Evaluator({}, frozenset())
    result = evaluator.value(value)
    return None if result is None else (result[0], result[1], evaluator.divided)


@lru_cache(maxsize=32)
def number_macros(text: str) -> tuple[NumberMacro, ...]:
    """The number macros `text` defines and uses afterwards, in order."""
    if "define" not in text:
        return ()
    rows = text.split("\n")
    known: dict[str, tuple[str, str]] = {}  # name -> (value, expansion)
    found = []
    for number, row in enumerate(rows, 1):
        match = _DEFINE.match(row)
        if not match:  # a function-like macro (`#define F(x) ...`) has no space after its name
            continue
        name, body = match.group(1), match.group(2)
        expansion = body
        for other, (value, expanded) in known.items():
            body = re.sub(rf"\b{re.escape(other)}\b", f"({value})", body)
            expansion = re.sub(rf"\b{re.escape(other)}\b", lambda _, e=expanded: e, expansion)
        result = fold(body)
        if result is None:
            continue
        known[name] = (str(int(result[0])) if result[1] else repr(result[0]), expansion)
        used = re.compile(rf"\b{re.escape(name)}\b")
        if any(used.search(r) for r in rows[number:]):
            written = row.split("//", 1)[0].strip()
            found.append(NumberMacro(name, result[0], number, written, result[1], result[2], expansion))
    return tuple(found)


def top_level_parts(body: str) -> list[str]:
    """`body` split at its commas outside parentheses."""
    parts, depth, start = [], 0, 0
    for i, ch in enumerate(body):
        depth += {"(": 1, ")": -1}.get(ch, 0)
        if ch == "," and depth == 0:
            parts.append(body[start:i])
            start = i + 1
    return [*parts, body[start:]]
