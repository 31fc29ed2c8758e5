"""A `for` loop whose own counter is never stepped (`for (int j = 0; j < 3; ++i)`, the
inner loop stepping the outer one's counter): it never ends, whichever loop the
driver's counters saw run most (the outer one's counter runs away with it); so is one
stepped away from its bound (`for (int l = 2; l >= 0; l++)`).  Read
only when a grade fails with `loop_limit`."""

from __future__ import annotations

import re

from grader.source.lines import expanded_rows
from grader.source.paths import descendants
from grader.source.syntax import Node, parse, text_of


def _steps(name: str, text: str) -> bool:
    n = re.escape(name)
    return re.search(rf"\b{n}\s*(?:\+\+|--|[-+*/]?=(?!=))|(?:\+\+|--)\s*{n}\b", text) is not None


def _unstepped(loop: Node) -> bool:
    condition, update, body = (loop.child_by_field_name(f) for f in ("condition", "update", "body"))
    if condition is None or update is None or body is None or condition.type != "binary_expression":
        return False
    left = condition.child_by_field_name("left")
    if left is None or left.type != "identifier":
        return False
    counter = text_of(left)
    stepped = text_of(update)
    return (
        bool(re.search(r"\w", stepped))
        and not _steps(counter, stepped)
        and not _steps(counter, text_of(body))
    )


def _wrong_way(loop: Node) -> bool:
    """`for (int l = 2; l >= 0; l++)`: the update steps the counter away from the bound it
    is tested against (up for `>`/`>=`, down for `<`/`<=`), and the body does not step it."""
    condition, update, body = (loop.child_by_field_name(f) for f in ("condition", "update", "body"))
    if condition is None or update is None or body is None or condition.type != "binary_expression":
        return False
    left, op = condition.child_by_field_name("left"), condition.child_by_field_name("operator")
    if left is None or op is None or left.type != "identifier" or _steps(text_of(left), text_of(body)):
        return False
    n, step = re.escape(text_of(left)), re.sub(r"\s+", "", text_of(update))
    up = re.fullmatch(rf"(?:{n}\+\+|\+\+{n}|{n}\+=\d*\.?\d+)", step) is not None
    down = re.fullmatch(rf"(?:{n}--|--{n}|{n}-=\d*\.?\d+)", step) is not None
    return (up and text_of(op) in (">", ">=")) or (down and text_of(op) in ("<", "<="))


def never_stepped(text: str) -> int | None:
    """The student's line of the one `for` loop whose condition's counter is stepped
    neither by its update nor in its body, or stepped away from its bound (None where
    there is not exactly one)."""
    code, numbers = expanded_rows(text)
    found = [
        numbers[row] if row < len(numbers) else row + 1
        for node in descendants(parse(code).root_node)
        if node.type == "for_statement" and (_unstepped(node) or _wrong_way(node))
        for row in [node.start_point[0]]
    ]
    return found[0] if len(found) == 1 else None
