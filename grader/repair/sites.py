"""The small edits a repair tries, on the student's parse tree (tree-sitter's GLSL).

Only code inside function bodies is edited: never a global or `const` declaration (its
initializer must stay constant), a macro or other preprocessor line, an array size, a
`case` label, a loop's update or an int counter's step (an edit there could make a loop
endless), nor the left side of an assignment (a choice between two names is no lvalue).
Each edit keeps the type of what it replaces, so one program can hold them all."""

from __future__ import annotations

import re
from bisect import bisect_left
from dataclasses import dataclass, replace
from itertools import permutations

from grader.repair.definitions import counted, definition_lines, definitions, literal_definition, macro_body
from grader.repair.edits import Edit, Site
from grader.repair.operands import comparison, constructor_orders, deletions, int_division, zero_start
from grader.repair.pairs import Use, exchanges, merged
from grader.source.syntax import Node, line_of, parse, text_of

# The lecture's constants (k1..k5) and their doubles, the values a float literal is tried at.
LECTURE = (0.429043, 0.511664, 0.743125, 0.886227, 0.247708)
SWAPPED_TYPES = {"float", "vec2", "vec3", "vec4"}
MATRICES = {"mat2", "mat3", "mat4"}  # a matrix is replaced by another where it is read, never exchanged
_SKIPPED = {"preproc_def", "preproc_function_def", "preproc_call", "preproc_if", "preproc_ifdef",
            "case_statement", "array_declarator", "update_expression", "comment"}  # fmt: skip
_VECTOR_TYPE = re.compile(r"vec[234]\b")
_VECTOR_SIZE = {"vec2": 2, "vec3": 3, "vec4": 4}
_LETTERS = ("xyzw", "rgba", "stpq")
_OUTPUT = re.compile(r"\b(out|inout)\b")  # an output is never read in place of a value


@dataclass(frozen=True)
class _Declared:
    name: str
    type: str
    start: int  # byte where its declarator ends (a name is not visible in its own initializer)
    scope: tuple[int, int]  # byte range where it is visible


def _float_text(value: float) -> str:
    text = repr(round(value, 6))
    return text if any(c in text for c in ".e") else text + ".0"


def _float_edits(node: Node) -> list[Edit]:
    written = text_of(node)
    try:
        value = float(written.rstrip("fF"))
    except ValueError:
        return []
    values = [*LECTURE, *(2 * k for k in LECTURE), 2 * value, value / 2, 0.0, 1.0, -value]
    out: list[Edit] = []
    for v in values:
        text = _float_text(v)
        if abs(v - value) > 1e-9 and text not in [e.text for e in out]:
            out.append(Edit(text if v >= 0 else f"({text})", f"{written} -> {text}"))
    return out


def _int_edits(node: Node) -> list[Edit]:
    written = text_of(node)
    if not written.isdigit():
        return []
    k = int(written)
    values = [v for v in range(10) if v != k] if k <= 9 else [k - 1, k + 1]
    return [Edit(str(v), f"{k} -> {v}") for v in values]


def _literal_edits(node: Node) -> list[Edit]:
    written = text_of(node)
    if any(c in written.lower() for c in ".e") and not written.lower().startswith("0x"):
        return _float_edits(node)
    return _int_edits(node)


def _binary_edits(node: Node) -> list[Edit]:
    operator = node.child_by_field_name("operator")
    left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
    if operator is None or left is None or right is None:
        return []
    op = text_of(operator)
    edits: list[Edit] = []
    if op in "+-":
        other = "-" if op == "+" else "+"
        edits.append(Edit(f"({text_of(left)} {other} {text_of(right)})", f"{op} -> {other}"))
    parent = node.parent
    inside_product = (
        parent is not None
        and parent.type == "binary_expression"
        and any(text_of(c) in "*/" for c in parent.children if c.type in ("*", "/"))
    )
    if op in ("*", "/") and not inside_product:
        edits.append(Edit(f"(-({text_of(node)}))", f"{text_of(node)} negated"))
    return edits


def _unary_edits(node: Node) -> list[Edit]:
    operator = node.child_by_field_name("operator")
    argument = node.child_by_field_name("argument")
    if operator is None or argument is None or text_of(operator) != "-":
        return []
    return [Edit(f"({text_of(argument)})", f"-{text_of(argument)} -> {text_of(argument)}")]


def _swizzle_edits(node: Node, declarations: list[_Declared]) -> list[Edit]:
    target, field = node.child_by_field_name("argument"), node.child_by_field_name("field")
    if target is None or field is None:
        return []
    letters = text_of(field)
    alphabet = next((a for a in _LETTERS if letters and all(c in a for c in letters)), None)
    if alphabet is None or len(letters) > 3:
        return []
    size = 3
    if target.type == "identifier":
        known = _type_of(target, declarations)
        if known not in _VECTOR_SIZE:
            return []
        size = min(_VECTOR_SIZE[known], 3)
    elif alphabet[3] in letters:
        return []
    if any(alphabet.index(c) >= size for c in letters):
        return []
    choices: list[str] = []
    if len(letters) == 1:
        choices = [c for c in alphabet[:size] if c != letters]
    else:
        choices = ["".join(p) for p in permutations(letters) if "".join(p) != letters]
    return [Edit(f"{text_of(target)}.{c}", f".{letters} -> .{c}") for c in choices]


def _declarations(root: Node) -> list[_Declared]:
    """Every name declared in the program, with where it is visible (an output is left
    out: it is never read in place of a value)."""
    found: list[_Declared] = []

    def visit(node: Node, scope: tuple[int, int]) -> None:
        if node.type in ("compound_statement", "for_statement"):
            scope = (node.start_byte, node.end_byte)
        kind = node.child_by_field_name("type")
        written_before = text_of(node)[: kind.start_byte - node.start_byte] if kind is not None else ""
        if node.type == "declaration" and kind is not None and not _OUTPUT.search(written_before):
            for declarator in node.children_by_field_name("declarator"):
                name = (
                    declarator.child_by_field_name("declarator")
                    if declarator.type == "init_declarator"
                    else declarator
                )
                if name is not None and name.type == "identifier":
                    found.append(_Declared(text_of(name), text_of(kind), declarator.end_byte, scope))
        if node.type == "function_definition":
            body = node.child_by_field_name("body")
            if body is not None:
                where = (body.start_byte, body.end_byte)
                found.extend(_Declared(n, t, body.start_byte, where) for t, n in _parameters(node) if n)
        for child in node.children:
            visit(child, scope)

    visit(root, (root.start_byte, root.end_byte))
    return found


_QUALIFIERS = {"const", "in", "out", "inout", "highp", "mediump", "lowp", "precise"}


def _parameters(function: Node) -> list[tuple[str, str]]:
    """A function's parameters as (type, name), read from their text (the grammar takes
    `in` for a type); an `out` or `inout` one, or an array, as ("", name): never edited."""
    declarator = function.child_by_field_name("declarator")
    listed = declarator.child_by_field_name("parameters") if declarator is not None else None
    if listed is None:
        return []
    made: list[tuple[str, str]] = []
    for part in text_of(listed).strip()[1:-1].split(","):
        words = re.findall(r"\w+", part)
        plain = [w for w in words if w not in _QUALIFIERS]
        if len(plain) < 2 or plain == ["void"]:
            continue
        writable = bool({"out", "inout"} & set(words)) or "[" in part
        made.append(("" if writable else plain[0], plain[1]))
    return made


def _visible(node: Node, declarations: list[_Declared]) -> list[_Declared]:
    return [
        d for d in declarations
        if d.start < node.start_byte and d.scope[0] <= node.start_byte < d.scope[1]
    ]  # fmt: skip


def _type_of(node: Node, declarations: list[_Declared]) -> str | None:
    """The declared type of the name `node` reads (the innermost, latest declaration)."""
    mine = [d for d in _visible(node, declarations) if d.name == text_of(node)]
    return mine[-1].type if mine else None


def _name_edits(node: Node, declarations: list[_Declared]) -> list[Edit]:
    name = text_of(node)
    visible = _visible(node, declarations)
    kind = _type_of(node, declarations)
    if kind not in SWAPPED_TYPES | MATRICES:
        return []
    others: list[str] = []
    for d in visible:
        if d.type == kind and d.name != name and d.name not in others:
            others.append(d.name)
    return [Edit(other, f"{name} -> {other}", replaced=name) for other in others]


def _parameter_types(root: Node) -> dict[str, list[str]]:
    """Each function the program defines: its parameters' types, in order (under
    `name()` too where it returns a value)."""
    found: dict[str, list[str]] = {}
    for function in root.children:
        declarator = (
            function.child_by_field_name("declarator") if function.type == "function_definition" else None
        )
        name = declarator.child_by_field_name("declarator") if declarator is not None else None
        if name is not None:
            returned = function.child_by_field_name("type")
            # A void function's call is no value: its arguments are never exchanged as one.
            kinds = [t for t, _ in _parameters(function)]
            found[text_of(name)] = kinds
            if returned is not None and text_of(returned) != "void":
                found[f"{text_of(name)}()"] = kinds
    return found


def _argument_edits(node: Node, declarations: list[_Declared], functions: dict[str, list[str]]) -> list[Edit]:
    """An argument of the program's own function replaced by a name of its parameter's type."""
    listed = node.parent
    call = listed.parent if listed is not None else None
    if listed is None or call is None or listed.type != "argument_list" or call.type != "call_expression":
        return []
    function = call.child_by_field_name("function")
    kinds = functions.get(text_of(function), []) if function is not None else []
    arguments = [c for c in listed.children if c.is_named and c.type != "comment"]
    place = next((i for i, c in enumerate(arguments) if c.start_byte == node.start_byte), None)
    if place is None or place >= len(kinds) or kinds[place] not in SWAPPED_TYPES:
        return []
    visible = [d.name for d in _visible(node, declarations) if d.type == kinds[place]]
    names = [n for i, n in enumerate(visible) if n not in visible[:i] and n != text_of(node)]
    return [Edit(n, f"{text_of(node)} -> {n}") for n in names]


def _exchanged_arguments(call: Node, functions: dict[str, list[str]]) -> list[Edit]:
    """Two arguments of the program's own function, of one type, passed the other way round."""
    function, listed = call.child_by_field_name("function"), call.child_by_field_name("arguments")
    if function is None or listed is None or f"{text_of(function)}()" not in functions:
        return []
    kinds = functions[f"{text_of(function)}()"]
    arguments = [text_of(c) for c in listed.children if c.is_named and c.type != "comment"]
    if len(arguments) != len(kinds):
        return []
    edits: list[Edit] = []
    for i in range(len(arguments)):
        for j in range(i + 1, len(arguments)):
            if kinds[i] in SWAPPED_TYPES and kinds[i] == kinds[j] and arguments[i] != arguments[j]:
                exchanged = list(arguments)
                exchanged[i], exchanged[j] = arguments[j], arguments[i]
                said = f"{arguments[i]} and {arguments[j]} exchanged"
                edits.append(Edit(f"{text_of(function)}({', '.join(exchanged)})", said))
    return edits


def _dropped_step(node: Node, declarations: list[_Declared]) -> list[Edit]:
    """`v += t` (or `-=`) of a float or vector without its term: a step written once too often."""
    left, operator = node.child_by_field_name("left"), node.child_by_field_name("operator")
    right = node.child_by_field_name("right")
    if left is None or operator is None or right is None or text_of(operator) not in ("+=", "-="):
        return []
    if left.type != "identifier" or _type_of(left, declarations) not in SWAPPED_TYPES:
        return []
    if _steps_a_loop(node, text_of(left)):
        return []
    written = f"{text_of(left)} {text_of(operator)} {text_of(right)}"
    return [Edit(f"{text_of(left)} {text_of(operator)} 0.0 * ({text_of(right)})", f"{written} left out")]


def _edits(node: Node, declarations: list[_Declared], functions: dict[str, list[str]]) -> list[Edit]:
    if node.type != "identifier" and node.parent is not None and node.parent.type == "argument_list":
        passed = _argument_edits(node, declarations, functions)
        if passed:
            return passed + _edits(node, declarations, {})
    if node.type == "number_literal":
        return _literal_edits(node)
    if node.type == "call_expression":
        return _exchanged_arguments(node, functions) + constructor_orders(node) + zero_start(node)
    if node.type == "assignment_expression":
        return _dropped_step(node, declarations)
    if node.type == "binary_expression":
        kinds = {c.start_byte: k for c in node.children for k in [_kind(c, declarations)] if k}
        return _binary_edits(node) + int_division(node) + comparison(node) + deletions(node, kinds)
    if node.type == "unary_expression":
        return _unary_edits(node)
    if node.type == "field_expression":
        return _swizzle_edits(node, declarations)
    if node.type == "identifier":
        return _name_edits(node, declarations)
    return []


_EXPRESSIONS = {"binary_expression", "unary_expression", "call_expression", "field_expression",
                "subscript_expression", "parenthesized_expression", "conditional_expression",
                "argument_list"}  # fmt: skip


_KINDS = {"int", "uint", "float", "vec2", "vec3", "vec4"}


def _kind(node: Node, declarations: list[_Declared]) -> str | None:
    """The type of an expression, where its literals and declared names say it."""
    if node.type == "number_literal":
        written = text_of(node).lower()
        return "float" if any(c in written for c in ".e") and not written.startswith("0x") else "int"
    if node.type == "identifier":
        known = _type_of(node, declarations)
        return known if known in _KINDS else None
    if node.type in ("parenthesized_expression", "unary_expression"):
        inner = [c for c in node.children if c.is_named]
        return _kind(inner[-1], declarations) if len(inner) == 1 or node.type == "unary_expression" else None
    if node.type == "field_expression":
        target, field = node.child_by_field_name("argument"), node.child_by_field_name("field")
        if target is None or field is None or _kind(target, declarations) not in _VECTOR_SIZE:
            return None
        size = len(text_of(field))
        return "float" if size == 1 else f"vec{size}" if size <= 4 else None
    if node.type == "binary_expression":
        operator = node.child_by_field_name("operator")
        left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
        if operator is None or left is None or right is None or text_of(operator) not in "+-*/":
            return None
        kinds = {_kind(left, declarations), _kind(right, declarations)}
        if len(kinds) == 1:
            return kinds.pop()
        vectors = kinds & {"vec2", "vec3", "vec4"}
        return vectors.pop() if "float" in kinds and len(vectors) == 1 else None
    return None


def _written(node: Node, top: Node | None = None) -> str:
    """The widest expression around `node` that starts on its line (what a student reads),
    inside `top` where given (a macro's body)."""
    while (
        node.parent is not None and node.parent.type in _EXPRESSIONS and line_of(node.parent) == line_of(node)
    ):
        if top is not None and node.start_byte == top.start_byte and node.end_byte == top.end_byte:
            break
        node = node.parent
    return text_of(node) if node.type != "argument_list" else text_of(node)[1:-1]


def _is_const(node: Node) -> bool:
    return any(c.type == "type_qualifier" and "const" in text_of(c) for c in node.children)


_LOOPS = ("for_statement", "while_statement", "do_statement")


def _steps_a_loop(node: Node, name: str) -> bool:
    """Whether `node` lies in a loop whose condition reads `name`."""
    outer = node.parent
    while outer is not None:
        condition = outer.child_by_field_name("condition") if outer.type in _LOOPS else None
        if condition is not None and re.search(rf"\b{re.escape(name)}\b", text_of(condition)):
            return True
        outer = outer.parent
    return False


def _editable_children(node: Node, declarations: list[_Declared], consts: set[int]) -> list[Node]:
    """The children of `node` whose text may be edited (see the module's list; `consts`:
    the start bytes of the `const` declarations `grader.repair.definitions` lets be edited)."""
    if node.type == "declaration":
        if _is_const(node) and node.start_byte not in consts:
            return []
        return [
            value for d in node.children_by_field_name("declarator") if d.type == "init_declarator"
            for value in [d.child_by_field_name("value")] if value is not None
        ]  # fmt: skip
    if node.type == "assignment_expression":
        left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
        if left is None or right is None:
            return []
        if left.type == "identifier" and _type_of(left, declarations) in ("int", "uint"):
            return []  # an int counter's step
        if _steps_a_loop(node, text_of(left)):
            return []  # a float counter's step: an edit could make its loop endless
        return [right]
    if node.type == "for_statement":
        update = node.child_by_field_name("update")
        return [c for c in node.children if update is None or c.start_byte != update.start_byte]
    if node.type == "call_expression":
        arguments = node.child_by_field_name("arguments")
        return [arguments] if arguments is not None else []
    if node.type == "field_expression":
        target = node.child_by_field_name("argument")
        return [target] if target is not None else []
    return [c for c in node.children if c.type not in _SKIPPED]


def mutation_sites(text: str, names: bool = True) -> list[Site]:
    """Every edit site of the program, in source order: inside its function bodies, and
    the definitions `grader.repair.definitions` lets be edited (without `names`, no name
    is replaced by another, and no integer division made a float one)."""
    root = parse(text).root_node
    declarations = _declarations(root)
    functions = _parameter_types(root)
    plan = definitions(text)
    consts = plan.editable
    # A global vector's literals are a colour or pasted coefficients, not the lecture's
    # constants: its other edits are tried, its literals not (a table of 27 would be 405).
    tables = [
        (d.start_byte, d.end_byte)
        for d in plan.hoisted
        if _VECTOR_TYPE.match(text_of(d.child_by_field_name("type") or d))
    ]
    rows = [i for i, b in enumerate(text.encode("utf-8")) if b == 10]
    found: list[Site] = []
    uses: list[Use] = []
    declared: list[Node] = []

    def visit(node: Node, shift: int = 0, macro: str = "", top: Node | None = None) -> None:
        known = declarations if not shift else []  # a macro's names have no type where it is written
        own = functions if not shift else {}
        edits = _edits(node, known, own) if names or node.type != "identifier" else []
        if node.type == "number_literal" and not shift and any(a <= node.start_byte < b for a, b in tables):
            edits = []
        if not names:
            edits = [e for e in edits if not e.retyped]
        whole = top is not None and node.start_byte == top.start_byte and node.type == "number_literal"
        alias = (macro if whole else "") if shift else literal_definition(node, consts)
        if alias:
            edits = [replace(e, defines=alias) for e in edits]
        if edits:
            start = node.start_byte + shift
            line = bisect_left(rows, start) + 1
            found.append(Site(start, node.end_byte + shift, line, tuple(edits), _written(node, top)))
        kind = _type_of(node, declarations) if node.type == "identifier" and not shift else None
        if names and kind in SWAPPED_TYPES:
            uses.append(Use(node, str(kind)))
        if node.type == "declaration" and (not _is_const(node) or node.start_byte in consts):
            declared.append(node)
        for child in _editable_children(node, known, consts):
            visit(child, shift, "", top)

    for function in root.children:
        body = function.child_by_field_name("body") if function.type == "function_definition" else None
        if body is not None and not body.has_error:
            visit(body)
    for declaration in plan.hoisted:
        visit(declaration)
    for macro in plan.macros:
        parsed = macro_body(macro)
        called = macro.child_by_field_name("name")
        if parsed is not None:
            visit(*parsed, macro=text_of(called) if called is not None else "", top=parsed[0])
    return merged(found, exchanges(uses, declared))


def testable_lines(text: str) -> set[int]:
    """The lines a repair can test: inside a function body, outside `const` declarations
    and preprocessor lines it does not edit, and the definitions it edits
    (`grader.repair.definitions`): a definition never edited is never disproved."""
    root = parse(text).root_node
    consts = definitions(text).editable
    lines: set[int] = set()

    def lines_of(node: Node) -> set[int]:
        return set(range(line_of(node), int(node.end_point[0]) + 2))

    def untested(node: Node) -> set[int]:
        definition = node.type == "declaration" and _is_const(node) and node.start_byte not in consts
        # An array's size is never the silent mistake (the compiler matches it with its
        # initializer), and `i++` has no edit that keeps its loop finite and running.
        sized = node.type in ("comment", "array_declarator") or counted(node)
        if definition or (node.type in _SKIPPED and not sized):
            return lines_of(node)
        return set().union(*(untested(c) for c in node.children)) if node.children else set()

    for function in root.children:
        body = function.child_by_field_name("body") if function.type == "function_definition" else None
        if body is not None:
            lines |= lines_of(body) - untested(body)
    return lines | definition_lines(text)
