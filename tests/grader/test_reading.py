"""grader.source.reading: what the program says it computes, on the student's lines."""

from __future__ import annotations

import pytest

from grader.sh.slide import K1, K2
from grader.source.coefficient_macros import coefficient_macros, named_index
from grader.source.loop_reads import coefficient_loops
from grader.source.reading import read_program

HEADER = "#version 410 core\n\nuniform vec3 sh[10];\nin vec4 nv;\nuniform mat4 mg;\nout vec3 idiff;\n"


def _line(source: str, text: str) -> int:
    return next(i for i, row in enumerate(source.split("\n"), start=1) if text in row)


def test_terms_weights_polynomials_and_lines_are_read_through_variables() -> None:
    source = HEADER + (
        "void main() {\n"
        "  const float k1 = 0.429043, k2 = 0.511664;\n"
        "  vec3 n = normalize((mg * nv).xyz);\n"
        "  float x = n.x, y = n.y;\n"
        "  vec3 e = 2.0 * k2 * (sh[3] * x + sh[1] * y)\n"
        "         - k1 * sh[8] * (x * x - y * y);\n"
        "  idiff = e;\n"
        "}\n"
    )
    reading = read_program(source)
    (l11,) = reading.terms_of(3)
    assert l11.axes == "x" and l11.weight == pytest.approx(2 * K2) and l11.summed
    assert l11.line == _line(source, "sh[3] * x") and l11.vectors == ("n",)
    (l22,) = reading.terms_of(8)
    assert l22.axes == "xx-yy" and l22.weight == pytest.approx(-K1) and l22.line == _line(source, "sh[8]")
    assert reading.normal is not None and reading.normal.line == _line(source, "vec3 n =")
    # every row is the student's line, the blanked #version included
    assert reading.rows[_line(source, "idiff = e")].strip() == "idiff = e;"
    assert [w.line for w in reading.outputs] == [_line(source, "idiff = e")]


def test_glsl_integer_division_and_terms_that_do_not_reach_the_output() -> None:
    source = HEADER + (
        "void main() {\n"
        "  float k2 = 1 / 2 * 1.023328;\n"
        "  vec3 unused = k2 * sh[2] * (mg * nv).z;\n"
        "  vec3 e = 0.886227 * sh[0];\n"
        "  idiff = e;\n"
        "  e += sh[4];\n"
        "}\n"
    )
    reading = read_program(source)
    assert reading.constants["k2"].value == 0.0 and reading.constants["k2"].integer_division
    (unused,) = reading.terms_of(2)
    assert not unused.summed and unused.target == "unused" and unused.weight == 0.0
    assert reading.terms_of(0)[0].summed
    assert [w.line for w in reading.late] == [_line(source, "e += sh[4]")]


def test_macros_and_line_directives_keep_the_students_lines() -> None:
    source = HEADER + (
        "#define L11 sh[3]\n"
        "#line 100\n"
        "void main() {\n"
        "  vec3 n = normalize((mg * nv).xyz);\n"
        "  idiff = 1.023328 * L11 * n.x;\n"
        "}\n"
    )
    reading = read_program(source)
    (term,) = reading.terms_of(3)
    assert term.line == _line(source, "L11 * n.x") and term.weight == pytest.approx(1.023328)
    assert term.axes == "x" and term.summed


def test_coefficient_macros_say_which_coefficient_their_name_means() -> None:
    assert [
        named_index(n) for n in ("L00", "L1m1", "L10", "L11", "L2m2", "L2m1", "L20", "L21", "L22")
    ] == list(range(9))
    assert named_index("L1_1") is None and named_index("Lx") is None and named_index("L20x") is None
    source = "#define L21 sh[5]\n#define L2m1 (sh[5])\n#define K 0.4\nvoid main() {}\n"
    macros = coefficient_macros(source)
    assert [(m.name, m.index, m.meant, m.line) for m in macros] == [("L21", 5, 7, 1), ("L2m1", 5, 5, 2)]


def test_loops_over_the_coefficients_say_which_they_read() -> None:
    source = HEADER + (
        "void main() {\n"
        "  vec3 e = vec3(0.0);\n"
        "  for (int i = 1; i < 9; ++i) e += sh[i];\n"
        "  for (int j = 0; j <= 3; j++) { e += 2.0 * sh[j]; }\n"
        "  for (int k = 0; k < n(); k++) e += sh[k];\n"
        "  idiff = e;\n"
        "}\n"
    )
    loops = coefficient_loops(source)
    assert [(loop.line, loop.variable, loop.first, loop.last) for loop in loops] == [
        (_line(source, "int i = 1"), "i", 1, 8),
        (_line(source, "int j = 0"), "j", 0, 3),
    ]  # the third's end is not a literal: not read
    assert loops[0].header == "for (int i = 1; i < 9; ++i)" and 0 not in loops[0].reads
