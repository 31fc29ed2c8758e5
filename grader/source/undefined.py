"""What GLSL leaves undefined, read from the parse tree: warnings, not failures.

The grader's driver (llvmpipe) gives these programs one result, which may even be the
expected one; a student's GPU may give another.  Each warning names the line and says
what a GPU may do instead:

- an index outside an array or vector that is not a constant expression (a constant
  one is a compile error): `int k = 9; sh[k]` on `uniform vec3 sh[9]`, or a for loop's
  counter that runs one past the end.  GLSL leaves the value read undefined.
- a local variable that may be read before any statement gives it a value, where
  Mesa's own "used uninitialized" warning is silent (a write only inside an if, a loop,
  or a switch's case).  GLSL leaves its value undefined.

Cautious in the other direction from grader.source.paths: what cannot be shown to be
undefined (an index the tree cannot bound) is never warned about, so a correct shader
written in an unusual way gets no warning.  `pow` of a negative base, `normalize` of a
zero vector and a division by zero depend on the values: grader.source.zeros (whose
`nonnegative` from here leaves out the bases that cannot be negative).
"""

from __future__ import annotations

from grader.report import Diagnosis
from grader.source.paths import descendants, functions_of, writes_on_every_path
from grader.source.structs import field_read, fields_written, struct_fields
from grader.source.syntax import Node, assignment_to, line_of, parse, text_of
from grader.text import Text

_NONNEGATIVE_CALLS = ("abs", "length", "exp", "exp2", "sqrt", "inversesqrt", "distance")
_WIDTHS = {"vec2": 2, "vec3": 3, "vec4": 4, "ivec2": 2, "ivec3": 3, "ivec4": 4}


def _strip(node: Node) -> Node:
    while node.type == "parenthesized_expression" and node.named_children:
        node = node.named_children[0]
    return node


def number_of(node: Node) -> float | None:
    node = _strip(node)
    if node.type == "unary_expression" and text_of(node).startswith("-") and node.named_children:
        inner = number_of(node.named_children[-1])
        return -inner if inner is not None else None
    if node.type != "number_literal":
        return None
    try:
        return float(text_of(node).rstrip("fFuU"))
    except ValueError:
        return None


def assigned_values(function: Node, name: str) -> list[Node] | None:
    """Every value `name` is given in `function` (its initializer, each `=`); None where
    it is also changed otherwise (+=, ++, an out argument) or is a parameter."""
    values: list[Node] = []
    for node in descendants(function):
        if node.type == "init_declarator":
            named, value = node.child_by_field_name("declarator"), node.child_by_field_name("value")
            if named is not None and text_of(named) == name and value is not None:
                values.append(value)
        elif node.type == "assignment_expression":
            left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
            operator = node.child_by_field_name("operator")
            if left is not None and text_of(_strip(left)) == name:
                if operator is None or text_of(operator) != "=" or right is None:
                    return None
                values.append(right)
        elif node.type == "update_expression":
            if text_of(node).replace("+", "").replace("-", "").strip() == name:
                return None
        elif node.type == "parameter_declaration":
            named = node.child_by_field_name("declarator")
            if named is not None and text_of(named) == name:
                return None
    return values


def nonnegative(node: Node, function: Node, depth: int = 0) -> bool:
    """Whether an expression is provably >= 0 (a literal, abs(), max(_, c >= 0), a square
    a * a, a variable every value of which is): the cautious side for a warning."""
    node = _strip(node)
    number = number_of(node)
    if number is not None:
        return number >= 0
    if depth > 4:
        return False
    if node.type == "call_expression":
        callee = node.child_by_field_name("function")
        name = text_of(callee) if callee is not None else ""
        arguments = node.child_by_field_name("arguments")
        args = arguments.named_children if arguments is not None else []
        if name in _NONNEGATIVE_CALLS:
            return True
        if name in ("max", "clamp") and len(args) >= 2:
            return nonnegative(args[1], function, depth + 1) or nonnegative(args[0], function, depth + 1)
        if name == "dot" and len(args) == 2 and text_of(args[0]) == text_of(args[1]):
            return True
        if name in ("min", "pow") and args:
            return all(nonnegative(a, function, depth + 1) for a in args[: 1 if name == "pow" else 2])
        return False
    if node.type == "binary_expression":
        left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
        operator = node.child_by_field_name("operator")
        if left is None or right is None or operator is None:
            return False
        if text_of(operator) == "*" and text_of(_strip(left)) == text_of(_strip(right)):
            return True
        if text_of(operator) in ("*", "/", "+"):
            return nonnegative(left, function, depth + 1) and nonnegative(right, function, depth + 1)
        return False
    if node.type == "identifier":
        values = assigned_values(function, text_of(node))
        return bool(values) and all(nonnegative(v, function, depth + 1) for v in values or [])
    return False


def enclosing_function(node: Node) -> Node:
    current = node
    while current.parent is not None and current.type != "function_definition":
        current = current.parent
    return current


def _sizes(nodes: list[Node]) -> dict[str, int]:
    """The constant size of every array declared (global or local), and each vector's
    component count, by name (a name declared twice with different sizes is left out)."""
    sizes: dict[str, int] = {}
    clashes: set[str] = set()
    for node in nodes:
        if node.type == "array_declarator":
            named, size = node.child_by_field_name("declarator"), node.child_by_field_name("size")
            count = number_of(size) if size is not None else None
            if named is not None and count is not None:
                name = text_of(named)
                clashes |= {name} if sizes.get(name, int(count)) != int(count) else set()
                sizes[name] = int(count)
        elif node.type == "declaration":
            declared = node.child_by_field_name("type")
            width = _WIDTHS.get(text_of(declared)) if declared is not None else None
            for named in node.children_by_field_name("declarator"):
                if width is None or named.type == "array_declarator":
                    continue
                target = named.child_by_field_name("declarator") if named.type == "init_declarator" else named
                if target is not None and target.type == "identifier":
                    name = text_of(target)
                    clashes |= {name} if sizes.get(name, width) != width else set()
                    sizes[name] = width
    return {name: size for name, size in sizes.items() if name not in clashes}


def _counter_range(node: Node, name: str) -> tuple[int, int] | None:
    """The values a for loop's counter takes in its body: `for (int i = a; i < b; ++i)`
    (or <=), where the body does not assign i; None otherwise."""
    current = node.parent
    while current is not None:
        if current.type == "for_statement":
            start, condition = (
                current.child_by_field_name("initializer"),
                current.child_by_field_name("condition"),
            )
            first = None
            if start is not None:
                for found in descendants(start):
                    named = (
                        found.child_by_field_name("declarator") if found.type == "init_declarator" else None
                    )
                    value = found.child_by_field_name("value")
                    if named is not None and text_of(named) == name and value is not None:
                        first = number_of(value)
            if first is not None and condition is not None and condition.type == "binary_expression":
                left, right = condition.child_by_field_name("left"), condition.child_by_field_name("right")
                operator = condition.child_by_field_name("operator")
                bound = number_of(right) if right is not None else None
                if left is not None and text_of(left) == name and bound is not None and operator is not None:
                    last = {"<": bound - 1, "<=": bound}.get(text_of(operator))
                    body = current.child_by_field_name("body")
                    if last is not None and body is not None and assigned_values(body, name) == []:
                        return int(first), int(last)
            return None
        current = current.parent
    return None


def _index_range(index: Node, function: Node) -> tuple[int, int] | None:
    """The values an index may take, where the tree can bound them: a literal, a local
    int given one literal value, a for loop's counter, either plus or minus a literal."""
    index = _strip(index)
    number = number_of(index)
    if number is not None:
        return int(number), int(number)
    if index.type == "binary_expression":
        left, right = index.child_by_field_name("left"), index.child_by_field_name("right")
        operator = index.child_by_field_name("operator")
        shift = number_of(right) if right is not None else None
        if left is None or shift is None or operator is None or text_of(operator) not in "+-":
            return None
        inner = _index_range(left, function)
        sign = 1 if text_of(operator) == "+" else -1
        return (inner[0] + sign * int(shift), inner[1] + sign * int(shift)) if inner else None
    if index.type != "identifier":
        return None
    counted = _counter_range(index, text_of(index))
    if counted is not None:
        return counted
    values = assigned_values(function, text_of(index))
    numbers = [number_of(v) for v in values or []]
    if values and len(numbers) == 1 and numbers[0] is not None:
        return int(numbers[0]), int(numbers[0])
    return None


def _index_warnings(nodes: list[Node]) -> list[Diagnosis]:
    sizes = _sizes(nodes)
    found = []
    for node in nodes:
        if node.type != "subscript_expression":
            continue
        array, index = node.child_by_field_name("argument"), node.child_by_field_name("index")
        if array is None or index is None or array.type != "identifier" or text_of(array) not in sizes:
            continue
        if number_of(index) is not None:
            continue  # a constant index out of range is the compiler's error
        bounds = _index_range(index, enclosing_function(node))
        size = sizes[text_of(array)]
        if bounds is None or (bounds[0] >= 0 and bounds[1] < size):
            continue
        outside = bounds[1] if bounds[1] >= size else bounds[0]
        name, line = text_of(array), line_of(node)
        found.append(
            Diagnosis.of(
                "index_out_of_range",
                "warning",
                Text(
                    f"Line {line}: {text_of(node)} reads {name}[{outside}], outside '{name}' "
                    f"(valid: 0 to {size - 1}). GLSL leaves the value undefined: the grader's driver "
                    "read one value (often 0 or a neighbouring entry), a GPU may read another uniform "
                    f"or garbage. Keep the index between 0 and {size - 1}.",
                    f"{line} 行目: {text_of(node)} は範囲外の {name}[{outside}] を読みます（有効なのは "
                    f"0 から {size - 1}）。GLSL ではその値は未定義です。採点のドライバはある値（0 や"
                    "隣の要素など）を読みましたが、GPU では別の uniform や無意味な値になることが"
                    f"あります。添字を 0 から {size - 1} の間にしてください。",
                    line,
                ),
                detail={"expression": text_of(node), "index": outside, "size": size},
            )
        )
    return found


def _out_argument(node: Node, functions: dict[str, Node]) -> bool:
    """Whether an identifier is passed as an `out` argument of the student's function."""
    listing = node.parent
    call = listing.parent if listing is not None else None
    callee = call.child_by_field_name("function") if call is not None else None
    function = functions.get(text_of(callee)) if callee is not None else None
    if listing is None or function is None:
        return False
    declarator = function.child_by_field_name("declarator")
    parameters = declarator.child_by_field_name("parameters") if declarator is not None else None
    declared = [
        p for p in (parameters.named_children if parameters else []) if p.type == "parameter_declaration"
    ]
    place = [k for k, a in enumerate(listing.named_children) if a == node]
    if not place or place[0] >= len(declared):
        return False
    return any(c.type == "out" for c in declared[place[0]].children)


def _is_read(node: Node, functions: dict[str, Node]) -> bool:
    """An identifier that is read: not the target of a plain `=` (whole or a component),
    a declaration or an `out` argument."""
    parent = node.parent
    if parent is None:
        return False
    assigned = assignment_to(node)  # `e = ...`, `e.x = ...`: written, not read; `e += ...` reads
    if assigned is not None:
        return assigned[1] not in ("", "=")
    if parent.type == "argument_list":
        return not _out_argument(node, functions)
    if (
        parent.type in ("init_declarator", "declaration", "field_expression")
        and parent.child_by_field_name("declarator") == node
    ):
        return False
    if parent.type == "field_expression" and parent.child_by_field_name("field") == node:
        return False
    return parent.type not in ("parameter_declaration", "function_declarator")


def _counted_passes(loop: Node) -> tuple[str, int, int] | None:
    """A for loop's counter and the values it takes, where the tree shows the loop runs
    at least once: `for (int i = a; i < b; i++)` (<=, >, >=; ++i, i--, i += 1) with
    literal a and b and a body that neither assigns i nor leaves early."""
    start, condition = loop.child_by_field_name("initializer"), loop.child_by_field_name("condition")
    step, body = loop.child_by_field_name("update"), loop.child_by_field_name("body")
    kinds = ("init_declarator", "assignment_expression")  # `int i = 0`, or `i = 0` on a declared i
    declared = [n for n in descendants(start) if n.type in kinds] if start is not None else []
    if len(declared) != 1 or condition is None or condition.type != "binary_expression" or body is None:
        return None
    fields = ("declarator", "value") if declared[0].type == "init_declarator" else ("left", "right")
    named, value = (declared[0].child_by_field_name(f) for f in fields)
    left, right = condition.child_by_field_name("left"), condition.child_by_field_name("right")
    operator = condition.child_by_field_name("operator")
    if named is None or value is None or left is None or right is None or operator is None:
        return None
    name, first, bound = text_of(named), number_of(value), number_of(right)
    if text_of(left) != name or first is None or bound is None or step is None:
        return None
    stepped = text_of(step).replace(" ", "")
    rising = stepped in (f"{name}++", f"++{name}", f"{name}+=1")
    falling = stepped in (f"{name}--", f"--{name}", f"{name}-=1")
    last = {"<": bound - 1, "<=": bound} if rising else {">": bound + 1, ">=": bound} if falling else {}
    end = last.get(text_of(operator))
    leaves = ("break_statement", "continue_statement", "return_statement", "discard_statement")
    if end is None or (end < first if rising else end > first) or assigned_values(body, name) != []:
        return None
    if any(n.type in leaves or (n.child_count == 0 and text_of(n) == "discard") for n in descendants(body)):
        return None
    return name, int(min(first, end)), int(max(first, end))


def _loop_fills(loop: Node, name: str, width: int | None, functions: dict[str, Node]) -> bool:
    """Whether a counted loop that surely runs assigns `name` whatever its condition: a
    statement of its body that writes it on every path, or `name[i] = ...` (i the
    counter) where the counter's values cover every component."""
    passes = _counted_passes(loop) if loop.type == "for_statement" else None
    body = loop.child_by_field_name("body")
    if passes is None or body is None:
        return False
    counter, low, high = passes
    statements = body.named_children if body.type == "compound_statement" else [body]
    for statement in statements:
        if writes_on_every_path(statement, name, functions):
            return True
        target = statement.named_children[0] if statement.type == "expression_statement" else None
        left = target.child_by_field_name("left") if target is not None else None
        operator = target.child_by_field_name("operator") if target is not None else None
        if target is None or target.type != "assignment_expression" or left is None or operator is None:
            continue
        array, index = left.child_by_field_name("argument"), left.child_by_field_name("index")
        if left.type != "subscript_expression" or array is None or index is None:
            continue
        covers = width is not None and low <= 0 and high >= width - 1
        plain = text_of(operator) == "=" and text_of(_strip(index)) == counter
        if text_of(array) == name and plain and covers:
            return True
    return False


def _writes(
    statement: Node, name: str, width: int | None, functions: dict[str, Node], is_struct: bool = False
) -> bool:
    """Whether every path through `statement` assigns `name` (grader.source.paths), or it
    is a counted loop that surely runs and fills it."""
    whole = writes_on_every_path(statement, name, functions, is_struct)
    return whole or _loop_fills(statement, name, width, functions)


def _first_unset_read(
    declaration: Node, name: str, functions: dict[str, Node], structs: dict[str, frozenset[str]]
) -> Node | None:
    """The first read of `name` (declared without a value by `declaration`) that some path
    reaches with no statement having assigned it.  A struct counts as assigned once
    straight-line statements have set each of its fields, and a read of one field once
    that field is set (a struct filled field by field, then returned, is no warning)."""
    declared = declaration.child_by_field_name("type")
    width = _WIDTHS.get(text_of(declared)) if declared is not None else None
    fields = structs.get(text_of(declared)) if declared is not None else None
    block = declaration.parent
    if block is None or block.type != "compound_statement":
        return None
    later = [c for c in block.named_children if c.start_byte > declaration.start_byte]
    set_fields: set[str] = set()
    for statement in later:
        reads = [
            n
            for n in descendants(statement)
            if n.type == "identifier" and text_of(n) == name and _is_read(n, functions)
        ]
        for read in reads:
            if field_read(read) in set_fields:
                continue
            if not _assigned_before(read, statement, name, width, functions, fields is not None):
                return read
        if _writes(statement, name, width, functions, fields is not None):
            return None
        set_fields |= fields_written(statement, name)
        if fields and fields <= set_fields:
            return None
    return None


def _assigned_before(
    read: Node, top: Node, name: str, width: int | None, functions: dict[str, Node], is_struct: bool
) -> bool:
    """Whether, inside the statement `top`, every path to `read` has assigned `name`: a
    statement before it in one of the blocks that enclose it does, or an assignment of
    the same statement, evaluated before the read (`v = 1.0, v`, a for's initializer)."""
    current = read
    while current != top and current.parent is not None:
        parent = current.parent
        if parent.type == "compound_statement":
            for sibling in parent.named_children:
                if sibling.start_byte >= current.start_byte:
                    break
                if _writes(sibling, name, width, functions, is_struct):
                    return True
        elif parent.type == "for_statement" and parent.child_by_field_name("initializer") != current:
            start = parent.child_by_field_name("initializer")
            if start is not None and writes_on_every_path(start, name, functions, is_struct):
                return True
        current = parent
    return False


def _uninitialised_warnings(root: Node) -> list[Diagnosis]:
    functions = functions_of(root)
    structs = struct_fields(root)
    found = []
    for function in functions.values():
        for node in descendants(function):
            if node.type != "declaration" or node.parent is None or node.parent.type != "compound_statement":
                continue
            for named in node.children_by_field_name("declarator"):
                if named.type != "identifier":
                    continue  # initialised, or an array (left to the compiler)
                read = _first_unset_read(node, text_of(named), functions, structs)
                if read is not None:
                    found.append(_uninitialised(text_of(named), line_of(read), line_of(node)))
    return found


def _uninitialised(name: str, line: int, declared: int) -> Diagnosis:
    return Diagnosis.of(
        "uninitialized_read",
        "warning",
        Text(
            f"Line {line}: '{name}' (declared on line {declared} without a value) may be read here "
            "before any statement assigns it (on a path where an if, a loop or a switch skips the "
            "assignment). GLSL leaves its value undefined: the grader's driver used one value, a GPU "
            f"may use any other, so the colour may differ on your computer. Give '{name}' a value "
            "where it is declared.",
            f"{line} 行目: '{name}'（{declared} 行目で値なしに宣言）は、代入される前にここで読まれる"
            "ことがあります（if・ループ・switch が代入を飛ばす経路）。GLSL ではその値は未定義です。"
            "採点のドライバはある値を使いましたが、GPU では別の値になることがあり、手元の色が"
            f"違って見えるかもしれません。宣言するときに '{name}' に値を入れてください。",
            line,
        ),
        detail={"variable": name, "declared": declared},
    )


def undefined_warnings(text: str, already: list[Diagnosis]) -> list[Diagnosis]:
    """The warnings for what GLSL leaves undefined in `text`, leaving out a line the
    compiler already warned about for the same variable (`already`: its warnings)."""
    root = parse(text).root_node
    compiler_lines = {d.line for d in already if "uninitialized" in d.message}
    nodes = list(descendants(root))
    found = _index_warnings(nodes)
    found += [w for w in _uninitialised_warnings(root) if w.line not in compiler_lines]
    return sorted(found, key=lambda d: d.line or 0)
