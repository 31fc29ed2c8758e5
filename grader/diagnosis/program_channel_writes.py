"""A per-channel loop that writes one fixed component (issue 19, read20b class 2).

`for (int c = 0; c < 3; ++c) e[0] = ... sh[k][c] ...;` computes each channel in turn
but stores every one in red (`e[0]`, `e.r`, `e.x`): red keeps the last pass's value
(or, with `+=`, the sum of all three) and green and blue stay 0.  The measurement says
which output channels are 0 (a `channel_mismatch` with zero rows, or a `scale` with a
channel factor 0); where the program has one loop over the three channels whose body
writes literal components only, the written ones being every channel the measurement
finds non-zero and none of the zero ones, that write is the error, on its line, the
loop's header after it."""

from __future__ import annotations

import re
from dataclasses import dataclass

from grader.diagnosis.linear_messages import CHANNELS
from grader.diagnosis.observed import located
from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.lines import expanded_rows
from grader.source.paths import descendants
from grader.source.reading import Reading
from grader.source.statements import Statement, statements
from grader.source.syntax import Node, parse, text_of
from grader.text import Text

_COMPONENT = {"r": 0, "x": 0, "s": 0, "g": 1, "y": 1, "t": 1, "b": 2, "z": 2, "p": 2}
_WRITTEN = re.compile(r"^\s*(\w+)\s*(?:\[\s*(\w+)\s*\]|\.\s*(\w+))\s*$")


@dataclass(frozen=True)
class _Loop:
    start: int  # its start byte in the expanded code (a Statement's `loops` entry)
    line: int
    header: str
    counter: str


def _over_three(condition: str) -> str | None:
    """The counter of a condition `c < 3` or `c <= 2` (parentheses allowed)."""
    bound = re.fullmatch(r"\s*\(?\s*(\w+)\s*(<=?)\s*(\d+)\s*\)?\s*", condition)
    if bound is None or int(bound.group(3)) + (bound.group(2) == "<=") != 3:
        return None
    return bound.group(1)


def _while_over_three(node: Node) -> str | None:
    """`int c = 0; while (c < 3) { ...; c++; }`: its counter, stepped once in the body."""
    body, condition, before = (
        node.child_by_field_name("body"),
        node.child_by_field_name("condition"),
        node.prev_named_sibling,
    )
    c = _over_three(text_of(condition)) if condition is not None else None
    if c is None or body is None or before is None:
        return None
    if not re.fullmatch(rf"\s*(?:int\s+)?{c}\s*=\s*0\s*;\s*", text_of(before)):
        return None
    steps = re.findall(
        rf"(?<![\w.]){c}\s*(?:\+\+|\+=\s*1\b|=)|\+\+\s*{c}\b|--\s*{c}\b|\b{c}\s*--", text_of(body)
    )
    return c if len(steps) == 1 and "=" not in steps[0].replace("+=", "") else None


def _channel_loops(text: str) -> list[_Loop]:
    """The loops over 0, 1, 2 (`c < 3` or `c <= 2`, from 0, by one): `for`, or a `while`
    after `int c = 0;` that steps c once."""
    code, numbers = expanded_rows(text)
    found = []
    for node in descendants(parse(code).root_node):
        if node.type == "while_statement":
            c = _while_over_three(node)
            body = node.child_by_field_name("body")
            if c is not None and body is not None:
                row = node.start_point[0]
                head = text_of(node)[: body.start_byte - node.start_byte].strip()
                found.append(_Loop(node.start_byte, numbers[row] if row < len(numbers) else row + 1, head, c))
            continue
        if node.type != "for_statement":
            continue
        body, condition = node.child_by_field_name("body"), node.child_by_field_name("condition")
        start, update = node.child_by_field_name("initializer"), node.child_by_field_name("update")
        if body is None or condition is None or start is None or update is None:
            continue
        bound = re.fullmatch(r"\s*(\w+)\s*(<=?)\s*(\d+)\s*", text_of(condition))
        if bound is None or int(bound.group(3)) + (bound.group(2) == "<=") != 3:
            continue
        c = bound.group(1)
        step = re.sub(r"\s+", "", text_of(update))
        if not re.search(rf"\b{c}\s*=\s*0\b", text_of(start)) or step not in (f"{c}++", f"++{c}", f"{c}+=1"):
            continue
        row = node.start_point[0]
        head = text_of(node)[: body.start_byte - node.start_byte].strip()
        found.append(_Loop(node.start_byte, numbers[row] if row < len(numbers) else row + 1, head, c))
    return found


def _component(s: Statement) -> tuple[str, int | str] | None:
    """The variable and component a statement writes: (e, 0) for `e[0]` or `e.r`, (e, "c")
    for `e[c]`; None for a whole variable or anything else."""
    if s.plain or not s.variable or s.operator in ("", "decl"):
        return None
    left = s.text.split(s.operator, 1)[0]
    match = _WRITTEN.match(left)
    if match is None or match.group(1) != s.variable:
        return None
    index, field = match.group(2), match.group(3)
    if index is not None:
        return (s.variable, int(index) if index.isdigit() else index)
    return (s.variable, _COMPONENT[field]) if field in _COMPONENT else None


def _zero_channels(d: Diagnosis) -> set[int] | None:
    """The output channels the measurement finds always 0 (None: not that finding)."""
    if (
        d.code == "channel_mismatch"
        and isinstance(d.detail.get("matrix"), list)
        and len(d.detail["matrix"]) == 3
    ):
        rows = d.detail["matrix"]
        return {o for o, row in enumerate(rows) if all(abs(float(v)) < 1e-6 for v in row)}
    if d.code == "scale" and isinstance(d.detail.get("factors"), list) and len(d.detail["factors"]) == 3:
        return {o for o, f in enumerate(d.detail["factors"]) if abs(float(f)) < 1e-6}
    return None


def _fixed_write(d: Diagnosis, reading: Reading, text: str) -> tuple[Statement, _Loop] | None:
    zero = _zero_channels(d)
    if not zero or len(zero) == 3:
        return None
    candidates = []
    for loop in _channel_loops(text):
        inside = [s for s in statements(text) if loop.start in s.loops]
        if not any(re.search(rf"\b{loop.counter}\b", s.text) for s in inside):
            continue
        writes = [
            (s, w) for s in inside for w in [_component(s)] if w is not None and w[0] in reading.carrying
        ]
        fixed = [(s, w) for s, w in writes if isinstance(w[1], int)]
        if not fixed or len(fixed) != len(writes):
            continue  # `e[c] = ...` beside it: the loop writes each channel
        written = {int(w[1]) for _, w in fixed}
        if written & zero or written | zero != {0, 1, 2}:
            continue  # the measurement contradicts it
        candidates.append((fixed[0][0], loop))
    return candidates[0] if len(candidates) == 1 else None


def channel_fixed_write(found: list[Diagnosis], reading: Reading, pointers: Pointers) -> list[Diagnosis]:
    """Channels measured 0 and a loop over the channels that writes a literal component:
    that write, as a channel mistake."""
    out = []
    for d in found:
        hit = _fixed_write(d, reading, pointers.text)
        if hit is None:
            out.append(d)
            continue
        s, loop = hit
        zero = sorted(_zero_channels(d) or ())
        kept = next(c for c in range(3) if c not in zero)
        left = s.text.split(s.operator, 1)[0].strip()
        zeros = Text(" and ".join(CHANNELS[i].en for i in zero), "と".join(CHANNELS[i].ja for i in zero))
        ends = (
            Text("the sum of all three", "3 回分の和")
            if s.operator == "+="
            else Text("the last pass's value", "最後の回の値")
        )
        said = Text(
            f"The {zeros.en} channel{'s are' if len(zero) > 1 else ' is'} always 0: line {s.line} writes "
            f"{left} on every pass of the loop over the channels on line {loop.line} ({loop.header}), so "
            f"each channel's value goes into {CHANNELS[kept].en}, which keeps {ends.en}. Write "
            f"{s.variable}[{loop.counter}] there.",
            f"{zeros.ja}のチャンネルが常に 0 です。{s.line} 行目は {loop.line} 行目のチャンネルのループ"
            f"（{loop.header}）の毎回 {left} に書いているので、"
            f"どのチャンネルの値も{CHANNELS[kept].ja}に入り、{CHANNELS[kept].ja}には{ends.ja}が残ります。"
            f"そこは {s.variable}[{loop.counter}] と書いてください。",
        )
        detail = {
            **d.detail,
            "kind": "channel_fixed",
            "expressions": [expression(s.line, s.text), expression(loop.line, loop.header)],
        }
        lines = list(dict.fromkeys([s.line, loop.line, *d.lines]))
        out.append(located("channel_mismatch", said, lines, detail))
    return out
