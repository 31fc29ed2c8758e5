"""Constant values of GLSL expressions, as the compiler folds them.

For `grader.source.reading`: a constant's value (`1 / 2 * 1.023328` is 0 in GLSL: an
int divided by an int truncates), a term's numeric factors.  What is not a constant
(a uniform, an attribute, a variable written twice) has no value here.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable

from grader.source.syntax import Node, text_of


def literal(node: Node) -> tuple[float, bool] | None:
    """A number literal's value and whether it is an int."""
    raw = text_of(node).rstrip("fFuU").replace("lf", "").replace("LF", "")
    try:
        if re.fullmatch(r"0[xX][0-9a-fA-F]+|\d+", raw):
            return float(int(raw, 0) if not re.fullmatch(r"0\d+", raw) else int(raw, 8)), True
        return float(raw), False
    except ValueError:
        return None


class Evaluator:
    """Constant values of expressions (GLSL's arithmetic, int division truncating)."""

    def __init__(self, values: dict[str, Node], rewritten: frozenset[str]) -> None:
        self.values = values  # each variable's defining expression
        self.rewritten = rewritten  # variables written more than once: no constant value
        self.seen: set[str] = set()
        self.divided = False

    def value(self, node: Node | None) -> tuple[float, bool] | None:
        if node is None:
            return None
        kind = node.type
        if kind == "number_literal":
            return literal(node)
        if kind == "parenthesized_expression" and node.named_children:
            return self.value(node.named_children[0])
        if kind == "identifier":
            name = text_of(node)
            source = self.values.get(name)
            if source is None or name in self.seen or name in self.rewritten:
                return None
            self.seen.add(name)
            try:
                return self.value(source)
            finally:
                self.seen.discard(name)
        if kind == "unary_expression":
            op = node.child_by_field_name("operator")
            inner = self.value(node.child_by_field_name("argument"))
            if inner is None or op is None or text_of(op) not in "+-":
                return None
            return (-inner[0] if text_of(op) == "-" else inner[0]), inner[1]
        if kind == "call_expression":
            return self._constructor(node)
        if kind == "binary_expression":
            return self._binary(node)
        return None

    def _constructor(self, node: Node) -> tuple[float, bool] | None:
        function = node.child_by_field_name("function")
        arguments = node.child_by_field_name("arguments")
        name = text_of(function) if function is not None else ""
        if arguments is None or (name not in ("float", "int", "double") and name not in _FUNCTIONS):
            return None
        args = [self.value(a) for a in arguments.named_children]
        if not args or any(a is None for a in args):
            return None
        values = [a[0] for a in args if a is not None]
        if name in _FUNCTIONS:
            try:
                return float(_FUNCTIONS[name](*values)), False
            except (TypeError, ValueError, OverflowError, ZeroDivisionError):
                return None  # undefined in GLSL (sqrt(-1), pow(-1, 0.5)): no value here
        if len(values) != 1:
            return None
        integer = name == "int"
        return (float(int(values[0])) if integer else values[0]), integer

    def _binary(self, node: Node) -> tuple[float, bool] | None:
        op = node.child_by_field_name("operator")
        left = self.value(node.child_by_field_name("left"))
        right = self.value(node.child_by_field_name("right"))
        if op is not None and text_of(op) == "*" and (left == (0.0, True) or right == (0.0, True)):
            return 0.0, False  # (1 / 4) * anything is 0, whatever the rest is
        if op is None or left is None or right is None:
            return None
        a, b, both = left[0], right[0], left[1] and right[1]
        symbol = text_of(op)
        if symbol == "+":
            return a + b, both
        if symbol == "-":
            return a - b, both
        if symbol == "*":
            return a * b, both
        if symbol == "/" and b != 0:
            if both:
                self.divided = True
                return float(int(a / b)), True
            return a / b, False
        return None


# Built-in functions of constant arguments a student writes into a constant (float math).
_FUNCTIONS: dict[str, Callable[..., float]] = {
    "sqrt": math.sqrt, "pow": math.pow, "abs": abs, "inversesqrt": lambda v: 1.0 / math.sqrt(v),
    "exp": math.exp, "log": math.log, "sin": math.sin, "cos": math.cos, "radians": math.radians,
}  # fmt: skip
