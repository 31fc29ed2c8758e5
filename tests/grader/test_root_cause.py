"""One root cause, one error: what follows from an earlier diagnosis is folded into it.

A loop the driver cut explains the output's numbers (no "output is 6.554e+04 times the
expected value" beside it); a full-width space stops Mesa's lexer (no "file ends inside
a statement" beside the non_ascii error); an initializer that fails to compile leaves
its variable "used uninitialized" (no such warning beside the error).  Written as
students write them: other names, helpers, other loops."""

from __future__ import annotations

from pathlib import Path

import pytest

from grader.config import GradeConfig

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)
CORRECT = (CORPUS / "correct_int_literals.vert").read_text(encoding="utf-8")
ANCHOR = "  idiff = kdiff * e;"


def line_of(text: str, needle: str) -> int:
    return next(k for k, line in enumerate(text.split("\n"), start=1) if needle in line)


def errors(report) -> list[str]:  # type: ignore[no-untyped-def]
    return [d.code for d in report.diagnoses if d.severity == "error"]


CUT = {
    "scaled-by-a-counter": (
        "  float steps = 0.0;\n  while (steps >= 0.0) { steps += 1.0; }\n  idiff = kdiff * e * steps;",
        "while (steps",
    ),
    "summed-in-a-for": (
        "  vec3 total = vec3(0.0);\n  for (int i = 0; i >= 0; i++) { total += e; }\n  idiff = kdiff * total;",
        "for (int i = 0; i >= 0",
    ),
    "do-in-a-helper": ("  idiff = kdiff * e * grow(1.0);", "do {"),
}
GROW = "float grow(float v)\n{\n  do {\n    v *= 1.5;\n  } while (v > 0.0);\n  return v;\n}\n"


@pytest.mark.parametrize("name", sorted(CUT))
def test_a_cut_loop_is_the_only_error(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    code, needle = CUT[name]
    text = CORRECT.replace(ANCHOR, code)
    if "grow" in code:
        text = text.replace("void main(void)", GROW + "void main(void)")
    report = engine.grade(
        text.encode(), f"{name}.vert", GradeConfig(images=False, strict_compiler=False)
    ).report
    assert report.status == "timeout" and errors(report) == ["loop_limit"], report.codes
    assert report.diagnoses[0].line == line_of(text, needle)
    assert "times the expected" not in " ".join(d.message for d in report.diagnoses)


@pytest.mark.parametrize(
    ("old", "new"),
    [
        ("  float y = n.y;", "  float y\u3000= n.y;"),  # a full-width space
        ("  gl_Position = mc * pv;", "  gl_Position = mc * pv;\u3000"),  # at the end of a line
        ("k5 = 0.247708;", "k5 = 0.247708\uff1b"),  # a full-width semicolon
    ],
    ids=["space-inside", "space-at-end", "full-width-semicolon"],
)
def test_a_full_width_character_is_one_error(engine, old: str, new: str) -> None:  # type: ignore[no-untyped-def]
    text = CORRECT.replace(old, new)
    report = engine.grade(text.encode(), "wide.vert", CONFIG).report
    assert report.status == "compile_error"
    assert errors(report) == ["non_ascii"], [d.message for d in report.diagnoses]
    wide = next(c for c in new if ord(c) > 127)
    assert report.diagnoses[0].line == line_of(text, wide)
    said = " ".join(d.message + d.message_ja for d in report.diagnoses)
    assert "file ends" not in said and "ファイルが終わって" not in said


def test_a_missing_semicolon_says_the_file_ends_once_in_each_language(engine) -> None:  # type: ignore[no-untyped-def]
    report = engine.grade((CORPUS / "compile_unfinished.vert").read_bytes(), "u.vert", CONFIG).report
    (error,) = [d for d in report.diagnoses if d.severity == "error"]
    assert error.message.count("file ends") == 1
    assert error.message_ja.count("ファイルが終わって") == 1 and "';'" in error.message_ja


@pytest.mark.parametrize(
    ("old", "new", "needle"),
    [
        ("(x * x - y * y)", "(x ^ 2 - y ^ 2)", "(x ^ 2"),
        ("k3 * sh[6] * z * z", "k3 * sh[6] * z ^ 2", "z ^ 2"),
    ],
    ids=["band-2-xor", "z-squared-xor"],
)
def test_a_failed_initializer_does_not_also_warn_uninitialized(
    engine, old: str, new: str, needle: str
) -> None:  # type: ignore[no-untyped-def]
    text = CORRECT.replace(old, new)
    report = engine.grade(text.encode(), "xor.vert", CONFIG).report
    assert report.status == "compile_error" and errors(report) == ["compile_error"]
    assert report.diagnoses[0].line == line_of(text, needle) and "XOR" in report.diagnoses[0].message
    assert not any("uninitialized" in d.message for d in report.diagnoses), report.codes


def test_an_uninitialized_variable_of_its_own_still_warns_beside_another_error(engine) -> None:  # type: ignore[no-untyped-def]
    """Only the warning that follows from the error is folded: a variable that is never
    given a value, beside an unrelated error, is still reported."""
    text = CORRECT.replace(ANCHOR, "  vec3 tint;\n  idiff = kdiff * e * tint;\n  float q = 2 ^ 1.0;")
    report = engine.grade(text.encode(), "two.vert", CONFIG).report
    assert report.status == "compile_error"
    warned = [d for d in report.diagnoses if "uninitialized" in d.message]
    assert warned and warned[0].line == line_of(text, "idiff = kdiff * e * tint")
