"""`#line` cannot move a diagnosis outside the student's file (issue 11, item 10)."""

from __future__ import annotations

from pathlib import Path

import pytest

from grader.config import GradeConfig

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)
CORRECT = (CORPUS / "correct_int_literals.vert").read_text(encoding="utf-8")


def line_of(text: str, needle: str) -> int:
    return next(k for k, line in enumerate(text.split("\n"), start=1) if needle in line)


@pytest.mark.parametrize("directive", ["#line 4294967295", "#line 0", "  #  line 7 3", "#line 2147483647 9"])
def test_a_compile_error_after_line_directives_names_the_files_own_line(engine, directive: str) -> None:  # type: ignore[no-untyped-def]
    text = CORRECT.replace("  float x = n.x;", f"{directive}\n  float x = n.q;")
    report = engine.grade(text.encode(), "line.vert", CONFIG).report
    assert report.status == "compile_error"
    errors = [d for d in report.diagnoses if d.code == "compile_error"]
    assert errors and errors[0].line == line_of(text, "n.q")
    count = len(text.split("\n"))
    assert all(d.line is None or 1 <= d.line <= count for d in report.diagnoses)
    warning = next(d for d in report.diagnoses if d.code == "source_warning" and "#line" in d.message)
    assert warning.line == line_of(text, directive.strip()) and "#line" in warning.message_ja


def test_a_correct_shader_with_a_line_directive_passes(engine) -> None:  # type: ignore[no-untyped-def]
    text = CORRECT.replace("void main(void)", "#line 4294967295\nvoid main(void)")
    report = engine.grade(text.encode(), "line.vert", CONFIG).report
    assert report.status == "graded" and report.passed
