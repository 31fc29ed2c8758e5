"""grader.source.holders: a coefficient kept in a struct's field, a constructor's
argument, a local or a helper's parameter, and its uses read as terms (issue 19)."""

from __future__ import annotations

from grader.source.holders import MAX_HOLDERS, held_terms

_HEAD = "#version 410 core\nuniform vec3 sh[10];\nout vec3 idiff;\n"


def test_a_field_filled_from_sh_is_read_through_its_uses() -> None:
    source = _HEAD + (
        "struct C { vec3 L10; vec3 L21; };\n"
        "void main() {\n"
        "  vec3 n = vec3(0.0, 0.0, 1.0);\n"
        "  C c;\n"
        "  c.L10 = sh[2];\n"
        "  c.L21 = sh[5];\n"
        "  idiff = 1.023328 * c.L10 * n.z + 0.858086 * c.L21 * n.x * n.z;\n"
        "}\n"
    )
    found = {(h.holder.written, h.holder.index, h.holder.line): h.term for h in held_terms(source)}
    assert set(found) == {("c.L10", 2, 8), ("c.L21", 5, 9)}
    l21 = found[("c.L21", 5, 9)]
    assert l21 is not None and l21.axes == "xz" and abs((l21.weight or 0.0) - 0.858086) < 1e-9
    assert l21.line == 10


def test_constructor_arguments_and_parameters_are_their_places() -> None:
    source = _HEAD + (
        "struct P { vec3 a; vec3 b; };\n"
        "vec3 f(vec3 n, vec3 L11) { return L11 * n.x; }\n"
        "void main() {\n"
        "  vec3 n = vec3(1.0, 0.0, 0.0);\n"
        "  P p = P(sh[1],\n"
        "          sh[3]);\n"
        "  idiff = f(n, sh[3]) + p.a * n.y + p.b * n.x;\n"
        "}\n"
    )
    by_name = {h.holder.written: h for h in held_terms(source)}
    assert by_name["p.b"].holder.line == 9 and by_name["p.b"].holder.index == 3
    assert by_name["L11"].term is not None and by_name["L11"].term.axes == "x"
    assert by_name["p.a"].term is not None and by_name["p.a"].term.axes == "y"


def test_a_generated_source_with_too_many_reads_is_not_read() -> None:
    body = "".join(f"  vec3 a{i} = sh[{i % 9}];\n" for i in range(MAX_HOLDERS + 1))
    assert held_terms(_HEAD + "void main() {\n" + body + "  idiff = a0;\n}\n") == ()
