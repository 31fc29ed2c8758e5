"""The student's program instrumented so that instance K writes statement K's value.

The statements traced are the value-bearing ones (a declaration with an initialiser or
an assignment, of float, vec2-4 or mat2-4) that run once per vertex, in order: the
globals' initialisers, then the statements of `main`'s body and of plain blocks in it,
and those of a helper called exactly once from there (its `return` too).  A statement
in a loop or under a condition, an int, an array read through a computed index, a
macro, a helper called twice or with an `out` parameter is not traced: what it writes
is unknown, and a statement reading it is never decided on (`grader.values.rule`).

After statement K, `if (gl_InstanceID == K) _values_v = vec4(value...);` keeps its
value; `main` is renamed and a new `main` calls it and, from instance 1 on, writes the
kept value into the output (its 3 components) and gl_Position.x (a 4th).  A matrix
takes one instance per column.  Nothing is inserted across a line break, so the
program's lines are the student's."""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace

from grader.source.syntax import Node, line_of, parse, text_of

GIVEN = -1  # a uniform, an input, a built-in: what the formula is made of
UNKNOWN = -2  # written by something not traced
SELECTOR = "gl_InstanceID"
HOLDER = "_values_v"
_SIZES = {"float": (1, 1), "vec2": (2, 1), "vec3": (3, 1), "vec4": (4, 1),
          "mat2": (2, 2), "mat3": (3, 3), "mat4": (4, 4)}  # fmt: skip
_GIVEN_QUALIFIERS = ("uniform", "in", "attribute")
# an argument that is a name or a swizzle of one, with nothing computed
_AS_IS = re.compile(r"\s*[A-Za-z_]\w*(\s*\.\s*[xyzwrgba]{1,4})?\s*")
MAX_INSTANCES = 400


@dataclass(frozen=True)
class Statement:
    number: int  # its place in `Probed.statements`
    first: int  # its first instance (1, 2, ...); a matrix uses `columns` of them
    columns: int
    size: int  # components per column
    line: int
    key: str  # what it defines: a name, `Y[2]`, `f()` (a helper's return)
    reads: frozenset[int]  # the statements it reads (or GIVEN, UNKNOWN)
    text: str  # the expression as written, from its line on
    output: bool = False  # writes the program's output
    last: int = 0  # the line it ends on
    previous: int = -1  # `v += t` or `v -= t`: the statement whose `v` it adds to
    sign: float = 1.0  # -1.0 for `-=`


@dataclass(frozen=True)
class Probed:
    text: str
    statements: tuple[Statement, ...]
    instances: int  # 1 + every statement's columns
    output: int | None  # the statement whose value is the output; None where not traced


@dataclass
class _Function:
    node: Node
    name: str
    returns: str
    parameters: list[tuple[str, str]]  # (type, name)
    writable: bool  # an out or inout parameter


def _declared_name(declarator: Node) -> Node | None:
    name = (
        declarator.child_by_field_name("declarator") if declarator.type == "init_declarator" else declarator
    )
    return name if name is not None and name.type == "identifier" else None


def _base_type(declaration: Node) -> str:
    kind = declaration.child_by_field_name("type")
    return text_of(kind) if kind is not None else ""


def _functions(root: Node) -> dict[str, _Function]:
    found: dict[str, _Function] = {}
    for node in root.children:
        if node.type != "function_definition":
            continue
        declarator = node.child_by_field_name("declarator")
        name = declarator.child_by_field_name("declarator") if declarator is not None else None
        listed = declarator.child_by_field_name("parameters") if declarator is not None else None
        if name is None or listed is None:
            continue
        parameters: list[tuple[str, str]] = []
        writable = False
        for part in text_of(listed).strip()[1:-1].split(","):
            words = [
                w for w in part.replace("[", " [ ").split() if w not in ("const", "in", "highp", "mediump")
            ]
            writable = writable or "out" in words or "inout" in words or "[" in words
            if len(words) >= 2:
                parameters.append((words[0], words[1]))
        returned = node.child_by_field_name("type")
        found[text_of(name)] = _Function(node, text_of(name), text_of(returned or name), parameters, writable)
    return found


def _calls(node: Node, functions: dict[str, _Function]) -> list[Node]:
    """The calls of the program's own functions under `node`, innermost first."""
    found: list[Node] = []
    for child in node.children:
        found += _calls(child, functions)
    if node.type == "call_expression":
        function = node.child_by_field_name("function")
        if function is not None and text_of(function) in functions:
            found.append(node)
    return found


@dataclass
class _State:
    latest: dict[str, frozenset[int]] = field(default_factory=dict)
    statements: list[Statement] = field(default_factory=list)
    edits: list[tuple[int, int, str]] = field(default_factory=list)  # (start, end, text)
    instances: int = 1


class _Walker:
    def __init__(self, text: str, output: str) -> None:
        self.root = parse(text).root_node
        self.output = output
        self.functions = _functions(self.root)
        self.counts: dict[str, int] = {}
        for call in _calls(self.root, self.functions):
            name = text_of(call.child_by_field_name("function") or call)
            self.counts[name] = self.counts.get(name, 0) + 1
        self.macros = _macros(self.root)
        self.arrays: set[str] = set()
        self.cut = False  # a `return` under a condition was passed: nothing after it is traced
        self.types: dict[str, str] = {}
        self.given: set[str] = set()
        self.state = _State()

    # -- reads ---------------------------------------------------------------------
    def _key(self, node: Node) -> str | None:
        """The key of an lvalue or a read: `e`, `Y[2]`; None for a computed index."""
        if node.type == "identifier":
            return text_of(node)
        if node.type == "field_expression":
            target = node.child_by_field_name("argument")
            return self._key(target) if target is not None else None
        if node.type == "subscript_expression":
            target = node.child_by_field_name("argument")
            index = next((c for c in node.children if c.type == "number_literal"), None)
            if target is not None and target.type == "identifier" and index is not None:
                return f"{text_of(target)}[{text_of(index)}]"
        return None

    def _read_key(self, key: str) -> frozenset[int]:
        if key in self.state.latest:
            return self.state.latest[key]
        base = key.split("[")[0]
        return frozenset({GIVEN if base in self.given or base.startswith("gl_") else UNKNOWN})

    def reads(self, node: Node) -> frozenset[int]:
        found: set[int] = set()
        if node.type == "subscript_expression":
            target = node.child_by_field_name("argument")
            key = self._key(node)
            if key is not None:
                return self._read_key(key)
            base = text_of(target) if target is not None and target.type == "identifier" else ""
            found |= {GIVEN} if base in self.given else {UNKNOWN}
            for child in node.children:
                if child != target:
                    found |= self.reads(child)
            return frozenset(found)
        if node.type == "call_expression":
            function = node.child_by_field_name("function")
            name = text_of(function) if function is not None else ""
            if name in self.macros:
                found.add(UNKNOWN)
            if name in self.functions:
                found |= self.state.latest.get(f"{name}()", frozenset({UNKNOWN}))
            arguments = node.child_by_field_name("arguments")
            return frozenset(found | (self.reads(arguments) if arguments is not None else set()))
        if node.type == "identifier":
            return self._read_key(text_of(node))
        if node.type == "field_expression":
            target = node.child_by_field_name("argument")
            return self.reads(target) if target is not None else frozenset()
        for child in node.children:
            found |= self.reads(child)
        return frozenset(found)

    # -- what a statement defines --------------------------------------------------
    def _type_of_key(self, key: str) -> str:
        return self.types.get(key.split("[")[0], "")

    def _capture(self, key: str, kind: str, expression: str, line: int, reads: frozenset[int],
                 written: str, after: int, last: int) -> None:  # fmt: skip
        size, columns = _SIZES.get(kind, (0, 0))
        state = self.state
        if not size or state.instances + columns > MAX_INSTANCES:
            state.latest[key] = frozenset({UNKNOWN})
            return
        parts = []
        for column in range(columns):
            value = f"({expression})[{column}]" if columns > 1 else f"({expression})"
            padded = value if size == 4 else f"vec4({value}{', 0.0' * (4 - size)})"
            parts.append(f" if ({SELECTOR} == {state.instances + column}) {HOLDER} = {padded};")
        number = len(state.statements)
        state.statements.append(
            Statement(
                number, state.instances, columns, size, line, key, reads, written, key == self.output, last
            )
        )
        state.edits.append((after, after, "".join(parts)))
        state.instances += columns
        state.latest[key] = frozenset({number})

    def declaration(self, node: Node, traced: bool) -> None:
        kind = _base_type(node)
        for declarator in node.children_by_field_name("declarator"):
            name = _declared_name(declarator)
            if name is None:
                array = _array_name(declarator)
                if array is not None:
                    self.arrays.add(text_of(array))
                    self.types[text_of(array)] = kind
                    self._unknown(array)  # its elements are traced once written one by one
                continue
            self.types[text_of(name)] = kind
            value = declarator.child_by_field_name("value") if declarator.type == "init_declarator" else None
            if value is None:
                self.state.latest.pop(text_of(name), None)  # declared, not yet written
                continue
            if not traced:
                self.state.latest[text_of(name)] = frozenset({UNKNOWN})
                continue
            self._capture(text_of(name), kind, text_of(name), line_of(declarator), self.reads(value),
                          text_of(declarator), node.end_byte, int(declarator.end_point[0]) + 1)  # fmt: skip

    def assignment(self, statement: Node, node: Node, traced: bool) -> None:
        left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
        operator = node.child_by_field_name("operator")
        key = self._key(left) if left is not None else None
        base = left.child_by_field_name("argument") if left is not None else None
        indexed = left is not None and left.type == "subscript_expression"
        if indexed and base is not None and base.type == "identifier" and text_of(base) not in self.arrays:
            key = text_of(base)  # a vector's component, by index: the vector written
        if left is None or right is None or key is None:
            self.unknown_writes(node)
            return
        reads = self.reads(right)
        if (operator is not None and text_of(operator) != "=") or left.type != "identifier":
            reads |= self._read_key(key)
        if left.type == "subscript_expression":
            reads |= self.reads(left.child_by_field_name("argument") or left) - {UNKNOWN}
        kind = self._type_of_key(key)
        if not traced or (kind.startswith("mat") and left.type == "subscript_expression"):
            self.state.latest[key] = frozenset({UNKNOWN})
            return
        target = key
        last = int(node.end_point[0]) + 1
        before = self.state.latest.get(key, frozenset())
        step = text_of(operator) if operator is not None else "="
        self._capture(key, kind, target, line_of(node), reads, text_of(node), statement.end_byte, last)
        if step in ("+=", "-=") and left.type == "identifier" and len(before) == 1 and min(before) >= 0:
            made = self.state.statements
            if made and made[-1].key == key:
                made[-1] = replace(made[-1], previous=min(before), sign=-1.0 if step == "-=" else 1.0)

    def unknown_writes(self, node: Node) -> None:
        """Everything `node` writes, and what the functions it calls write, unknown."""
        if node.type == "assignment_expression" or node.type == "update_expression":
            target = node.child_by_field_name("left") or node.child_by_field_name("argument")
            if target is not None:
                self._unknown(target)
        if node.type == "declaration":
            self.declaration(node, False)
        if node.type == "call_expression":
            function = node.child_by_field_name("function")
            called = self.functions.get(text_of(function)) if function is not None else None
            if called is not None:
                self.state.latest[f"{called.name}()"] = frozenset({UNKNOWN})
                body = called.node.child_by_field_name("body")
                if body is not None and called.name != "main":
                    self._written_anywhere(body)
        for child in node.children:
            self.unknown_writes(child)

    def _unknown(self, target: Node) -> None:
        """An lvalue written by something not traced: its variable, every element of it."""
        while target.type in ("field_expression", "subscript_expression", "parenthesized_expression"):
            inner = target.child_by_field_name("argument") or next(
                (c for c in target.children if c.is_named), None
            )
            if inner is None:
                return
            target = inner
        if target.type != "identifier":
            return
        base = text_of(target)
        for key in [k for k in self.state.latest if k.split("[")[0] == base]:
            self.state.latest[key] = frozenset({UNKNOWN})
        self.state.latest[base] = frozenset({UNKNOWN})

    def _written_anywhere(self, body: Node) -> None:
        if body.type == "assignment_expression":
            target = body.child_by_field_name("left")
            if target is not None:
                self._unknown(target)
        for child in body.children:
            self._written_anywhere(child)

    # -- statements ----------------------------------------------------------------
    def statement(self, node: Node, helper: _Function | None) -> None:
        """One statement of a traced body (a plain block's statements in turn)."""
        if node.type == "compound_statement":
            for child in node.children:
                if child.is_named and child.type != "comment":
                    self.statement(child, helper)
            return
        if self.cut or node.type not in ("declaration", "expression_statement", "return_statement"):
            self.unknown_writes(node)  # a loop, a condition, a switch: nothing in it traced
            # After a `return` under a condition, the rest runs on some vertices only.
            self.cut = self.cut or _returns(node)
            return
        for call in _calls(node, self.functions):
            self.call(call)
        if node.type == "declaration":
            self.declaration(node, True)
        elif node.type == "return_statement":
            self.returned(node, helper)
        else:
            inner = next((c for c in node.children if c.is_named and c.type != "comment"), None)
            if inner is not None and inner.type == "assignment_expression":
                self.assignment(node, inner, True)
            elif inner is not None:
                self.unknown_writes(inner)

    def call(self, call: Node) -> None:
        """A helper's body traced where it is called, if it is called once and writes
        through no parameter; otherwise what it writes is unknown."""
        function = call.child_by_field_name("function")
        called = self.functions.get(text_of(function)) if function is not None else None
        if called is None or called.name == "main":
            return
        body = called.node.child_by_field_name("body")
        if self.counts.get(called.name, 0) != 1 or called.writable or body is None or body.has_error:
            self.unknown_writes(call)
            return
        listed = call.child_by_field_name("arguments")
        arguments = [c for c in (listed.children if listed else []) if c.is_named and c.type != "comment"]
        saved, types = dict(self.state.latest), dict(self.types)
        local = {name for _, name in called.parameters}
        for (kind, name), argument in zip(called.parameters, arguments, strict=False):
            # A parameter is a statement of its own, on the call's line: what is passed.
            self.types[name] = kind
            last = int(argument.end_point[0]) + 1
            reads, opening = self.reads(argument), body.start_byte + 1
            if reads == {GIVEN} and _AS_IS.fullmatch(text_of(argument)):
                # an input passed as it is (`toEye(nv)`, `nrm(nv.xyz)`) is given in the
                # helper too: the normal's attribute is no polynomial of the formula, and
                # the call is not where a mistake in the helper's body starts
                self.state.latest[name] = frozenset({GIVEN})
                continue
            self._capture(name, kind, name, line_of(argument), reads, text_of(argument), opening, last)
        self.counts[called.name] = 0  # a recursive call is not walked again
        cut, self.cut = self.cut, False
        self.statement(body, called)
        self.cut = cut
        local |= _declared_in(body)
        after = self.state.latest
        self.state.latest = saved
        self.types = types
        for key, value in after.items():  # a global the helper writes stays written
            if key.split("[")[0] not in local:
                self.state.latest[key] = value
        self.state.latest.setdefault(f"{called.name}()", frozenset({UNKNOWN}))

    def returned(self, node: Node, helper: _Function | None) -> None:
        value = next((c for c in node.children if c.is_named and c.type != "comment"), None)
        if helper is None or value is None:
            return
        key = f"{helper.name}()"
        size = _SIZES.get(helper.returns, (0, 0))[0]
        if not size or self.state.instances + 4 > MAX_INSTANCES:
            self.state.latest[key] = frozenset({UNKNOWN})
            return
        reads = self.reads(value)
        holder = "_values_r"
        self.state.edits.append((node.start_byte, value.start_byte, f"{{ {helper.returns} {holder} = "))
        self.state.edits.append((value.end_byte, node.end_byte, ";"))
        last = int(node.end_point[0]) + 1
        self._capture(key, helper.returns, holder, line_of(node), reads, text_of(value), node.end_byte, last)
        at, _, kept = self.state.edits.pop()  # the capture, then the return, in one insertion
        self.state.edits.append((at, at, f"{kept} return {holder}; }}"))

    def globals(self) -> list[Node]:
        """The global declarations: a uniform or an input is given, an initialised one
        traced (its value kept at the start of `main`)."""
        traced = []
        for node in self.root.children:
            if node.type != "declaration":
                continue
            qualifiers = text_of(node)[
                : max(0, (node.child_by_field_name("type") or node).start_byte - node.start_byte)
            ]
            names = [_declared_name(d) or _array_name(d) for d in node.children_by_field_name("declarator")]
            if any(q in qualifiers.split() for q in _GIVEN_QUALIFIERS) or "in " in qualifiers:
                self.given |= {text_of(n) for n in names if n is not None}
            elif "out" not in qualifiers.split():
                traced.append(node)
            for n in names:
                if n is not None:
                    self.types[text_of(n)] = _base_type(node)
        return traced


def _array_name(declarator: Node) -> Node | None:
    inner = (
        declarator.child_by_field_name("declarator") if declarator.type == "init_declarator" else declarator
    )
    while inner is not None and inner.type == "array_declarator":
        inner = inner.child_by_field_name("declarator")
    return inner if inner is not None and inner.type == "identifier" else None


def _returns(node: Node) -> bool:
    return node.type == "return_statement" or any(_returns(c) for c in node.children)


def _macros(node: Node) -> set[str]:
    found: set[str] = set()
    if node.type in ("preproc_def", "preproc_function_def"):
        name = node.child_by_field_name("name")
        if name is not None:
            found.add(text_of(name))
    for child in node.children:
        found |= _macros(child)
    return found


def _declared_in(body: Node) -> set[str]:
    found: set[str] = set()
    if body.type == "declaration":
        for d in body.children_by_field_name("declarator"):
            name = _declared_name(d) or _array_name(d)
            if name is not None:
                found.add(text_of(name))
    for child in body.children:
        found |= _declared_in(child)
    return found


def probe(text: str, output: str) -> Probed | None:
    """The program instrumented (see the module); None where it has no `main` body, its
    output is not a vec3, or its parse tree holds an error."""
    walker = _Walker(text, output)
    main = walker.functions.get("main")
    body = main.node.child_by_field_name("body") if main is not None else None
    declarator = main.node.child_by_field_name("declarator") if main is not None else None
    name = declarator.child_by_field_name("declarator") if declarator is not None else None
    if main is None or body is None or name is None or walker.root.has_error:
        return None
    for node in walker.globals():
        if node.end_byte < body.start_byte:
            walker.declaration(node, True)
    if walker.types.get(output) != "vec3":
        return None
    # A global's capture is made at the start of main, where every global is visible.
    opening = body.start_byte + 1
    state = walker.state
    state.edits = [(opening, opening, text) for _, _, text in state.edits]
    walker.statement(body, None)
    first = next(n for n in walker.root.children if n.type == "function_definition")
    state.edits.append((first.start_byte, first.start_byte, f"vec4 {HOLDER} = vec4(0.0); "))
    state.edits.append((name.start_byte, name.end_byte, "_values_main"))
    data = text.encode("utf-8")
    for start, end, inserted in sorted(state.edits, key=lambda e: (e[0], e[1]), reverse=True):
        data = data[:start] + inserted.encode("utf-8") + data[end:]
    ending = (
        f"\nvoid main(void) {{ _values_main(); if ({SELECTOR} > 0) {{ {output} = {HOLDER}.xyz; "
        f"gl_Position = vec4({HOLDER}.w, 0.0, 0.0, 1.0); }} }}\n"
    )
    latest = state.latest.get(output, frozenset({UNKNOWN}))
    only = next(iter(latest)) if len(latest) == 1 else UNKNOWN
    return Probed(
        data.decode("utf-8") + ending, tuple(state.statements), state.instances, only if only >= 0 else None
    )
