"""Lines of the student's own file, found through the preprocessor."""

from __future__ import annotations

from grader.source.lines import (
    alias_lines,
    assignment_lines,
    call_lines,
    code_lines,
    coefficient_lines,
    definition_lines,
)

TEXT = """#version 410 core
#define L22 sh[8]
uniform vec3 sh[10];
out vec3 idiff;
// sh[1] in a comment is not a read
#if 0
vec3 dead = sh[1];
#endif
void main(void)
{
#line 100
  vec3 a = sh[1]
         + L22;
  vec3 c = sh[ 2 ];
  float k2 = 1 / 3;
  idiff = clamp(a + c * c, 0.0, 1.0);
  idiff += vec3(0.0);
  if (idiff == vec3(0.0)) {}
}
"""


def test_coefficients_are_found_through_macros_and_not_in_dead_code() -> None:
    code = code_lines(TEXT)
    assert coefficient_lines(code, 1) == [12]  # not the comment, not #if 0; #line ignored
    assert coefficient_lines(code, 8) == [13]  # where the macro is used
    assert coefficient_lines(code, 2) == [14]


def test_loop_reads_fall_back_to_every_indexed_read() -> None:
    code = code_lines(
        "uniform vec3 sh[10];\nvoid main(){\n vec3 e;\n for (int i = 0; i < 9; i++)\n  e += sh[i];\n}\n"
    )
    assert coefficient_lines(code, 4) == [5]


def test_definitions_assignments_calls_and_aliases() -> None:
    code = code_lines(TEXT)
    assert definition_lines(code, "k2") == [15]
    assert assignment_lines(code, "idiff") == [16, 17]
    assert call_lines(code, "clamp") == [16]
    aliased = code_lines("uniform vec3 sh[10];\nvoid main(){\n vec3 L22 = sh[8];\n vec3 e = L22 * 2.0;\n}\n")
    assert alias_lines(aliased, 8) == [3, 4]


def test_text_the_preprocessor_refuses_is_searched_as_written() -> None:
    code = code_lines("#if\nvec3 a = sh[3];\n")
    assert coefficient_lines(code, 3) == [2]
