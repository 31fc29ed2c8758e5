"""A vector declared without a value whose components are set one by one, one of
them never (`vec3 m; m.x = n.x; m.y = n.y;` and then `m.z` read).

Mesa says nothing ("used uninitialized" is for whole variables), and GLSL leaves the
component undefined: the grader's driver may fold the whole sum into a constant.  Read
in the order of the text, cautiously: a write of the whole vector, a component written
by a computed index, the vector passed to a function or changed otherwise (`+=`, `++`)
ends the search with no finding.  Used by `grader.diagnosis.undefined_start`, for a
failing grade only."""

from __future__ import annotations

from dataclasses import dataclass

from grader.source.lines import expanded_rows
from grader.source.paths import descendants
from grader.source.syntax import Node, assignment_to, parse, text_of

_WIDTHS = {"vec2": 2, "vec3": 3, "vec4": 4}
_LETTERS = {"x": 0, "y": 1, "z": 2, "w": 3, "r": 0, "g": 1, "b": 2, "a": 3, "s": 0, "t": 1, "p": 2, "q": 3}


@dataclass(frozen=True)
class UnsetRead:
    name: str
    component: str  # the letter read that nothing set: "z"
    declared: int  # the student's lines
    line: int


def _picked(use: Node) -> set[int] | None:
    """The components a use of the vector names (`m.xz`, `m[1]`), None for the whole."""
    parent = use.parent
    if (
        parent is not None
        and parent.type == "field_expression"
        and parent.child_by_field_name("argument") == use
    ):
        field = parent.child_by_field_name("field")
        letters = text_of(field) if field is not None else ""
        return {_LETTERS[c] for c in letters if c in _LETTERS} if letters else None
    if (
        parent is not None
        and parent.type == "subscript_expression"
        and parent.child_by_field_name("argument") == use
    ):
        index = parent.child_by_field_name("index")
        text = text_of(index).strip() if index is not None else ""
        return {int(text)} if text.isdigit() else set()
    return None


def _first_unset(declaration: Node, name: str, width: int, function: Node) -> tuple[str, Node] | None:
    written: set[int] = set()
    for use in descendants(function):
        if use.start_byte <= declaration.end_byte or use.type != "identifier" or text_of(use) != name:
            continue
        picked = _picked(use)
        target = assignment_to(use)
        if target is not None:
            if target[1] != "=" or picked is None or not picked:
                return None  # the whole vector, `+=`, or a computed index: not followed
            written |= picked
            continue
        if use.parent is not None and use.parent.type in ("argument_list", "update_expression"):
            return None  # passed to a function (maybe an `out` argument) or changed in place
        wanted = set(range(width)) if picked is None else picked
        unset = sorted(wanted - written)
        if unset:
            return "xyzw"[unset[0]], use
    return None


def unset_component_reads(text: str) -> list[UnsetRead]:
    """Each vector of a function declared without a value and read where one of its
    components was never set before."""
    code, numbers = expanded_rows(text)
    root = parse(code).root_node

    def line(node: Node) -> int:
        row = int(node.start_point[0])
        return numbers[row] if row < len(numbers) else row + 1

    found = []
    for function in (n for n in root.named_children if n.type == "function_definition"):
        for node in descendants(function):
            if node.type != "declaration" or node.parent is None or node.parent.type != "compound_statement":
                continue
            kind = node.child_by_field_name("type")
            width = _WIDTHS.get(text_of(kind).strip()) if kind is not None else None
            if width is None:
                continue
            for named in node.children_by_field_name("declarator"):
                if named.type != "identifier":
                    continue
                hit = _first_unset(node, text_of(named), width, function)
                if hit is not None:
                    found.append(UnsetRead(text_of(named), hit[0], line(node), line(hit[1])))
    return found
