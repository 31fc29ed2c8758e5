"""The parse tree the diagnosis reads: lines as the student wrote them, errors tolerated."""

from __future__ import annotations

from grader.config import SHADERS_DIR
from grader.source.syntax import line_of, parse, text_of


def test_the_template_parses_and_its_output_assignment_is_on_its_line() -> None:
    text = (SHADERS_DIR / "ggsample10" / "template.vert").read_text()
    tree = parse(text)
    assert not tree.root_node.has_error
    found = []
    stack = [tree.root_node]
    while stack:
        node = stack.pop()
        if node.type == "assignment_expression" and text_of(node.child_by_field_name("left")) == "idiff":
            found.append(line_of(node))
        stack.extend(node.children)
    expected = [i for i, line in enumerate(text.splitlines(), start=1) if line.strip().startswith("idiff =")]
    assert found == expected and len(expected) == 1


def test_a_source_that_does_not_compile_still_gives_a_tree_with_its_error_marked() -> None:
    tree = parse("void main() { float e = 2.0 ^ ; }")
    assert tree.root_node.has_error
    assert tree.root_node.children[0].type == "function_definition"
