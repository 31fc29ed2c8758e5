"""Loops that read the coefficients by their index (`for (int i = 1; i < 9; ++i) e +=
basis[i] * sh[i];`): which `sh[k]` such a loop reads, from its header, when the header
is a plain count (a literal start, `<`/`<=` a literal end, a step of one).

The diagnosis reads this where the measurement finds a coefficient unused that no
literal `sh[k]` reads: a loop that never reaches it is the line to point at.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from grader.source.constants import literal
from grader.source.lines import expanded_rows
from grader.source.syntax import Node, parse, text_of


@dataclass(frozen=True)
class CoefficientLoop:
    line: int  # the student's line of the `for`
    header: str  # `for (int i = 1; i < 9; ++i)`
    variable: str
    first: int
    last: int  # inclusive

    @property
    def reads(self) -> range:
        return range(self.first, self.last + 1)


def _int(node: Node | None) -> int | None:
    if node is None or node.type != "number_literal":
        return None
    value = literal(node)
    return int(value[0]) if value is not None and value[1] else None


def _bounds(loop: Node, lengths: dict[str, int] | None = None) -> tuple[str, int, int] | None:
    """(variable, first, last) of `for (int i = A; i < B; ++i)` (or `i <= B`, `i++`, `i += 1`);
    B may be an array's `.length()` (`sh.length()` is the declared 10)."""
    init, condition, update = (loop.child_by_field_name(f) for f in ("initializer", "condition", "update"))
    declarator = next((c for c in init.named_children if c.type == "init_declarator"), None) if init else None
    if declarator is None or condition is None or update is None or condition.type != "binary_expression":
        return None
    name = declarator.child_by_field_name("declarator")
    first = _int(declarator.child_by_field_name("value"))
    left, right = condition.child_by_field_name("left"), condition.child_by_field_name("right")
    op = condition.child_by_field_name("operator")
    if name is None or first is None or left is None or op is None or text_of(left) != text_of(name):
        return None
    end = _int(right)
    length = re.fullmatch(r"(\w+)\s*\.\s*length\s*\(\s*\)", text_of(right).strip() if right else "")
    if end is None and length is not None:
        end = (lengths or {}).get(length.group(1))
    step = text_of(update).replace(" ", "")
    variable = text_of(name)
    if end is None or step not in (f"++{variable}", f"{variable}++", f"{variable}+=1"):
        return None
    last = {"<": end - 1, "<=": end}.get(text_of(op))
    return None if last is None else (variable, first, last)


def _reads(body: Node, uniform: str, variable: str) -> bool:
    stack = [body]
    while stack:
        n = stack.pop()
        if n.type == "subscript_expression":
            argument, index = n.child_by_field_name("argument"), n.child_by_field_name("index")
            named = argument is not None and text_of(argument) == uniform
            if named and index is not None and text_of(index).strip() == variable:
                return True
        stack.extend(n.named_children)
    return False


def _do_loop(n: Node, code: str, line_map: tuple[int, ...], uniform: str) -> list[CoefficientLoop]:
    """`int i = A; do { ... sh[i] ... } while (++i < B);` (or `i++ < B`, `<=`): the
    loop, on the line of its condition (where its range is written)."""
    body, condition = n.child_by_field_name("body"), n.child_by_field_name("condition")
    said = re.sub(r"\s+", "", text_of(condition)) if condition is not None else ""
    match = re.fullmatch(r"\((\+\+)?([A-Za-z_]\w*)(\+\+)?(<=?)(\d+)\)", said)
    if body is None or condition is None or match is None or bool(match.group(1)) == bool(match.group(3)):
        return []
    variable, end = match.group(2), int(match.group(5)) + (match.group(4) == "<=")
    starts = re.findall(rf"\bint\s+{variable}\s*=\s*(\d+)\s*;", code[: n.start_byte])
    if not starts or not _reads(body, uniform, variable):
        return []
    first = int(starts[-1])
    last = end - 1 if match.group(1) else end  # `i++ < B`: the body sees i + 1 up to B
    row = int(condition.start_point[0])
    line = line_map[row] if row < len(line_map) else row + 1
    return [CoefficientLoop(line, f"while {text_of(condition)}", variable, first, last)]


@lru_cache(maxsize=32)
def coefficient_loops(text: str, uniform: str = "sh") -> tuple[CoefficientLoop, ...]:
    code, line_map = expanded_rows(text)
    declared = re.search(rf"\buniform\s+vec3\s+{re.escape(uniform)}\s*\[\s*(\d+)\s*\]", code)
    lengths = {uniform: int(declared.group(1))} if declared is not None else {}
    found: list[CoefficientLoop] = []
    stack = [parse(code).root_node]
    while stack:
        n = stack.pop()
        stack.extend(n.named_children)
        if n.type == "do_statement":
            found += _do_loop(n, code, line_map, uniform)
        if n.type != "for_statement":
            continue
        bounds, body = _bounds(n, lengths), n.child_by_field_name("body")
        if bounds is None or body is None or not _reads(body, uniform, bounds[0]):
            continue
        row = int(n.start_point[0])
        header = text_of(n)[: max(0, int(body.start_byte) - int(n.start_byte))].strip()
        line = line_map[row] if row < len(line_map) else row + 1
        found.append(CoefficientLoop(line, header, *bounds))
    return tuple(sorted(found, key=lambda loop: loop.line))
