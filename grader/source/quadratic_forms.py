"""The irradiance as a matrix form, E = nᵀ M n with n = (x, y, z, 1): each entry of M,
the polynomial it multiplies, and the coefficient it reads.

M is read where it is built: `mat4(...)` (or `mat3(...)`) with one argument per entry,
column by column, or its columns assigned one by one (`M[0] = vec4(...)`).  Entry
(column c, row r) multiplies n_r n_c.  The coefficient an entry reads is found through
the names it uses: `sh[5]` itself, a variable defined from it (`float L2m1 =
sh[5][ch]`), or a helper's parameter that every call passes `sh[5]...` in its place.
An entry whose coefficient cannot be told (two coefficients, none) is not listed.

Read for failing grades only (`grader.diagnosis.program_matrix`), cached per source.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from grader.source.lines import expanded_rows
from grader.source.paths import descendants
from grader.source.syntax import Node, parse, text_of

_AXES = "xyz"


@dataclass(frozen=True)
class Entry:
    line: int  # the student's line of the entry
    text: str  # the entry as written: `c1 * L2m1`
    column: int
    row: int
    coefficient: int  # the sh index it reads

    @property
    def polynomial(self) -> str:
        """What n_row n_column is, as the reader writes it: "xy", "x", "zz", ""."""
        return "".join(sorted(_AXES[i] for i in (self.row, self.column) if i < len(_AXES)))


class _Forms:
    def __init__(self, text: str, uniform: str) -> None:
        code, self.line_map = expanded_rows(text)
        self.root = parse(code).root_node
        self.nodes = [n for n in descendants(self.root) if n.is_named]
        self.uniform = re.compile(rf"\b{re.escape(uniform)}\s*\[\s*(\d+)\s*\]")
        self.values: dict[str, list[str]] = {}  # a name -> the texts it is given (definitions, arguments)
        for n in self.nodes:
            if n.type == "init_declarator":
                name, value = n.child_by_field_name("declarator"), n.child_by_field_name("value")
                if name is not None and value is not None:
                    self.values.setdefault(text_of(name), []).append(text_of(value))
        self._parameters()

    def line(self, node: Node) -> int:
        row = int(node.start_point[0])
        return self.line_map[row] if row < len(self.line_map) else row + 1

    def _parameters(self) -> None:
        """Each helper parameter's name -> the arguments its calls pass in its place."""
        places: dict[str, list[str]] = {}
        for function in (c for c in self.root.named_children if c.type == "function_definition"):
            declarator = function.child_by_field_name("declarator")
            called = declarator.child_by_field_name("declarator") if declarator is not None else None
            listing = declarator.child_by_field_name("parameters") if declarator is not None else None
            if called is None or listing is None:
                continue
            names = []
            for p in (p for p in listing.named_children if p.type == "parameter_declaration"):
                name = p.child_by_field_name("declarator")
                names.append(text_of(name) if name is not None else "")
            places[text_of(called)] = names
        for n in self.nodes:
            if n.type != "call_expression":
                continue
            called_as, passed = n.child_by_field_name("function"), n.child_by_field_name("arguments")
            listed = places.get(text_of(called_as)) if called_as is not None else None
            if listed is None or passed is None or len(passed.named_children) != len(listed):
                continue
            for parameter, argument in zip(listed, passed.named_children, strict=True):
                self.values.setdefault(parameter, []).append(text_of(argument))

    def coefficient(self, text: str, depth: int = 0) -> int | None:
        """The one coefficient an expression reads, through the names it uses."""
        found = {int(k) for k in self.uniform.findall(text)}
        if depth < 3:
            for name in set(re.findall(r"[A-Za-z_]\w*", text)):
                for value in self.values.get(name, []):
                    k = self.coefficient(value, depth + 1)
                    if k is not None:
                        found.add(k)
        return found.pop() if len(found) == 1 else None

    def entries(self) -> list[Entry]:
        found: list[Entry] = []
        for n in self.nodes:
            if n.type == "call_expression":
                found += self._constructor(n)
            elif n.type == "assignment_expression":
                found += self._column(n)
        return found

    def _constructor(self, call: Node) -> list[Entry]:
        function, arguments = call.child_by_field_name("function"), call.child_by_field_name("arguments")
        size = {"mat4": 4, "mat3": 3}.get(text_of(function) if function is not None else "")
        args = arguments.named_children if arguments is not None else []
        if size is None or len(args) != size * size:
            return []
        return self._listed(args, lambda i: (i // size, i % size))

    def _column(self, assignment: Node) -> list[Entry]:
        left, right = assignment.child_by_field_name("left"), assignment.child_by_field_name("right")
        op = assignment.child_by_field_name("operator")
        if (
            left is None
            or right is None
            or op is None
            or text_of(op) != "="
            or right.type != "call_expression"
        ):
            return []
        column = re.fullmatch(r"\w+\s*\[\s*([0-3])\s*\]", text_of(left))
        function, arguments = right.child_by_field_name("function"), right.child_by_field_name("arguments")
        size = {"vec4": 4, "vec3": 3}.get(text_of(function) if function is not None else "")
        args = arguments.named_children if arguments is not None else []
        if column is None or size is None or len(args) != size:
            return []
        c = int(column.group(1))
        return self._listed(args, lambda i: (c, i))

    def _listed(self, args: list[Node], place: object) -> list[Entry]:
        found = []
        for i, a in enumerate(args):
            k = self.coefficient(text_of(a))
            if k is not None and callable(place):
                column, row = place(i)
                found.append(Entry(self.line(a), text_of(a), column, row, k))
        return found


@lru_cache(maxsize=32)
def matrix_entries(text: str, uniform: str = "sh") -> tuple[Entry, ...]:
    """The entries of every matrix the program builds whose coefficients can be told."""
    if "mat" not in text:
        return ()
    try:
        return tuple(_Forms(text, uniform).entries())
    except RecursionError:
        return ()
