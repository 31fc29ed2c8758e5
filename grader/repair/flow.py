"""Which names each line writes and reads: a repair that only bypasses a local (`grey`
replaced by the `E` it is made from) or re-defines an index the reader's line reads
proves the reader's definition-use chain, not another line (`grader.repair.locate`)."""

from __future__ import annotations

from dataclasses import dataclass

from grader.source.syntax import Node, line_of, parse, text_of


@dataclass(frozen=True)
class Flow:
    written: dict[int, set[str]]  # line -> names declared or assigned by a statement on it
    read: dict[int, set[str]]  # line -> names read on it
    ints: set[str]  # names declared int


def _lines(node: Node) -> range:
    return range(line_of(node), int(node.end_point[0]) + 2)


def flow_of(text: str) -> Flow:
    written: dict[int, set[str]] = {}
    read: dict[int, set[str]] = {}
    ints: set[str] = set()

    def visit(node: Node) -> None:
        names: list[Node] = []
        if node.type == "declaration":
            kind = node.child_by_field_name("type")
            for d in node.children_by_field_name("declarator"):
                name = d.child_by_field_name("declarator") if d.type == "init_declarator" else d
                if name is not None and name.type == "identifier":
                    names.append(name)
                    if kind is not None and text_of(kind) in ("int", "uint"):
                        ints.add(text_of(name))
        elif node.type == "assignment_expression":
            left = node.child_by_field_name("left")
            if left is not None and left.type == "identifier":
                names.append(left)
        for name in names:
            for line in _lines(node):
                written.setdefault(line, set()).add(text_of(name))
        if node.type == "identifier":
            read.setdefault(line_of(node), set()).add(text_of(node))
        for child in node.children:
            visit(child)

    visit(parse(text).root_node)
    return Flow(written, read, ints)


def same_chain(flow: Flow, reader: int, edit_line: int, replaced: str, new: str = "") -> bool:
    """Whether an edit on `edit_line` only moves along the reader's chain: it replaces a
    name the reader's line writes, or by one written there or made from one written
    there (`lin` by the `total = lin + quad` of the reader's `quad`), or its line writes
    an int the reader's line reads."""
    mine = flow.written.get(reader, set())
    if replaced and replaced in mine:
        return True
    if new and (
        new in mine
        or any(new in names and flow.read.get(line, set()) & mine for line, names in flow.written.items())
    ):
        return True
    indices = flow.written.get(edit_line, set()) & flow.ints
    return bool(indices & flow.read.get(reader, set()))
