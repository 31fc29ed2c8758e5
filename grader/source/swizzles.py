"""Components picked from the coefficients (`sh[3].bgr`, `c.r`, `(band0 + band1).r`):
where a channel mix-up measured by grader.diagnosis is written.  With the small tree
lookups grader.source.reading shares."""

from __future__ import annotations

import re

from grader.source.syntax import Node, text_of

Writes = list[tuple[str, Node, "Node | None"]]  # (variable or function, statement, value)


def declared_name(declarator: Node) -> str | None:
    inner = declarator.child_by_field_name("declarator")
    while inner is not None and inner.type != "identifier":
        inner = inner.child_by_field_name("declarator")
    return text_of(inner) if inner is not None else None


def base_name(node: Node | None) -> str | None:
    while node is not None and node.type in ("field_expression", "subscript_expression"):
        node = node.child_by_field_name("argument")
    return text_of(node) if node is not None and node.type == "identifier" else None


def identifiers(node: Node | None) -> set[str]:
    found: set[str] = set()
    stack = [node] if node is not None else []
    while stack:
        n = stack.pop()
        if n.type == "identifier":
            found.add(text_of(n))
        stack.extend(n.named_children)
    return found


_IDENTITY = frozenset({"xyz", "rgb", "stp", "xyzw", "rgba"})


def _derived(writes: Writes, uniform: str) -> set[str]:
    """The variables (and functions, by their returns) made from the uniform, however
    many steps away: `band0 = c4 * sh[0]`, `e = band0 + band1`, `return e`."""
    users: dict[str, set[str]] = {}
    for variable, _, value in writes:
        for name in identifiers(value):
            users.setdefault(name, set()).add(variable)
    derived: set[str] = set()
    todo = [uniform]
    while todo:
        for variable in users.get(todo.pop(), set()) - derived:
            derived.add(variable)
            todo.append(variable)
    return derived


def picked_components(root: Node, writes: Writes, uniform: str) -> list[tuple[str, Node]]:
    """Components picked from a coefficient or a value made from one (a variable, a
    sum in parentheses, a call of the student's function: `(band0 + band1).r`), each
    with what its statement writes, in source order."""
    derived = _derived(writes, uniform) | {uniform}
    found: list[tuple[str, Node]] = []
    stack = [root]
    while stack:
        n = stack.pop()
        stack.extend(n.named_children)
        if n.type == "subscript_expression" and _component_index(n) is not None:
            argument = n.child_by_field_name("argument")
            if (
                argument is not None
                and argument.type == "subscript_expression"
                and base_name(argument) in derived
            ):
                found.append((_written(n), n))  # `sh[i][1]`: one component by its index
            continue
        if n.type != "field_expression":
            continue
        field, argument = n.child_by_field_name("field"), n.child_by_field_name("argument")
        letters = text_of(field) if field is not None else ""
        if letters in _IDENTITY or not re.fullmatch(r"[rgbxyz]{1,4}", letters):
            continue
        name = base_name(argument)  # `sh[3].bgr`, `c.r`; else what it is made of: `(a + b).r`
        if (name in derived) if name is not None else bool(identifiers(argument) & derived):
            found.append((_written(n), n))
    found.sort(key=lambda w: w[1].start_byte)
    return found


def _component_index(node: Node) -> int | None:
    """The literal index 0..2 of a subscript (`v[1]`), else None."""
    index = node.child_by_field_name("index")
    if index is None or index.type != "number_literal" or text_of(index) not in ("0", "1", "2"):
        return None
    return int(text_of(index))


def component_letters(picked: str) -> str:
    """The components a pick reads, as letters: `sh[3].bgr` -> "bgr", `sh[i][1]` -> "g"."""
    match = re.search(r"\[\s*([012])\s*\]\s*$", picked)
    return "rgb"[int(match.group(1))] if match else picked.rsplit(".", 1)[-1]


def _written(node: Node) -> str:
    """What the statement around `node` writes, as written (`e.g`, `r`), or ""."""
    parent = node.parent
    while parent is not None and parent.type not in ("assignment_expression", "init_declarator"):
        if parent.type in ("compound_statement", "argument_list"):
            return ""
        parent = parent.parent
    if parent is None:
        return ""
    if parent.type == "init_declarator":
        return declared_name(parent) or ""
    left = parent.child_by_field_name("left")
    return text_of(left) if left is not None else ""
