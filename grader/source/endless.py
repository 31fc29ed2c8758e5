"""Loops whose condition nothing in the loop can change: they may never end.

`while (true) { x += 1.0; }` or `for (int i = 0; i < 9; ) { ... }` never ends once
entered (short of a break).  If nothing uses what the loop computes, Mesa's optimizer
removes it, and the driver's iteration budget (grader.source.loops) never sees it; a
GPU whose compiler keeps it hangs.  The parse tree finds such loops where main can
reach them: a condition that is always true, or made only of names that neither the
loop's body nor its update assigns (nor passes to a function of the student's, which
might assign them).  That only picks the loops; whether one is entered and runs past
the budget is measured by grader.pipelines.loop_limit with every loop kept.
"""

from __future__ import annotations

from grader.report import Diagnosis
from grader.source.loops import (
    BUSIEST_OUTPUT,
    CUT_OUTPUT,
    DRIVER_LOOP_LIMIT,
    STUDENT_MAIN,
    WRITTEN,
    rename_main,
)
from grader.source.paths import always_true, descendants, functions_of
from grader.source.syntax import Node, line_of, parse, text_of
from grader.text import Text

_LOOPS = ("for_statement", "while_statement", "do_statement")
_KEPT = "_grader_kept_passes"


def _reachable(functions: dict[str, Node]) -> list[Node]:
    """The bodies of main and of every function of the student's that main calls."""
    seen: list[str] = []
    todo = ["main"]
    while todo:
        name = todo.pop()
        if name in seen or name not in functions:
            continue
        seen.append(name)
        for node in descendants(functions[name]):
            callee = node.child_by_field_name("function") if node.type == "call_expression" else None
            if callee is not None:
                todo.append(text_of(callee))
    return [functions[name] for name in seen]


def _assigned(node: Node, functions: dict[str, Node]) -> set[str] | None:
    """The names a loop's body or update may assign (None: it calls a function of the
    student's, which may assign anything it is passed or any global)."""
    names: set[str] = set()
    for found in descendants(node):
        target: Node | None = None
        if found.type == "assignment_expression":
            target = found.child_by_field_name("left")
        elif found.type == "update_expression":
            target = found.child_by_field_name("argument")
        elif found.type == "call_expression":
            callee = found.child_by_field_name("function")
            if callee is not None and text_of(callee) in functions:
                return None
        while target is not None and target.type in (
            "field_expression", "subscript_expression", "parenthesized_expression",
        ):  # fmt: skip
            target = target.child_by_field_name("argument") or (
                target.named_children[0] if target.named_children else None
            )
        if target is not None and target.type == "identifier":
            names.add(text_of(target))
    return names


def _never_changes(loop: Node, functions: dict[str, Node]) -> bool:
    condition = loop.child_by_field_name("condition")
    if always_true(condition):
        return True
    assert condition is not None
    read = {text_of(n) for n in descendants(condition) if n.type == "identifier"}
    if any(text_of(n.child_by_field_name("function") or n) in functions
           for n in descendants(condition) if n.type == "call_expression"):  # fmt: skip
        return False
    changed: set[str] = set()
    for part in ("body", "update"):
        child = loop.child_by_field_name(part)
        if child is None:
            continue
        names = _assigned(child, functions)
        if names is None:
            return False
        changed |= names
    return not (read & changed)


def _strip(node: Node | None) -> Node | None:
    while node is not None and node.type == "parenthesized_expression" and node.named_children:
        node = node.named_children[0]
    return node


def _step(node: Node, counter: str) -> int:
    """+1 where `node` (an update or a statement) adds a positive constant to `counter`,
    -1 where it subtracts one, 0 otherwise."""
    inner = node.named_children[0] if node.type == "expression_statement" and node.named_children else node
    node_or_none = _strip(inner)
    if node_or_none is None:
        return 0
    node = node_or_none
    target = node.child_by_field_name("argument" if node.type == "update_expression" else "left")
    operator = node.child_by_field_name("operator")
    if target is None or operator is None or text_of(target) != counter:
        return 0
    sign = {"++": 1, "--": -1, "+=": 1, "-=": -1}.get(text_of(operator), 0)
    if node.type == "assignment_expression":
        right = node.child_by_field_name("right")
        amount = text_of(right).rstrip("uUfF") if right is not None else ""
        if right is None or right.type != "number_literal" or not float(amount or 0) > 0:
            return 0
    return sign


def _ends(loop: Node, functions: dict[str, Node]) -> bool:
    """A counted loop: `i < E` (or <=, >, >=) whose update, or an unconditional
    statement of its body, steps i towards E, nothing else in it assigns i, and E does
    not change inside it."""
    condition = _strip(loop.child_by_field_name("condition"))
    if condition is None or condition.type != "binary_expression":
        return False
    operator = condition.child_by_field_name("operator")
    left, right = condition.child_by_field_name("left"), condition.child_by_field_name("right")
    if operator is None or left is None or right is None:
        return False
    direction = {"<": 1, "<=": 1, ">": -1, ">=": -1}.get(text_of(operator), 0)
    if left.type != "identifier":
        left, right, direction = right, left, -direction
    if left.type != "identifier" or not direction:
        return False
    counter = text_of(left)
    body, update = loop.child_by_field_name("body"), loop.child_by_field_name("update")
    steps = [update] if update is not None else []
    if body is not None:
        steps += body.named_children if body.type == "compound_statement" else [body]
    stepping = [node for node in steps if _step(node, counter)]
    if len(stepping) != 1 or _step(stepping[0], counter) != direction:
        return False
    others = [n for n in (body, update) if n is not None]
    bounds = {text_of(n) for n in descendants(right) if n.type == "identifier"}
    assigned: set[str] = set()
    for part in others:
        names = _assigned(part, functions)
        if names is None:
            return False
        assigned |= names
    writes = sum(1 for part in others for n in descendants(part) if _writes(n, counter))
    return not (bounds & assigned) and writes == 1


def _writes(node: Node, name: str) -> bool:
    if node.type not in ("assignment_expression", "update_expression"):
        return False
    target = _strip(node.child_by_field_name("argument" if node.type == "update_expression" else "left"))
    return target is not None and text_of(target) == name


def _loops(text: str) -> tuple[dict[str, Node], list[Node]]:
    root = parse(text).root_node
    functions = functions_of(root)
    found: list[Node] = []
    for body in _reachable(functions):
        found += [node for node in descendants(body) if node.type in _LOOPS]
    return functions, found


def endless_loops(text: str) -> list[int]:
    """The lines of the loops main can reach whose condition nothing in them changes and
    that hold no break or return: once entered, nothing leaves them."""
    functions, loops = _loops(text)
    leaves = ("break_statement", "return_statement")
    return sorted({
        line_of(loop) for loop in loops
        if _never_changes(loop, functions) and not any(n.type in leaves for n in descendants(loop))
    })  # fmt: skip


def unproven_loops(text: str) -> list[int]:
    """The lines of the loops main can reach that are not plainly counted loops
    (`for (int i = 0; i < 9; ++i)`): those that may run past the driver's budget."""
    functions, loops = _loops(text)
    return sorted({line_of(loop) for loop in loops if not _ends(loop, functions)})


def with_loops_kept(text: str, stage: str = "vertex") -> tuple[str, list[int]] | None:
    """A variant whose loops the driver cannot remove, with the loop sentinel after
    them, and the line of each loop it counts (None: no loop, or no main).

    A loop whose result nothing uses is removed by the optimizer, endless or not, and
    then uses none of the driver's budget: the sentinel of grader.source.loops cannot see
    it, while on a GPU that keeps it the program hangs.  Here the body of every loop
    (a block or one statement) is wrapped in a block that first counts the pass into a
    global array, and the counts decide an output (only where their sum is -1, which the
    compiler cannot rule out), so each loop runs as written: `_grader_loop_cut` says
    whether the budget ran out, `_grader_busiest_loop` which loop ran most (index + 1;
    vertex stage only: a fragment shader's flag is its second colour output, location 1).
    In the vertex stage both carry `WRITTEN` added: where a loop has no exit the compiler
    may drop what follows it as unreachable, and an output never written is captured as
    whatever the memory held (random floats and NaN: heldout4's ng36 was graded
    `ignores_sh`, not `loop_limit`, in runs where none of that happened to exceed 0.5), so
    a value without the mark means the code after the student's main never ran.
    Nothing moves to another line."""
    root = parse(text).root_node
    loops = [node for node in descendants(root) if node.type in _LOOPS]
    first = next((node for node in root.children if node.type == "function_definition"), None)
    bodies = [loop.child_by_field_name("body") for loop in loops]
    if first is None or not loops or any(body is None for body in bodies):
        return None
    inserts = [(first.start_byte, f"int {_KEPT}[{len(loops)}]; ")]
    for k, body in enumerate(bodies):
        assert body is not None
        inserts += [(body.start_byte, f"{{ ++{_KEPT}[{k}]; "), (body.end_byte, " }")]
    encoded = text.encode("utf-8")
    for at, added in sorted(inserts, key=lambda item: item[0], reverse=True):
        encoded = encoded[:at] + added.encode() + encoded[at:]
    renamed = rename_main(encoded.decode("utf-8"))
    if renamed is None:
        return None
    size, fragment = len(loops), stage == "fragment"
    mark = "" if fragment else f" + {WRITTEN}"
    return (
        f"{renamed}\n"
        "uniform int _grader_zero;\n"
        f"{'layout (location = 1) ' if fragment else ''}out float {CUT_OUTPUT};\n"
        f"{'' if fragment else f'out float {BUSIEST_OUTPUT};'}\n"
        "void main(void) {\n"
        f"  for (int k = 0; k < {size}; ++k) {_KEPT}[k] = 0;\n"
        f"  {STUDENT_MAIN}();\n"
        "  int passes = 0, total = 0, busiest = -1, most = 0;\n"
        "  for (int i = 0; i < _grader_zero + 2; ++i) ++passes;\n"
        f"  for (int k = 0; k < {size}; ++k) {{\n"
        f"    total += {_KEPT}[k];\n"
        f"    if ({_KEPT}[k] > most) {{ most = {_KEPT}[k]; busiest = k; }}\n"
        "  }\n"
        f"  {CUT_OUTPUT} = float(2 - passes) + (total == -1 ? 4.0 : 0.0){mark};\n"
        f"  {'' if fragment else f'{BUSIEST_OUTPUT} = float(busiest + 1) + {WRITTEN};'}\n"
        "}\n"
    ), [line_of(loop) for loop in loops]


def endless_diagnosis(line: int, output: str) -> Diagnosis:
    """The error where the driver dropped the output because a loop before it never ends
    (nothing after an endless loop runs, so nothing writes the output)."""
    return Diagnosis.of(
        "loop_limit",
        "error",
        Text(
            f"The loop on line {line} can never end: its condition never becomes false and "
            "nothing leaves it (no break or return), so the code after it never runs and "
            f"'{output}' is never written. "
            "On a GPU the program hangs there. Make the loop's condition change (e.g. ++i), or "
            "remove the loop: the expected shader needs none.",
            f"{line} 行目のループは終わりません。条件が偽になることがなく、抜け出す処理"
            "（break や return）もないため、"
            f"その後のコードは実行されず '{output}' に値が書かれません。GPU ではそこでプログラムが"
            "止まります。条件が変わるようにする（++i など）か、ループを消してください。正解の"
            "シェーダにループは要りません。",
            line,
        ),
        detail={"limit": DRIVER_LOOP_LIMIT, "loop_lines": [line], "removed_by_driver": True},
    )
