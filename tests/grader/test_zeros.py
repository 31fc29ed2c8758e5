"""`normalize` of a zero vector and a division by zero, on some vertices, are warnings on
their line (grader.source.zeros, grader.pipelines.zeros), even where a clamp hides them
from the grader's driver; guarded or never-zero ones get no warning, and the usual
shader (normalize of the normal, constant divisors) needs no extra pass at all."""

from __future__ import annotations

from pathlib import Path

import pytest

from grader.config import GradeConfig
from grader.source.syntax import parse
from grader.source.zeros import with_zero_checks, zero_sites

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)
CORRECT = (CORPUS / "correct_int_literals.vert").read_text(encoding="utf-8")
ANCHOR = "  idiff = kdiff * e;"


def before_output(code: str, helper: str = "") -> str:
    return CORRECT.replace(ANCHOR, f"{code}\n{ANCHOR}").replace("void main(void)", f"{helper}void main(void)")


def line_of(text: str, needle: str) -> int:
    return next(k for k, line in enumerate(text.split("\n"), start=1) if needle in line)


ZERO = {
    "divisor-zero-on-the-back": (
        before_output("  float facing = min(1.0 / max(z, 0.0), 1.0);\n  e += 0.0 * facing;"),
        "division_by_zero",
        "1.0 / max(z, 0.0)",
    ),
    "divide-assign-in-a-helper": (
        before_output(
            "  e += 0.0 * ratio(y);",
            "float ratio(float up)\n{\n  float r = 1.0;\n  r /= step(0.0, up);\n  return min(r, 1.0);\n}\n",
        ),
        "division_by_zero",
        "r /= step",
    ),
    "normalize-of-a-difference": (
        before_output("  vec3 dir = normalize(n - n);\n  e += 0.0 * clamp(dir, 0.0, 0.0);"),
        "zero_normalize",
        "normalize(n - n)",
    ),
}

NEVER_ZERO = {
    "guarded-by-if": "  float r = 0.0;\n  if (abs(z) > 1e-6) r = 1.0 / z;\n  e += 0.0 * min(r, 0.0);",
    "guarded-by-ternary": "  float r = z != 0.0 ? 1.0 / z : 0.0;\n  e += 0.0 * min(r, 0.0);",
    "normalize-of-a-shifted-normal": "  vec3 m = normalize(n + vec3(0.0, 0.0, 3.0));\n  e += 0.0 * m;",
    "constant-divisors": "  const float PI = 3.14159265;\n  float k = 1.0 / (4.0 * PI);\n"
    "  e *= k * 4.0 * PI;",
}


@pytest.mark.parametrize("name", sorted(ZERO))
def test_a_zero_met_on_some_vertices_warns_on_its_line(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    text, code, needle = ZERO[name]
    report = engine.grade(text.encode(), f"{name}.vert", CONFIG).report
    assert report.passed is True, report.codes  # hidden here by min/clamp: a warning, not a failure
    (found,) = [d for d in report.diagnoses if d.code == code]
    assert found.severity == "warning" and found.line == line_of(text, needle), found.message
    assert found.detail["vertices"] > 0 and "GPU" in found.message and "GPU" in found.message_ja


@pytest.mark.parametrize("name", sorted(NEVER_ZERO))
def test_guarded_or_never_zero_sites_do_not_warn(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    report = engine.grade(before_output(NEVER_ZERO[name]).encode(), f"{name}.vert", CONFIG).report
    assert report.passed is True and report.score == 100, report.codes
    assert not {"zero_normalize", "division_by_zero"} & set(report.codes)


def test_the_usual_shaders_need_no_extra_pass() -> None:
    for name in ("correct_int_literals.vert", "correct_mw_w0.vert", "correct_helper_function.vert"):
        assert zero_sites((CORPUS / name).read_text(encoding="utf-8")) == [], name


def test_the_variant_wraps_nested_sites_and_moves_no_line() -> None:
    text = before_output("  vec3 q = normalize(n / (x - y));\n  e += 0.0 * clamp(q, 0.0, 0.0);")
    made = with_zero_checks(text)
    assert made is not None
    variant, sites = made
    assert [s.kind for s in sites] == ["normalize", "division"]
    assert "_grader_nz(_grader_dz" not in variant and "_grader_nz(n / _grader_dz((x - y), 1), 0)" in variant
    assert not parse(variant).root_node.has_error
    assert len(variant.split("\n")[: len(text.split("\n"))]) == len(text.split("\n"))
    assert line_of(variant, "_grader_nz(n /") == line_of(text, "normalize(n /")
