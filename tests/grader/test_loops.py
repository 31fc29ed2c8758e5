"""Loops the driver cuts short (llvmpipe stops after about 65536 iterations) fail with
`loop_limit` on the student's own line; loops that end are graded as before."""

from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from grader.config import SHADERS_DIR, GradeConfig
from grader.source.loops import find_loops, with_loop_counters, with_loop_sentinel

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)
CORRECT = (CORPUS / "correct_int_literals.vert").read_text(encoding="utf-8")
ANCHOR = "  idiff = kdiff * e;"


def with_code(code: str, before: str = "") -> str:
    """The correct shader with `code` run just before its output is written (and `before`
    inserted above main); `code` adds 1e-30 * w to e, so a w that ends changes nothing."""
    text = CORRECT.replace(ANCHOR, f"{code}\n  e += w * 1e-30;\n{ANCHOR}")
    return text.replace("void main(void)", f"{before}void main(void)")


def line_of(text: str, needle: str) -> int:
    return next(k for k, line in enumerate(text.split("\n"), start=1) if needle in line)


def test_loops_are_found_on_their_lines_outside_comments() -> None:
    text = (
        "void f() {\n"  # 1
        "  // for (;;) in a comment\n"  # 2
        "  for (int i = 0; i < 3; ++i) { }\n"  # 3
        "  do { x++; } while (x < 3);\n"  # 4
        "  do x++; while (x < 9);\n"  # 5
        "  /* while (true) */ while (x > 0) x--;\n"  # 6
        "  while (y) { }\n"  # 7
        "}\n"
    )
    loops = find_loops(text)
    assert [(loop.keyword, loop.line) for loop in loops] == [
        ("for", 3), ("do", 4), ("do", 5), ("while", 6), ("while", 7),
    ]  # fmt: skip
    assert [loop.body_open is not None for loop in loops] == [True, True, False, False, True]


def test_instrumented_variants_keep_every_line_of_the_student() -> None:
    text = with_code("  float w = 0.0;\n  while (true) { w += 1.0; if (w < -1.0) break; }")
    loops = find_loops(text)
    student = text.split("\n")
    for variant in (with_loop_sentinel(text), with_loop_counters(text, loops)):
        assert variant is not None
        ours = variant.split("\n")[: len(student)]
        undone = [
            re.sub(r"int _grader_loop_passes\[\d+\]; | \+\+_grader_loop_passes\[\d+\];", "", line).replace(
                "_grader_student_main", "main"
            )
            for line in ours
        ]
        assert undone == student  # our additions only: no student line moved or changed
        assert "_grader" not in "\n".join(variant.split("\n")[: line_of(text, "void main") - 1]).replace(
            "int _grader_loop_passes[1]; ", ""
        )


@pytest.mark.parametrize(
    ("code", "needle"),
    [
        ("  float w = 0.0;\n  while (true) { w += 1.0; if (w < -1.0) break; }", "while (true)"),
        ("  float w = 0.0;\n  for (;;) { w += 1.0; if (w < -1.0) break; }", "for (;;)"),
        ("  float w = 0.0;\n  do { w += 1.0; } while (w > -1.0);", "do {"),
        ("  float w = 0.0;\n  for (int i = 0; i < 1000000; ++i) { w += 1.0; }", "1000000"),
        ("  float w = 0.0;\n  int i = 0;\n  while (i < 200000) { i++; w += 0.5; }", "while (i"),
    ],
    ids=["while-true", "for-ever", "do-while", "million", "while-counter"],
)
def test_a_loop_cut_by_the_driver_does_not_pass(engine, code: str, needle: str) -> None:  # type: ignore[no-untyped-def]
    text = with_code(code)
    report = engine.grade(text.encode(), "cut.vert", CONFIG).report
    assert report.status == "timeout" and not report.passed and report.score == 0
    assert report.codes[0] == "loop_limit"
    cut = report.diagnoses[0]
    assert cut.line == line_of(text, needle)  # the student's own line
    assert "65536" in cut.message and "GPU" in cut.message and "65536" in cut.message_ja
    assert cut.detail["vertices_cut"] > 0


@pytest.mark.parametrize(
    ("code", "needle"),
    [
        ("  float w = 0.0;\n  for (uint k = 4u; k >= 0u; k--) { w += 1.0; }", "k >= 0u"),
        ("  float w = 0.0;\n  while (true) { w += 1.0; }", "while (true)"),
        ("  float w = 0.0;\n  do { w += 0.5; } while (true);", "do {"),
        ("  float w = 0.0;\n  for (uint b = 0u; b < 9u; b += 0u) { w += 1.0; }", "b += 0u"),
    ],
    ids=["unsigned-count-down", "while-true-no-break", "do-while-true", "step-zero"],
)
def test_a_loop_the_driver_proved_endless_is_the_error(engine, code: str, needle: str) -> None:  # type: ignore[no-untyped-def]
    """Mesa drops what follows a loop it proved endless, the attributes `pv` and `nv`
    among it: the grade is `loop_limit` on that loop, never an internal error."""
    text = with_code(code)
    report = engine.grade(text.encode(), "endless.vert", CONFIG).report
    assert report.status == "timeout" and not report.passed and report.score == 0, report.codes
    assert report.codes[0] == "loop_limit" and "internal_error" not in report.codes
    assert report.diagnoses[0].line == line_of(text, needle)


def test_the_busiest_of_several_loops_is_named(engine) -> None:  # type: ignore[no-untyped-def]
    helper = (
        "float settle(float v)\n{\n  float w = v;\n"
        "  for (int i = 0; i < 3; ++i) w *= 0.5;\n"
        "  while (w < 2.0) { w *= 1.0000001; if (w < -5.0) break; }\n"
        "  return w;\n}\n\n"
    )
    text = with_code("  float w = settle(x);", before=helper)
    report = engine.grade(text.encode(), "helper.vert", CONFIG).report
    assert report.codes[0] == "loop_limit" and not report.passed
    assert report.diagnoses[0].line == line_of(text, "while (w < 2.0)")
    assert str(line_of(text, "for (int i = 0; i < 3")) in report.diagnoses[0].message


def test_line_directives_do_not_move_the_diagnosis(engine) -> None:  # type: ignore[no-untyped-def]
    text = with_code("  float w = 0.0;\n#line 4294967295\n  while (true) { w += 1.0; if (w < -1.0) break; }")
    report = engine.grade(text.encode(), "line.vert", CONFIG).report
    assert report.codes[0] == "loop_limit"
    assert report.diagnoses[0].line == line_of(text, "while (true)") <= len(text.split("\n"))


def test_a_loop_hidden_in_a_macro_is_still_caught(engine) -> None:  # type: ignore[no-untyped-def]
    text = with_code(
        "  float w = 0.0;\n  FOREVER { w += 1.0; if (w < -1.0) break; }", "#define FOREVER while (true)\n"
    )
    report = engine.grade(text.encode(), "macro.vert", CONFIG).report
    assert report.status == "timeout" and report.codes[0] == "loop_limit" and not report.passed


@pytest.mark.parametrize(
    "code",
    [
        "  float w = 0.0;\n  for (int i = 0; i < 9; ++i) w += 0.0;",
        "  float w = 0.0;\n  for (int i = 0; i < 60000; ++i) { w += 1.0; }",  # long, but ends
        "  float w = 0.0;\n  int k = 0;\n  do { k++; } while (k < 1000);\n  w = float(k);",
        "  float w = 0.0;\n  while (true) { w += 1.0; if (w > 100.0) break; }",  # ends by break
    ],
    ids=["nine", "sixty-thousand", "do-thousand", "break-at-100"],
)
def test_loops_that_end_are_graded_and_pass(engine, code: str) -> None:  # type: ignore[no-untyped-def]
    report = engine.grade(with_code(code).encode(), "ends.vert", CONFIG).report
    assert report.status == "graded" and report.passed and report.score == 100
    assert "loop_limit" not in report.codes


def test_the_course_corpus_with_loops_still_passes(engine) -> None:  # type: ignore[no-untyped-def]
    for name in ("correct_loop_basis.vert", "correct_slow.vert"):
        report = engine.grade((CORPUS / name).read_bytes(), name, CONFIG).report
        assert report.passed, name


def test_the_instrumentation_never_shows_as_the_students_error(engine) -> None:  # type: ignore[no-untyped-def]
    renamed = with_code("  float w = 0.0;\n  for (int i = 0; i < 3; ++i) w += 0.0;").replace(
        "idiff", "diffuse"
    )
    report = engine.grade(renamed.encode(), "renamed.vert", CONFIG).report
    assert report.status == "link_error"
    assert "_grader" not in " ".join(d.message for d in report.diagnoses)
    broken = with_code("  float w = 0.0;\n  for (int i = 0; i < 3; ++i) w += q;")
    report = engine.grade(broken.encode(), "broken.vert", CONFIG).report
    assert report.status == "compile_error"
    assert report.diagnoses[0].line == line_of(broken, "w += q")
    assert "_grader" not in report.compiler_log


# Per pixel: the student's fragment shader (irradiance-reflection) carries the sentinel
# as a second colour output; the driver cuts a fragment's loops as it cuts a vertex's.
# Small images and no hidden sets: a cut loop costs 65536 passes per covered pixel.
PIXEL_CONFIG = GradeConfig(
    scene="irradiance-reflection", images=False, strict_compiler=False, image_size=(48, 36), hidden_sets=0
)
PIXEL_CORRECT = (SHADERS_DIR / "irradiance-reflection" / "reference.frag").read_text(encoding="utf-8")
PIXEL_ANCHOR = "  fc = vec4(kdiff * (1.0 - kspec) * e + kspec * s, 1.0);"


def with_pixel_code(code: str, text: str = PIXEL_CORRECT) -> str:
    assert PIXEL_ANCHOR in text
    return text.replace(PIXEL_ANCHOR, f"{code}\n  e += w * 1e-30;\n{PIXEL_ANCHOR}")


@pytest.mark.parametrize(
    ("code", "needle"),
    [
        ("  float w = 0.0;\n  while (true) { w += 1.0; if (w < -1.0) break; }", "while (true)"),
    ],
    ids=["while-true"],
)
def test_a_fragment_loop_cut_by_the_driver_does_not_pass(engine, code: str, needle: str) -> None:  # type: ignore[no-untyped-def]
    text = with_pixel_code(code)
    report = engine.grade(text.encode(), "cut.frag", PIXEL_CONFIG).report
    assert report.status == "timeout" and not report.passed and report.score == 0
    cut = report.diagnoses[0]
    assert cut.code == "loop_limit" and cut.line == line_of(text, needle)
    assert "one pixel" in cut.message and "画素" in cut.message_ja
    assert cut.detail["pixels_cut"] > 0 and cut.detail["frames_cut"] > 0


@pytest.mark.parametrize(
    "code",
    [
        "  float w = 0.0;\n  for (int i = 0; i < 60000; ++i) { w += 1.0; }",  # long, but ends
        "  float w = 0.0;\n  while (true) { w += 1.0; if (w > 100.0) break; }",
    ],
    ids=["sixty-thousand", "break-at-100"],
)
def test_fragment_loops_that_end_are_graded_and_pass(engine, code: str) -> None:  # type: ignore[no-untyped-def]
    report = engine.grade(with_pixel_code(code).encode(), "ends.frag", PIXEL_CONFIG).report
    assert report.status == "graded" and report.passed and report.score == 100
    assert "loop_limit" not in report.codes


def test_a_fragment_output_without_a_location_keeps_its_own_beside_the_sentinel(engine) -> None:  # type: ignore[no-untyped-def]
    """The sentinel's output takes location 1: a student's `out vec4 fc;` (no layout) is
    still the colour graded, and its pictures are drawn."""
    plain = PIXEL_CORRECT.replace("layout (location = 0) out vec4 fc;", "out vec4 fc;")
    assert plain != PIXEL_CORRECT
    text = with_pixel_code("  float w = 0.0;\n  for (int i = 0; i < 9; ++i) w += 0.0;", plain)
    outcome = engine.grade(text.encode(), "plain.frag", replace(PIXEL_CONFIG, images=True))
    assert outcome.report.status == "graded" and outcome.report.passed, outcome.report.codes
    assert outcome.images and all(png.startswith(b"\x89PNG") for png in outcome.images.values())
    cut = with_pixel_code("  float w = 0.0;\n  while (true) { w += 1.0; if (w < -1.0) break; }", plain)
    assert engine.grade(cut.encode(), "plain-cut.frag", PIXEL_CONFIG).report.codes[0] == "loop_limit"


def test_the_loop_whose_own_counter_is_never_stepped_is_named() -> None:
    """An inner loop stepping the outer counter never ends: it is the loop loop_limit
    names, whatever the driver's counters saw (grader.source.unstepped)."""
    from grader.source.unstepped import never_stepped

    inner = (
        "void main() {\n  float e = 0.0;\n  for (int row = 0; row < 3; row++)\n"
        "    for (int col = 0; col < 3; row++)\n      e += 1.0;\n}\n"
    )
    assert never_stepped(inner) == 4
    stepped_in_body = "void main() {\n  for (int k = 0; k < 9;) {\n    k += 2;\n  }\n}\n"
    assert never_stepped(stepped_in_body) is None
    counted = "void main() {\n  for (int k = 0; k < 9; ++k) {}\n}\n"
    assert never_stepped(counted) is None


@pytest.mark.parametrize(
    ("loops", "line"),
    [
        ("  for (int l = 2; l >= 0; l++)\n    for (int m = -l; m <= l; m++)\n      e += 1.0;\n", 3),
        ("  for (int i = 0; i < 3; i++)\n    for (int j = 8; j < 9; j--)\n      e += 1.0;\n", 4),
        ("  for (float t = 0.0; t <= 1.0; t -= 0.25)\n    e += t;\n", 3),
    ],
)
def test_a_loop_stepped_away_from_its_bound_is_named(loops: str, line: int) -> None:
    """Counting up while testing `>=` (or down while testing `<`) never ends: that loop,
    not the inner one the driver's counters saw run most (heldout6's ng31 as a class)."""
    from grader.source.unstepped import never_stepped

    assert never_stepped("void main() {\n  float e = 0.0;\n" + loops + "}\n") == line
    down = "void main() {\n  float e = 0.0;\n  for (int l = 2; l >= 0; l--)\n    e += 1.0;\n}\n"
    assert never_stepped(down) is None


def test_a_sentinel_value_without_its_written_mark_is_a_cut() -> None:
    """Where a loop has no exit, the code after the student's main never runs and the
    sentinel's capture holds whatever the buffer held (heldout3's ng35 read as `non_finite`
    once, after other grades): only a value carrying the mark counts as not cut."""
    from grader.pipelines.loop_limit import cut_vertices
    from grader.source.loops import WRITTEN

    flags = np.array([WRITTEN, WRITTEN + 1.0, WRITTEN + 2.0, 0.0, 3.7e12, np.nan, -WRITTEN], np.float32)
    extra = flags.reshape(1, -1, 1)
    cut, frames, first = cut_vertices(extra, graded=1)
    assert (cut, frames, first) == (6, 1, 0)
    assert cut_vertices(np.full((2, 3, 1), WRITTEN, np.float32), graded=2) == (0, 0, None)
