"""What GLSL leaves undefined is a warning on its line saying what a GPU may do, not a
failure (grader.source.undefined, and for pow grader.source.zeros); correct shaders
written in unusual but defined ways get no such warning.  Fresh cases, written as students write them."""

from __future__ import annotations

from pathlib import Path

import pytest

from grader.config import GradeConfig

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)
CORRECT = (CORPUS / "correct_int_literals.vert").read_text(encoding="utf-8")
ANCHOR = "  idiff = kdiff * e;"
CODES = ("undefined_pow", "index_out_of_range", "uninitialized_read")


def edited(old: str, new: str, helper: str = "") -> str:
    assert old in CORRECT
    return CORRECT.replace(old, new).replace("void main(void)", f"{helper}void main(void)")


def line_of(text: str, needle: str) -> int:
    return next(k for k, line in enumerate(text.split("\n"), start=1) if needle in line)


# (shader, the code, the text on the line it must name)
WARNED = {
    "pow-of-z": (edited("k3 * sh[6] * z * z", "k3 * sh[6] * pow(z, 2.0)"), "undefined_pow", "pow(z, 2.0)"),
    "pow-in-a-helper": (
        edited("(x * x - y * y)", "(sq(x) - sq(y))", "float sq(float t)\n{\n  return pow(t, 2.0);\n}\n"),
        "undefined_pow",
        "pow(t, 2.0)",
    ),
    "index-from-a-local": (
        edited("k4 * sh[0]", "k4 * sh[first - 12]").replace(
            "  float x = n.x;", "  int first = 22;\n  float x = n.x;"
        ),
        "index_out_of_range",
        "sh[first - 12]",
    ),
    "loop-one-past-the-end": (
        edited(
            ANCHOR,
            "  vec3 extra = vec3(0.0);\n  for (int b = 1; b <= 10; b++) {\n    extra += 0.0 * sh[b];\n  }\n"
            "  idiff = kdiff * (e + extra);",
        ),
        "index_out_of_range",
        "0.0 * sh[b]",
    ),
    "set-only-in-an-if": (
        edited(ANCHOR, "  float boost;\n  if (z > 5.0) boost = 0.0;\n  idiff = kdiff * e + boost * 0.0;"),
        "uninitialized_read",
        "boost * 0.0",
    ),
    "set-only-in-a-loop": (
        edited(
            ANCHOR,
            "  vec3 last;\n  for (int i = 0; i < int(z); ++i) last = e;\n  idiff = kdiff * e + 0.0 * last;",
        ),
        "uninitialized_read",
        "0.0 * last",
    ),
    "switch-without-default": (
        edited(
            ANCHOR,
            "  float gain;\n  switch (int(z * 2.0)) {\n  case 0: gain = 1.0; break;\n"
            "  case 1: gain = 1.0; break;\n  }\n"
            "  idiff = kdiff * e * (gain * 0.0 + 1.0);",
        ),
        "uninitialized_read",
        "(gain * 0.0",
    ),
    "counted-loop-fills-two-of-three": (
        edited(
            ANCHOR,
            "  vec3 lit;\n  for (int c = 0; c < 2; c++) { lit[c] = e[c]; }\n  idiff = kdiff * lit;",
        ),
        "uninitialized_read",
        "idiff = kdiff * lit;",
    ),
    # a struct returned whole with one field never set: that field is undefined
    "struct-with-a-field-left-unset": (
        edited(
            ANCHOR,
            "  idiff = kdiff * mixed(e).base;",
            "struct Shade\n{\n  vec3 base;\n  vec3 gain;\n};\n"
            "Shade mixed(vec3 irr)\n{\n  Shade s;\n  s.base = irr;\n  return s;\n}\n",
        ),
        "uninitialized_read",
        "return s;",
    ),
    # a field set only under an if, then read
    "struct-field-set-only-in-an-if": (
        edited(
            ANCHOR,
            "  Shade s;\n  s.base = kdiff * e;\n  if (z > 5.0) s.gain = vec3(0.0);\n"
            "  idiff = s.base + 0.0 * s.gain;",
            "struct Shade\n{\n  vec3 base;\n  vec3 gain;\n};\n",
        ),
        "uninitialized_read",
        "0.0 * s.gain",
    ),
}

# An uninitialised value the output is made from, where the grade fails because of it:
# the error, on the declaration's line (grader.diagnosis.undefined_start).
NEVER_SET = edited(
    ANCHOR, "  vec3 lit;\n  for (int c = 3; c < 3; ++c)\n    lit[c] = e[c];\n  idiff = kdiff * lit;"
)


@pytest.mark.parametrize("name", sorted(WARNED))
def test_undefined_behaviour_warns_on_its_line(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    text, code, needle = WARNED[name]
    report = engine.grade(text.encode(), f"{name}.vert", CONFIG).report
    found = [d for d in report.diagnoses if d.code == code]
    assert found, report.codes
    assert found[0].severity == "warning" and found[0].line == line_of(text, needle), found[0].message
    assert "GPU" in found[0].message and "GPU" in found[0].message_ja
    assert not any(
        d.code == code for d in report.diagnoses[1:] if d.line != found[0].line and d is not found[0]
    )


def test_an_uninitialised_value_that_fails_the_grade_is_its_error(engine) -> None:  # type: ignore[no-untyped-def]
    """A counted loop that never runs leaves `lit` undefined; the driver's output then
    follows no coefficient, and "read them from sh" would send the student after
    constants the program does not have: the undefined read is the error."""
    report = engine.grade(NEVER_SET.encode(), "never-set.vert", CONFIG).report
    errors = [d for d in report.diagnoses if d.severity == "error"]
    assert not report.passed and [d.code for d in errors] == ["uninitialized_read"], report.codes
    assert errors[0].line == line_of(NEVER_SET, "vec3 lit;")
    assert errors[0].lines[1] == line_of(NEVER_SET, "idiff = kdiff * lit;")
    assert "GPU" in errors[0].message and "GPU" in errors[0].message_ja
    assert errors[0].detail["folded"], "the whole-output finding it explains is folded in"


def test_a_warning_is_not_a_failure(engine) -> None:  # type: ignore[no-untyped-def]
    text, _, _ = WARNED["pow-of-z"]
    report = engine.grade(text.encode(), "pow.vert", CONFIG).report
    assert report.passed is True and report.score == 100


DEFINED = {
    "pow-of-a-clamped-base": edited(
        "k3 * sh[6] * z * z", "k3 * sh[6] * (pow(max(z, 0.0), 2.0) + pow(max(-z, 0.0), 2.0))"
    ),
    # not provably >= 0 from the text, but never negative on a vertex: the values decide
    "pow-of-a-shifted-base": edited("k3 * sh[6] * z * z", "k3 * sh[6] * (pow(z + 2.0, 2.0) - 4.0 * z - 4.0)"),
    "pow-of-a-square": edited("k3 * sh[6] * z * z", "k3 * sh[6] * pow(z * z, 1.0)"),
    "pow-of-abs-in-a-local": edited("k3 * sh[6] * z * z", "k3 * sh[6] * pow(az, 2.0)").replace(
        "  float z = n.z;", "  float z = n.z;\n  float az = abs(z);"
    ),
    "indices-in-range": edited(
        ANCHOR,
        "  vec3 s = vec3(0.0);\n  int last = 9;\n  for (int i = 0; i < 10; ++i) s += 0.0 * sh[i];\n"
        "  idiff = kdiff * (e + s + 0.0 * sh[last]);",
    ),
    "declared-then-set-in-both-branches": edited(
        ANCHOR, "  vec3 c;\n  if (z > 0.0) { c = kdiff * e; } else { c = e * kdiff; }\n  idiff = c;"
    ),
    "declared-then-set-by-out-parameter": edited(
        ANCHOR,
        "  vec3 c;\n  shade(e, c);\n  idiff = c;",
        "void shade(vec3 irr, out vec3 result)\n{\n  result = kdiff * irr;\n}\n",
    ),
    "declared-then-set-in-every-case": edited(
        ANCHOR,
        "  float g;\n  switch (int(z > 0.0)) {\n  case 1: g = 1.0; break;\n  default: g = 1.0; break;\n  }\n"
        "  idiff = kdiff * e * g;",
    ),
    "set-in-a-do-loop": edited(
        ANCHOR, "  vec3 c;\n  int k = 0;\n  do { c = kdiff * e; k++; } while (k < 2);\n  idiff = c;"
    ),
    "early-return-before-the-read": edited(
        ANCHOR,
        "  float g;\n  gl_Position = mc * pv;\n  idiff = kdiff * e;\n  if (z > 2.0) return;\n"
        "  g = 1.0;\n  idiff *= g;",
    ),
    # a counted loop with literal bounds surely runs, and its counter covers every component
    "filled-per-channel-by-a-counted-loop": edited(
        ANCHOR,
        "  vec3 lit;\n  for (int c = 0; c <= 2; ++c) {\n    lit[c] = kdiff[c] * e[c];\n  }\n  idiff = lit;",
    ),
    "filled-by-a-loop-counting-down": edited(
        ANCHOR,
        "  vec4 lit;\n  for (int c = 3; c >= 0; c--)\n    lit[c] = c == 3 ? 1.0 : e[c];\n"
        "  idiff = kdiff * lit.rgb;",
    ),
    "filled-by-a-loop-over-a-declared-counter": edited(
        ANCHOR,
        "  vec3 lit;\n  int c;\n  for (c = 0; c < 3; c += 1) lit[c] = kdiff[c] * e[c];\n  idiff = lit;",
    ),
    "whole-value-set-inside-a-counted-loop": edited(
        ANCHOR, "  vec3 lit;\n  for (int pass = 0; pass < 2; pass++) lit = kdiff * e;\n  idiff = lit;"
    ),
    "filled-component-by-component": edited(
        ANCHOR,
        "  vec3 lit;\n  lit.r = kdiff.r * e.r;\n  lit.g = kdiff.g * e.g;\n"
        "  lit[2] = kdiff.b * e.b;\n  idiff = lit;",
    ),
    # a struct filled field by field on straight lines, then returned or read whole
    "struct-filled-field-by-field-then-returned": edited(
        ANCHOR,
        "  idiff = mixed(e).base * mixed(e).gain;",
        "struct Shade\n{\n  vec3 base;\n  vec3 gain;\n};\n"
        "Shade mixed(vec3 irr)\n{\n  Shade s;\n  s.gain = kdiff;\n  s.base = irr;\n  return s;\n}\n",
    ),
    "struct-field-read-after-it-is-set": edited(
        ANCHOR,
        "  Shade s;\n  s.base = e;\n  s.gain = kdiff * s.base;\n  idiff = s.gain;",
        "struct Shade\n{\n  vec3 base;\n  vec3 gain;\n};\n",
    ),
}


@pytest.mark.parametrize("name", sorted(DEFINED))
def test_correct_unusual_shaders_get_no_wrong_warning(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    report = engine.grade(DEFINED[name].encode(), f"{name}.vert", CONFIG).report
    assert report.passed is True and report.score == 100, report.codes
    assert not set(CODES) & set(report.codes), [d.message for d in report.diagnoses]
    assert not any("uninitialized" in d.message for d in report.diagnoses)
