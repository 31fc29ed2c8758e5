"""Every shader of the corpus, graded by the real engine, with its expected verdict.

The corpus (tests/grader/corpus/) holds correct answers written in several forms and
one shader for each mistake class; each row says the status, the verdict and the
diagnosis codes the student must see (and codes that must not appear).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pytest

from grader.config import GradeConfig

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)


@dataclass(frozen=True)
class Expected:
    status: str
    passed: bool
    codes: frozenset[str] = frozenset()
    absent: frozenset[str] = frozenset()


def expect(status: str, passed: bool, *codes: str, absent: tuple[str, ...] = ()) -> Expected:
    return Expected(status, passed, frozenset(codes), frozenset(absent))


# Output diagnoses that must not be blamed on a shader whose colours are right.
OUTPUT_CODES = ("scale", "term_mismatch", "ignores_sh", "normal_space", "point_light_term", "clamped")

CASES: dict[str, Expected] = {
    "correct_int_literals.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_helper_function.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_loop_basis.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_slow.vert": expect("graded", True, absent=(*OUTPUT_CODES, "loop_limit")),
    "correct_exact_constants.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_old_header.vert": expect("graded", True, absent=OUTPUT_CODES),
    "removed_uniforms.vert": expect("graded", True, absent=OUTPUT_CODES),
    "compile_xor.vert": expect("compile_error", False, "compile_error"),
    "compile_undeclared_xyz.vert": expect("compile_error", False, "compile_error"),
    "compile_unfinished.vert": expect("compile_error", False, "compile_error"),
    "link_renamed_output.vert": expect("link_error", False, "link_error"),
    "link_wrong_output_type.vert": expect("link_error", False, "link_error"),
    "shadowed_output.vert": expect("graded", False, "output_not_written", absent=("link_error",)),
    "template_unchanged.vert": expect("graded", False, "template_unchanged"),
    "point_light_term.vert": expect("graded", False, "point_light_term"),
    "pasted_constants.vert": expect("graded", False, "ignores_sh"),
    "scale_no_kdiff.vert": expect("graded", False, "scale"),
    "normal_space.vert": expect("graded", False, "normal_space"),
    "uses_sh9.vert": expect("graded", False, "uses_sh9", "term_mismatch"),
    "term_swapped_x_y.vert": expect("graded", False, "term_mismatch"),
    "term_missing_factor2.vert": expect("graded", False, "term_mismatch"),
    "term_k5_sign.vert": expect("graded", False, "term_mismatch"),
    "clamped_output.vert": expect("graded", False, "clamped"),
    "non_finite.vert": expect("graded", False, "non_finite"),
    "position_changed.vert": expect("graded", False, "position_changed", absent=OUTPUT_CODES),
}


def test_every_corpus_file_has_an_expectation() -> None:
    on_disk = {p.name for p in CORPUS.glob("*.vert")} - {"slow_loop.vert"}
    assert on_disk == set(CASES)


@pytest.mark.parametrize("name", sorted(CASES))
def test_corpus_verdict(engine, gl_clean, name: str) -> None:  # type: ignore[no-untyped-def]
    expected = CASES[name]
    report = engine.grade((CORPUS / name).read_bytes(), name, CONFIG).report
    codes = set(report.codes)
    assert report.status == expected.status
    assert report.passed is expected.passed
    assert expected.codes <= codes, f"missing diagnoses; got {sorted(codes)}"
    assert not (expected.absent & codes), f"unexpected diagnoses; got {sorted(codes)}"
    if expected.passed:
        assert report.score == 100.0
        assert all(f.passed for f in report.frames)
    else:
        assert report.score < 100.0
    for d in report.diagnoses:
        assert d.message and d.message_ja, "every diagnosis speaks English and Japanese"


def _report(engine, name: str):  # type: ignore[no-untyped-def]
    return engine.grade((CORPUS / name).read_bytes(), name, CONFIG).report


def _diagnosis(report, code: str):  # type: ignore[no-untyped-def]
    return next(d for d in report.diagnoses if d.code == code)


def test_compile_error_names_the_students_line_and_column(engine) -> None:  # type: ignore[no-untyped-def]
    report = _report(engine, "compile_xor.vert")
    source_lines = (CORPUS / "compile_xor.vert").read_text().split("\n")
    error = _diagnosis(report, "compile_error")
    assert error.line is not None and "x^2" in source_lines[error.line - 1]
    # Mesa's column (1-based) points at the start of the offending expression.
    assert source_lines[error.line - 1][error.column - 1 :].startswith("(x^2")
    assert "XOR" in error.message and "排他的論理和" in error.message_ja
    excerpt = error.detail["excerpt"].splitlines()
    assert excerpt[1].endswith(source_lines[error.line - 1])
    # The caret sits under the column: the gutter "     | " is 7 characters wide.
    assert excerpt[2].index("^") - 7 == error.column - 1


def test_undeclared_xyz_is_reported_once_per_name(engine) -> None:  # type: ignore[no-untyped-def]
    report = _report(engine, "compile_undeclared_xyz.vert")
    errors = [d for d in report.diagnoses if d.code == "compile_error"]
    undeclared = [d for d in errors if "undeclared" in d.message]
    assert sorted(d.message.split("`")[1][0] for d in undeclared) == ["x", "y", "z"]
    assert all("n." in d.message for d in undeclared)


def test_pasted_constants_name_the_environment(engine) -> None:  # type: ignore[no-untyped-def]
    report = _report(engine, "pasted_constants.vert")
    assert _diagnosis(report, "ignores_sh").detail["pasted_set"] == "Grace Cathedral"
    course = [f for f in report.frames if not f.hidden]
    # The pasted set itself is right, every other course set and every hidden set fails.
    assert [f.set for f in course if f.passed] == ["Grace Cathedral"]
    assert not any(f.passed for f in report.frames if f.hidden)


def test_scale_reports_the_factor_of_a_missing_kdiff(engine) -> None:  # type: ignore[no-untyped-def]
    report = _report(engine, "scale_no_kdiff.vert")
    assert _diagnosis(report, "scale").detail["factor"] == pytest.approx(1.25, abs=1e-4)


def test_term_mismatch_names_the_swapped_coefficients(engine) -> None:  # type: ignore[no-untyped-def]
    report = _report(engine, "term_swapped_x_y.vert")
    wrong = {d.detail["coefficient"] for d in report.diagnoses if d.code == "term_mismatch"}
    assert wrong == {1, 3}
    sh3 = next(d for d in report.diagnoses if d.code == "term_mismatch" and d.detail["coefficient"] == 3)
    assert "instead of the x term" in sh3.message


def test_term_mismatch_finds_the_missing_factor_two(engine) -> None:  # type: ignore[no-untyped-def]
    report = _report(engine, "term_missing_factor2.vert")
    wrong = [d for d in report.diagnoses if d.code == "term_mismatch"]
    assert {d.detail["coefficient"] for d in wrong} == {1, 2, 3}
    assert all("factor 2" in d.message for d in wrong)


def test_term_mismatch_finds_the_sign_of_k5(engine) -> None:  # type: ignore[no-untyped-def]
    report = _report(engine, "term_k5_sign.vert")
    (only,) = [d for d in report.diagnoses if d.code == "term_mismatch"]
    assert only.detail["coefficient"] == 6
    assert "k5" in only.message
    # measured constant weight of L20: k3/3 + k5 instead of k3/3 - k5
    assert only.detail["measured"][0] == pytest.approx(0.743125 / 3 + 0.247708, abs=1e-4)


def test_uses_sh9_also_says_sh8_is_unused(engine) -> None:  # type: ignore[no-untyped-def]
    report = _report(engine, "uses_sh9.vert")
    sh8 = [d for d in report.diagnoses if d.code == "term_mismatch" and d.detail["coefficient"] == 8]
    assert sh8 and "not used" in sh8[0].message


def test_non_finite_gives_count_and_first_vertex(engine) -> None:  # type: ignore[no-untyped-def]
    report = _report(engine, "non_finite.vert")
    found = _diagnosis(report, "non_finite")
    assert found.detail["count"] > 0 and found.detail["vertex"] >= 0
    assert all(f.non_finite > 0 and not f.passed for f in report.frames)


def test_position_changed_fails_only_on_positions(engine) -> None:  # type: ignore[no-untyped-def]
    report = _report(engine, "position_changed.vert")
    assert all(f.max_abs_error <= CONFIG.tolerance for f in report.frames)
    assert all(f.position_error > CONFIG.position_tolerance for f in report.frames)
    assert report.score == pytest.approx(90.0)  # everything but the positions part
