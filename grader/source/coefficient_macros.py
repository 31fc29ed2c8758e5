"""Macros that stand for a coefficient (`#define L21 sh[7]`), read from the parse tree
of the source as written (the reading's tree is of the expanded code, where they are gone).

A macro named as the lecture names a coefficient (L00, L1m1, L1_1, L10, L11, L2m2, ...,
L22, any case) says which `sh[k]` the student meant; where its value reads another
index, the `#define` is the mistake, not the lines that use it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from grader.source.syntax import Node, parse, text_of

_NAMED = re.compile(r"^L_?([012])(m|n|-|_m|_n|_)?([012])$", re.IGNORECASE)


@dataclass(frozen=True)
class CoefficientMacro:
    name: str
    index: int  # the k of the `uniform[k]` it expands to
    meant: int | None  # the k its name says (L21 -> 7), None for other names
    line: int  # the student's line of the #define
    text: str  # the directive as written


def named_index(name: str) -> int | None:
    """The coefficient a lecture-style name says: L00 -> 0, L1m1 -> 1, L22 -> 8."""
    match = _NAMED.match(name)
    if match is None:
        return None
    if match.group(2) == "_":  # L1_1: L11 or L1-1, the name does not say
        return None
    band, minus, order = int(match.group(1)), bool(match.group(2)), int(match.group(3))
    if order > band or (minus and order == 0):
        return None
    m = -order if minus else order
    return band * band + band + m


@lru_cache(maxsize=32)
def coefficient_macros(text: str, uniform: str = "sh") -> tuple[CoefficientMacro, ...]:
    """Every object-like macro whose whole value is `uniform[k]` (parentheses allowed)."""
    if "define" not in text:  # most sources: no second tree
        return ()
    value = re.compile(rf"^\(?\s*{re.escape(uniform)}\s*\[\s*(\d+)\s*\]\s*\)?$")
    found: list[CoefficientMacro] = []
    stack: list[Node] = [parse(text).root_node]
    while stack:
        node = stack.pop()
        stack.extend(node.named_children)
        if node.type != "preproc_def":
            continue
        name, body = node.child_by_field_name("name"), node.child_by_field_name("value")
        if name is None or body is None:
            continue
        match = value.match(text_of(body).strip())
        if match:
            found.append(
                CoefficientMacro(
                    text_of(name), int(match.group(1)), named_index(text_of(name)),
                    int(node.start_point[0]) + 1, text_of(node).strip(),
                )
            )  # fmt: skip
    return tuple(sorted(found, key=lambda m: m.line))
