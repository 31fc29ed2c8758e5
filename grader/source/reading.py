"""What the student's program says it computes, read from its parse tree.

A small data-flow reader over `grader.source.syntax`'s tree of the expanded source
(macros applied, each row on the student's physical line, `grader.source.lines`):

* every read of a coefficient by a literal index (`sh[3]`) and the term it is in: the
  product it is a factor of, read up to the statement (`2.0 * k2 * (sh[3] * x + ...)`
  gives sh[3] the weight 2·k2 and the polynomial x), the variable the statement
  writes, and whether that variable reaches the output;
* the constants (`const float k2 = 1 / 2 * 1.023328;`) and their values, with GLSL's
  integer division;
* the vector whose components are the polynomials' x, y, z (the normal as the program
  has it) and the expression that makes it;
* the output's assignments, and writes to what they read that come after the last one.

The diagnosis reads this only when a grade fails (`grader.diagnosis.reading`), once
per source (cached).  What it cannot read (a loop's index, a helper's parameter, a
vector-valued factor) it leaves unknown rather than guessing: `weight` and `axes`
are None there, and the diagnosis falls back to the lines the measurement names.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from functools import lru_cache

from grader.source.constants import Evaluator
from grader.source.lines import expanded_rows
from grader.source.structs import assigned_target, reaches_output
from grader.source.summands import (
    MAX_READS,
    TooLargeToRead,
    carrying,
    free_summands,
    indexed_reads,
    parameter_at,
    passed_for,
    pasted,
    uniform_reads,
)
from grader.source.swizzles import base_name as _base_name
from grader.source.swizzles import declared_name as _declared_name
from grader.source.swizzles import identifiers as _identifiers
from grader.source.swizzles import picked_components
from grader.source.syntax import Node, parse, text_of

_AXES = frozenset("xyz")
_WRITES = frozenset({"=", "+=", "-=", "*=", "/="})
_STOP = frozenset({
    "expression_statement", "declaration", "init_declarator", "return_statement", "argument_list",
    "compound_statement", "subscript_expression", "assignment_expression", "condition_clause",
})  # fmt: skip


@dataclass(frozen=True)
class Term:
    """One literal read `uniform[index]` and the term it is a factor of."""

    index: int
    line: int  # the student's line of the read
    text: str  # the product it is a factor of, as written (expanded)
    axes: str | None  # the polynomial read: "", "x", "xy", "zz", "xx-yy"; None when unknown
    weight: float | None  # the numeric factors' product, constants resolved; None when unknown
    target: str | None  # the variable its statement writes (a function's name for a return)
    summed: bool  # whether what it writes reaches the output
    vectors: tuple[str, ...] = ()  # the vectors whose components make its polynomial


@dataclass(frozen=True)
class Constant:
    name: str
    value: float | None
    line: int
    text: str  # the declarator as written: `k2 = 1 / 2 * 1.023328`
    integer_division: bool  # an int / int in its value (0 in GLSL where the C reader expects 0.5)


@dataclass(frozen=True)
class Write:
    variable: str
    line: int
    text: str  # the assignment or declaration as written
    end_line: int = 0  # the student's line it ends on (0: its first)


@dataclass(frozen=True)
class Reading:
    terms: tuple[Term, ...]
    constants: dict[str, Constant]
    outputs: tuple[Write, ...]  # the output's assignments
    late: tuple[Write, ...]  # writes to what the last output assignment read, after it
    normal: Write | None  # where the vector whose x, y, z the terms use gets its value
    normal_chain: tuple[Write, ...]  # that write and the writes of the vectors it is made from
    definitions: dict[str, Write]  # each variable's first write
    writes: tuple[Write, ...]  # every assignment, declaration with a value and return, in order
    swizzles: tuple[Write, ...]  # components picked from a coefficient (`sh[3].bgr`, `c.r`); variable:
    # what the statement writes, as written (`g`, `e.g`; "" outside an assignment)
    rows: dict[int, str]  # the student's line -> its expanded code
    # grader.source.summands: the parts of sums no coefficient drives (variable: what the
    # statement writes), colours pasted from literals, the uniform read by a computed index
    free: tuple[Write, ...] = ()
    pasted: tuple[Write, ...] = ()
    indexed: tuple[Write, ...] = ()
    carrying: frozenset[str] = frozenset()

    def terms_of(self, index: int) -> list[Term]:
        return [t for t in self.terms if t.index == index]

    def writes_of(self, names: list[str]) -> list[Write]:
        return [self.definitions[n] for n in names if n in self.definitions]

    def writes_on(self, line: int) -> list[Write]:
        """The statements that write something starting on the student's line `line`."""
        return [w for w in self.writes if w.line == line]

    def has(self, line: int, text: str) -> bool:
        """Whether `text` is on the student's line `line` (spaces ignored)."""
        return _squeeze(text) in _squeeze(self.rows.get(line, ""))


def _squeeze(text: str) -> str:
    return re.sub(r"\s+", "", text)


class _Program:
    """The tree and the row -> line map, with the reader's lookups."""

    def __init__(self, text: str, uniform: str, output: str) -> None:
        self.code, self.line_map = expanded_rows(text)
        self.root = parse(self.code).root_node
        self.uniform = uniform
        self.output = output
        self.values: dict[str, Node] = {}  # a variable's (last) defining expression
        self.writes: list[tuple[str, Node, Node | None]] = []  # (variable, statement, value)
        self._collect(self.root)
        counts: dict[str, int] = {}
        for variable, _, _ in self.writes:
            counts[variable] = counts.get(variable, 0) + 1
        self.rewritten = frozenset(v for v, c in counts.items() if c > 1)

    def line(self, node: Node) -> int:
        row = int(node.start_point[0])
        return self.line_map[row] if row < len(self.line_map) else row + 1

    def _collect(self, node: Node) -> None:
        stack = [node]
        while stack:
            n = stack.pop()
            if n.type == "init_declarator":
                name = _declared_name(n)
                value = n.child_by_field_name("value")
                if name and value is not None:
                    self.values.setdefault(name, value)
                    self.writes.append((name, n, value))
            elif n.type == "assignment_expression":
                left = n.child_by_field_name("left")
                name = _base_name(left)
                op = n.child_by_field_name("operator")
                if name and op is not None and text_of(op) in _WRITES:
                    self.writes.append((name, n, n.child_by_field_name("right")))
            elif n.type == "return_statement":
                function = _enclosing_function(n)
                if function:
                    value = n.named_children[0] if n.named_children else None
                    self.writes.append((function, n, value))
            stack.extend(reversed(n.named_children))
        self.writes.sort(key=lambda w: w[1].start_byte)


def _enclosing_function(node: Node) -> str | None:
    parent = node.parent
    while parent is not None and parent.type != "function_definition":
        parent = parent.parent
    if parent is None:
        return None
    declarator = parent.child_by_field_name("declarator")
    name = declarator.child_by_field_name("declarator") if declarator is not None else None
    return text_of(name) if name is not None else None


_MATERIAL = re.compile(r"vec3\((?:0?\.80*)(?:,0?\.80*){0,2}\)")


def _material(node: Node, values: dict[str, Node], depth: int = 0) -> bool:
    """The assignment's material kdiff = vec3(0.8, 0.8, 0.8) (written out, or a name for it)."""
    if _MATERIAL.fullmatch(re.sub(r"\s+", "", text_of(node))):
        return True
    source = values.get(text_of(node)) if node.type == "identifier" and depth < 2 else None
    return source is not None and _material(source, values, depth + 1)


class _TermReader:
    """Each literal coefficient read's weight, polynomial and statement."""

    def __init__(self, program: _Program) -> None:
        self.program = program
        self.evaluator = Evaluator(program.values, program.rewritten)
        self.vectors: dict[str, int] = {}  # the vectors whose x, y, z the terms use, and how often
        self.current: set[str] = set()  # those of the term being read

    def axis(self, node: Node, depth: int = 0) -> str | None:
        """The axis letter a node reads (`n.x`, or `x` where `float x = n.x`)."""
        if node.type == "field_expression":
            field = node.child_by_field_name("field")
            argument = node.child_by_field_name("argument")
            letter = text_of(field) if field is not None else ""
            if letter in _AXES and argument is not None and not self._reads_uniform(argument):
                name = text_of(argument)
                self.vectors[name] = self.vectors.get(name, 0) + 1
                self.current.add(name)
                return letter
            return None
        if node.type == "identifier" and depth < 4:
            source = self.program.values.get(text_of(node))
            if source is not None and text_of(node) not in self.program.rewritten:
                return self.axis(source, depth + 1)
        return None

    def _reads_uniform(self, node: Node) -> bool:
        return node.type == "subscript_expression" and _base_name(node) == self.program.uniform

    def factor(self, node: Node, depth: int = 0) -> tuple[float | None, str | None]:
        """(weight, axes) of a factor that reads no coefficient."""
        constant = self.evaluator.value(node)
        if constant is not None:
            return constant[0], ""
        letter = self.axis(node)
        if letter is not None:
            return 1.0, letter
        kind = node.type
        if kind == "parenthesized_expression" and node.named_children:
            return self.factor(node.named_children[0], depth)
        if kind == "unary_expression" and text_of(node).lstrip().startswith("-"):
            weight, axes = self.factor(node.named_children[0], depth)
            return (None if weight is None else -weight), axes
        if kind == "identifier" and depth < 4:
            source = self.program.values.get(text_of(node))
            if source is not None and text_of(node) not in self.program.rewritten:
                return self.factor(source, depth + 1)
        if kind == "binary_expression":
            return self._binary_factor(node, depth)
        return None, None

    def _binary_factor(self, node: Node, depth: int) -> tuple[float | None, str | None]:
        op = node.child_by_field_name("operator")
        left, right = node.child_by_field_name("left"), node.child_by_field_name("right")
        if op is None or left is None or right is None:
            return None, None
        a, b = self.factor(left, depth), self.factor(right, depth)
        symbol = text_of(op)
        if symbol == "*":
            weight = None if a[0] is None or b[0] is None else a[0] * b[0]
            return weight, _product(a[1], b[1])
        if symbol == "/":
            divisor = self.evaluator.value(right)
            if divisor is None or divisor[0] == 0 or a[0] is None:
                return None, None
            return a[0] / divisor[0], a[1]
        if symbol == "-" and a[1] == "xx" and b[1] == "yy" and a[0] is not None and a[0] == b[0]:
            return a[0], "xx-yy"
        return None, None

    def term(self, read: Node, index: int) -> Term:
        self.current = set()
        weight: float | None = 1.0
        axes: str | None = ""
        current = read
        product = read
        parent = current.parent
        while parent is not None and parent.type not in _STOP:
            kind = parent.type
            symbol = text_of(parent.child_by_field_name("operator") or parent)
            if kind == "binary_expression" and symbol in "*/":
                side = "right" if current == parent.child_by_field_name("left") else "left"
                other = parent.child_by_field_name(side)
                if symbol == "/" and other == parent.child_by_field_name("left"):
                    weight, axes = None, None
                elif other is not None and symbol == "*" and _material(other, self.program.values):
                    pass  # `idiff = kdiff * (...)` in one statement: the material, no term's weight
                elif other is not None:
                    w, a = self.factor(other) if symbol == "*" else self._divisor(other)
                    weight = None if weight is None or w is None else weight * w
                    axes = _product(axes, a)
                if product.parent == parent or product == current:
                    product = parent
            elif kind == "binary_expression" and symbol in "+-":
                if symbol == "-" and current == parent.child_by_field_name("right") and weight is not None:
                    weight = -weight
            elif kind == "unary_expression" and symbol == "-":
                weight = None if weight is None else -weight
            elif kind == "field_expression" and current == read:
                product = parent  # a swizzle of the coefficient (`sh[3].bgr`)
            elif kind not in ("parenthesized_expression", "unary_expression"):
                weight, axes = None, None
                break
            if kind == "parenthesized_expression" and product == current:
                product = parent
            current = parent
            parent = current.parent
        target, negated = self._statement(current)
        if negated and weight is not None:
            weight = -weight
        line = self.program.line(read)
        return Term(index, line, text_of(product), axes, weight, target, False, tuple(sorted(self.current)))

    def _divisor(self, node: Node) -> tuple[float | None, str | None]:
        value = self.evaluator.value(node)
        return (None, None) if value is None or value[0] == 0 else (1.0 / value[0], "")

    def _statement(self, node: Node) -> tuple[str | None, bool]:
        """The variable the statement around `node` writes, and whether it subtracts."""
        while node.type not in ("init_declarator", "assignment_expression", "return_statement"):
            if node.type in ("compound_statement", "translation_unit"):
                return None, False
            parent = node.parent
            if parent is None:
                return None, False
            node = parent
        if node.type == "init_declarator":
            return _declared_name(node), False
        if node.type == "return_statement":
            return _enclosing_function(node), False
        op = node.child_by_field_name("operator")
        return assigned_target(node.child_by_field_name("left")), op is not None and text_of(op) == "-="


def _product(a: str | None, b: str | None) -> str | None:
    """The polynomial of a product of two: letters sorted; x²−y² times nothing else."""
    if a is None or b is None:
        return None
    if "-" in a or "-" in b:
        return a + b if not (a and b) else None
    return "".join(sorted(a + b))


def _reaching(program: _Program, starts: set[str]) -> set[str]:
    """The variables whose values flow into `starts` (and `starts`)."""
    reads: dict[str, set[str]] = {}
    for variable, _, value in program.writes:
        reads.setdefault(variable, set()).update(_identifiers(value))
    found = set(starts)
    todo = list(starts)
    while todo:
        for source in reads.get(todo.pop(), set()) - found:
            found.add(source)
            todo.append(source)
    return found


def _late_writes(program: _Program, outputs: list[tuple[str, Node, Node | None]]) -> list[Write]:
    if not outputs:
        return []
    _, last, value = outputs[-1]
    function = _enclosing_function(last)
    read = _identifiers(value) - {program.output}
    late = [
        _write(program, variable, statement)
        for variable, statement, _ in program.writes
        if statement.start_byte > last.end_byte
        and variable in read
        and _enclosing_function(statement) == function
    ]
    return late


def _normal(program: _Program, vectors: dict[str, int], reads: list[Node]) -> Write | None:
    if not vectors:
        return None
    name = max(vectors, key=lambda v: vectors[v])
    own = [] if parameter_at(program.root, reads, name) else program.writes  # else: its calls
    for variable, statement, _ in own:
        if variable == name:
            return _write(program, name, statement)
    for _, argument in passed_for(program.root, name):  # a helper's parameter: what it is passed
        return _write(program, name, argument)
    return None


def _definitions(program: _Program) -> dict[str, Write]:
    found: dict[str, Write] = {}
    for variable, statement, _ in program.writes:
        if variable not in found and statement.type != "return_statement":
            found[variable] = _write(program, variable, statement)
    return found


def _chain(program: _Program, normal: Write | None) -> list[Write]:
    """The normal's write, then those of what it is made from, three steps deep."""
    if normal is None:
        return []
    found = [normal]
    names = [normal.variable]
    for _ in range(3):
        nxt: list[str] = []
        for variable, statement, value in program.writes:
            if variable in names and statement.type != "return_statement":
                for source in sorted(_identifiers(value)):
                    for other, made, _ in program.writes:
                        if other == source and other not in names and made.start_byte < statement.start_byte:
                            found.append(_write(program, other, made))
                            nxt.append(other)
        names = nxt
    return list(dict.fromkeys(found))


def _write(program: _Program, variable: str, statement: Node) -> Write:
    end = program.line_map[min(int(statement.end_point[0]), len(program.line_map) - 1)]
    return Write(variable, program.line(statement), text_of(statement), end)


def _constants(program: _Program) -> dict[str, Constant]:
    found: dict[str, Constant] = {}
    for variable, statement, value in program.writes:
        if statement.type != "init_declarator" or value is None or variable in program.rewritten:
            continue
        evaluator = Evaluator(program.values, program.rewritten)
        result = evaluator.value(value)
        if result is not None:
            found[variable] = Constant(
                variable, result[0], program.line(statement), text_of(statement), evaluator.divided
            )
    return found


def read_program(text: str, uniform: str = "sh", output: str = "idiff") -> Reading:
    """What the program computes, as far as its text says (cached per source; so is the
    RecursionError of a source too nested or too long, as three steps of a grade ask)."""
    outcome = _read_or_refusal(text, uniform, output)
    if isinstance(outcome, RecursionError):
        raise type(outcome)(*outcome.args)  # a new one: a cached one's traceback would grow
    return outcome


@lru_cache(maxsize=32)
def _read_or_refusal(text: str, uniform: str, output: str) -> Reading | RecursionError:
    try:
        return _read(text, uniform, output)
    except RecursionError as refused:
        return refused


def _read(text: str, uniform: str, output: str) -> Reading:
    program = _Program(text, uniform, output)
    reads = uniform_reads(program.root, uniform)
    if len(reads) > MAX_READS:
        raise TooLargeToRead(f"more than {MAX_READS} reads of {uniform}")
    reader = _TermReader(program)
    outputs = [w for w in program.writes if w[0] == output]
    reaching = _reaching(program, set().union(*(_identifiers(v) for _, _, v in outputs)))
    terms = []
    sources = [
        text_of(value)
        for v, _, value in program.writes
        if value is not None and (v == output or v in reaching)
    ]
    for node, index in reads:
        term = reader.term(node, index)
        terms.append(replace(term, summed=reaches_output(term.target, output, reaching, sources)))
    normal = _normal(program, reader.vectors, [node for node, _ in reads])
    writes = program.writes
    carried = carrying(writes, uniform)
    rows: dict[int, str] = {}
    for row, number in zip(program.code.split("\n"), program.line_map, strict=False):
        rows[number] = f"{rows[number]} {row}" if number in rows else row
    return Reading(
        terms=tuple(terms),
        constants=_constants(program),
        outputs=tuple(_write(program, v, s) for v, s, _ in outputs),
        late=tuple(_late_writes(program, outputs)),
        normal=normal,
        normal_chain=tuple(_chain(program, normal)),
        definitions=_definitions(program),
        writes=tuple(_write(program, v, statement) for v, statement, _ in program.writes),
        swizzles=tuple(
            Write(variable, program.line(node), text_of(node))
            for variable, node in picked_components(program.root, program.writes, program.uniform)
        ),
        rows=rows,
        free=tuple(
            Write(v, program.line(n), text_of(n))
            for v, n in free_summands(program.writes, uniform, output, carried)
        ),
        pasted=tuple(
            _write(program, v, n) for v, n in pasted(program.writes, reaching, output, _declared_type)
        ),
        indexed=tuple(Write("", program.line(n), text_of(n)) for n in indexed_reads(program.root, uniform)),
        carrying=carried,
    )


def _declared_type(declarator: Node) -> str:
    kind = declarator.parent.child_by_field_name("type") if declarator.parent is not None else None
    return text_of(kind) if kind is not None else ""
