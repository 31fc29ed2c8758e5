"""Definitions outside the statements of a function body that a repair may still edit: a
global declaration's initializer, a `const` local's, and a `#define`'s body.

A global or `const` initializer must be a constant expression, so an edit behind
`gl_InstanceID` cannot stay there: the schema (`grader.repair.schema`) declares such a
global without its initializer and assigns it at the start of `main` (in source order,
before anything reads it), and drops a local's `const`.  A macro's body is edited where
it is written; every use expands the same choice, so the mutant is the edit of the
`#define` line.  None of this is done for a name a constant expression needs (an array
size, a `case` label, a qualifier, an `#if`, an initializer that stays constant), nor for
what such a name is made of."""

from __future__ import annotations

import re
from dataclasses import dataclass

from grader.source.syntax import Node, line_of, parse, text_of

_STORAGE = {"uniform", "in", "out", "inout", "attribute", "varying", "buffer", "shared", "layout"}
_MACROS = ("preproc_def", "preproc_function_def")
_WORD = re.compile(r"[A-Za-z_]\w*")
_STEP = re.compile(r"\s*(\+\+|--)?\s*\w+\s*(\+\+|--)?\s*")


@dataclass(frozen=True)
class Definitions:
    hoisted: tuple[Node, ...]  # global declarations whose initializers move into `main`
    unconst: tuple[Node, ...]  # `const` declarations in function bodies, edited without `const`
    macros: tuple[Node, ...]  # `#define`s whose bodies are edited
    main: Node | None  # main's body

    @property
    def editable(self) -> set[int]:
        """The start bytes of the declarations whose initializers may be edited."""
        return {d.start_byte for d in (*self.hoisted, *self.unconst)}


def _is_const(node: Node) -> bool:
    return any(c.type == "type_qualifier" and "const" in text_of(c) for c in node.children)


def _qualifiers(node: Node) -> set[str]:
    kind = node.child_by_field_name("type")
    before = text_of(node)[: kind.start_byte - node.start_byte] if kind is not None else text_of(node)
    return set(_WORD.findall(before))


def declared_names(declaration: Node) -> list[str]:
    names = []
    for d in declaration.children_by_field_name("declarator"):
        target = d.child_by_field_name("declarator") if d.type == "init_declarator" else d
        name = _name_of(target) if target is not None else ""
        if name:
            names.append(name)
    return names


def _values(declaration: Node) -> list[Node]:
    return [
        v for d in declaration.children_by_field_name("declarator") if d.type == "init_declarator"
        for v in [d.child_by_field_name("value")] if v is not None
    ]  # fmt: skip


def _contexts(root: Node) -> list[str]:
    """The texts a constant expression must stay in: sizes, labels, qualifiers, `#if`s
    and the initializers of storage-qualified globals."""
    found: list[str] = []

    def visit(node: Node) -> None:
        if node.type == "array_declarator":
            size = node.child_by_field_name("size")
            found.append(text_of(size) if size is not None else "")
        elif node.type == "subscript_expression" and node.parent is not None:
            if node.parent.type == "call_expression" and node.parent.child_by_field_name("function") == node:
                found.append(text_of(node))  # float[N](...)
        elif node.type in ("case_statement", "layout_specification"):
            found.append(text_of(node))
        elif node.type in ("preproc_if", "preproc_elif"):
            condition = node.child_by_field_name("condition")
            found.append(text_of(condition) if condition is not None else "")
        elif node.type == "declaration" and _qualifiers(node) & _STORAGE:
            found.extend(text_of(v) for v in _values(node))
        for child in node.children:
            visit(child)

    visit(root)
    return found


def _constant_names(root: Node, declarations: list[Node], macros: list[Node]) -> set[str]:
    """Every name a constant expression needs, and the names those are made of."""
    names = {w for text in _contexts(root) for w in _WORD.findall(text)}
    made: dict[str, set[str]] = {}
    for declaration in declarations:
        words = {w for v in _values(declaration) for w in _WORD.findall(text_of(v))}
        for name in declared_names(declaration):
            made.setdefault(name, set()).update(words)
    for macro in macros:
        called, body = macro.child_by_field_name("name"), macro.child_by_field_name("value")
        if called is not None and body is not None:
            made.setdefault(text_of(called), set()).update(_WORD.findall(text_of(body)))
    grown = True
    while grown:
        more = set().union(*(made.get(n, set()) for n in names)) - names
        names |= more
        grown = bool(more)
    return names


def _main_body(root: Node) -> Node | None:
    for function in root.children:
        if function.type != "function_definition":
            continue
        declarator = function.child_by_field_name("declarator")
        name = declarator.child_by_field_name("declarator") if declarator is not None else None
        if name is not None and text_of(name) == "main":
            return function.child_by_field_name("body")
    return None


def definitions(text: str) -> Definitions:
    root = parse(text).root_node
    declarations: list[Node] = []

    def collect(node: Node) -> None:
        if node.type == "declaration" and _values(node) and not node.has_error:
            declarations.append(node)
        for child in node.children:
            collect(child)

    collect(root)
    macros = [n for n in root.children if n.type in _MACROS and n.child_by_field_name("value") is not None]
    constant = _constant_names(root, declarations, macros)
    main = _main_body(root)
    hoisted, unconst = [], []
    for declaration in declarations:
        names = declared_names(declaration)
        if not names or set(names) & constant or _qualifiers(declaration) & _STORAGE:
            continue
        if declaration.parent is not None and declaration.parent.type == "translation_unit":
            if main is not None:
                hoisted.append(declaration)
        elif _is_const(declaration):
            unconst.append(declaration)
    edited = [m for m in macros if text_of(m.child_by_field_name("name") or m) not in constant]
    return Definitions(tuple(hoisted), tuple(unconst), tuple(edited), main)


def definition_lines(text: str) -> set[int]:
    """The lines of the definitions a repair edits outside function statements."""
    found = definitions(text)
    lines: set[int] = set()
    for node in (*found.hoisted, *found.unconst, *found.macros):
        lines |= set(range(line_of(node), int(node.end_point[0]) + 2))
    return lines


def without_const(declaration: Node) -> list[tuple[int, int, str]]:
    """The byte ranges to blank out of a `const` local (its `const`)."""
    return [
        (c.start_byte, c.end_byte, " " * (c.end_byte - c.start_byte))
        for c in declaration.children if c.type == "type_qualifier" and text_of(c).strip() == "const"
    ]  # fmt: skip


def global_rewrite(declaration: Node) -> tuple[list[tuple[int, int, str]], list[tuple[str, Node]]]:
    """A hoisted global: the byte ranges to replace in its declaration (its `const` and
    every `= value` dropped) and the assignments `main` makes instead, as (name, value)."""
    ranges = without_const(declaration)
    assignments: list[tuple[str, Node]] = []
    for d in declaration.children_by_field_name("declarator"):
        value = d.child_by_field_name("value") if d.type == "init_declarator" else None
        target = d.child_by_field_name("declarator")
        if value is None or target is None:
            continue
        ranges.append((target.end_byte, value.end_byte, ""))
        name = _name_of(target)
        if name:
            assignments.append((name, value))
    return ranges, assignments


def _name_of(target: Node) -> str:
    while target.type == "array_declarator":
        inner = target.child_by_field_name("declarator")
        if inner is None:
            return ""
        target = inner
    return text_of(target) if target.type == "identifier" else ""


def macro_body(macro: Node) -> tuple[Node, int] | None:
    """A macro's body parsed as an expression, and what to add to its nodes' bytes to
    have the program's; None where the body is no expression."""
    body = macro.child_by_field_name("value")
    if body is None:
        return None
    raw = text_of(body)
    prefix = "void main(){("
    snippet = prefix + raw.replace("\\\n", "  ") + "\n);}"
    if len(snippet.encode("utf-8")) != len(prefix) + len(raw.encode("utf-8")) + 4:
        return None
    tree = parse(snippet).root_node
    if tree.has_error:
        return None
    function = tree.children[0] if tree.children else None
    statement = function.child_by_field_name("body") if function is not None else None
    inner = statement.named_children[0] if statement is not None and statement.named_children else None
    if inner is None or inner.type != "expression_statement" or not inner.named_children:
        return None
    bracketed = inner.named_children[0]
    if bracketed.type != "parenthesized_expression" or not bracketed.named_children:
        return None
    return bracketed.named_children[0], body.start_byte - len(prefix)


def literal_definition(node: Node, consts: set[int]) -> str:
    """The name a definition outside statements gives `node`, a literal, as its whole value."""
    declarator = node.parent
    declaration = declarator.parent if declarator is not None else None
    if node.type != "number_literal" or declarator is None or declaration is None:
        return ""
    if declarator.type != "init_declarator" or declaration.start_byte not in consts:
        return ""
    target = declarator.child_by_field_name("declarator")
    return text_of(target) if target is not None and target.type == "identifier" else ""


def counted(node: Node) -> bool:
    """`i++` or `--i`: a step of one."""
    return node.type == "update_expression" and _STEP.fullmatch(text_of(node)) is not None
