"""Lines the program proves right are never the main line (grader.diagnosis.proven_right)."""

from __future__ import annotations

import pytest

from grader.diagnosis.proven_right import off_proven_lines, proven_right
from grader.report import Diagnosis

RIGHT = [
    "  vec3 L00 = sh[0];",
    "  vec3 L00 = sh[0], L1m1 = sh[1], L10 = sh[2], L11 = sh[3];  // 係数",
    "vec3 l2m2 = sh[4], L2_m1 = sh[5], l20 = sh[ 6 ];",
    "const float c1 = 0.429043, c2 = 0.511664, c3 = 0.743125, c4 = 0.886227, c5 = 0.247708;",
    "  float k4 = 0.886227;",
    "const float K5 = 0.247708f;",
]
NOT_RIGHT = [
    "  vec3 L2m2 = sh[5];",  # a copy under another coefficient's name
    "  vec3 L00 = sh[0] * 2.0;",
    "  vec3 a = sh[0];",  # a name that says nothing
    "const float c3 = 0.743125, c1 = 0.511664;",  # c1 holds k2's value
    "  float k1 = 0.43;",  # rounded
    "  vec3 e = k4 * sh[0];",
    "  float c2 = 1.0 / 2.0;",
]


@pytest.mark.parametrize("row", RIGHT)
def test_copies_and_constants_under_their_own_names_are_right(row: str) -> None:
    assert proven_right(row)


@pytest.mark.parametrize("row", NOT_RIGHT)
def test_anything_else_is_not_proven(row: str) -> None:
    assert not proven_right(row)


TEXT = "\n".join(["  vec3 L2m2 = sh[4];", "  vec3 cross = k1 * L2m2 * x * y;", "  idiff = e;"])


def _finding(code: str, line: int, lines: tuple[int, ...]) -> Diagnosis:
    return Diagnosis(code, "error", "m", "m", line=line, lines=lines, detail={})


def test_the_next_listed_line_goes_first_and_the_proven_one_stays_listed() -> None:
    (moved,) = off_proven_lines([_finding("term_mismatch", 1, (1, 2))], TEXT)
    assert moved.line == 2 and moved.lines == (2, 1)
    assert moved.detail["proven_right"] == 1
    assert moved.detail["expressions"][0] == {"line": 2, "text": "vec3 cross = k1 * L2m2 * x * y;"}


@pytest.mark.parametrize(
    ("code", "line", "lines"),
    [
        ("term_mismatch", 1, (1,)),  # nothing else listed: the line stays
        ("compile_error", 1, (1, 2)),  # the compiler's line is the compiler's
        ("term_mismatch", 2, (2, 1)),  # the first line is not a proven one
    ],
)
def test_it_moves_nothing_else(code: str, line: int, lines: tuple[int, ...]) -> None:
    finding = _finding(code, line, lines)
    assert off_proven_lines([finding], TEXT) == [finding]
