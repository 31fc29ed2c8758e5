"""Every shader of the corpus, graded by the real engine, with its expected verdict.

The corpus (tests/grader/corpus/) holds correct answers written in several forms and
one shader for each mistake class; each row says the status, the verdict and the
diagnosis codes the student must see (and codes that must not appear).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path

import pytest

from grader.config import GradeConfig
from grader.diagnosis.normal_vector import DIRECTION_MATCH
from grader.diagnosis.transfer import POLYNOMIAL_MATCH
from tests.grader.test_diagnosis_located import errors_off_their_lines

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)


@dataclass(frozen=True)
class Expected:
    status: str
    passed: bool
    codes: frozenset[str] = frozenset()
    absent: frozenset[str] = frozenset()
    phrase: str = ""  # the first expected diagnosis's message must contain it
    line_has: str = ""  # and its `line` must be a line of the file containing this


def expect(
    status: str, passed: bool, *codes: str, absent: tuple[str, ...] = (), phrase: str = "", line_has: str = ""
) -> Expected:
    return Expected(status, passed, frozenset(codes), frozenset(absent), phrase, line_has)


def mistake(code: str, phrase: str, line_has: str, *more: str, absent: tuple[str, ...] = ()) -> Expected:
    """A graded, failing shader whose diagnosis `code` says `phrase` on a line with `line_has`."""
    return Expected("graded", False, frozenset((code, *more)), frozenset(absent), phrase, line_has)


# Diagnoses that say what is wrong with the colours: never for a shader whose colours are right.
SEMANTIC_CODES = (
    "scale", "term_mismatch", "ignores_sh", "normal_space", "point_light_term", "clamped",
    "channel_mismatch", "normal_vector", "nonlinear", "extra_term", "wrong_output", "template_unchanged",
)  # fmt: skip
OUTPUT_CODES = SEMANTIC_CODES
FIRST_CODE = {}  # filled below: the code whose phrase and line are checked

# The corpus before the measured diagnosis (issue 10 added the rest).
ORIGINAL = frozenset({
    "correct_int_literals.vert", "correct_helper_function.vert", "correct_loop_basis.vert",
    "correct_exact_constants.vert", "correct_old_header.vert", "removed_uniforms.vert", "compile_xor.vert",
    "compile_undeclared_xyz.vert", "compile_unfinished.vert", "link_renamed_output.vert",
    "link_wrong_output_type.vert", "template_unchanged.vert", "point_light_term.vert",
    "pasted_constants.vert", "scale_no_kdiff.vert", "normal_space.vert", "uses_sh9.vert",
    "term_swapped_x_y.vert", "term_missing_factor2.vert", "term_k5_sign.vert", "clamped_output.vert",
    "non_finite.vert", "position_changed.vert",
})  # fmt: skip

CASES: dict[str, Expected] = {
    "correct_int_literals.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_helper_function.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_loop_basis.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_slow.vert": expect("graded", True, absent=(*OUTPUT_CODES, "loop_limit")),
    "correct_exact_constants.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_old_header.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_macros.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_per_channel.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_matrix_form.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_mw_w0.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_clamp_high.vert": expect("graded", True, absent=OUTPUT_CODES),
    "removed_uniforms.vert": expect("graded", True, absent=OUTPUT_CODES),
    "compile_xor.vert": expect("compile_error", False, "compile_error"),
    "compile_undeclared_xyz.vert": expect("compile_error", False, "compile_error"),
    "compile_unfinished.vert": expect("compile_error", False, "compile_error"),
    "link_renamed_output.vert": expect("link_error", False, "link_error"),
    "link_wrong_output_type.vert": expect("link_error", False, "link_error"),
    "shadowed_output.vert": expect(
        "graded", False, "output_not_written", absent=("link_error",), line_has="vec3 idiff ="
    ),
    "template_unchanged.vert": mistake("template_unchanged", "template", "idiff ="),
    "point_light_term.vert": mistake("point_light_term", "cosine", "dot(n, l)"),
    "pasted_constants.vert": mistake("ignores_sh", "Grace Cathedral", "L0 = vec3("),
    "scale_no_kdiff.vert": mistake("scale", "1/kdiff", "idiff ="),
    "scale_kdiff_twice.vert": mistake("scale", "kdiff is multiplied twice", "kdiff"),
    "normal_space.vert": mistake("normal_space", "model-space normal", "nv"),
    "normal_model_nv.vert": mistake("normal_space", "model-space normal", "nv.xyz"),
    "uses_sh9.vert": mistake("uses_sh9", "sh[9] is not a coefficient", "sh[9]", "term_mismatch"),
    # every index one too far: reading sh[9] follows from the shift and is said in its message
    "term_one_based.vert": mistake("term_mismatch", "one index off", "sh[", absent=("uses_sh9",)),
    "term_swapped_x_y.vert": mistake("term_mismatch", "L1-1 and L11 are swapped", "sh[1] * x"),
    "term_missing_factor2.vert": mistake("term_mismatch", "factor 2", "k2"),
    "term_k5_sign.vert": mistake("term_mismatch", "−k5·L20 has the wrong sign", "k5 * sh[6]"),
    "term_k5_missing.vert": mistake("term_mismatch", "The term −k5·L20 is missing", "sh[6]"),
    "term_l21_l2m1_swapped.vert": mistake(
        "term_mismatch", "sh[5] drives xz and sh[7] drives yz", "sh[5] * x * z"
    ),
    "term_macro_swap.vert": mistake("term_mismatch", "L1-1 and L10 are swapped", "L10 * y"),
    "term_l22_forgotten.vert": mistake("term_mismatch", "k1·L22·(x²−y²) is missing", "sh["),
    "term_l22_plus.vert": mistake("term_mismatch", "sh[8] (L22)", "x * x + y * y"),
    "term_int_div_k1.vert": mistake("term_mismatch", "k1 is 0: every term", "(1 / 4)"),
    "term_int_div_k2.vert": mistake("term_mismatch", "integer division", "1 / 2"),
    "term_k2_typo.vert": mistake("term_mismatch", "k2 is 0.591664 instead of 0.511664", "0.591664"),
    "term_sign_l1m1.vert": mistake("term_mismatch", "sign of the term 2·k2·L1-1·y", "- sh[1] * y"),
    "chan_bgr_swizzle.vert": mistake("channel_mismatch", "red and blue channels are swapped", ".bgr"),
    "chan_red_only.vert": mistake("channel_mismatch", "from the red components", "sh[8].r"),
    "chan_one_term_bgr.vert": mistake("channel_mismatch", "for sh[3] (L11)", "sh[3].bgr"),
    "chan_grey.vert": mistake("channel_mismatch", "grey value 0.299·red", "float lum = dot("),
    "chan_green_lost.vert": mistake("channel_mismatch", "green channel is computed from the red", "e.r, e.r"),
    "normal_vec4_normalize.vert": mistake("normal_vector", "length 0.71", "normalize(mg * nv)"),
    "normal_light_vector.vert": mistake("normal_vector", "light vector", "l.x"),
    "normal_mw_w1.vert": mistake("normal_vector", "mw's translation", "mw * nv"),
    "normal_transpose.vert": mistake("normal_vector", "transpose", "nv * mg"),
    "normal_yz_swapped.vert": mistake("normal_vector", "axes are permuted", "y = n.z"),
    "normal_negated.vert": mistake("normal_vector", "negated", "-normalize"),
    "clamped_output.vert": mistake("clamped", "clamped at zero", "max("),
    "nl_max_zero_vec.vert": mistake("clamped", "clamped at zero", "max("),
    "nl_clamp01.vert": mistake("nonlinear", "clamped to [0, 1]", "clamp("),
    "nl_gamma.vert": mistake("nonlinear", "gamma correction", "pow("),
    "nl_abs.vert": mistake("nonlinear", "absolute value", "abs("),
    "nl_normalize.vert": mistake("nonlinear", "normalized as a vector", "normalize(e)"),
    "nl_reinhard.vert": mistake("nonlinear", "not linear in the coefficients", "idiff ="),
    # sqrt of the irradiance: NaN where it is negative, which follows from the square root
    "nl_sqrt.vert": mistake("nonlinear", "square root", "sqrt(", absent=("non_finite",)),
    "extra_lambert_added.vert": mistake("extra_term", "Lambert term", "dot(n, l)"),
    "extra_ambient.vert": mistake("extra_term", "adds a constant (0.1, 0.1, 0.1)", "kamb +"),
    # Held out: written before the diagnosis was finished and graded once as it stood
    # (docs/grading.md gives that first run's rates); expectations are a careful instructor's.
    "correct_ho_dot.vert": expect("graded", True, absent=OUTPUT_CODES),
    "correct_ho_terms.vert": expect("graded", True, absent=OUTPUT_CODES),
    "ho_ambient_in_e.vert": mistake("extra_term", "adds a constant (0.04, 0.04, 0.04)", "E += vec3(0.05)"),
    "ho_clamp_before_kdiff.vert": mistake("nonlinear", "clamped to [0, 1] (before kdiff)", "clamp(E"),
    "ho_green_blue.vert": mistake("channel_mismatch", "green and blue channels are swapped", ".rbg"),
    "ho_k3_int_div.vert": mistake("term_mismatch", "k3·L20·z² is missing", "3 / 4"),
    "ho_l10_l11_swapped.vert": mistake("term_mismatch", "L10 and L11 are swapped", "sh[3] * nz"),
    "ho_lambert_added_white.vert": mistake("extra_term", "Lambert term", "dot(N, L)"),
    "ho_loop_basis_xy_half.vert": mistake("term_mismatch", "factor 2 of the term 2·k1·L2-2·xy", "Y[4]"),
    "ho_no_kdiff.vert": mistake("scale", "1/kdiff", "idiff = E"),
    "ho_normal_mc.vert": mistake("normal_vector", "through the projection", "mc * nv"),
    "ho_rgb_rotated.vert": mistake("channel_mismatch", "red takes green", ".gbr"),
    "ho_squared.vert": mistake("nonlinear", "raised to the power 2", "E * E"),
    "ho_vec4_normal.vert": mistake("normal_vector", "length 0.71", "normalize(mg * nv)"),
    "ho_x_negated.vert": mistake("normal_vector", "vec3(-n.x, n.y, n.z)", "-N.x"),
    "non_finite.vert": expect("graded", False, "non_finite"),
    "position_changed.vert": expect(
        "graded", False, "position_changed", absent=OUTPUT_CODES, phrase="gl_Position", line_has="gl_Position"
    ),
}
FIRST_CODE.update({
    name: min(e.codes - {"uses_sh9"} or e.codes) if len(e.codes) > 1 else next(iter(e.codes))
    for name, e in CASES.items() if e.codes
})  # fmt: skip
FIRST_CODE["uses_sh9.vert"] = "uses_sh9"
FIRST_CODE["term_one_based.vert"] = "term_mismatch"


def test_every_corpus_file_has_an_expectation() -> None:
    on_disk = {p.name for p in CORPUS.glob("*.vert")} - {"slow_loop.vert"}
    assert len([n for n in CASES if n not in ORIGINAL]) >= 30  # new shaders of issue 10
    assert on_disk == set(CASES)


@pytest.mark.parametrize("name", sorted(CASES))
def test_corpus_verdict(engine, name: str) -> None:  # type: ignore[no-untyped-def]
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
    if expected.phrase:
        named = next(d for d in report.diagnoses if d.code == FIRST_CODE[name])
        assert expected.phrase in named.message, named.message
        lines = (CORPUS / name).read_text(encoding="utf-8").split("\n")
        assert named.line is not None and expected.line_has in lines[named.line - 1], (
            named.line,
            named.lines,
        )
        assert named.lines[0] == named.line
    source = (CORPUS / name).read_text(encoding="utf-8")
    # every error names the expression it is about, written where it says (issue 19)
    assert errors_off_their_lines(report, source) == []
    for d in report.diagnoses:
        if d.code in SEMANTIC_CODES and d.code != "wrong_output":
            assert d.line is not None, f"{d.code} points at no line"
        if d.code in ("nonlinear", "clamped") and "max_error" in d.detail:
            # a fitted output function reproduces the shader within the grading tolerance
            assert d.detail["max_error"] <= CONFIG.tolerance
        if "direction_error" in d.detail:  # the vector used matches the one named
            assert d.detail["direction_error"] <= DIRECTION_MATCH
        if "fit_residual" in d.detail:  # the transfer map was read from a polynomial fit
            assert d.detail["fit_residual"] <= POLYNOMIAL_MATCH
        if "formula" in d.detail:
            assert d.detail["formula"]["slide"].startswith("E(n) = ") and d.detail["formula"]["terms"]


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
    (swap,) = [d for d in report.diagnoses if d.code == "term_mismatch"]
    assert swap.detail["kind"] == "swapped" and set(swap.detail["coefficients"]) == {1, 3}
    assert "sh[1] drives x and sh[3] drives y" in swap.message
    # The page's formula: the student's weights term by term, the swap as missing and extra.
    terms = {(t["coefficient"], t["term"]): t for t in swap.detail["formula"]["terms"]}
    assert terms[(1, "y")]["status"] == "missing" and terms[(1, "x")]["status"] == "extra"
    assert terms[(1, "x")]["student"] == pytest.approx(2 * 0.511664, abs=1e-4)
    assert terms[(0, "1")]["status"] == "ok"
    assert "L1-1·x" in swap.detail["formula"]["student"]


def test_term_mismatch_finds_the_missing_factor_two(engine) -> None:  # type: ignore[no-untyped-def]
    report = _report(engine, "term_missing_factor2.vert")
    (wrong,) = [d for d in report.diagnoses if d.code == "term_mismatch"]
    # measured as k2 times 0.5; the program says k2 is right and its terms lack the factor 2
    assert wrong.detail["kind"] == "terms_factor" and wrong.detail["constant"] == "k2"
    assert "k2 is right" in wrong.message and "sh[1] * y" in wrong.message
    assert set(wrong.detail["coefficients"]) == {1, 2, 3} and wrong.detail["factor"] == pytest.approx(0.5)
    assert "factor 2" in wrong.message and "係数 2" in wrong.message_ja


def test_term_mismatch_finds_the_sign_of_k5(engine) -> None:  # type: ignore[no-untyped-def]
    report = _report(engine, "term_k5_sign.vert")
    (only,) = [d for d in report.diagnoses if d.code == "term_mismatch"]
    assert only.detail["coefficient"] == 6
    assert "k5" in only.message
    # measured weights of L20 on the slide's polynomials 1 and z²: +k5 instead of −k5, and k3
    assert only.detail["measured"][0] == pytest.approx(0.247708, abs=1e-4)
    assert only.detail["measured"][6] == pytest.approx(0.743125, abs=1e-4)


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


def _grid_obj(path: Path, bend: float) -> Path:
    """A 12 × 12 grid whose normals tilt at most `bend` radians from +z (0: flat)."""
    rows = []
    for i in range(12):
        for j in range(12):
            u, v = i / 11 - 0.5, j / 11 - 0.5
            rows.append(f"v {u:.6f} {v:.6f} 0\nvn {bend * u:.6f} {bend * v:.6f} 1")
    faces = [
        f"f {a}//{a} {a + 1}//{a + 1} {a + 13}//{a + 13}\nf {a}//{a} {a + 13}//{a + 13} {a + 12}//{a + 12}"
        for i in range(11)
        for j in range(11)
        for a in [i * 12 + j + 1]
    ]
    path.write_text("\n".join(rows + faces) + "\n", encoding="utf-8")
    return path


def test_a_flat_mesh_cannot_decide_and_blames_no_term(engine, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    config = replace(CONFIG, mesh=_grid_obj(tmp_path / "flat.obj", 0.0))
    wrong = engine.grade((CORPUS / "term_k5_sign.vert").read_bytes(), "k5.vert", config).report
    assert not wrong.passed
    (only,) = [d for d in wrong.diagnoses if d.code in SEMANTIC_CODES]
    assert only.code == "wrong_output" and only.detail["decidable"] is False
    assert "too few or too alike" in only.message
    right = engine.grade((CORPUS / "correct_int_literals.vert").read_bytes(), "ok.vert", config).report
    assert right.passed and not (set(right.codes) & set(SEMANTIC_CODES))
