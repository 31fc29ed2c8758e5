"""Coefficients kept in a holder before the terms use them: a struct's field (`c.L21 =
sh[5];`, or the 8th argument of `SH9(sh[0], ...)`), a local (`vec3 a = sh[5];`), an
array element (`L[7] = sh[5];`, `vec3[9](...)`) or a helper's parameter (the argument
passed in its place), and each use of that holder read as a term.

The reader (`grader.source.reading`) reads a term from a literal `sh[k]`; a holder's
term (`c.L21 * n.x * n.z`) reads no coefficient, so the polynomial the coefficient is
put on is only known through the holder.  Here each holder's uses are read with the
reader's own term walk, as if the holder were `sh[k]`, and the fill keeps its line: a
holder filled from the wrong coefficient is wrong where it is filled, not where used.

Read for failing grades only, cached per source.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from grader.source.paths import descendants
from grader.source.reading import Term, _Program, _TermReader
from grader.source.summands import uniform_reads
from grader.source.syntax import Node, text_of

MAX_HOLDERS = 100  # more reads of the coefficients than a hand-written shader has: not read here


@dataclass(frozen=True)
class Holder:
    name: str  # the holder as a use names it: `L21` for a field, `a` for a local, `L[7]`
    field: bool  # a struct's field (its uses are `x.L21` for any struct value x)
    index: int  # the coefficient it is filled from
    line: int  # the student's line of the fill
    text: str  # the fill as written (the statement, or the constructor's argument)
    written: str = ""  # what it fills, as the program names it: `c.L21`, `a`, `L[7]`


@dataclass(frozen=True)
class HeldTerm:
    holder: Holder
    term: Term | None  # the use, read as a term of the holder's coefficient; None: never used


def _ordered_fields(root: Node) -> dict[str, list[str]]:
    """Each struct type's fields, in declaration order."""
    found: dict[str, list[str]] = {}
    for node in descendants(root):
        named, body = node.child_by_field_name("name"), node.child_by_field_name("body")
        if node.type == "struct_specifier" and named is not None and body is not None:
            found[text_of(named)] = [text_of(d) for d in descendants(body) if d.type == "field_identifier"]
    return found


def _bare(read: Node) -> Node:
    """The read with the parentheses around it."""
    while read.parent is not None and read.parent.type == "parenthesized_expression":
        read = read.parent
    return read


def _holder(program: _Program, read: Node, index: int, fields: dict[str, list[str]]) -> Holder | None:
    """The holder a read of the coefficient fills, where the read is the whole value."""
    whole = _bare(read)
    parent = whole.parent
    if parent is None:
        return None
    line = program.line(read)
    if parent.type == "init_declarator" and parent.child_by_field_name("value") == whole:
        name = parent.child_by_field_name("declarator")
        if name is not None and name.type == "identifier":
            return Holder(text_of(name), False, index, line, text_of(parent), text_of(name))
    if parent.type == "assignment_expression" and parent.child_by_field_name("right") == whole:
        left, op = parent.child_by_field_name("left"), parent.child_by_field_name("operator")
        if left is None or op is None or text_of(op) != "=":
            return None
        shown = text_of(left).replace(" ", "")
        if left.type == "field_expression":
            field = left.child_by_field_name("field")
            return Holder(text_of(field), True, index, line, text_of(parent), shown) if field else None
        if left.type in ("identifier", "subscript_expression"):
            return Holder(shown, False, index, line, text_of(parent), shown)
    if parent.type == "argument_list" and parent.parent is not None:
        called = parent.parent.child_by_field_name("function")
        names = fields.get(text_of(called)) if called is not None else None
        arguments = [c for c in parent.named_children if c.type != "comment"]
        place = arguments.index(whole)
        if called is not None and called.type == "subscript_expression":  # `vec3[9](sh[0], ...)`
            return _element(parent.parent, place, index, line, text_of(read))
        taken = _parameters(program.root).get(text_of(called)) if called is not None else None
        if taken and len(taken) == len(arguments) and taken[place]:  # a helper's parameter
            return Holder(taken[place], False, index, line, text_of(read), taken[place])
        if names and len(names) == len(arguments):
            made = parent.parent.parent
            variable = (
                made.child_by_field_name("declarator") if made and made.type == "init_declarator" else None
            )
            shown = f"{text_of(variable)}.{names[place]}" if variable is not None else names[place]
            return Holder(names[place], True, index, line, text_of(read), shown)
    return None


def _parameters(root: Node) -> dict[str, list[str]]:
    """Each function the program defines, with its parameters' names in order."""
    found: dict[str, list[str]] = {}
    for function in (c for c in root.named_children if c.type == "function_definition"):
        declarator = function.child_by_field_name("declarator")
        listing = declarator.child_by_field_name("parameters") if declarator is not None else None
        called = declarator.child_by_field_name("declarator") if declarator is not None else None
        if listing is None or called is None:
            continue
        names = []
        for parameter in (p for p in listing.named_children if p.type == "parameter_declaration"):
            named = parameter.child_by_field_name("declarator")
            names.append(text_of(named) if named is not None and named.type == "identifier" else "")
        found[text_of(called)] = names
    return found


def _element(call: Node, place: int, index: int, line: int, text: str) -> Holder | None:
    """Element `place` of an array made by the constructor `call` (`vec3 L[9] = vec3[9](...)`)."""
    made = call.parent
    declarator = made.child_by_field_name("declarator") if made and made.type == "init_declarator" else None
    if declarator is None or declarator.type != "array_declarator":
        return None
    name = declarator.child_by_field_name("declarator")
    if name is None or name.type != "identifier":
        return None
    element = f"{text_of(name)}[{place}]"
    return Holder(element, False, index, line, text, element)


def _uses(program: _Program, holder: Holder, fill: Node) -> list[Node]:
    """The nodes that read the holder, outside its fill."""
    found = []
    for node in descendants(program.root):
        if fill.start_byte <= node.start_byte < fill.end_byte:
            continue
        if holder.field and node.type == "field_expression":
            field, parent = node.child_by_field_name("field"), node.parent
            assigned = (
                parent is not None
                and parent.type == "assignment_expression"
                and (parent.child_by_field_name("left") == node)
            )
            if field is not None and text_of(field) == holder.name and not assigned:
                found.append(node)
        elif (
            not holder.field
            and node.type in ("identifier", "subscript_expression")
            and text_of(node).replace(" ", "") == holder.name
            and not _written(node)
        ):
            found.append(node)
    return found


def _written(node: Node) -> bool:
    parent = node.parent
    if parent is None:
        return False
    if parent.type == "init_declarator" and parent.child_by_field_name("declarator") == node:
        return True
    return parent.type == "assignment_expression" and parent.child_by_field_name("left") == node


@lru_cache(maxsize=32)
def held_terms(text: str, uniform: str = "sh", output: str = "idiff") -> tuple[HeldTerm, ...]:
    """Every holder filled with one literal `uniform[k]`, and its uses as terms (one
    entry with no term for a holder never used)."""
    if f"{uniform}[" not in text.replace(" ", ""):
        return ()
    program = _Program(text, uniform, output)
    reads = uniform_reads(program.root, uniform)
    if len(reads) > MAX_HOLDERS:  # a generated source: each holder's uses are a walk of the tree
        return ()
    reader = _TermReader(program)
    fields = _ordered_fields(program.root)
    holders = [(h, read) for read, k in reads if (h := _holder(program, read, k, fields)) is not None]
    names = [h.name for h, _ in holders]
    found = []
    for holder, read in holders:
        if names.count(holder.name) != 1 or holder.name in program.rewritten:
            continue  # filled twice: which fill a use reads is not for this reader
        fill = _bare(read).parent or read
        uses = _uses(program, holder, fill if fill.type != "argument_list" else read)
        found += [HeldTerm(holder, reader.term(use, holder.index)) for use in uses]
        if not uses:
            found.append(HeldTerm(holder, None))
    return tuple(found)
