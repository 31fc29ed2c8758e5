"""The name the coefficients are read by where the program passes the uniform array to
a helper: `vec3 irradiance(const in vec3 L[10], vec3 n)` called as `irradiance(sh,
normal)` reads `L[8]`, never `sh[8]` (heldout6's ng22, ng68).  The readers look for the
uniform by its name; where the program reads it only through one helper's array
parameter that every call passes the uniform, they read that parameter instead."""

from __future__ import annotations

import re

from grader.source.paths import descendants, functions_of
from grader.source.syntax import Node, parse, text_of

_ARRAY = re.compile(r"(?:\b(?:const|in)\s+)*vec3\s+([A-Za-z_]\w*)\s*\[\s*\d*\s*\]\s*$")


def _array_parameters(function: Node) -> list[tuple[int, str]]:
    """(position, name) of each `vec3 NAME[N]` parameter of a function definition."""
    declarator = function.child_by_field_name("declarator")
    parameters = declarator.child_by_field_name("parameters") if declarator is not None else None
    if parameters is None:
        return []
    found = []
    for position, parameter in enumerate(parameters.named_children):
        matched = _ARRAY.fullmatch(" ".join(text_of(parameter).split()))
        if matched is not None:
            found.append((position, matched.group(1)))
    return found


def passed_uniform(text: str, uniform: str) -> str:
    """The helper parameter the coefficients are read by, else `uniform` itself."""
    if "[" not in text or not re.search(
        rf"\(\s*{re.escape(uniform)}\s*[,)]|,\s*{re.escape(uniform)}\s*[,)]", text
    ):
        return uniform
    root = parse(text).root_node
    reads = [
        n for n in descendants(root)
        if n.type == "subscript_expression" and text_of(n.named_children[0]).strip() == uniform
    ]  # fmt: skip
    if reads:
        return uniform
    found = set()
    for name, function in functions_of(root).items():
        for position, parameter in _array_parameters(function):
            calls = [n for n in descendants(root) if n.type == "call_expression" and _called(n) == name]
            passed = [_argument(call, position) for call in calls]
            if calls and all(p == uniform for p in passed):
                found.add(parameter)
    return found.pop() if len(found) == 1 else uniform


def _called(call: Node) -> str:
    function = call.child_by_field_name("function")
    return text_of(function).strip() if function is not None else ""


def _argument(call: Node, position: int) -> str:
    arguments = call.child_by_field_name("arguments")
    named = arguments.named_children if arguments is not None else []
    return text_of(named[position]).strip() if position < len(named) else ""
