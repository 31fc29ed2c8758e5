"""`normalize` of a zero vector, division by zero and `pow` of a negative base, on the
vertices where they happen.

GLSL leaves all three undefined: llvmpipe gives NaN or infinity (which a `clamp`, `max`
or `?:` after them may hide) or, for `pow(z, 2.0)`, the product; a GPU may give 0, NaN
or anything.  Only the values can tell which vertices reach them, so the parse tree
picks the sites (`normalize(E)`, `A / B` or `A /= B` whose divisor is not a constant,
`pow(B, y)` whose base is not plainly >= 0) and a variant of the program records, per
vertex, which sites met a zero or a negative base (grader.pipelines.zeros runs it).

Sites that cannot meet a zero are left out, so that the usual shader needs no variant
(and no second compile): `normalize` of the vertex's normal through the uniform
matrices (`normalize((mg * nv).xyz)`, `normalize(mat3(mg) * nv.xyz)`, a local holding
such a value), divisors made only of literals and constants (`1.0 / (4.0 * PI)`), and bases such as
`max(d, 0.0)`, `abs(z)` or `z * z` (grader.source.undefined.nonnegative).
"""

from __future__ import annotations

from dataclasses import dataclass

from grader.source.loops import STUDENT_MAIN, rename_main
from grader.source.paths import descendants
from grader.source.syntax import Node, line_of, parse, text_of
from grader.source.undefined import assigned_values, nonnegative, number_of

ZEROS_OUTPUT = "_grader_zero_sites"
_HITS = "_grader_zero_hits"
MAX_SITES = 20  # one bit each in a float output (exact to 2^24)
_FLOATS = ("float", "vec2", "vec3", "vec4")
_INTS = ("int", "ivec2", "ivec3", "ivec4")


@dataclass(frozen=True)
class ZeroSite:
    kind: str  # "normalize" | "division" | "pow"
    line: int
    expression: str  # the call, or the divisor


def _globals(root: Node, qualifier: str) -> set[str]:
    names: set[str] = set()
    for node in root.children:
        if node.type == "declaration" and any(c.type == qualifier for c in node.children):
            names |= {text_of(c) for c in node.children_by_field_name("declarator") if c.type == "identifier"}
    return names


def _strip(node: Node) -> Node:
    while node.type == "parenthesized_expression" and node.named_children:
        node = node.named_children[0]
    return node


def _from_normal(node: Node, inputs: set[str], uniforms: set[str], function: Node, depth: int = 0) -> bool:
    """An expression of the vertex's inputs through uniform matrices and swizzles (never
    zero where the mesh's normal is not)."""
    node = _strip(node)
    if depth > 4:
        return False
    if node.type == "identifier":
        if text_of(node) in inputs:
            return True
        values = assigned_values(function, text_of(node))
        return bool(values) and all(
            _from_normal(v, inputs, uniforms, function, depth + 1) for v in values or []
        )
    if node.type == "field_expression":
        argument = node.child_by_field_name("argument")
        return argument is not None and _from_normal(argument, inputs, uniforms, function, depth + 1)
    if node.type == "call_expression":
        arguments = node.child_by_field_name("arguments")
        args = arguments.named_children if arguments is not None else []
        callee = node.child_by_field_name("function")
        name = text_of(callee) if callee is not None else ""
        rest = all(number_of(a) is not None for a in args[1:])  # vec4(n.xyz, 0.0)
        return (
            name in ("vec3", "vec4", "normalize")
            and bool(args)
            and rest
            and _from_normal(args[0], inputs, uniforms, function, depth + 1)
        )
    if node.type == "binary_expression":
        left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
        operator = node.child_by_field_name("operator")
        if left is None or right is None or operator is None or text_of(operator) != "*":
            return False
        if _is_matrix(left, uniforms):  # M * n
            return _from_normal(right, inputs, uniforms, function, depth + 1)
        return _is_matrix(right, uniforms) and _from_normal(left, inputs, uniforms, function, depth + 1)
    return False


def _is_matrix(node: Node, uniforms: set[str]) -> bool:
    node = _strip(node)
    if node.type == "identifier":
        return text_of(node) in uniforms
    if node.type == "call_expression":
        callee, arguments = node.child_by_field_name("function"), node.child_by_field_name("arguments")
        args = arguments.named_children if arguments is not None else []
        return (
            callee is not None
            and text_of(callee) in ("mat3", "mat4", "transpose", "inverse")
            and len(args) == 1
            and _is_matrix(args[0], uniforms)
        )
    return False


def _constant(node: Node, function: Node, depth: int = 0) -> bool:
    """Made only of literals and names given only literals (or such expressions)."""
    node = _strip(node)
    if number_of(node) is not None:
        return number_of(node) != 0
    if depth > 4:
        return False
    if node.type == "identifier":
        values = assigned_values(function, text_of(node))
        return bool(values) and all(_constant(v, function, depth + 1) for v in values or [])
    if node.type == "binary_expression":
        left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
        operator = node.child_by_field_name("operator")
        return (
            left is not None
            and right is not None
            and operator is not None
            and text_of(operator) in ("*", "/")
            and _constant(left, function, depth + 1)
            and _constant(right, function, depth + 1)
        )
    return False


def zero_sites(text: str) -> list[tuple[ZeroSite, Node]]:
    """The sites inside functions that may meet a zero, in the order of the text."""
    root = parse(text).root_node
    inputs, uniforms = _globals(root, "in"), _globals(root, "uniform")
    found: list[tuple[ZeroSite, Node]] = []
    functions = [node for node in root.children if node.type == "function_definition"]
    for function, node in ((f, n) for f in functions for n in descendants(f)):
        if node.type == "call_expression":
            callee, arguments = node.child_by_field_name("function"), node.child_by_field_name("arguments")
            args = arguments.named_children if arguments is not None else []
            name = text_of(callee) if callee is not None else ""
            if (
                name == "normalize"
                and len(args) == 1
                and not _from_normal(args[0], inputs, uniforms, function)
            ):
                found.append((ZeroSite("normalize", line_of(node), text_of(node)), args[0]))
            elif name == "pow" and len(args) == 2 and not nonnegative(args[0], function):
                found.append((ZeroSite("pow", line_of(node), text_of(node)), args[0]))
        elif node.type in ("binary_expression", "assignment_expression"):
            operator, right = node.child_by_field_name("operator"), node.child_by_field_name("right")
            if operator is None or right is None or text_of(operator) not in ("/", "/="):
                continue
            if not _constant(right, function, 0) and not _global_constant(root, right):
                found.append((ZeroSite("division", line_of(node), text_of(right)), right))
    return found[:MAX_SITES]


def _global_constant(root: Node, node: Node) -> bool:
    """A divisor made of the global constants (`const float PI = 3.14159;`)."""
    node = _strip(node)
    if node.type == "identifier":
        values = assigned_values(root, text_of(node))
        return bool(values) and all(number_of(v) not in (None, 0) for v in values or [])
    if node.type == "binary_expression":
        left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
        return all(
            part is not None and (number_of(part) not in (None, 0) or _global_constant(root, part))
            for part in (left, right)
        )
    return False


def _helpers() -> str:
    out = [f"int {_HITS}[{MAX_SITES}];"]
    for kind in _FLOATS:
        out.append(
            f"{kind} _grader_nz({kind} v, int k) "
            f"{{ if (dot(v, v) == 0.0) {_HITS}[k] = 1; return normalize(v); }}"
        )
    for kind in _FLOATS:
        test = "v < 0.0" if kind == "float" else f"any(lessThan(v, {kind}(0)))"
        out.append(f"{kind} _grader_nb({kind} v, int k) {{ if ({test}) {_HITS}[k] = 1; return v; }}")
    for kind in _FLOATS + _INTS:
        zero = f"{kind}(0)"
        test = f"v == {zero}" if kind in ("float", "int") else f"any(equal(v, {zero}))"
        out.append(f"{kind} _grader_dz({kind} v, int k) {{ if ({test}) {_HITS}[k] = 1; return v; }}")
    return " ".join(out) + " "


def with_zero_checks(text: str) -> tuple[str, list[ZeroSite]] | None:
    """A variant whose `_grader_zero_sites` output holds, per vertex, a bit for each site
    that met a zero (the student's lines unmoved); None where there is no site or no main."""
    sites = zero_sites(text)
    root = parse(text).root_node
    first = next((node for node in root.children if node.type == "function_definition"), None)
    if not sites or first is None:
        return None
    # (where, end of the text replaced, size of the site: at one place an inner site's
    # closing goes left of an outer one's, text)
    inserts: list[tuple[int, int, int, str]] = [(first.start_byte, first.start_byte, 0, _helpers())]
    for k, (site, node) in enumerate(sites):
        size = node.end_byte - node.start_byte
        if site.kind == "normalize":
            call = node.parent.parent if node.parent is not None else None
            callee = call.child_by_field_name("function") if call is not None else None
            if callee is None:
                return None
            inserts += [
                (callee.start_byte, callee.end_byte, size, "_grader_nz"),
                (node.end_byte, node.end_byte, size, f", {k}"),
            ]
        else:  # the divisor, or pow's base, wrapped
            wrapper = "_grader_dz(" if site.kind == "division" else "_grader_nb("
            inserts += [
                (node.start_byte, node.start_byte, -size, wrapper),
                (node.end_byte, node.end_byte, size, f", {k})"),
            ]
    encoded = text.encode("utf-8")
    for start, end, _, added in sorted(inserts, key=lambda item: (item[0], item[2]), reverse=True):
        encoded = encoded[:start] + added.encode() + encoded[end:]
    renamed = rename_main(encoded.decode("utf-8"))
    if renamed is None:
        return None
    return (
        f"{renamed}\n"
        f"out float {ZEROS_OUTPUT};\n"
        "void main(void) {\n"
        f"  for (int k = 0; k < {MAX_SITES}; ++k) {_HITS}[k] = 0;\n"
        f"  {STUDENT_MAIN}();\n"
        "  int bits = 0;\n"
        f"  for (int k = 0; k < {MAX_SITES}; ++k) if ({_HITS}[k] != 0) bits += 1 << k;\n"
        f"  {ZEROS_OUTPUT} = float(bits);\n"
        "}\n"
    ), [site for site, _ in sites]
