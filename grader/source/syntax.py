"""The student's program as a parse tree (tree-sitter's GLSL grammar).

Diagnoses name expressions, not only lines: which `sh[]` entry feeds which basis term,
where the output is assigned, which branch guards it.  The tree is built from the text
the compiler saw (after decoding), once per source, and cached with it.  tree-sitter is
error tolerant: a source that does not compile still gives a tree (with ERROR nodes),
which the compile hints may read too.

Line numbers in the tree are 0-based rows of the text given; `line_of` turns a node into
the student's 1-based line.  Sources with macros are parsed as written: the parts a
macro hides are found through `grader.source.lines`, which expands them.
"""

from __future__ import annotations

import re
import warnings
from functools import lru_cache
from typing import Any

import tree_sitter
import tree_sitter_glsl

Node = tree_sitter.Node
Tree = tree_sitter.Tree


@lru_cache(maxsize=1)
def _parser() -> tree_sitter.Parser:
    language: Any = tree_sitter_glsl.language()
    with warnings.catch_warnings():
        # tree-sitter-glsl 0.2 (the newest) hands its grammar over as an int, which
        # tree-sitter 0.25+ still takes but calls deprecated; pyproject.toml pins below
        # the version that would drop it.
        warnings.simplefilter("ignore", DeprecationWarning)
        return tree_sitter.Parser(tree_sitter.Language(language))


# The grammar reads `const in vec3 n` as a parameter named `vec3` of type `in` (and `n`
# an error); `in` alone, or `const` alone, it reads right.  The `in` after `const` is
# blanked with as many spaces, so every byte, column and line stays where it was.
_CONST_IN = re.compile(r"\bconst(\s+)in(?=\s)")


@lru_cache(maxsize=64)
def parse(text: str) -> Tree:
    """The parse tree of a source's text (cached: a grade and its diagnosis share it)."""
    if "const" in text:
        text = _CONST_IN.sub(lambda m: f"const{m.group(1)}  ", text)
    return _parser().parse(text.encode("utf-8"))


def line_of(node: Node) -> int:
    """The 1-based line a node starts on."""
    return int(node.start_point[0]) + 1


def text_of(node: Node) -> str:
    return (node.text or b"").decode("utf-8", errors="replace")


def assignment_to(node: Node) -> tuple[Node, str] | None:
    """The assignment `node` is the left side of, whole or through the component it picks
    (`e = ...`, `e.x += ...`, `e[1] = ...`): the target and the operator's text."""
    target, parent = node, node.parent
    if (
        parent is not None
        and parent.type in ("field_expression", "subscript_expression")
        and parent.child_by_field_name("argument") == node
    ):
        target, parent = parent, parent.parent
    if parent is None or parent.type != "assignment_expression":
        return None
    if parent.child_by_field_name("left") != target:
        return None
    operator = parent.child_by_field_name("operator")
    return target, text_of(operator) if operator is not None else ""
