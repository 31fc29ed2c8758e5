"""Is the output written on every path through `main`?

GLSL leaves an output undefined on a path that does not write it (`if (dot(n, l) > 0.0)
idiff = ...;` where the condition is false, a loop that runs zero times, an early
`return`).  Mesa's optimizer often writes it anyway, so the captured numbers cannot tell;
a student's GPU may show black, garbage or the previous vertex's colour there.

This module reads the parse tree (grader.source.syntax) and says where a path may leave
`main` without writing every component of the output: a definite-assignment analysis
over if/else, loops, switch, return and calls of the student's own functions (a global
write inside them, or an `out`/`inout` argument).  It is deliberately cautious: what it
cannot prove written (a macro, a non-constant index) counts as "may be skipped".  That
only decides whether the grade runs the sentinel variant (`with_output_sentinel`); the
verdict comes from the captured values (grader.pipelines.output_paths), so a caution
here costs time, never a wrong verdict.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field

from grader.source.syntax import Node, line_of, parse, text_of

# What the sentinel variant first writes into the output: a value no shading computes
# (exact in float32, so a captured value equal to it was never overwritten).
SENTINEL = -123456.78125
_WIDTHS = {"float": 1, "vec2": 2, "vec3": 3, "vec4": 4}
_SWIZZLE = {c: k for letters in ("xyzw", "rgba", "stpq") for k, c in enumerate(letters)}
_LOOPS = ("for_statement", "while_statement", "do_statement")


@dataclass(frozen=True)
class Skip:
    """Where a path through main may leave the output (some of its components) unwritten."""

    output: str
    line: int  # the condition, loop, switch or return that lets the path skip the write
    kind: str  # "branch" | "loop" | "switch" | "return" | "partial" | "unseen"
    components: tuple[int, ...]  # the components that path leaves unwritten


@dataclass(frozen=True)
class _State:
    """What every path reaching a point has written, and the first construct (line) that
    let one of them skip a component."""

    written: frozenset[int]
    skipped_at: tuple[int, str] | None = None


@dataclass
class _Walk:
    output: str
    full: frozenset[int]
    functions: dict[str, Node]
    exits: list[_State] = field(default_factory=list)  # at each `return` of the function walked
    breaks: list[list[_State]] = field(default_factory=list)  # per enclosing loop/switch
    calling: set[str] = field(default_factory=set)  # recursion guard (GLSL has none)
    # A struct's fields are not components: `s.base = ...` sets one field, though "base"
    # spells swizzle letters (b, a, s) that would count as a vector's components.
    is_struct: bool = False


def output_width(root: Node, name: str) -> int | None:
    """The component count of the global `out` declaration of `name` (None: not found)."""
    for node in root.children:
        if node.type != "declaration" or not any(c.type == "out" for c in node.children):
            continue
        declared = node.child_by_field_name("type")
        names = [text_of(c) for c in node.children_by_field_name("declarator")]
        if declared is not None and name in names:
            return _WIDTHS.get(text_of(declared))
    return None


def functions_of(root: Node) -> dict[str, Node]:
    found: dict[str, Node] = {}
    for node in root.children:
        if node.type != "function_definition":
            continue
        declarator = node.child_by_field_name("declarator")
        named = declarator.child_by_field_name("declarator") if declarator else None
        if named is not None and node.child_by_field_name("body") is not None:
            found.setdefault(text_of(named), node)
    return found


def unwritten_path(text: str, output: str) -> Skip | None:
    """The first place a path through main may skip writing `output` (None: every path
    writes every component, or the output or main is not found)."""
    root = parse(text).root_node
    width = output_width(root, output)
    functions = functions_of(root)
    main = functions.get("main")
    if width is None or main is None:
        return None
    full = frozenset(range(width))
    walk = _Walk(output, full, functions)
    body = main.child_by_field_name("body")
    assert body is not None
    end = _statement(walk, body, _State(frozenset()))
    exits = walk.exits + ([end] if end is not None else [])
    for state in exits:
        missing = full - state.written
        if missing:
            line, kind = state.skipped_at or _unseen(root, output, state)
            return Skip(output, line, kind, tuple(sorted(missing)))
    return None


def writes_on_every_path(
    statement: Node, name: str, functions: dict[str, Node], is_struct: bool = False
) -> bool:
    """Whether every path through `statement` assigns the variable `name` (a component
    of it counts, a struct's field does not) or leaves the function:
    grader.source.undefined's question."""
    walk = _Walk(name, frozenset({0}), functions, is_struct=is_struct)
    after = _statement(walk, statement, _State(frozenset()))
    return after is None or bool(after.written)


def _unseen(root: Node, output: str, state: _State) -> tuple[int, str]:
    """No construct skipped the write: part of the output is never written (its first
    write's line), or no write was seen at all (the declaration's line)."""
    writes = [n for n in descendants(root) if n.type == "identifier" and text_of(n) == output]
    if state.written and len(writes) > 1:
        return line_of(writes[1]), "partial"
    return (line_of(writes[0]) if writes else 1), "unseen"


def descendants(node: Node) -> Iterator[Node]:
    stack = [node]
    while stack:
        current = stack.pop()
        yield current
        stack.extend(reversed(current.children))


def _join(states: Sequence[_State | None], line: int, kind: str) -> _State | None:
    """Paths meeting again: what all of them wrote; a skip on this line if they differ."""
    reached = [s for s in states if s is not None]
    if not reached:
        return None
    written = frozenset.intersection(*(s.written for s in reached))
    inherited = next((s.skipped_at for s in reached if s.skipped_at and s.written == written), None)
    differs = any(s.written != written for s in reached)
    return _State(written, inherited or ((line, kind) if differs else None))


def _wrote(state: _State, components: frozenset[int], full: frozenset[int]) -> _State:
    written = state.written | components
    return _State(written, None if written == full else state.skipped_at)


def _statement(walk: _Walk, node: Node, state: _State | None) -> _State | None:
    """The state after `node` (None: no path goes on after it)."""
    if state is None:
        return None
    kind = node.type
    if kind == "compound_statement" or kind == "case_statement":
        for child in node.named_children:
            if kind == "case_statement" and child == node.child_by_field_name("value"):
                continue
            state = _statement(walk, child, state)
        return state
    if kind == "if_statement":
        return _if(walk, node, state)
    if kind in _LOOPS:
        return _loop(walk, node, state)
    if kind == "switch_statement":
        return _switch(walk, node, state)
    if kind == "return_statement":
        state = _expression(walk, node, state)
        walk.exits.append(state if state.skipped_at else _State(state.written, (line_of(node), "return")))
        return None
    if kind == "break_statement" or kind == "continue_statement":
        if walk.breaks:
            walk.breaks[-1].append(state)
        return None
    return _expression(walk, node, state)


def _if(walk: _Walk, node: Node, state: _State) -> _State | None:
    condition = node.child_by_field_name("condition")
    if condition is not None:
        state = _expression(walk, condition, state)
    then = node.child_by_field_name("consequence")
    otherwise = node.child_by_field_name("alternative")
    after_then = _statement(walk, then, state) if then is not None else state
    after_else: _State | None = state
    if otherwise is not None:
        branch = otherwise.named_children[-1] if otherwise.named_children else None
        after_else = _statement(walk, branch, state) if branch is not None else state
    return _join([after_then, after_else], line_of(node), "branch")


def always_true(condition: Node | None) -> bool:
    if condition is None:
        return True
    while condition.type == "parenthesized_expression" and condition.named_children:
        condition = condition.named_children[0]
    word = text_of(condition)
    return word == "true" or (condition.type == "number_literal" and word.rstrip("uU") not in ("0", "0.0"))


def _loop(walk: _Walk, node: Node, state: _State) -> _State | None:
    """A for or while loop may run zero times (unless its condition is always true); a
    do loop runs once.  What the body writes on a later pass never adds to that."""
    initializer = node.child_by_field_name("initializer")
    if initializer is not None:
        state = _expression(walk, initializer, state)
    condition = node.child_by_field_name("condition")
    body = node.child_by_field_name("body")
    walk.breaks.append([])
    if node.type == "do_statement" or always_true(condition):
        after = _statement(walk, body, state) if body is not None else state
        left = walk.breaks.pop()
        if node.type != "do_statement":  # for (;;): only a break (or return) leaves it
            return _join(left, line_of(node), "loop")
        return _join([after, *left], line_of(node), "loop")
    if condition is not None:
        state = _expression(walk, condition, state)
    after = _statement(walk, body, state) if body is not None else state
    left = walk.breaks.pop()
    return _join([state, after, *left], line_of(node), "loop")


def _switch(walk: _Walk, node: Node, state: _State) -> _State | None:
    """Each case from the switch's state (a case that falls through counts alone: the
    cautious side); without a default, a path past every case."""
    condition = node.child_by_field_name("condition")
    if condition is not None:
        state = _expression(walk, condition, state)
    body = node.child_by_field_name("body")
    cases = [c for c in (body.named_children if body else []) if c.type == "case_statement"]
    walk.breaks.append([])
    ends = [_statement(walk, case, state) for case in cases]
    left = walk.breaks.pop()
    has_default = any(c.children and c.children[0].type == "default" for c in cases)
    return _join([*ends, *left, *([] if has_default else [state])], line_of(node), "switch")


def _expression(walk: _Walk, node: Node, state: _State) -> _State:
    """Writes an expression (or declaration) makes wherever it is evaluated: assignments
    and calls, but not inside `?:` branches or the right side of && and ||."""
    for found in _evaluated(node):
        if found.type == "assignment_expression":
            left = found.child_by_field_name("left")
            if left is not None:
                state = _wrote(state, _components(walk, left, walk.output), walk.full)
        elif found.type == "call_expression":
            written, skipped_at = _call_writes(walk, found)
            state = _wrote(state, written, walk.full)
            if skipped_at and state.written != walk.full and state.skipped_at is None:
                state = _State(state.written, skipped_at)  # the skip inside the helper
    return state


def _evaluated(node: Node) -> Iterator[Node]:
    """The nodes of an expression that are evaluated on every path through it, inner
    ones first (the right side of `a = b` is done before `a` is written).  A stack, not
    recursion: a sum of 1,500 terms is a tree 1,500 deep, past Python's recursion limit,
    and a long but valid shader was an internal error."""
    stack: list[tuple[Node, bool]] = [(node, False)]
    while stack:
        current, children_done = stack.pop()
        if children_done:
            yield current
            continue
        if current.type == "conditional_expression":  # only its condition surely runs
            condition = current.child_by_field_name("condition")
            if condition is not None:
                stack.append((condition, False))
            continue
        children = current.named_children
        if current.type == "binary_expression":
            operator = current.child_by_field_name("operator")
            if operator is not None and text_of(operator) in ("&&", "||", "^^"):
                children = children[:1]
        stack.append((current, True))
        stack.extend((child, False) for child in reversed(children))


def _components(walk: _Walk, target: Node, name: str) -> frozenset[int]:
    """The components of `name` an assignment's left side writes (`idiff`, `idiff.rgb`,
    `idiff[0]`); none for anything else."""
    if target.type == "parenthesized_expression" and target.named_children:
        return _components(walk, target.named_children[0], name)
    if target.type == "identifier":
        return walk.full if text_of(target) == name else frozenset()
    base = target.child_by_field_name("argument")
    if base is None or base.type != "identifier" or text_of(base) != name:
        return frozenset()
    if target.type == "field_expression":
        if walk.is_struct:
            return frozenset()
        field_node = target.child_by_field_name("field")
        letters = text_of(field_node) if field_node is not None else ""
        return frozenset(_SWIZZLE[c] for c in letters if c in _SWIZZLE) & walk.full
    index = target.child_by_field_name("index")
    if target.type == "subscript_expression" and index is not None and index.type == "number_literal":
        digits = text_of(index).rstrip("uU")
        return frozenset([int(digits)]) & walk.full if digits.isdigit() else frozenset()
    return frozenset()


def _call_writes(walk: _Walk, call: Node) -> tuple[frozenset[int], tuple[int, str] | None]:
    """What a call of the student's own function writes into the output on every path
    through it (the global itself inside its body, or an `out`/`inout` parameter it is
    passed as), and where inside it a path skips a write it makes on another."""
    callee = call.child_by_field_name("function")
    name = text_of(callee) if callee is not None else ""
    function = walk.functions.get(name)
    if function is None or name in walk.calling or name == "main":
        return frozenset(), None
    arguments = call.child_by_field_name("arguments")
    passed = arguments.named_children if arguments is not None else []
    declarator = function.child_by_field_name("declarator")
    listing = declarator.child_by_field_name("parameters") if declarator else None
    parameters = [p for p in (listing.named_children if listing else []) if p.type == "parameter_declaration"]
    body = function.child_by_field_name("body")
    assert body is not None
    written: frozenset[int] = frozenset()
    skipped_at: tuple[int, str] | None = None
    walk.calling.add(name)
    try:
        targets = [(walk.output, walk.full)]
        for parameter, argument in zip(parameters, passed, strict=False):
            if any(c.type in ("out", "inout") for c in parameter.children):
                into = _components(walk, argument, walk.output)
                named = parameter.child_by_field_name("declarator")
                if into and named is not None:
                    targets.append((text_of(named), into))
        for target, into in targets:
            inner = _Walk(target, walk.full, walk.functions, calling=walk.calling, is_struct=walk.is_struct)
            end = _statement(inner, body, _State(frozenset()))
            ends = [s for s in [*inner.exits, end] if s is not None]
            skipped_at = skipped_at or next((s.skipped_at for s in ends if s.skipped_at), None)
            if ends:
                done = frozenset.intersection(*(s.written for s in ends))
                written |= into if target != walk.output else done
                if target != walk.output and done != walk.full:
                    written -= into
    finally:
        walk.calling.discard(name)
    return written, skipped_at


def _out_parameters(root: Node, output: str, functions: dict[str, Node]) -> list[tuple[Node, str]]:
    """(function body, parameter name) for each `out` parameter the output is passed as.

    GLSL copies an `out` parameter back when the function returns, written or not: an
    undefined value would overwrite a sentinel of main's, so the sentinel goes into the
    parameter itself at the start of the function."""
    found: list[tuple[Node, str]] = []
    for call in descendants(root):
        if call.type != "call_expression":
            continue
        callee = call.child_by_field_name("function")
        function = functions.get(text_of(callee)) if callee is not None else None
        arguments = call.child_by_field_name("arguments")
        if function is None or arguments is None:
            continue
        declarator = function.child_by_field_name("declarator")
        listing = declarator.child_by_field_name("parameters") if declarator else None
        parameters = [
            p for p in (listing.named_children if listing else []) if p.type == "parameter_declaration"
        ]
        for parameter, argument in zip(parameters, arguments.named_children, strict=False):
            named = parameter.child_by_field_name("declarator")
            is_out = any(c.type == "out" for c in parameter.children)
            if is_out and named is not None and argument.type == "identifier" and text_of(argument) == output:
                body = function.child_by_field_name("body")
                if body is not None and (body, text_of(named)) not in found:
                    found.append((body, text_of(named)))
    return found


def with_output_sentinel(text: str, output: str) -> str | None:
    """The source with `output = SENTINEL;` as main's first statement, on the line of
    main's `{` (no line moves), and the same for each `out` parameter the output is
    passed as; None where main or the output's type is not found."""
    root = parse(text).root_node
    width = output_width(root, output)
    functions = functions_of(root)
    main = functions.get("main")
    body = main.child_by_field_name("body") if main is not None else None
    if width is None or body is None:
        return None
    value = f"{'float' if width == 1 else f'vec{width}'}({SENTINEL!r})"
    inserts = [(body.start_byte + 1, output)]
    inserts += [(start.start_byte + 1, name) for start, name in _out_parameters(root, output, functions)]
    encoded = text.encode("utf-8")
    for at, name in sorted(inserts, reverse=True):
        encoded = encoded[:at] + f" {name} = {value};".encode() + encoded[at:]
    return encoded.decode("utf-8")
