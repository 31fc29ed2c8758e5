"""Diagnosis = measurement + reading (issue 19): every error names the expression and
the line that produce it.

tests/grader/located/ holds shaders written for this test, one or more per class of
mistake the measurement alone mislocated (band-1 index mix-ups, terms computed but not
added, a precedence slip, the output assigned before the last terms, a vec4 normal
normalized with w = 1, the reflection vector or pv as the normal, rounded constants, a
channel typo inside a loop, a constant off by a factor, a macro naming the wrong
coefficient, `#line`, a loop that skips sh[0]; `one_of_*`: where the program cannot
decide, every candidate; and the classes the held-out shaders missed, several fresh
cases each: `missing_*` a term never written (the sum it belongs in), `pasted_*` the
coefficients typed in as colours (the table or constants), `uninit_*` a sum started
from an undefined value, `gamma_*` a power of the irradiance that is NaN where it is
negative, `shift_*` every coefficient read one index too far, `precedence_l22_*` and
`precedence_x2_*` a polynomial left outside the coefficient's product; `sum_*` a term
not added, on the sum of the other parts, `passed_*` a vector passed to the helper as
the normal, on the call, `axes_*` one component or the swizzle of the normal wrong, on
the statement that picks it, `clip_*` a clamp at 1 only bright sets reach, `cond_*` a
test of the normal that changes the output on part of the vertices; `define_*` and
`folded_*` a constant wrong where a macro or a folded expression defines it,
`material_*` kdiff changed where it is defined, `loop_*`, `table_*` and `matrix_*`
coefficients paired with the wrong term by a loop, an index table or a matrix entry, `defined_*` a
value defined wrong (a macro, a constant, a table entry, a local alias or product), on its
definition), `values_*` where the statements' values decide (a wrong constant in a
derivation chain, a basis function or product named for another, a term summed twice in a
step; and two where the reader's line must stay: a constant used once with another's
value, two wrong terms), and correct
shaders written differently (helper functions, loops, macros, fractions, three-digit
constants, `#line`).  The first line of each says what the student must see:
`// expect: pass`, or `// expect: CODE @ TEXT`, where CODE is the first error's code
and TEXT is on the line it names (`A || B`: either is right, as for two coefficients
swapped, each on its own line).
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from grader.config import GradeConfig
from grader.report import Diagnosis, GradeReport

LOCATED = Path(__file__).parent / "located"
CONFIG = GradeConfig(images=False, strict_compiler=False)
COLOUR_CODES = frozenset({
    "scale", "term_mismatch", "ignores_sh", "normal_space", "point_light_term", "clamped",
    "channel_mismatch", "normal_vector", "nonlinear", "extra_term", "wrong_output", "template_unchanged",
})  # fmt: skip
_EXPECT = re.compile(r"^// expect: (?:(pass)|(\w+) @ (.+))$")


def _squeezed(text: str) -> str:
    return re.sub(r"\s+", "", text)


def expressions_off_their_lines(d: Diagnosis, source: str) -> list[str]:
    """The expressions an error names that are not written where it says (each must
    start on its line and read on from there as written), and the diagnosis's own line
    when none of its expressions is on it."""
    rows = source.split("\n")
    wrong = []
    named = d.detail.get("expressions", [])
    for e in named:
        line, text = int(e["line"]), _squeezed(e["text"])
        if not 0 < line <= len(rows):
            wrong.append(f"line {line} is not in the file")
            continue
        rest = _squeezed("\n".join(rows[line - 1 :]))
        if not (rest.startswith(text[:1]) or text[: min(12, len(text))] in _squeezed(rows[line - 1])):
            wrong.append(f"{e['text']!r} does not start on line {line}: {rows[line - 1].strip()!r}")
        elif text not in rest:
            wrong.append(f"{e['text']!r} is not written from line {line} on")
    if named and d.line not in {int(e["line"]) for e in named}:
        wrong.append(f"none of {[e['text'] for e in named]} is on the diagnosis's line {d.line}")
    return wrong


# The compiler's own errors point at its line and column (with a caret), not at an expression.
COMPILER_CODES = frozenset({"compile_error", "link_error"})


def errors_off_their_lines(report: GradeReport, source: str) -> list[str]:
    """Every error of a graded report that names no expression, or names one that is not
    written where it says (issue 19: each error on the expression that causes it)."""
    wrong = []
    for d in report.diagnoses:
        if d.severity != "error" or d.code in COMPILER_CODES or d.code == "internal_error":
            continue
        if not d.detail.get("expressions"):
            wrong.append(f"{d.code} names no expression: {d.message}")
        wrong += [f"{d.code}: {w}" for w in expressions_off_their_lines(d, source)]
        if d.lines and d.lines[0] != d.line:
            wrong.append(f"{d.code}: lines {d.lines} do not start with its line {d.line}")
    return wrong


def _cases() -> list[str]:
    return sorted(p.name for p in LOCATED.glob("*.vert"))


def test_the_located_corpus_covers_every_class() -> None:
    names = _cases()
    wrong = [n for n in names if not n.startswith("correct_")]
    assert len(wrong) >= 15 and len(names) - len(wrong) >= 6
    for name in names:
        assert _EXPECT.match((LOCATED / name).read_text(encoding="utf-8").split("\n")[0]), name


@pytest.mark.parametrize("name", _cases())
def test_each_diagnosis_names_the_expression_on_its_line(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    source = (LOCATED / name).read_text(encoding="utf-8")
    match = _EXPECT.match(source.split("\n")[0])
    assert match is not None
    report = engine.grade(source.encode("utf-8"), name, CONFIG).report
    first_line = source.split("\n")[0]
    status = "link_error" if "link_error" in first_line else "graded"
    status = "timeout" if "loop_limit" in first_line else status
    assert report.status == status
    errors = [d for d in report.diagnoses if d.severity == "error"]
    if match.group(1):  # a correct shader written differently: no error of any kind
        assert report.passed, [d.message for d in errors]
        assert not errors and not (set(report.codes) & COLOUR_CODES), report.codes
        return
    code, fragment = match.group(2), match.group(3)
    assert not report.passed
    assert errors and errors[0].code == code, [(d.code, d.message) for d in errors]
    rows = source.split("\n")
    first = errors[0]
    fragments = [_squeezed(f) for f in fragment.split(" || ")]
    assert first.line is not None and any(f in _squeezed(rows[first.line - 1]) for f in fragments), (
        first.line,
        first.message,
    )
    if name.startswith("one_of_"):  # the program cannot decide: every candidate, with its line
        assert first.detail["kind"] == "one_of" and "one of these" in first.message
        assert len(first.detail["expressions"]) >= 2 and len(set(first.lines)) >= 2
    assert errors_off_their_lines(report, source) == []
    for d in errors:
        assert d.lines and d.lines[0] == d.line


HELDOUT = Path(__file__).resolve().parents[2] / "benchmarks" / "heldout"


@pytest.mark.parametrize("name", sorted(p.name for p in HELDOUT.glob("*.vert")))
def test_every_heldout_error_names_the_expression_on_its_line(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    """The held-out shaders (benchmarks/heldout, measured by bench_heldout.py): whatever
    each error is, the expression it names is written on the line it points at."""
    source = (HELDOUT / name).read_text(encoding="utf-8")
    report = engine.grade(source.encode("utf-8"), name, CONFIG).report
    assert report.status != "internal_error", report.diagnoses[-1].message
    assert errors_off_their_lines(report, source) == []


@pytest.mark.parametrize(
    ("name", "advice"),
    [("kdiff_added_to_sum.vert", "kdiff * E(n), not kdiff + E(n)"), ("ambient_added_doubled.vert", "remove")],
)
def test_a_constant_added_beside_a_scale_is_the_main_error(engine, name: str, advice: str) -> None:  # type: ignore[no-untyped-def]
    """With a constant added, the output is no multiple of the expected one: the addition
    comes first, and the scale speaks only of the part that follows the coefficients."""
    report = engine.grade((LOCATED / name).read_bytes(), name, CONFIG).report
    errors = [d for d in report.diagnoses if d.severity == "error"]
    assert [d.code for d in errors[:2]] == ["extra_term", "scale"], [d.code for d in errors]
    assert advice in errors[0].message
    assert errors[1].message.startswith("Apart from the constant added") and "times the expected" not in (
        errors[1].message
    )


@pytest.mark.parametrize(
    ("name", "own"),
    [
        ("value_define_transposed.vert", "K3"),
        ("value_define_k5_typo_helper.vert", "C5"),
        ("value_const_band_int_division.vert", "A1"),
        ("value_const_k2_int_division_fraction.vert", "B1"),
        ("value_local_band2_zero_loop.vert", "a2"),
        ("value_local_float_typo.vert", "c2"),
        ("value_const_helper_transposed.vert", "kB"),
        ("value_const_a1_basis_ternary.vert", "A1"),
        ("define_k2_digit_dropped_helper.vert", "C2"),
        ("define_k3_halved_expression.vert", "W_L20"),
        ("define_k4_sqrt_pi_macro.vert", "K4"),
        ("folded_k3_sqrt_times_pi.vert", "K3"),
        ("folded_k2_pow_doubled.vert", "b1"),
        ("folded_k1_quarter_dropped_local.vert", "c1"),
        ("define_k2_int_division.vert", "HALF_B1"),
        ("define_a2_int_fraction_band2.vert", "A2"),
    ],
)
def test_a_wrong_value_is_named_by_the_programs_own_name(engine, name: str, own: str) -> None:  # type: ignore[no-untyped-def]
    """A constant whose value is wrong where it is defined: the main error is on that
    line and says the program's name for it (in both languages), never a slide name
    (`k2 is 0`) the program does not define."""
    source = (LOCATED / name).read_text(encoding="utf-8")
    report = engine.grade(source.encode("utf-8"), name, CONFIG).report
    first = next(d for d in report.diagnoses if d.severity == "error")
    assert first.line is not None and re.search(
        rf"\b{own}\s*=|#define\s+{own}\b", source.split("\n")[first.line - 1]
    )
    assert re.search(rf"\b{own}\b", first.message) and re.search(rf"\b{own}\b", first.message_ja), (
        first.message
    )
    said = re.match(r"(k[1-5]) (is|has)\b", first.message)
    assert said is None or re.search(rf"\b{said.group(1)}\b", source, re.IGNORECASE), first.message


def test_a_term_read_through_number_macros_is_quoted_as_written(engine) -> None:  # type: ignore[no-untyped-def]
    """`#define K3 0.743125`: the message and the expression quote `K3 * sh[5] * z * z`,
    what the student's line says, not the expanded `0.743125 * sh[5] * z * z`."""
    name = "index_l20_z2_define_helper.vert"
    report = engine.grade((LOCATED / name).read_bytes(), name, CONFIG).report
    first = next(d for d in report.diagnoses if d.severity == "error")
    assert "K3 * sh[5] * z * z" in first.message and "0.743125 * sh[5]" not in first.message, first.message
    assert "K3 * sh[5] * z * z" in first.message_ja
    assert [e["text"] for e in first.detail["expressions"]] == ["K3 * sh[5] * z * z"]


def test_a_band_made_zero_by_a_division_is_one_error(engine) -> None:  # type: ignore[no-untyped-def]
    """`float a2 = 1 / 4 * pi;` is the factor of every band-2 term: L20 measured missing
    beside it follows from it, folded into the one error on a2's line."""
    name = "value_local_band2_zero_loop.vert"
    report = engine.grade((LOCATED / name).read_bytes(), name, CONFIG).report
    errors = [d for d in report.diagnoses if d.severity == "error"]
    assert len(errors) == 1, [d.message for d in errors]
    assert "L20" in errors[0].message and errors[0].message.startswith("a2 is 0")


@pytest.mark.parametrize(
    ("name", "kind"),
    [
        ("loop_literal_index_while_weights.vert", "loop_literal_index"),
        ("loop_literal_index_helper_band2.vert", "loop_literal_index"),
        ("table_order_missing_l10.vert", "index_table"),
        ("table_slide_order_l22_twice.vert", "index_table"),
        ("loop_bands_bound_one.vert", "loop_range"),
        ("loop_bound_constant_n.vert", "loop_range"),
        ("matrix_mat4_yz_reads_l21.vert", "matrix_entry"),
        ("matrix_columns_x_reads_l1m1.vert", "matrix_entry"),
        ("matrix_locals_xz_reads_l2m2.vert", "matrix_entry"),
    ],
)
def test_coefficients_through_a_table_loop_or_matrix_are_one_error(engine, name: str, kind: str) -> None:  # type: ignore[no-untyped-def]
    """Where a loop's run or the matrix decides which coefficient meets which term, the
    deciding expression is the one error (the findings that follow folded in), and no
    cause the program contradicts is stated: no integer division (there is none), no
    "one of these" over the weights."""
    report = engine.grade((LOCATED / name).read_bytes(), name, CONFIG).report
    errors = [d for d in report.diagnoses if d.severity == "error"]
    assert errors[0].detail["kind"] == kind, [(d.code, d.message) for d in errors]
    assert errors[0].detail.get("folded"), errors[0].detail
    for d in errors:
        assert "integer division" not in d.message and "one of these" not in d.message, d.message


@pytest.mark.parametrize("name", ["material_white_local.vert", "material_grey_from_constant.vert"])
def test_a_material_changed_where_it_is_defined_is_named_there(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    """kdiff defined as the measured scale times the assignment's: its definition, and
    never "multiply the irradiance by kdiff" where the program does; where the program
    does not multiply by kdiff, that stays the advice (material_unused_white)."""
    source = (LOCATED / name).read_text(encoding="utf-8")
    report = engine.grade(source.encode("utf-8"), name, CONFIG).report
    first = next(d for d in report.diagnoses if d.severity == "error")
    assert first.line is not None and re.search(r"\bkdiff\s*=", source.split("\n")[first.line - 1])
    assert "multiply the irradiance by kdiff" not in first.message, first.message
    unused = engine.grade((LOCATED / "material_unused_white.vert").read_bytes(), "u.vert", CONFIG).report
    said = next(d for d in unused.diagnoses if d.severity == "error").message
    assert "multiply the irradiance by kdiff" in said, said


_WRITTEN_WHERE_FILLED = sorted(
    (p.name, kind)
    for prefix, kind in (("holder_", "wrong_index"), ("sign_band1_", "band1_sign"), ("weights_", "exchanged"))
    for p in LOCATED.glob(f"{prefix}*.vert")
    if p.name not in ("weights_right_table_l00_added.vert", "weights_switch_one_case.vert")
)


@pytest.mark.parametrize(
    ("name", "kind"), [*_WRITTEN_WHERE_FILLED, ("slot_basis_table_rows_exchanged.vert", "exchanged")]
)
def test_a_slot_filled_wrong_is_one_error_of_its_kind(engine, name: str, kind: str) -> None:  # type: ignore[no-untyped-def]
    """A holder filled from the wrong sh[k], band 1 negated, two table entries or basis
    slots exchanged: one error of that kind, the consequences folded in; band 1 negated
    is never said as "the normal negated" when the program makes the normal right."""
    report = engine.grade((LOCATED / name).read_bytes(), name, CONFIG).report
    errors = [d for d in report.diagnoses if d.severity == "error"]
    assert [d.detail.get("kind") for d in errors] == [kind], [(d.code, d.message) for d in errors]
    assert "normal_vector" not in report.codes or kind != "band1_sign"
