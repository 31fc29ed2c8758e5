"""Edits made in two places at once: two things of one type exchanged (`k1` and `k3` in
one statement, the values of `y = n.z, z = n.y` in one declaration).  Each is one mutant
whose two halves share its instance number (`grader.repair.schema`), so a mistake made by
exchanging two things is repaired on its own line, not by an edit elsewhere that
compensates for it."""

from __future__ import annotations

from dataclasses import dataclass, replace
from itertools import combinations

from grader.repair.edits import Edit, Site
from grader.source.syntax import Node, line_of, text_of

MAX_PAIRS = 45  # exchanges tried in one statement
_STATEMENTS = ("declaration", "expression_statement", "return_statement")


@dataclass(frozen=True)
class Use:
    """A name read where it may be edited, with its declared type."""

    node: Node
    type: str


def _statement(node: Node) -> Node | None:
    outer = node.parent
    while outer is not None and outer.type not in _STATEMENTS:
        outer = outer.parent
    return outer


def _half(node: Node, text: str, said: str, pair: str, defines: str = "") -> tuple[tuple[int, int], Site]:
    edit = Edit(text, said, pair, defines=defines)
    site = Site(node.start_byte, node.end_byte, line_of(node), (edit,), text_of(node))
    return (node.start_byte, node.end_byte), site


def exchanges(uses: list[Use], declarations: list[Node]) -> list[tuple[tuple[int, int], Site]]:
    """The two halves of every exchange, keyed by the byte range they edit."""
    made: list[tuple[tuple[int, int], Site]] = []
    by_statement: dict[int, list[Use]] = {}
    for use in uses:
        statement = _statement(use.node)
        if statement is not None:
            by_statement.setdefault(statement.start_byte, []).append(use)
    groups: list[list[tuple[Node, str]]] = [[(u.node, u.type) for u in us] for us in by_statement.values()]
    for declaration in declarations:
        values = [d.child_by_field_name("value") for d in declaration.children_by_field_name("declarator")]
        groups.append([(v, "value") for v in values if v is not None])
    for group in groups:
        pairs = [
            (a, b) for (a, kind_a), (b, kind_b) in combinations(group, 2)
            if kind_a == kind_b and text_of(a) != text_of(b)
        ][:MAX_PAIRS]  # fmt: skip
        for a, b in pairs:
            key = f"{a.start_byte}:{b.start_byte}"
            said = f"{text_of(a)} and {text_of(b)} exchanged"
            defines = _literal_names(a, b)
            made.append(_half(a, text_of(b), said, key, defines))
            made.append(_half(b, text_of(a), said, key, defines))
    return made


def _literal_names(a: Node, b: Node) -> str:
    """`k4,k5` where two declarators' whole values, both literals, are exchanged."""
    names = []
    for value in (a, b):
        declarator = value.parent
        target = declarator.child_by_field_name("declarator") if declarator is not None else None
        if value.type != "number_literal" or declarator is None or declarator.type != "init_declarator":
            return ""
        if target is None or target.type != "identifier":
            return ""
        names.append(text_of(target))
    return ",".join(names)


def merged(sites: list[Site], halves: list[tuple[tuple[int, int], Site]]) -> list[Site]:
    """The sites with the exchanges' halves added to the site of the node they edit."""
    at = {(s.start, s.end): s for s in sites}
    for key, half in halves:
        known = at.get(key)
        at[key] = half if known is None else replace(known, edits=known.edits + half.edits)
    return sorted(at.values(), key=lambda s: (s.start, -s.end))
