"""Edits on an expression's operands and operators that keep its type (beside
`grader.repair.sites`'s literals, signs, names and swizzles): an integer division made a
float one (`3 / 4` -> `3.0 / 4.0`), a comparison made inclusive or strict (`m < l` ->
`m <= l`), a vector constructor's arguments in another order (`vec4(1.0, n)` ->
`vec4(n, 1.0)`), a term of a sum or difference deleted (`2 - c` -> `c`), and a sum that
starts from zero started from the formula's `-k5 L20`."""

from __future__ import annotations

import re
from itertools import permutations

from grader.repair.edits import Edit
from grader.source.syntax import Node, text_of

K5 = 0.247708
_VECTORS = {"vec2", "vec3", "vec4"}
_COMPARED = {"<": "<=", "<=": "<", ">": ">=", ">=": ">"}
_SH = re.compile(r"\buniform\s+vec3\s+sh\s*\[")
_READS_SH = re.compile(r"\bsh\s*\[")
MAX_ORDERS = 23  # every other order of at most 4 arguments


def _is_int_literal(node: Node) -> bool:
    return node.type == "number_literal" and text_of(node).isdigit()


def _in_int_context(node: Node) -> bool:
    """Whether `node` is read as an int: an index, or an int declaration's value."""
    outer = node.parent
    while outer is not None and outer.type in ("binary_expression", "parenthesized_expression"):
        node, outer = outer, outer.parent
    if outer is None:
        return False
    if outer.type == "subscript_expression" and outer.child_by_field_name("index") == node:
        return True
    if outer.type == "init_declarator" and outer.parent is not None:
        kind = outer.parent.child_by_field_name("type")
        return kind is not None and text_of(kind) in ("int", "uint")
    return False


def int_division(node: Node) -> list[Edit]:
    """`3 / 4` (0 in integers) as the float division the student meant."""
    left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
    operator = node.child_by_field_name("operator")
    if left is None or right is None or operator is None or text_of(operator) != "/":
        return []
    if not (_is_int_literal(left) and _is_int_literal(right)) or _in_int_context(node):
        return []
    written = f"{text_of(left)} / {text_of(right)}"
    floats = f"{text_of(left)}.0 / {text_of(right)}.0"
    return [Edit(f"({floats})", f"{written} -> {floats}", retyped=True)]


def comparison(node: Node) -> list[Edit]:
    """`<` <-> `<=`, `>` <-> `>=`: a loop or a test one step too short or too long."""
    operator = node.child_by_field_name("operator")
    left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
    if operator is None or left is None or right is None or text_of(operator) not in _COMPARED:
        return []
    if "number_literal" in (left.type, right.type):
        return []  # `i < 9`: its literal's edits say it (and `i <= 9` reads a 9-array past its end)
    other = _COMPARED[text_of(operator)]
    return [Edit(f"({text_of(left)} {other} {text_of(right)})", f"{text_of(operator)} -> {other}")]


def constructor_orders(node: Node) -> list[Edit]:
    """A vector built from 2 to 4 parts in each other order (the components are counted
    the same in every order, so the type stays)."""
    function, listed = node.child_by_field_name("function"), node.child_by_field_name("arguments")
    if function is None or listed is None or text_of(function) not in _VECTORS:
        return []
    parts = [text_of(c) for c in listed.children if c.is_named and c.type != "comment"]
    if not 2 <= len(parts) <= 4 or len(set(parts)) < 2:
        return []
    if any(_READS_SH.search(p) for p in parts):
        return []  # coefficients listed as their table is: an index edit says which is wrong
    made: list[Edit] = []
    seen = {tuple(parts)}
    for order in permutations(parts):
        if order not in seen and len(made) < MAX_ORDERS:
            seen.add(order)
            written = f"{text_of(function)}({', '.join(order)})"
            made.append(Edit(written, f"{text_of(node)} -> {written}"))
    return made


def deletions(node: Node, kind_of: dict[int, str]) -> list[Edit]:
    """`a + b` or `a - b` as one of its terms, where both have the type of the whole
    (`kind_of`: the known types, by start byte)."""
    operator = node.child_by_field_name("operator")
    left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
    if operator is None or left is None or right is None or text_of(operator) not in ("+", "-"):
        return []
    kinds = {kind_of.get(left.start_byte), kind_of.get(right.start_byte)}
    if len(kinds) != 1 or None in kinds:
        return []
    written = " ".join(text_of(node).split())
    return [Edit(f"({text_of(part)})", f"{written} -> {text_of(part)}") for part in (left, right)]


def _declares_sh(node: Node) -> bool:
    while node.parent is not None:
        node = node.parent
    return _SH.search(text_of(node)) is not None


def zero_start(node: Node) -> list[Edit]:
    """`vec3(0.0)` where a vec3 sum starts: started from `-k5 L20` instead."""
    function, listed = node.child_by_field_name("function"), node.child_by_field_name("arguments")
    if function is None or listed is None or text_of(function) != "vec3":
        return []
    parts = [text_of(c) for c in listed.children if c.is_named and c.type != "comment"]
    if not parts or any(p.rstrip("fF").rstrip(".0") not in ("", "0") for p in parts):
        return []
    outer = node.parent
    if outer is None or outer.type not in ("init_declarator", "assignment_expression"):
        return []
    if not _declares_sh(node):
        return []
    written = text_of(node)
    # Only -k5 L20: the one term no loop over the nine basis functions makes (a sum
    # lacking k4 L00 is a loop started at 1, which the loop's own line repairs).
    return [Edit(f"((-{K5}) * sh[6])", f"{written} -> (-{K5}) * sh[6]")]
