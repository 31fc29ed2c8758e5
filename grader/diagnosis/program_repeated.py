"""A condition repeated in an if-chain (issue 19): `else if (i == 5) return z * z;` after
`else if (i == 5) return y * z;` can never be taken, so the case it was written for
falls through to another.  Where terms are measured wrong and the program has exactly
one such repeat, the repeated condition is the error: a fact of the program, the
measurement says what it costs."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.lines import expanded_rows
from grader.source.syntax import Node, parse, text_of
from grader.text import Text


def _returns(node: Node | None) -> bool:
    if node is None:
        return False
    if node.type == "compound_statement":
        return any(c.type == "return_statement" for c in node.named_children)
    return node.type == "return_statement"


def _chains(root: Node) -> list[list[Node]]:
    """Each if-else chain's ifs, and each run of sibling `if (...) return ...;` in a block."""
    chains: list[list[Node]] = []
    stack = [root]
    while stack:
        node = stack.pop()
        stack.extend(node.named_children)
        if node.type == "if_statement" and node.parent is not None and node.parent.type != "else_clause":
            chain, at = [node], node
            while True:
                alternative = at.child_by_field_name("alternative")
                nested = alternative.named_children[0] if alternative and alternative.named_children else None
                if nested is None or nested.type != "if_statement":
                    break
                chain.append(nested)
                at = nested
            chains.append(chain)
        if node.type == "compound_statement":
            run = [
                c
                for c in node.named_children
                if c.type == "if_statement" and _returns(c.child_by_field_name("consequence"))
            ]
            if len(run) > 1:
                chains.append(run)
    return chains


def repeated_conditions(text: str) -> list[tuple[int, str, int]]:
    """(line, the repeated if as written up to its consequence, the line of the first)."""
    code, numbers = expanded_rows(text)
    found: dict[int, tuple[int, str, int]] = {}

    def line(node: Node) -> int:
        row = node.start_point[0]
        return numbers[row] if row < len(numbers) else row + 1

    for chain in _chains(parse(code).root_node):
        seen: dict[str, Node] = {}
        for node in chain:
            condition = node.child_by_field_name("condition")
            consequence = node.child_by_field_name("consequence")
            if condition is None or consequence is None:
                continue
            key = re.sub(r"\s+", "", text_of(condition))
            if key in seen and node.start_byte not in found:
                said = code.encode("utf-8")[node.start_byte : consequence.end_byte].decode("utf-8", "replace")
                found[node.start_byte] = (line(node), said, line(seen[key]))
            seen.setdefault(key, node)
    return sorted(found.values())


def condition_repeated(found: list[Diagnosis], pointers: Pointers) -> list[Diagnosis]:
    """The first term finding on the one repeated condition, where there is one."""
    first = next((i for i, d in enumerate(found) if d.code == "term_mismatch"), None)
    repeats = repeated_conditions(pointers.text) if first is not None else []
    if first is None or len(repeats) != 1:
        return found
    line, said, earlier = repeats[0]
    d = found[first]
    condition = re.sub(r"\s+", " ", said.split("\n")[0]).strip().rstrip("{").strip()
    text = d.text + Text(
        f" Line {line}: '{condition}' tests what line {earlier} already tested, so it is never "
        "taken and its case falls through to another: test the index it was written for.",
        f" {line} 行目の '{condition}' は {earlier} 行目と同じ条件なので実行されず、その場合は別の"
        "分岐に落ちます。書こうとした添字を判定してください。",
    )
    lines = list(dict.fromkeys([line, *d.lines]))
    detail = {**d.detail, "expressions": [expression(line, said)]}
    moved = replace(d.with_text(text), line=line, lines=tuple(lines), detail=detail)
    return [*found[:first], moved, *found[first + 1 :]]
