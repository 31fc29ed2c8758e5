"""Which coefficient each read inside a loop takes on each pass, by running the loops.

`for (int l = 0; l < 2; ++l) for (int m = -l; m <= l; ++m) { int i = l * l + l + m; e
+= w[i] * y[i] * sh[i]; }` reads sh[0] to sh[3]; `e += term[t] * sh[index[t]]` with
`const int index[9] = int[9](8, 6, 0, 4, 5, 5, 3, 1, 2)` reads sh[5] twice and sh[7]
never; `e += A[i] * Y[i] * sh[0]` reads sh[0] on every pass.  The `for` loops of the
program are run with their counters (ints, bounds of number literals, int constants and
outer counters, up to `MAX_PASSES` passes in all), the int locals of their bodies and
the int tables (arrays of int literals) evaluated as GLSL would.  A loop this cannot
run (a bound it cannot fold, a `break`, a counter written in the body) makes the whole
reading incomplete: the diagnosis then claims nothing about what is never read.

Read for failing grades only (`grader.diagnosis.program_loop_reads`), cached per source.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from grader.source.constants import literal
from grader.source.lines import expanded_rows
from grader.source.syntax import Node, parse, text_of

MAX_PASSES = 1000  # a loop nest's passes that are run; more: not read


@dataclass(frozen=True)
class Table:
    name: str
    values: tuple[int, ...]
    line: int
    text: str  # the declarator as written: `index[9] = int[9](8, 6, ...)`


@dataclass(frozen=True)
class LoopRead:
    """One read of the coefficients inside a loop nest, and the index of each pass."""

    line: int  # the student's line of the read
    text: str  # the read as written: `sh[index[t]]`
    loop_line: int  # the outermost loop of its nest
    header: str  # that loop's header: `for (int l = 0; l < 2; ++l)`
    indices: tuple[int, ...]  # its index on each pass, in order
    literal: bool  # the index is a number literal (`sh[0]`)
    varying: bool  # its statement reads something indexed by a counter (`A[i]`)
    table: Table | None  # the int table its index reads (`index[t]`)


@dataclass(frozen=True)
class LoopReads:
    reads: tuple[LoopRead, ...]
    complete: bool  # every read of the coefficients inside a loop was run


class _Unknown(Exception):
    """What the runner cannot fold or follow."""


_UPDATES = re.compile(r"^(\+\+|--)?(\w+)(\+\+|--)?$|^(\w+)([+\-*]?=)(.+)$")


class _Runner:
    def __init__(self, code: str, line_map: tuple[int, ...], uniform: str) -> None:
        self.root = parse(code).root_node
        self.line_map = line_map
        self.uniform = uniform
        self.ints: dict[str, Node] = {}  # int constants' values (`const int N = 9`)
        self.tables: dict[str, Table] = {}
        self.reads: dict[int, tuple[Node, Node, list[int], set[str]]] = {}  # by start byte
        self.passes = 0
        self._declarations()

    def line(self, node: Node) -> int:
        row = int(node.start_point[0])
        return self.line_map[row] if row < len(self.line_map) else row + 1

    def _declarations(self) -> None:
        stack = [self.root]
        while stack:
            n = stack.pop()
            stack.extend(n.named_children)
            if n.type != "declaration" or not re.match(
                r"^\s*(const\s+)?(highp\s+|mediump\s+|lowp\s+)?int\b", text_of(n)
            ):
                continue
            for d in (c for c in n.named_children if c.type == "init_declarator"):
                value, target = d.child_by_field_name("value"), d.child_by_field_name("declarator")
                if value is None or target is None:
                    continue
                name = re.match(r"\w+", text_of(target))
                if name is None:
                    continue
                if target.type == "array_declarator" or "[" in text_of(target):
                    values = self._table(value)
                    if values is not None:
                        self.tables[name.group(0)] = Table(name.group(0), values, self.line(d), text_of(d))
                else:
                    self.ints.setdefault(name.group(0), value)

    def _table(self, value: Node) -> tuple[int, ...] | None:
        arguments = value.child_by_field_name("arguments") if value.type == "call_expression" else None
        if arguments is None:
            return None
        found = []
        for a in arguments.named_children:
            v = literal(a) if a.type == "number_literal" else None
            if v is None or not v[1]:
                return None
            found.append(int(v[0]))
        return tuple(found)

    def value(self, node: Node | None, env: dict[str, int]) -> int:
        if node is None:
            raise _Unknown
        kind = node.type
        if kind == "number_literal":
            v = literal(node)
            if v is None:
                raise _Unknown
            return int(v[0])
        if kind == "parenthesized_expression" and node.named_children:
            return self.value(node.named_children[0], env)
        if kind == "identifier":
            name = text_of(node)
            if name in env:
                return env[name]
            if name in self.ints:
                return self.value(self.ints[name], {})
            raise _Unknown
        if kind == "unary_expression":
            op = text_of(node.child_by_field_name("operator") or node)[:1]
            inner = self.value(node.child_by_field_name("argument"), env)
            if op not in "-+!":
                raise _Unknown
            return {"-": -inner, "+": inner, "!": int(not inner)}[op]
        if kind == "subscript_expression":
            argument = node.child_by_field_name("argument")
            table = self.tables.get(text_of(argument)) if argument is not None else None
            index = self.value(node.child_by_field_name("index"), env)
            if table is None or not 0 <= index < len(table.values):
                raise _Unknown
            return table.values[index]
        if kind == "call_expression" and text_of(node.child_by_field_name("function") or node) == "int":
            arguments = node.child_by_field_name("arguments")
            if arguments is not None and len(arguments.named_children) == 1:
                return self.value(arguments.named_children[0], env)
        if kind == "binary_expression":
            return self._binary(node, env)
        raise _Unknown

    def _binary(self, node: Node, env: dict[str, int]) -> int:
        op = text_of(node.child_by_field_name("operator") or node)
        a = self.value(node.child_by_field_name("left"), env)
        b = self.value(node.child_by_field_name("right"), env)
        table = {
            "+": lambda: a + b, "-": lambda: a - b, "*": lambda: a * b,
            "/": lambda: int(a / b) if b else _raise(), "%": lambda: a % b if b else _raise(),
            "<": lambda: int(a < b), "<=": lambda: int(a <= b), ">": lambda: int(a > b),
            ">=": lambda: int(a >= b), "==": lambda: int(a == b), "!=": lambda: int(a != b),
            "&&": lambda: int(bool(a) and bool(b)), "||": lambda: int(bool(a) or bool(b)),
        }  # fmt: skip
        if op not in table:
            raise _Unknown
        return int(table[op]())

    def visit(self, node: Node, env: dict[str, int], counters: set[str]) -> None:
        kind = node.type
        if kind == "for_statement":
            for inner, variable in self._passes(node, env):
                body = node.child_by_field_name("body")
                if body is not None:
                    self.visit(body, inner, counters | {variable})
            return
        if kind in ("while_statement", "do_statement") or (
            kind in ("break_statement", "continue_statement", "return_statement") and counters
        ):
            raise _Unknown
        if kind == "declaration" and re.match(r"^\s*(const\s+)?int\b", text_of(node)):
            for d in (c for c in node.named_children if c.type == "init_declarator"):
                target, value = d.child_by_field_name("declarator"), d.child_by_field_name("value")
                if target is not None and target.type == "identifier" and value is not None:
                    try:
                        env[text_of(target)] = self.value(value, env)
                    except _Unknown:
                        env.pop(text_of(target), None)
        if kind == "assignment_expression" and counters:
            left = node.child_by_field_name("left")
            if left is not None and text_of(left) in env:
                raise _Unknown  # a counter or an int local written in the body
        argument = node.child_by_field_name("argument") if kind == "subscript_expression" else None
        if argument is not None and text_of(argument) == self.uniform and counters:
            self._record(node, env, counters)
        scoped = dict(env) if kind == "compound_statement" else env
        for child in node.named_children:
            self.visit(child, scoped, counters)

    def _record(self, node: Node, env: dict[str, int], counters: set[str]) -> None:
        index = self.value(node.child_by_field_name("index"), env)
        entry = self.reads.setdefault(int(node.start_byte), (node, node, [], set()))
        entry[2].append(index)
        entry[3].update(counters | set(env))

    def _passes(self, loop: Node, env: dict[str, int]) -> list[tuple[dict[str, int], str]]:
        init, condition, update = (
            loop.child_by_field_name(f) for f in ("initializer", "condition", "update")
        )
        declarator = (
            next((c for c in init.named_children if c.type == "init_declarator"), None) if init else None
        )
        target = declarator.child_by_field_name("declarator") if declarator is not None else None
        if declarator is None or target is None or condition is None or update is None:
            raise _Unknown
        variable = text_of(target)
        current = self.value(declarator.child_by_field_name("value"), env)
        found: list[tuple[dict[str, int], str]] = []
        while True:
            inner = {**env, variable: current}
            if not self.value(condition, inner):
                return found
            self.passes += 1
            if self.passes > MAX_PASSES:
                raise _Unknown
            found.append((inner, variable))
            current = self._step(update, inner, variable)

    def _step(self, update: Node, env: dict[str, int], variable: str) -> int:
        step = re.sub(r"\s+", "", text_of(update))
        match = _UPDATES.match(step)
        if match is None:
            raise _Unknown
        if match.group(2) == variable:
            return env[variable] + (1 if "++" in step else -1)
        if match.group(4) != variable:
            raise _Unknown
        right = update.child_by_field_name("right")
        amount = self.value(right, env)
        current = env[variable]
        return {"+=": current + amount, "-=": current - amount, "*=": current * amount, "=": amount}[
            match.group(5)
        ]


def _raise() -> int:
    raise _Unknown


def _other_factors(read: Node) -> str:
    """The text of the product a read is a factor of, the read itself (with its own
    channel or swizzle: `sh[1][i]`, `sh[0].r`) left out: `A[i] * Y[i] * #`."""
    own = read
    while own.parent is not None and (
        (own.parent.type == "subscript_expression" and own.parent.child_by_field_name("argument") == own)
        or own.parent.type == "field_expression"
    ):
        own = own.parent
    product = own
    while product.parent is not None and (
        product.parent.type in ("parenthesized_expression", "unary_expression")
        or (
            product.parent.type == "binary_expression"
            and text_of(product.parent.child_by_field_name("operator") or product.parent) in ("*", "/")
        )
    ):
        product = product.parent
    whole = text_of(product)
    start = int(own.start_byte) - int(product.start_byte)
    end = int(own.end_byte) - int(product.start_byte)
    return whole[:start] + "#" + whole[end:]


def _outermost(node: Node) -> Node:
    found = node
    parent = node.parent
    while parent is not None:
        if parent.type == "for_statement":
            found = parent
        parent = parent.parent
    return found


@lru_cache(maxsize=32)
def loop_reads(text: str, uniform: str = "sh") -> LoopReads:
    """Every read of `uniform` inside a `for` loop, with its index on each pass."""
    code, line_map = expanded_rows(text)
    runner = _Runner(code, line_map, uniform)
    try:
        runner.visit(runner.root, {}, set())
    except (_Unknown, RecursionError, KeyError):
        return LoopReads((), False)
    found = []
    for node, _, indices, counters in runner.reads.values():
        index = node.child_by_field_name("index")
        loop = _outermost(node)
        body = loop.child_by_field_name("body")
        header = (
            text_of(loop)[: max(0, int(body.start_byte) - int(loop.start_byte))] if body else text_of(loop)
        )
        said = _other_factors(node)
        varying = any(re.search(rf"\[[^\]]*\b{re.escape(c)}\b[^\]]*\]", said) for c in counters)
        tables = [
            t
            for name, t in runner.tables.items()
            if index is not None and re.search(rf"\b{name}\s*\[", text_of(index))
        ]
        found.append(
            LoopRead(
                runner.line(node), text_of(node), runner.line(loop), header.strip(), tuple(indices),
                index is not None and index.type == "number_literal", varying, tables[0] if tables else None,
            )
        )  # fmt: skip
    return LoopReads(tuple(sorted(found, key=lambda r: (r.line, r.text))), True)
