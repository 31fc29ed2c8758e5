"""Located by values (grader.values): the statements traced, the library's matcher, the
rule that finds where the error starts, and a grade's main line moved only where that
is decisive (never its code, message or verdict)."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from grader.config import GradeConfig
from grader.values.library import K1, K2, K3, K5, NORMS, WEIGHTS, Basis, Verdict, explain, polynomials
from grader.values.locate import formula, named_as
from grader.values.probes import GIVEN, HOLDER, SELECTOR, UNKNOWN, Statement, probe
from grader.values.rule import error_start

LOCATED = Path(__file__).parent / "located"
CONFIG = GradeConfig(images=False, strict_compiler=False)


@pytest.fixture(scope="module")
def basis() -> Basis:
    rng = np.random.default_rng(7)
    n = rng.normal(size=(64, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    return Basis(rng.uniform(-1, 1, size=(12, 10, 3)), polynomials(n), 0.8)


def _normal(basis: Basis) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    # The polynomials hold y, z, x in columns 1, 2, 3.
    return basis.polys[:, 3], basis.polys[:, 1], basis.polys[:, 2]


def _colour(basis: Basis, per_vertex: np.ndarray, i: int) -> np.ndarray:
    """(F, V, 3): sh[i] times a polynomial of the vertices, in float32 as a shader has it."""
    made = basis.sh[:, i][:, None, :] * per_vertex[None, :, None]
    return made.astype(np.float32).astype(np.float64)


def _scalar(basis: Basis, per_vertex: np.ndarray) -> np.ndarray:
    return np.broadcast_to(per_vertex[None, :, None], (len(basis.sh), len(per_vertex), 1)).copy()


def test_a_term_of_the_formula_is_explained_and_a_wrong_weight_is_not(basis: Basis) -> None:
    x, y, _ = _normal(basis)
    assert explain(basis, _colour(basis, K1 * (x * x - y * y), 8)).explained
    assert explain(basis, _colour(basis, 0.429 * (x * x - y * y), 8)).explained  # three digits
    wrong = explain(basis, _colour(basis, K2 * (x * x - y * y), 8))
    assert not wrong.explained and wrong.kind == "scale"
    dropped = explain(basis, _colour(basis, 2 * 0.51664 * y, 1))  # a digit dropped: 1 % off
    assert not dropped.explained and dropped.kind == "scale"
    placed = explain(basis, _colour(basis, 2 * K1 * x * y, 7))  # L21 on xy
    assert not placed.explained and placed.kind == "placed"


def test_parts_partial_sums_and_the_basis_form_are_explained(basis: Basis) -> None:
    x, y, z = _normal(basis)
    inner = _colour(basis, x * y, 4) + _colour(basis, y * z, 5) + _colour(basis, x * z, 7)
    assert explain(basis, inner).explained  # the inside of 2.0 * k1 * (...)
    band2 = _colour(basis, NORMS[2] * x * y, 4) + _colour(basis, NORMS[4] * (x * x - y * y), 8)
    assert explain(basis, band2).explained  # L Y without the band weight π/4
    assert explain(basis, _colour(basis, K3 * z * z, 6)).explained  # `k3 L20 z²`
    assert explain(basis, _colour(basis, np.full_like(x, K5), 6)).explained  # `k5 L20`, subtracted
    ones = np.ones_like(x)
    assert explain(basis, _colour(basis, ones, 3)).explained  # `vec3 L11 = sh[3];`
    assert explain(basis, _colour(basis, K1 * ones, 8)).explained  # `k1 * sh[8]`
    assert not explain(basis, _colour(basis, K2 * ones, 8)).explained
    whole = 0.8 * sum(_colour(basis, WEIGHTS[i] * basis.polys[:, i], i) for i in range(9))
    assert explain(basis, whole).explained
    flipped = whole - 2 * 0.8 * _colour(basis, WEIGHTS[3] * x, 3)
    assert not explain(basis, flipped).explained


def test_polynomials_constants_and_other_values(basis: Basis) -> None:
    x, y, z = _normal(basis)
    assert explain(basis, _scalar(basis, NORMS[2] * x * z)).explained
    assert explain(basis, _scalar(basis, np.full_like(x, math.sqrt(15 / math.pi)))).explained
    typo = explain(basis, _scalar(basis, np.full_like(x, 0.25 * math.sqrt(3 / math.pi))))
    assert not typo.explained and typo.kind == "constant"
    normal = np.stack([x, y, z], axis=1)[None].repeat(len(basis.sh), axis=0)
    assert explain(basis, normal).explained
    assert not explain(basis, np.sqrt(np.abs(normal) + 1.0)).explained  # not a formula value
    assert explain(basis, np.sqrt(np.abs(normal) + 1.0)).kind == "unfit"


def test_the_formula_in_the_terms_polynomials_is_the_slides(basis: Basis) -> None:
    e = formula(basis.sh, basis.polys)
    x, y, z = _normal(basis)
    c = basis.sh[:, :, None, :]  # (F, 9, 1, 3)
    poly = {"x2-y2": (x * x - y * y)[None, :, None], "z2": (z * z)[None, :, None], "y": y[None, :, None]}
    slide = K1 * c[:, 8] * poly["x2-y2"] + 0.743125 * c[:, 6] * poly["z2"] + 0.886227 * c[:, 0]
    slide = slide - K5 * c[:, 6] + 2 * K2 * c[:, 1] * poly["y"]
    rest = sum(WEIGHTS[i] * c[:, i] * basis.polys[None, :, i, None] for i in (2, 3, 4, 5, 7))
    assert np.allclose(e, slide + rest, atol=1e-5)


def test_names_say_what_they_hold() -> None:
    def says(name: str, label: str) -> bool:
        pattern = named_as(name)
        return pattern is not None and re.fullmatch(pattern, label) is not None

    assert says("nxy", "1 xy") and not says("nxy", "1 xz") and says("z2", "1 z²")
    assert says("N", "(1 x, 1 y, 1 z)") and not says("n", "(1 z, 1 y, 1 x)")
    assert says("Y21", "1.09255 xz") and not says("Y21", "1.09255 xy") and says("Y2m1", "1 yz")
    assert says("L21", "L7 (1 of the formula's)") and not says("L21", "L5 (1 of the formula's)")
    assert named_as("Y1_1") is None and named_as("band2") is None


def _s(number: int, line: int, reads: set[int], output: bool = False) -> Statement:
    return Statement(
        number, number + 1, 1, 3, line, f"v{number}", frozenset(reads), f"v{number}", output, line
    )


_YES, _CONSTANT = Verdict(True, "L0 (1 of the formula's)"), Verdict(True, "constant 0.5")


def test_the_error_starts_where_a_value_reads_only_explained_ones() -> None:
    # a = 0.2443 (wrong) -> Y = a * x (unexplained) -> out
    statements = (_s(0, 5, {GIVEN}), _s(1, 6, {0, GIVEN}), _s(2, 7, {1}, True))
    wrong = Verdict(False, "constant 0.244", "constant")
    verdicts = {0: wrong, 1: Verdict(False, "x", "scale"), 2: Verdict(False, "the output", "shape")}
    found = error_start(statements, verdicts, 2)
    assert found.decisive and found.lines == (5,)
    # a derivation step: a unexplained, read by an explained Y; the sum after it is wrong
    verdicts = {0: wrong, 1: _YES, 2: Verdict(False, "the output", "shape")}
    assert error_start(statements, verdicts, 2).lines == (7,)


def test_a_wrong_factor_ties_with_a_constant_read_only_there() -> None:
    statements = (_s(0, 5, set()), _s(1, 6, {0, GIVEN}), _s(2, 7, {1}, True))
    verdicts = {0: _CONSTANT, 1: Verdict(False, "L8 times 1.19", "scale"), 2: Verdict(False, "out", "shape")}
    found = error_start(statements, verdicts, 2)
    assert not found.decisive and found.why == "tie" and found.lines == (5, 6)
    # proven by another explained reader, the constant is right: the factor is line 6's
    statements = (*statements[:2], _s(2, 7, {0, GIVEN}), _s(3, 8, {1, 2}, True))
    verdicts = {**verdicts, 2: _YES, 3: Verdict(False, "out", "shape")}
    assert error_start(statements, verdicts, 3).lines == (6,)


def test_two_mistakes_an_unknown_read_and_a_missing_term_decide_nothing() -> None:
    statements = (_s(0, 5, {GIVEN}), _s(1, 6, {GIVEN}), _s(2, 7, {0, 1}, True))
    wrong = Verdict(False, "sh[7] with another polynomial", "placed")
    two = error_start(statements, {0: wrong, 1: wrong, 2: Verdict(False, "out", "shape")}, 2)
    assert not two.decisive and two.lines == (5, 6)
    statements = (_s(0, 5, {UNKNOWN}), _s(1, 6, {0}, True))
    assert error_start(statements, {0: wrong, 1: Verdict(False, "out", "shape")}, 1).lines == ()
    statements = (_s(0, 5, {GIVEN}), _s(1, 6, {0}, True))
    missing = error_start(statements, {0: _YES, 1: Verdict(False, "L0", "missing")}, 1)
    assert not missing.decisive and missing.why == "missing"
    unfit = error_start(statements, {0: _YES, 1: Verdict(False, "red only", "unfit")}, 1)
    assert not unfit.decisive and unfit.why == "unfit" and unfit.lines == (6,)


PROGRAM = """#version 410 core
uniform vec3 sh[10];
in vec4 nv;
out vec3 idiff;
const float k4 = 0.886227;
vec3 band(vec3 n)
{
  float y = n.y;
  return 1.023328 * sh[1] * y;
}
void main(void)
{
  vec3 n = normalize(nv.xyz);
  vec3 e = k4 * sh[0];
  for (int i = 0; i < 2; i++)
    e += sh[i];
  vec3 b = band(n);
  idiff = e + b;
}
"""


def test_the_probes_trace_straight_line_statements_and_a_helper_called_once() -> None:
    probed = probe(PROGRAM, "idiff")
    assert probed is not None
    keys = [(s.key, s.line) for s in probed.statements]
    assert keys == [
        ("k4", 5),
        ("n", 13),
        ("e", 14),
        ("n", 17),
        ("y", 8),
        ("band()", 9),
        ("b", 17),
        ("idiff", 18),
    ]
    by_key = {s.key: s for s in probed.statements}
    assert by_key["idiff"].reads == {UNKNOWN, by_key["b"].number}  # e was written in the loop
    assert by_key["b"].reads == {by_key["band()"].number, 1}  # the call and its argument, main's n
    assert probed.statements[3].reads == {1} and probed.statements[3].text == "n"  # the parameter, as passed
    assert probed.output == by_key["idiff"].number and probed.instances == 1 + len(probed.statements)
    # With no capture taken, the program is the student's: main renamed, captures inserted.
    text = re.sub(rf" if \({SELECTOR} == \d+\) {HOLDER} = [^;]*;", "", probed.text)
    text = text.replace(f"vec4 {HOLDER} = vec4(0.0); ", "").replace("_values_main", "main")
    text = re.sub(r"\{ vec3 _values_r = (.*?); return _values_r; \}", r"return \1;", text)
    assert text.split("\nvoid main(void) { main();")[0] == PROGRAM.rstrip("\n") + "\n"


def test_nothing_after_a_conditional_return_or_in_a_loop_is_traced() -> None:
    text = PROGRAM.replace("  float y = n.y;\n", "  if (n.z < 0.0) return vec3(0.0);\n  float y = n.y;\n")
    probed = probe(text, "idiff")
    assert probed is not None
    keys = [s.key for s in probed.statements]
    assert "y" not in keys and "band()" not in keys  # on some vertices only
    by_key = {s.key: s for s in probed.statements}
    assert UNKNOWN in by_key["b"].reads


def test_values_change_no_verdict_code_or_message_and_move_a_wrong_line(engine) -> None:  # type: ignore[no-untyped-def]
    off = GradeConfig(images=False, strict_compiler=False, values=False)
    name = "values_chain_sqrt_typo_l20.vert"
    data = (LOCATED / name).read_bytes()
    on_report, off_report = engine.grade(data, name, CONFIG).report, engine.grade(data, name, off).report
    assert on_report.passed == off_report.passed and on_report.codes == off_report.codes
    assert [f.max_abs_error for f in on_report.frames] == [f.max_abs_error for f in off_report.frames]
    before = next(d for d in off_report.diagnoses if d.severity == "error")
    after = next(d for d in on_report.diagnoses if d.severity == "error")
    assert after.message == before.message and after.code == before.code
    rows = data.decode().split("\n")
    assert "c20 = 0.25 * sqrt(3.0 / PI)" in rows[after.line - 1] and after.line != before.line
    assert after.detail["values"]["moved_from"] == before.line and after.lines[0] == after.line
