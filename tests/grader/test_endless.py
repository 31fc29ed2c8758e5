"""A loop that cannot end fails with `loop_limit` even where nothing uses its result and
the driver removed it (grader.source.endless, grader.pipelines.loop_limit): on a GPU
whose compiler keeps it, the program hangs.  Loops that end, written in the ways
students write them, are graded as before."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from grader.config import SHADERS_DIR, GradeConfig
from grader.source.endless import endless_loops, unproven_loops, with_loops_kept
from grader.source.syntax import parse

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)
CORRECT = (CORPUS / "correct_int_literals.vert").read_text(encoding="utf-8")
ANCHOR = "  idiff = kdiff * e;"


def with_code(code: str, helper: str = "") -> str:
    """The correct shader with `code` before its output's assignment (`helper` above main)."""
    return CORRECT.replace(ANCHOR, f"{code}\n{ANCHOR}").replace("void main(void)", f"{helper}void main(void)")


def line_of(text: str, needle: str) -> int:
    return next(k for k, line in enumerate(text.split("\n"), start=1) if needle in line)


# (code before the output, helper above main, the text on the loop's line); no result used
NEVER_ENDS = {
    "while-true-unused": ("  float spins = 0.0;\n  while (true) { spins += 1.0; }", "", "while (true)"),
    "for-without-update": ("  for (int t = 0; t < 9; ) { e *= 1.0; }", "", "for (int t = 0"),
    "do-self-assign": ("  int j = 0;\n  do { j = j; } while (j < 5);", "", "do {"),
    "counts-the-wrong-way": ("  float s = 0.0;\n  for (int i = 0; i < 9; --i) { s += 1.0; }", "", "--i"),
    "one-statement-body": ("  float q = 0.0;\n  while (q < 10.0) q -= 1.0;", "", "while (q < 10.0)"),
    "in-a-helper": (
        "  wait(x);",
        "void wait(float v)\n{\n  float q = v;\n  while (q < 10.0) {\n    q -= 1.0;\n  }\n}\n",
        "while (q < 10.0)",
    ),
}

ENDS = {
    "for-with-break": "  int m = 0;\n  for (;;) { if (++m > 20) break; }",
    "halving": "  int m = 40;\n  while (m > 0) { m /= 2; }",
    "do-runs-once": "  int r = 0;\n  do { r += 3; } while (r < 2);",
    "used-while": "  vec3 acc = vec3(0.0);\n  int c = 0;\n  while (c < 4) { acc += 0.25 * e; c++; }\n"
    "  e = acc;",
    "counted-unused": "  float s = 0.0;\n  for (int i = 0; i < 9; i++) s += 1.0;",
    "return-from-helper-loop": "  e *= settle(1.0);",
}
SETTLE = "float settle(float v)\n{\n  while (true) {\n    if (v > 0.5) return v;\n    v += 0.25;\n  }\n}\n"


@pytest.mark.parametrize("name", sorted(NEVER_ENDS))
def test_a_loop_that_never_ends_fails_even_where_its_result_is_unused(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    code, helper, needle = NEVER_ENDS[name]
    text = with_code(code, helper)
    report = engine.grade(text.encode(), f"{name}.vert", CONFIG).report
    assert report.status == "timeout" and report.passed is False and report.score == 0
    first = report.diagnoses[0]
    assert first.code == "loop_limit" and first.line == line_of(text, needle), (first.line, first.message)
    assert "GPU" in first.message and "GPU" in first.message_ja
    # One root cause, one error: no "output never written" nor a colour diagnosis beside it.
    assert [d.code for d in report.diagnoses if d.severity == "error"] == ["loop_limit"], report.codes


@pytest.mark.parametrize("name", sorted(ENDS))
def test_loops_that_end_pass(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    text = with_code(ENDS[name], SETTLE if "settle" in ENDS[name] else "")
    report = engine.grade(text.encode(), f"{name}.vert", CONFIG).report
    assert report.status == "graded" and report.passed is True and report.score == 100, report.codes
    assert "loop_limit" not in report.codes


def test_the_tree_tells_endless_and_counted_loops_apart() -> None:
    text = with_code(
        "  int a = 0;\n  while (a < 3) { a++; }\n  for (int i = 0; i < 4; ++i) { }\n"
        "  while (true) { e *= 1.0; }\n  float b = 1.0;\n  while (b > 0.0) { b -= 0.5; }"
    )
    assert endless_loops(text) == [line_of(text, "while (true)")]
    # `a++` in the body counts a towards 3 and `++i` i towards 4; b is a float stepped by
    # a constant, which also ends; the endless one is not proven.
    assert line_of(text, "while (true)") in unproven_loops(text)
    assert line_of(text, "for (int i") not in unproven_loops(text)
    assert line_of(text, "while (a < 3)") not in unproven_loops(text)


def test_the_kept_variant_moves_no_line_and_parses() -> None:
    text = with_code("  float q = 0.0;\n  while (q < 10.0) q -= 1.0;\n  do q += 1.0; while (q < 3.0);")
    made = with_loops_kept(text)
    assert made is not None
    variant, lines = made
    assert lines == [line_of(text, "while (q < 10.0)"), line_of(text, "do q")]
    assert not parse(variant).root_node.has_error
    ours, student = variant.split("\n"), text.split("\n")
    for k, line in enumerate(ours[: len(student)], start=1):  # nothing moved to another line
        line = line.replace("int _grader_kept_passes[2]; ", "").replace("_grader_student_main", "main")
        if k in lines:  # the body wrapped in a counting block, on the loop's own line
            line = re.sub(r"\{ \+\+_grader_kept_passes\[\d\]; (.*?) \}", r"\1", line)
        assert line == student[k - 1], (k, line)


# Per pixel (the student's fragment shader): the same, drawn once with every loop kept.
PIXEL_CONFIG = GradeConfig(
    scene="irradiance-reflection", images=False, strict_compiler=False, image_size=(48, 36), hidden_sets=0
)
PIXEL_CORRECT = (SHADERS_DIR / "irradiance-reflection" / "reference.frag").read_text(encoding="utf-8")
PIXEL_ANCHOR = "  fc = vec4(kdiff * (1.0 - kspec) * e + kspec * s, 1.0);"


def test_a_fragment_loop_that_never_ends_fails_even_where_its_result_is_unused(engine) -> None:  # type: ignore[no-untyped-def]
    text = PIXEL_CORRECT.replace(
        PIXEL_ANCHOR, f"  float glow = 1.0;\n  while (glow > 0.0) glow += 1.0;\n{PIXEL_ANCHOR}"
    )
    report = engine.grade(text.encode(), "spin.frag", PIXEL_CONFIG).report
    assert report.status == "timeout" and report.passed is False, report.codes
    first = report.diagnoses[0]
    assert first.code == "loop_limit" and first.line == line_of(text, "while (glow > 0.0)")
    assert first.detail["removed_by_driver"] is True and first.detail["pixels_cut"] > 0
    assert [d.code for d in report.diagnoses if d.severity == "error"] == ["loop_limit"]


def test_a_fragment_loop_that_ends_passes(engine) -> None:  # type: ignore[no-untyped-def]
    text = PIXEL_CORRECT.replace(
        PIXEL_ANCHOR, f"  float glow = 64.0;\n  while (glow > 1.0) glow *= 0.5;\n{PIXEL_ANCHOR}"
    )
    report = engine.grade(text.encode(), "halve.frag", PIXEL_CONFIG).report
    assert report.passed is True and "loop_limit" not in report.codes, report.codes


def test_a_kept_variant_output_never_written_counts_as_cut() -> None:
    """Where a loop has no exit, the compiler may drop the code after it: the capture then
    holds whatever the memory held (heldout4 ng36: huge negative floats, NaN), which must
    read as a cut, not as 'ended' (it did, by chance of the memory, under load)."""
    from grader.pipelines.loop_limit import never_finished
    from grader.source.endless import WRITTEN

    rows = [
        (WRITTEN + 0.0, WRITTEN + 2.0),  # ended, loop 2 ran most
        (WRITTEN + 1.0, WRITTEN + 1.0),  # cut, loop 1
        (-2.4e38, -2.4e38),  # never written: memory
        (float("nan"), float("nan")),
        (0.0, 0.0),  # zero-filled memory is not the mark either
        (WRITTEN + 0.0, 7.5),
    ]
    values = np.array(rows, dtype=np.float32)
    cut, busiest = never_finished(values, 2)
    assert cut.tolist() == [False, True, True, True, True, True]
    assert busiest.tolist()[:2] == [1, 0] and set(busiest.tolist()[2:]) == {-1}
