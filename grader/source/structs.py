"""A program's struct types and the statements that set their fields, for the
undefined-read warning (grader.source.undefined): a struct filled field by field is
assigned once every field is, and reading one field needs only that field set; and
what an assignment writes, a struct's field apart (grader.source.reading)."""

from __future__ import annotations

import re

from grader.source.paths import descendants
from grader.source.swizzles import base_name
from grader.source.syntax import Node, text_of


def struct_fields(root: Node) -> dict[str, frozenset[str]]:
    """Each struct type the program declares, with its fields' names."""
    found = {}
    for node in descendants(root):
        named, body = node.child_by_field_name("name"), node.child_by_field_name("body")
        if node.type == "struct_specifier" and named is not None and body is not None:
            found[text_of(named)] = frozenset(
                text_of(d) for d in descendants(body) if d.type == "field_identifier"
            )
    return found


def fields_written(statement: Node, name: str) -> set[str]:
    """The fields of struct `name` a straight-line statement assigns (`L.L00 = sh[0];`)."""
    expression = statement.named_children[0] if statement.type == "expression_statement" else None
    if expression is None or expression.type != "assignment_expression":
        return set()
    operator, left = expression.child_by_field_name("operator"), expression.child_by_field_name("left")
    if left is None or left.type != "field_expression" or (operator is not None and text_of(operator) != "="):
        return set()
    argument, field = left.child_by_field_name("argument"), left.child_by_field_name("field")
    if argument is None or field is None or argument.type != "identifier" or text_of(argument) != name:
        return set()
    return {text_of(field)}


def field_read(read: Node) -> str | None:
    """The field a read of a struct names (`L.L00` read as L00), None for the whole."""
    parent = read.parent
    if parent is None or parent.type != "field_expression" or parent.child_by_field_name("argument") != read:
        return None
    field = parent.child_by_field_name("field")
    return text_of(field) if field is not None else None


def assigned_target(left: Node | None) -> str | None:
    """What an assignment writes: a variable, or a struct's field (`b.two`: the output
    may read some fields and not others); a vector's components are the vector."""
    if left is not None and left.type == "field_expression":
        field, argument = left.child_by_field_name("field"), left.child_by_field_name("argument")
        name = text_of(field) if field is not None else ""
        if (
            argument is not None
            and argument.type == "identifier"
            and not re.fullmatch(r"[xyzwrgbastpq]{1,4}", name)
        ):
            return f"{text_of(argument)}.{name}"
    return base_name(left)


def reaches_output(target: str | None, output: str, reaching: set[str], values: list[str]) -> bool:
    """Whether what a term's statement writes flows into the output: a struct's field
    when the output's sources read that field, or the struct whole."""
    if target is None:
        return False
    if "." not in target:
        return target == output or target in reaching
    struct = target.split(".", 1)[0]
    whole = re.compile(rf"(?<![\w.]){re.escape(struct)}\b(?!\s*\.)")
    field = re.compile(rf"(?<![\w.]){re.escape(target)}\b")
    return struct in reaching and any(field.search(v) or whole.search(v) for v in values)
