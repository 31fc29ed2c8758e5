"""The program's statements in order, each with what it writes and where it stands.

A flat list over `grader.source.syntax`'s tree of the expanded source: every
declaration with a value and every assignment statement, the variable it writes
(a plain name; a component or element write keeps its base name), its operator,
the names it mentions, and the loops and the block around it.  What a diagnosis
asks of a statement's neighbours (was this value read before it was replaced?)
is answered here; loaded by failing grades only.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from grader.source.lines import expanded_rows
from grader.source.syntax import Node, parse, text_of

LOOPS = frozenset({"for_statement", "while_statement", "do_statement"})
_NAME = re.compile(r"[A-Za-z_]\w*")


@dataclass(frozen=True)
class Statement:
    index: int
    function: int  # the start byte of the function it is in
    line: int  # the student's line it starts on
    variable: str  # what it writes ("" for a statement that writes nothing)
    operator: str  # "=", "+=", ... ("decl" for a declaration's value, "" for none)
    plain: bool  # whether it writes the whole variable (no component, no element)
    value: str  # the expression on the right of the operator, as written
    text: str  # the statement as written, its `;` left off
    mentions: frozenset[str]  # every name it mentions
    loops: tuple[int, ...]  # the start bytes of the loops around it, outermost first
    block: int  # the start byte of the block it is in


def mentions(text: str) -> frozenset[str]:
    return frozenset(_NAME.findall(text))


def _written(left: Node) -> tuple[str, bool]:
    node, plain = left, True
    while node.type in ("field_expression", "subscript_expression", "parenthesized_expression"):
        plain = False
        node = node.named_children[0]
    return (text_of(node), plain) if node.type == "identifier" else ("", False)


def _made(node: Node, function: int, loops: tuple[int, ...], block: int, line: int) -> list[Statement]:
    text = text_of(node).rstrip(";").strip()

    def made(variable: str = "", operator: str = "", plain: bool = False, value: str = "") -> Statement:
        named = mentions(text)
        return Statement(0, function, line, variable, operator, plain, value, text, named, loops, block)

    if node.type == "declaration":
        found = []
        for declarator in node.children_by_field_name("declarator"):
            value = declarator.child_by_field_name("value")
            name = declarator.child_by_field_name("declarator")
            if declarator.type == "init_declarator" and value is not None and name is not None:
                variable, _ = _written(name if name.type == "identifier" else name.named_children[0])
                found.append(made(variable, "decl", True, text_of(value)))
        return found or [made()]
    inner = node.named_children[0] if node.named_children else None
    if inner is not None and inner.type == "assignment_expression":
        left, right, op = (inner.child_by_field_name(f) for f in ("left", "right", "operator"))
        if left is not None and right is not None and op is not None:
            variable, plain = _written(left)
            return [made(variable, text_of(op), plain, text_of(right))]
    return [made()]


@lru_cache(maxsize=16)
def statements(text: str) -> tuple[Statement, ...]:
    """Every declaration and expression statement inside a function, in order."""
    code, numbers = expanded_rows(text)
    found: list[Statement] = []

    def walk(node: Node, function: int, loops: tuple[int, ...], block: int) -> None:
        if node.type == "function_definition":
            function = node.start_byte
        if node.type == "compound_statement":
            block = node.start_byte
        if function >= 0 and node.type in ("declaration", "expression_statement"):
            row = node.start_point[0]
            line = numbers[row] if row < len(numbers) else row + 1
            found.extend(_made(node, function, loops, block, line))
            return
        inner = (*loops, node.start_byte) if node.type in LOOPS else loops
        for child in node.children:
            walk(child, function, inner, block)

    walk(parse(code).root_node, -1, (), -1)
    return tuple(
        Statement(i, s.function, s.line, s.variable, s.operator, s.plain, s.value, s.text, s.mentions,
                  s.loops, s.block)
        for i, s in enumerate(found)
    )  # fmt: skip
