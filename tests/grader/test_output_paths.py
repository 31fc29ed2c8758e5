"""An output written only on some paths through main fails with `output_not_written` on
the line that lets a path skip it, however llvmpipe compiled it (grader.source.paths,
grader.pipelines.output_paths); a shader that writes it on every path is graded as
before.  The cases are what students write: an if without else, a loop that may not
run, an early return, a switch without default, a helper that writes it conditionally."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from grader.config import GradeConfig
from grader.source.paths import SENTINEL, unwritten_path, with_output_sentinel
from grader.source.syntax import parse

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)
CORRECT = (CORPUS / "correct_int_literals.vert").read_text(encoding="utf-8")
ANCHOR = "  idiff = kdiff * e;"


def shader(code: str, helper: str = "") -> str:
    """The correct shader with its output's assignment replaced by `code` (and `helper`
    defined above main)."""
    assert ANCHOR in CORRECT
    return CORRECT.replace(ANCHOR, code).replace("void main(void)", f"{helper}void main(void)")


def line_of(text: str, needle: str) -> int:
    return next(k for k, line in enumerate(text.split("\n"), start=1) if needle in line)


# (code in main, helper above main, the text on the line the error must name)
UNWRITTEN = {
    "if-without-else": ("  if (dot(n, vec3(0.0, 0.0, 1.0)) > 0.0) idiff = kdiff * e;", "", "if (dot(n"),
    "if-else-if": (
        "  if (n.z > 0.5) idiff = kdiff * e;\n  else if (n.z > 0.0) idiff = 0.9 * kdiff * e;",
        "",
        "else if (n.z > 0.0)",
    ),
    "only-one-branch-writes": (
        "  if (n.y > 0.0) {\n    idiff = kdiff * e;\n  } else {\n    e = vec3(0.0);\n  }",
        "",
        "if (n.y > 0.0)",
    ),
    "loop-may-run-zero-times": (
        "  for (int i = 0; i < int(2.0 * n.x); ++i) idiff = kdiff * e;",
        "",
        "for (int i = 0",
    ),
    "early-return": (
        "  gl_Position = mc * pv;\n  if (n.x < -0.3) return;\n  idiff = kdiff * e;",
        "",
        "return;",
    ),
    "switch-without-default": (
        "  switch (int(n.z > 0.0)) {\n  case 1: idiff = kdiff * e; break;\n  }",
        "",
        "switch (",
    ),
    "helper-out-param": (
        "  shade(e, n.z, idiff);",
        "void shade(vec3 e, float up, out vec3 c) {\n  if (up > 0.1) c = kdiff * e;\n}\n",
        "if (up > 0.1)",
    ),
    "helper-writes-global": (
        "  shade(e, n);",
        "void shade(vec3 e, vec3 n) {\n  if (n.x < 0.2) return;\n  idiff = kdiff * e;\n}\n",
        "if (n.x < 0.2) return;",
    ),
    "blue-never-written": ("  idiff.rg = (kdiff * e).rg;", "", "idiff.rg"),
    "while-may-not-run": (
        "  float left = n.z;\n  while (left > 0.5) {\n    idiff = kdiff * e;\n    left -= 1.0;\n  }",
        "",
        "while (left > 0.5)",
    ),
    "return-inside-a-block": (
        "  if (z < -0.2) {\n    gl_Position = mc * pv;\n    return;\n  }\n  idiff = kdiff * e;",
        "",
        "return;",
    ),
    "helper-inout-param": (
        "  paint(idiff, e, y);",
        "void paint(inout vec3 colour, vec3 irr, float up)\n{\n  if (up >= 0.0)\n"
        "    colour = kdiff * irr;\n}\n",
        "if (up >= 0.0)",
    ),
    "switch-case-falls-out": (
        "  switch (int(sign(x))) {\n  case -1:\n    break;\n  default:\n    idiff = kdiff * e;\n  }",
        "",
        "switch (",
    ),
}

# Every path writes the output: graded as before, and passes.
WRITTEN = {
    "if-else": ("  if (n.z > 0.0) idiff = kdiff * e;\n  else idiff = kdiff * e;", ""),
    "if-else-blocks": (
        "  if (n.z > 0.0) {\n    idiff = kdiff * e;\n  } else {\n    idiff = e * kdiff;\n  }",
        "",
    ),
    "default-then-if": ("  idiff = vec3(0.0);\n  if (e.r > -1e9) idiff = kdiff * e;", ""),
    "ternary": ("  idiff = n.z > 0.0 ? kdiff * e : e * kdiff;", ""),
    "switch-with-default": (
        "  switch (int(n.z > 0.0)) {\n  case 1: idiff = kdiff * e; break;\n"
        "  default: idiff = e * kdiff;\n  }",
        "",
    ),
    "do-while": ("  int k = 0;\n  do { idiff = kdiff * e; ++k; } while (k < 2);", ""),
    "components": ("  idiff.r = kdiff.r * e.r;\n  idiff.gb = kdiff.gb * e.gb;", ""),
    "return-after-write": ("  idiff = kdiff * e;\n  gl_Position = mc * pv;\n  if (n.x < 0.0) return;", ""),
    "helper-out-param": ("  shade(e, idiff);", "void shade(vec3 e, out vec3 c) { c = kdiff * e; }\n"),
    "helper-returns": (
        "  idiff = shade(e);",
        "vec3 shade(vec3 e) {\n  if (e.r > 1e9) return e;\n  return kdiff * e;\n}\n",
    ),
}


@pytest.mark.parametrize("name", sorted(UNWRITTEN))
def test_an_output_skipped_on_some_path_fails_on_that_line(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    code, helper, needle = UNWRITTEN[name]
    text = shader(code, helper)
    report = engine.grade(text.encode(), f"{name}.vert", CONFIG).report
    assert report.status == "graded" and report.passed is False and report.score < 100
    first = report.diagnoses[0]
    assert first.code == "output_not_written", report.codes
    assert first.line == line_of(text, needle), (first.line, first.message)
    assert first.detail["vertices"] > 0 and "idiff" in first.message and "idiff" in first.message_ja
    # One root cause, one error: the sentinel's numbers are not explained as a colour mistake.
    assert [d.code for d in report.diagnoses if d.severity == "error"] == ["output_not_written"]


@pytest.mark.parametrize("name", sorted(WRITTEN))
def test_an_output_written_on_every_path_passes(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    code, helper = WRITTEN[name]
    text = shader(code, helper)
    assert unwritten_path(text, "idiff") is None, "the tree sees a write on every path"
    report = engine.grade(text.encode(), f"{name}.vert", CONFIG).report
    assert report.passed is True and report.score == 100, report.codes
    assert "output_not_written" not in report.codes


def test_a_skip_the_numbers_never_take_passes(engine) -> None:  # type: ignore[no-untyped-def]
    """The tree cannot tell that n.z > -2 always holds; the sentinel variant is graded,
    and since every vertex takes the writing path, the shader passes."""
    text = shader("  if (n.z > -2.0) idiff = kdiff * e;")
    assert unwritten_path(text, "idiff") is not None
    report = engine.grade(text.encode(), "always.vert", CONFIG).report
    assert report.passed is True and "output_not_written" not in report.codes


# A skip no graded vertex takes but other inputs do: a dark environment, a vertex behind
# the camera.  (code in main, helper above main, the text on the line the error must name)
SKIPPED_ELSEWHERE = {
    "irradiance-not-black": ("  if (dot(e, e) > 1e-12) idiff = kdiff * e;", "", "if (dot(e, e)"),
    "ambient-coefficient-set": (
        "  if (sh[0].r + sh[0].g + sh[0].b != 0.0) {\n    idiff = kdiff * e;\n  }",
        "",
        "if (sh[0].r",
    ),
    "in-front-of-the-camera": (
        "  vec4 clip = mc * pv;\n  if (clip.w >= 0.0) idiff = kdiff * e;",
        "",
        "if (clip.w",
    ),
    "helper-returns-on-dark": (
        "  paint(e);",
        "void paint(vec3 irr) {\n  if (max(irr.r, max(irr.g, irr.b)) <= 0.0) return;\n"
        "  idiff = kdiff * irr;\n}\n",
        "<= 0.0) return;",
    ),
}


@pytest.mark.parametrize("name", sorted(SKIPPED_ELSEWHERE))
def test_a_skip_only_other_inputs_take_fails(engine, name: str) -> None:  # type: ignore[no-untyped-def]
    """Every graded vertex writes the output, yet a black environment or a camera turned
    round takes the path that does not: undefined in GLSL, so the grade fails there."""
    code, helper, needle = SKIPPED_ELSEWHERE[name]
    text = shader(code, helper)
    report = engine.grade(text.encode(), f"{name}.vert", CONFIG).report
    assert report.status == "graded" and report.passed is False, report.codes
    first = report.diagnoses[0]
    assert first.code == "output_not_written" and first.line == line_of(text, needle), first.message
    assert first.detail["vertices"] == 0 and first.detail["elsewhere_vertices"] > 0
    assert "black environment" in first.message and "真っ暗" in first.message_ja
    assert [d.code for d in report.diagnoses if d.severity == "error"] == ["output_not_written"]


@pytest.mark.parametrize(
    "code", ["  if (dot(n, n) > 0.25) idiff = kdiff * e;", "  if (abs(n.x) <= 1.5) { idiff = kdiff * e; }"]
)
def test_a_test_no_input_can_fail_still_passes(engine, code: str) -> None:  # type: ignore[no-untyped-def]
    """A unit normal's tests hold for every input: no frame takes the skipping path."""
    text = shader(code)
    assert unwritten_path(text, "idiff") is not None
    report = engine.grade(text.encode(), "unit.vert", CONFIG).report
    assert report.passed is True and "output_not_written" not in report.codes, report.codes


def test_the_sentinel_goes_on_mains_line_and_moves_nothing() -> None:
    text = shader("  if (n.z > 0.0) idiff = kdiff * e;")
    variant = with_output_sentinel(text, "idiff")
    assert variant is not None
    before, after = text.split("\n"), variant.split("\n")
    assert len(before) == len(after)
    changed = [k for k, (a, b) in enumerate(zip(before, after, strict=True)) if a != b]
    assert len(changed) == 1 and f"idiff = vec3({SENTINEL!r});" in after[changed[0]]
    assert not parse(variant).root_node.has_error
    assert np.float32(SENTINEL) == SENTINEL  # exact in float32: a captured value can equal it


def test_macros_and_a_local_that_hides_the_output_keep_their_own_diagnoses(engine) -> None:  # type: ignore[no-untyped-def]
    macro = shader("  OUT = kdiff * e;").replace("void main(void)", "#define OUT idiff\nvoid main(void)")
    report = engine.grade(macro.encode(), "macro.vert", CONFIG).report
    assert report.passed is True, report.codes  # written through the macro on every path
    hidden = shader("  vec3 idiff;\n  if (n.z > 0.0) idiff = kdiff * e;")
    report = engine.grade(hidden.encode(), "hidden.vert", CONFIG).report
    (error,) = [d for d in report.diagnoses if d.severity == "error"]
    assert error.code == "output_not_written" and error.line == line_of(hidden, "  vec3 idiff;")
    assert "hides" in error.message
