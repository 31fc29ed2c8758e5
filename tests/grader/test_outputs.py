"""An output declared but never written is a graded failure on the student's line, never
a link error about transform feedback (the grader's own setup)."""

from __future__ import annotations

from pathlib import Path

import pytest

from grader.config import GradeConfig
from grader.source.outputs import declared_output_line, hiding_declarations

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)
CORRECT = (CORPUS / "correct_int_literals.vert").read_text(encoding="utf-8")
ASSIGN = "  idiff = kdiff * e;"


def line_of(text: str, needle: str) -> int:
    return next(k for k, line in enumerate(text.split("\n"), start=1) if needle in line)


def test_hiding_names_are_found_where_declared_not_where_used() -> None:
    text = (
        "out vec3 idiff;\n"  # 1
        "// vec3 idiff in a comment\n"  # 2
        "void f(in vec3 idiff) { }\n"  # 3
        "void main() {\n"  # 4
        "  g(a, idiff);\n"  # 5: a use, not a declaration
        "  vec3 a, idiff = vec3(0);\n"  # 6
        "  idiff = a;\n"  # 7
        "}\n"
    )
    assert declared_output_line(text, "idiff") == 1
    assert [(h.line, h.kind, h.function) for h in hiding_declarations(text, "idiff")] == [
        (3, "parameter", "f"),
        (6, "local", "main"),
    ]
    assert declared_output_line("vec3 idiff;\nvoid main() { }\n", "idiff") is None


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        (CORRECT.replace(ASSIGN, "  vec3 idiff = kdiff * e;"), "vec3 idiff = kdiff"),
        (CORRECT.replace(ASSIGN, "  vec3 c = kdiff * e, idiff = c;"), "vec3 c = kdiff"),
        (CORRECT.replace("  vec3 n = normalize", "  vec3 idiff;\n  vec3 n = normalize"), "  vec3 idiff;"),
        (CORRECT.replace(ASSIGN, "  { vec3 idiff = kdiff * e; }"), "{ vec3 idiff"),
    ],
    ids=["local", "second-declarator", "declared-early", "inner-block"],
)
def test_a_local_hiding_the_output_is_pointed_at(engine, text: str, needle: str) -> None:  # type: ignore[no-untyped-def]
    report = engine.grade(text.encode(), "hidden.vert", CONFIG).report
    assert report.status == "graded" and not report.passed and report.score == 0
    assert "link_error" not in report.codes
    (error,) = [d for d in report.diagnoses if d.severity == "error"]
    assert error.code == "output_not_written"
    assert error.line == line_of(text, needle)  # the hiding declaration
    assert error.detail["declared_on"] == line_of(text, "out vec3 idiff;")
    assert "hides" in error.message and "隠れて" in error.message_ja
    assert "transform feedback" not in (error.message + error.message_ja).lower()


def test_an_output_never_assigned_points_at_its_declaration(engine) -> None:  # type: ignore[no-untyped-def]
    text = CORRECT.replace(ASSIGN, "")
    report = engine.grade(text.encode(), "unassigned.vert", CONFIG).report
    assert report.status == "graded" and not report.passed
    assert report.codes == ["output_not_written"]
    assert report.diagnoses[0].line == line_of(text, "out vec3 idiff;")


def test_a_parameter_hiding_the_output(engine) -> None:  # type: ignore[no-untyped-def]
    helper = "void shade(vec3 idiff)\n{\n  idiff = vec3(1.0);\n}\n\nvoid main(void)"
    text = CORRECT.replace("void main(void)", helper).replace(ASSIGN, "  shade(kdiff * e);")
    report = engine.grade(text.encode(), "param.vert", CONFIG).report
    assert report.status == "graded" and report.codes[0] == "output_not_written"
    assert report.diagnoses[0].line == line_of(text, "void shade(vec3 idiff)")
    assert "parameter" in report.diagnoses[0].message


def test_unwritten_gl_position_is_a_graded_failure_too(engine) -> None:  # type: ignore[no-untyped-def]
    report = engine.grade(CORRECT.replace("  gl_Position = mc * pv;", "").encode(), "p.vert", CONFIG).report
    assert report.status == "graded" and not report.passed
    assert report.codes == ["output_not_written"] and "gl_Position" in report.diagnoses[0].message


def test_a_renamed_output_is_still_the_link_error_in_the_students_terms(engine) -> None:  # type: ignore[no-untyped-def]
    report = engine.grade(CORRECT.replace("idiff", "diffuse").encode(), "renamed.vert", CONFIG).report
    assert report.status == "link_error" and report.codes == ["link_error"]
    assert "no output" in report.diagnoses[0].message
    assert "transform feedback" not in report.diagnoses[0].message.lower()


def test_a_written_output_with_a_local_of_another_name_passes(engine) -> None:  # type: ignore[no-untyped-def]
    text = CORRECT.replace(ASSIGN, "  vec3 idiff2 = kdiff * e;\n  idiff = idiff2;")
    assert engine.grade(text.encode(), "fine.vert", CONFIG).report.passed
