"""The parts of a sum that the coefficients do not drive, and the coefficients a
program pastes in place of the uniform: what `grader.source.reading` adds for the
diagnoses whose cause is not a term of the slide.

* *Carrying* variables: those whose value is made from the uniform (`sh[3]`, a
  variable or a helper's result made from it, however many steps away).
* *Free summands*: a part of a sum, written into a carrying variable or the output,
  that reads nothing carrying (`k1 * sh[8] * x * x - y * y`: the `y * y`, which `*`
  binding before `-` left outside the coefficient's product; a template's Lambert
  term; an ambient constant).  A zero (`vec3(0.0)`, the sum's start) is not one.
* *Pasted* values: declarations of a colour or a table of colours from number literals
  only (`const vec3 L[9] = vec3[](vec3(0.79, 0.44, 0.54), ...)`), whose value flows into
  the output: the coefficients typed in instead of read from the uniform.
* *Indexed* reads: the uniform read by an index that is not a literal (`sh[i + 1]`).

All from the one cached tree the reader walks (no second parse).
"""

from __future__ import annotations

import re
from collections.abc import Callable

from grader.source.constants import literal
from grader.source.swizzles import base_name, identifiers
from grader.source.syntax import Node, text_of

Writes = list[tuple[str, Node, "Node | None"]]  # (variable or function, statement, value)
Found = list[tuple[str, Node]]  # (the variable the statement writes, the node)

_LITERALS = re.compile(r"^[\s\d.eE+\-,()\[\]]*$")
_COLOUR_TYPES = re.compile(r"\b(?:vec3|vec4)\b")


def _reads_uniform(node: Node | None, uniform: str) -> bool:
    stack = [node] if node is not None else []
    while stack:
        n = stack.pop()
        if n.type == "subscript_expression" and base_name(n) == uniform:
            return True
        stack.extend(n.named_children)
    return False


def carrying(writes: Writes, uniform: str) -> frozenset[str]:
    """The variables and functions whose value is made from the uniform."""
    found: set[str] = set()
    reads = [(v, value, identifiers(value)) for v, _, value in writes]
    changed = True
    while changed:
        changed = False
        for variable, value, names in reads:
            if variable not in found and (names & found or _reads_uniform(value, uniform)):
                found.add(variable)
                changed = True
    return frozenset(found)


def _summands(node: Node) -> list[Node]:
    """The parts of a sum, through `+`, `-`, parentheses and a unary minus, in order
    (iterative: a generated sum of thousands of terms nests that deep)."""
    found: list[Node] = []
    stack = [node]
    while stack:
        n = stack.pop()
        inner = n.named_children[0] if n.named_children else None
        op = n.child_by_field_name("operator") if n.type == "binary_expression" else None
        negated = n.type == "unary_expression" and text_of(n).lstrip().startswith("-")
        if inner is not None and (n.type == "parenthesized_expression" or negated):
            stack.append(inner)
        elif op is not None and text_of(op) in ("+", "-"):
            left, right = n.child_by_field_name("left"), n.child_by_field_name("right")
            stack += [part for part in (right, left) if part is not None]
        else:
            found.append(n)
    return found


def free_summands(writes: Writes, uniform: str, output: str, carried: frozenset[str]) -> Found:
    """The summands of what carrying variables and the output are assigned that read
    nothing carrying and are not zero, each with the variable its statement writes."""
    found: Found = []
    for variable, statement, value in writes:
        if value is None or (variable not in carried and variable != output):
            continue
        if statement.type == "assignment_expression":
            op = statement.child_by_field_name("operator")
            if op is None or text_of(op) not in ("=", "+=", "-="):
                continue
        parts = _summands(value)
        if len(parts) < 2 and not (statement.type == "assignment_expression" and _compound(statement)):
            continue  # a product or a call on its own: no sum to be outside of
        for part in parts:
            if identifiers(part) & (carried | {output}) or _reads_uniform(part, uniform):
                continue
            if not _zero(text_of(part)):
                found.append((variable, part))
    return found


def _zero(text: str) -> bool:
    """Whether a part is a zero written as literals (`0.0`, `vec3(0.0, 0.0, 0.0)`)."""
    numbers = _COLOUR_TYPES.sub("", re.sub(r"\b(?:float|vec2|vec4|int)\b", "", text))
    if not _LITERALS.match(numbers):
        return False
    return all(float(v) == 0.0 for v in re.findall(r"\d*\.?\d+(?:[eE][+-]?\d+)?", numbers))


def _compound(statement: Node) -> bool:
    op = statement.child_by_field_name("operator")
    return op is not None and text_of(op) in ("+=", "-=")


def pasted(writes: Writes, reaching: set[str], output: str, declared: Callable[[Node], str]) -> Found:
    """Declarations of colours or tables of colours from number literals only whose
    value flows into the output (`declared` gives a declaration's type as written)."""
    # What the output's own statements read is the material or the light (kdiff, ldiff).
    whole = set().union(*(identifiers(value) for v, _, value in writes if v == output))
    tables: Found = []
    single: Found = []
    for variable, statement, value in writes:
        if statement.type != "init_declarator" or value is None or variable not in reaching - whole:
            continue
        text = text_of(value)
        if not _COLOUR_TYPES.search(declared(statement)) and not _COLOUR_TYPES.search(text):
            continue
        numbers = _COLOUR_TYPES.sub("", re.sub(r"\bvec[34]\s*\[\s*\d*\s*\]", "", text))
        if _LITERALS.match(numbers) and re.search(r"[1-9]", numbers):
            colours = len(re.findall(r"\bvec[34]\s*\(", text))
            (tables if colours >= 3 else single).append((variable, statement))
    # A colour or two alone are a material or a light; pasted coefficients come several.
    return tables + (single if len(single) >= 4 else [])


def indexed_reads(root: Node, uniform: str) -> list[Node]:
    """The uniform read by an index that is not a number literal (`sh[i + 1]`, `sh[k]`)."""
    found = []
    stack = [root]
    while stack:
        n = stack.pop()
        if n.type == "subscript_expression" and base_name(n) == uniform:
            index = n.child_by_field_name("index")
            if index is not None and index.type != "number_literal":
                found.append(n)
        stack.extend(n.named_children)
    return sorted(found, key=lambda n: n.start_byte)


def passed_for(root: Node, name: str) -> list[tuple[str, Node]]:
    """Where a helper's parameter `name` gets its value: each call's argument in its
    place, with the function's name (`irradiance(normalize(pv.xyz))` for `vec3 n`)."""
    functions: dict[str, int] = {}
    for function in (c for c in root.named_children if c.type == "function_definition"):
        declarator = function.child_by_field_name("declarator")
        listing = declarator.child_by_field_name("parameters") if declarator is not None else None
        called = declarator.child_by_field_name("declarator") if declarator is not None else None
        parameters = [
            p for p in (listing.named_children if listing else []) if p.type == "parameter_declaration"
        ]
        for place, parameter in enumerate(parameters):
            named = parameter.child_by_field_name("declarator")
            if named is not None and called is not None and text_of(named) == name:
                functions[text_of(called)] = place
    found: list[tuple[str, Node]] = []
    stack = [root] if functions else []
    while stack:
        n = stack.pop()
        stack.extend(n.named_children)
        callee = n.child_by_field_name("function") if n.type == "call_expression" else None
        at = functions.get(text_of(callee)) if callee is not None else None
        arguments = n.child_by_field_name("arguments") if at is not None else None
        if arguments is not None and at is not None and at < len(arguments.named_children):
            found.append((text_of(callee) if callee is not None else "", arguments.named_children[at]))
    return sorted(found, key=lambda pair: pair[1].start_byte)


def parameter_at(root: Node, reads: list[Node], name: str) -> bool:
    """Whether `name` is a parameter of the function the reads are in: there the formula's
    vector is what each call passes, not a variable of the same name elsewhere (main's
    own `n`, unused, beside a helper `irradiance(vec3 n)` called with another vector)."""
    for read in reads:
        function = read.parent
        while function is not None and function.type != "function_definition":
            function = function.parent
        declarator = function.child_by_field_name("declarator") if function is not None else None
        listing = declarator.child_by_field_name("parameters") if declarator is not None else None
        for parameter in listing.named_children if listing is not None else []:
            named = parameter.child_by_field_name("declarator")
            if parameter.type == "parameter_declaration" and named is not None and text_of(named) == name:
                return True
    return False


# The most coefficient reads a program is read for.  The lecture's formula reads 9, one
# written out per channel 27, the longest correct form in the tests 60.  Each read's term
# is found by walking up its expression, so a sum of N reads costs N² steps: 400 took
# 2.3 s of a grade, 600 took 24 s and 1,500 took 293 s (cProfile, 2 cores, llvmpipe),
# far past the grading limit, for a shader whose verdict took under a second.
MAX_READS = 200


class TooLargeToRead(RecursionError):
    """A program with more coefficient reads than MAX_READS.  A RecursionError, as a
    source nested past Python's stack is: every caller then lets the measurement stand
    alone, which is what both need."""


def uniform_reads(root: Node, uniform: str) -> list[tuple[Node, int]]:
    """Every read of the uniform by a literal index (`sh[3]`) and that index, in order."""
    found: list[tuple[Node, int]] = []
    stack = [root]
    while stack:
        n = stack.pop()
        if n.type == "subscript_expression" and base_name(n) == uniform:
            index = n.child_by_field_name("index")
            if index is not None and index.type == "number_literal":
                value = literal(index)
                if value is not None and value[1]:
                    found.append((n, int(value[0])))
        stack.extend(n.named_children)
    found.sort(key=lambda pair: pair[0].start_byte)
    return found
