"""Compile and portability advice, measured against the real Mesa compiler.

Each case is a mistake a student makes, compiled by the driver; the explanation must
recognise the driver's own text and say it in Japanese.
"""

from __future__ import annotations

import pytest

from grader.config import GradeConfig
from grader.gpu.context import compile_stage, uncached
from grader.reference.catalog import load_scene
from grader.source.compile_hints import EXPLANATIONS, explain, header_advice, portability_warnings

REFERENCE = load_scene("ggsample10").read_shader("reference.vert")
LAST = "  idiff = kdiff * e;"
CONFIG = GradeConfig(images=False, strict_compiler=False)


def _before_last(line: str) -> str:
    return REFERENCE.replace(LAST, line + "\n" + LAST)


MISTAKES = {
    "missing ;": REFERENCE.replace("vec3 n = normalize((mg * nv).xyz);", "vec3 n = normalize((mg * nv).xyz)"),
    "vec4 into vec3": REFERENCE.replace("vec3 n = normalize((mg * nv).xyz);", "vec3 n = mg * nv;"),
    "HLSL saturate": _before_last("  vec3 q = saturate(e);"),
    "dot arguments": _before_last("  float q = dot(n, 1.0);"),
    "no .w": _before_last("  float q = n.w;"),
    "write an input": _before_last("  nv = vec4(1.0);"),
    "sh[10]": _before_last("  vec3 q = sh[10];"),
    "redeclared": _before_last("  vec3 n = vec3(1.0);"),
    "few components": _before_last("  vec3 q = vec3(1.0, 2.0);"),
    "reserved word": _before_last("  float input = 1.0;"),
    "vec3 + vec4": _before_last("  vec3 q = e + nv;"),
    "mat4 * vec3": _before_last("  vec3 q = (mg * n).xyz;"),
    "x^2": _before_last("  float q = x^2;"),
    "return in main": REFERENCE.replace(LAST, LAST + "\n  return 1.0;"),
    "vector condition": _before_last("  if (e) e = vec3(0.0);"),
    "C-style array": _before_last("  float w[3] = {1.0, 2.0, 3.0};"),
    "const from normal": _before_last("  const float q = x;"),
    "undeclared": _before_last("  float q = w2;"),
    "unfinished": REFERENCE[: REFERENCE.index(LAST)],
    "float3": _before_last("  float3 q = e;"),
    "version 460": REFERENCE.replace("#version 410 core", "#version 460 core"),
    "version late": "// c\n" + REFERENCE.replace("#version 410 core", "") + "\n#version 410 core\n",
}


@pytest.mark.parametrize("name", sorted(MISTAKES))
def test_each_mistakes_mesa_message_is_explained_in_japanese(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    with engine.ctx:  # an engine makes its context current only while it grades
        stage = compile_stage("vertex", uncached(MISTAKES[name]))
    assert not stage.ok
    first = next(line for line in stage.log.splitlines() if "error" in line)
    explained = explain(first)
    assert explained is not None, first
    translation, hint = explained
    assert hint.en and hint.ja
    assert any("\u3040" <= c <= "\u30ff" or "\u4e00" <= c <= "\u9fff" for c in translation)


def test_there_are_at_least_twenty_explanations() -> None:
    assert len(EXPLANATIONS) >= 20


def test_missing_version_explains_the_syntax_error(engine) -> None:  # type: ignore[no-untyped-def]
    text = REFERENCE.replace("#version 410 core", "")
    report = engine.grade(text.encode(), "a.vert", CONFIG).report
    assert report.status == "compile_error"
    first = report.diagnoses[0]
    assert first.detail["advice"] == "missing_version"
    assert "#version 410 core" in first.message and "#version 410 core" in first.message_ja
    assert "構文エラー" in first.message_ja


def test_webgl_header_gets_its_own_advice(engine) -> None:  # type: ignore[no-untyped-def]
    text = REFERENCE.replace("#version 410 core", "#version 300 es\nprecision highp float;")
    report = engine.grade(text.encode(), "a.vert", CONFIG).report
    assert report.status == "link_error"
    (link,) = [d for d in report.diagnoses if d.code == "link_error"]
    assert link.detail["advice"] == "es_header" and "WebGL" in link.message and "WebGL" in link.message_ja


def test_old_header_compiles_here_with_macos_warnings(engine) -> None:  # type: ignore[no-untyped-def]
    text = (
        REFERENCE.replace("#version 410 core", "#version 120")
        .replace("layout (location = 0) in", "attribute")
        .replace("layout (location = 1) in", "attribute")
        .replace("out vec3 idiff", "varying vec3 idiff")
    )
    report = engine.grade(text.encode(), "a.vert", CONFIG).report
    assert report.passed
    warnings = [d for d in report.diagnoses if d.code == "portability"]
    lines = text.split("\n")
    assert [d.line for d in warnings] == [1, 9, 16]
    assert "attribute" in lines[8] and "varying" in lines[15]
    assert all("macOS" in d.message and "macOS" in d.message_ja for d in warnings)


def test_template_header_has_no_advice_and_no_warning() -> None:
    assert header_advice(REFERENCE) is None
    assert portability_warnings(REFERENCE) == []
    assert portability_warnings(REFERENCE.replace("410 core", "150 core")) == []


# A statement left open: Mesa reports the next line's first token; the ';' goes above.
UNFINISHED = {
    "const": ("const vec3 kdiff", "const float q = 1.0\nconst vec3 kdiff", "const float q = 1.0"),
    "comment between": (
        "vec3 n = normalize((mg * nv).xyz);",
        "vec3 n = normalize((mg * nv).xyz)\n  // 法線 (the normal)\n",
        "  vec3 n = normalize((mg * nv).xyz)",
    ),
    "local": ("z = n.z;", "z = n.z", "  float x = n.x, y = n.y, z = n.z"),
    "sum": ("sh[2] * z);", "sh[2] * z)", "         + 2.0 * k2 * (sh[3] * x + sh[1] * y + sh[2] * z)"),
}


@pytest.mark.parametrize("name", sorted(UNFINISHED))
def test_a_missing_semicolon_is_pointed_at_the_line_it_belongs_to(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    old, new, open_line = UNFINISHED[name]
    text = REFERENCE.replace(old, new, 1)
    assert text != REFERENCE
    report = engine.grade(text.encode(), "a.vert", CONFIG).report
    first = report.diagnoses[0]
    rows = text.split("\n")
    assert report.status == "compile_error" and first.code == "compile_error"
    assert first.line is not None and rows[first.line - 1] == open_line, (first.line, first.message)
    assert first.lines[1] > first.line  # Mesa's own line stays listed second
    assert f"Line {first.line}, before it" in first.message and f"{first.line} 行目で文が" in first.message_ja


def test_an_error_whose_line_above_is_finished_stays_on_mesas_line(engine) -> None:  # type: ignore[no-untyped-def]
    text = _before_last("  vec3 q = vec3(1.0) vec3(2.0);")  # the line above ends with ';'
    report = engine.grade(text.encode(), "a.vert", CONFIG).report
    first = report.diagnoses[0]
    assert first.code == "compile_error" and first.line is not None
    assert "vec3(1.0) vec3(2.0)" in text.split("\n")[first.line - 1]
    assert "before it, does not end" not in first.message


def test_a_missing_operator_on_a_continued_line_stays_on_that_line(engine) -> None:  # type: ignore[no-untyped-def]
    """`+ 2.0 k2 * (...)` under an unfinished line above: Mesa's "unexpected IDENTIFIER,
    expecting ',' or ';'" (column 8 for the `k2` at 17), but the line does not begin with it."""
    text = REFERENCE.replace("+ 2.0 * k2 *", "+ 2.0 k2 *", 1)
    assert text != REFERENCE
    first = engine.grade(text.encode(), "a.vert", CONFIG).report.diagnoses[0]
    assert first.code == "compile_error" and first.line is not None
    assert "2.0 k2" in text.split("\n")[first.line - 1]


# A bracket left open lines above the `;` Mesa reports ("unexpected ';', expecting ')'"):
# the line the bracket opens on, Mesa's line listed second.
UNCLOSED = {
    "band 2 cross terms": ("x * y + sh[7]", "x * y + (sh[7]", "         + 2.0 * k1 * (sh[4]"),
    "first product": ("k4 * sh[0] - k5", "k4 * (sh[0] - k5", "  vec3 e = k1 * sh[8]"),
    "closing dropped": ("sh[5] * y * z)\n", "sh[5] * y * z\n", "         + 2.0 * k1 * (sh[4]"),
}


@pytest.mark.parametrize("name", sorted(UNCLOSED))
def test_a_bracket_left_open_is_pointed_at_the_line_it_opens_on(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    old, new, opened = UNCLOSED[name]
    text = REFERENCE.replace(old, new, 1)
    assert text != REFERENCE
    report = engine.grade(text.encode(), "a.vert", CONFIG).report
    first = report.diagnoses[0]
    rows = text.split("\n")
    assert report.status == "compile_error" and first.code == "compile_error", first.message
    assert first.line is not None and rows[first.line - 1].startswith(opened), (first.line, first.message)
    assert first.lines[1] > first.line and "is never closed" in first.message
    assert "閉じられていません" in first.message_ja


def test_a_bracket_left_open_on_mesas_own_line_stays_there(engine) -> None:  # type: ignore[no-untyped-def]
    text = REFERENCE.replace("vec3 n = normalize((mg * nv).xyz);", "vec3 n = normalize((mg * nv).xyz;")
    first = engine.grade(text.encode(), "a.vert", CONFIG).report.diagnoses[0]
    assert first.code == "compile_error" and first.line is not None
    assert "normalize((mg * nv).xyz;" in text.split("\n")[first.line - 1]
    assert "is never closed" not in first.message


def test_an_undeclared_name_on_a_continued_line_is_the_main_error(engine) -> None:  # type: ignore[no-untyped-def]
    """Mesa reports the enclosing sums on the statement's first line too ("operands to
    arithmetic operators must be numeric"): the name's own line is the error."""
    text = REFERENCE.replace("sh[1] * y + sh[2] * z", "sh[1] * y + L10 * z", 1)
    report = engine.grade(text.encode(), "a.vert", CONFIG).report
    errors = [d for d in report.diagnoses if d.severity == "error"]
    assert errors[0].line is not None and "L10 * z" in text.split("\n")[errors[0].line - 1]
    assert "L10" in errors[0].message and len(errors) == 1, [d.message for d in errors]
