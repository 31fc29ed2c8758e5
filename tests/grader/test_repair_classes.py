"""The repair's edits outside function statements (grader.repair.definitions: globals
hoisted into main, `const` locals, `#define` bodies) and its operand classes
(grader.repair.operands), the rescaling rule and a reader with no line."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from grader.config import GradeConfig
from grader.repair.edits import Edit, Site
from grader.repair.locate import Tried, _rescaled, relocate
from grader.repair.schema import Mutant, build_schema
from grader.repair.sites import mutation_sites
from grader.report import Diagnosis
from grader.text import Text

LOCATED = Path(__file__).parent / "located"

DEFINED = """#version 410 core
uniform vec3 sh[10];
out vec3 idiff;
#define HALF (1 / 2)
#define COUNT 3
const int N = COUNT;
const float w[N] = float[N](0.5, 1.0, 2.0);
const float k = HALF * 0.5;
void main(void)
{
  const vec2 p = vec2(k, 1.0);
  idiff = w[1] * sh[0] * p.x;
}
"""


def _edits_on(sites: list[Site], line: int) -> list[str]:
    return [e.said for s in sites if s.line == line for e in s.edits]


def test_definitions_are_edited_where_no_constant_needs_them() -> None:
    sites = mutation_sites(DEFINED)
    assert "1 / 2 -> 1.0 / 2.0" in _edits_on(sites, 4)  # a macro's body, on its #define line
    assert not _edits_on(sites, 5) and not _edits_on(sites, 6)  # COUNT and N size an array
    assert "0.5 -> 1.0" in _edits_on(sites, 7) and "0.5 -> 1.0" in _edits_on(sites, 8)
    assert "vec2(k, 1.0) -> vec2(1.0, k)" in _edits_on(sites, 11)


def test_the_schema_assigns_hoisted_globals_at_the_start_of_main() -> None:
    schema = build_schema(DEFINED)
    assert schema is not None
    text = schema.text
    assert "float w[N];" in text and "float k;" in text and "const int N = COUNT;" in text
    start = text.index("{", text.index("void main")) + 1
    assert text[start:].lstrip().startswith("w = ")  # before anything reads it
    assert "const vec2" not in text and "vec2 p = " in text


def test_operand_classes_keep_the_type_or_say_they_do_not() -> None:
    text = "uniform vec3 sh[10];\nvoid main(void)\n{\n  vec3 e = vec3(0.0);\n  int c = 1;\n"
    text += "  int k = 2 - c;\n  float a = sh[3 / 4].x;\n  for (int i = 0; i < k; i++)\n"
    text += "    e += vec3(a, 1.0, a * 2.0) + sh[i] * vec3(sh[1].x, sh[2].y, 0.0);\n}\n"
    sites = mutation_sites(text)
    assert "vec3(0.0) -> (-0.247708) * sh[6]" in _edits_on(sites, 4)  # a sum started from zero
    assert {"2 - c -> 2", "2 - c -> c"} <= set(_edits_on(sites, 6))  # both terms int
    assert not any(e.startswith("3 / 4 ->") for e in _edits_on(sites, 7))  # an index stays an integer
    assert "< -> <=" in _edits_on(sites, 8)
    assert "< -> <=" not in _edits_on(mutation_sites(text.replace("i < k", "i < 9")), 8)
    on_nine = _edits_on(sites, 9)
    assert "vec3(a, 1.0, a * 2.0) -> vec3(1.0, a, a * 2.0)" in on_nine
    assert not any(e.startswith("vec3(sh[1].x") for e in on_nine)  # coefficients keep their order
    retyped = [e for s in sites for e in s.edits if e.retyped]
    assert not retyped and not [e for s in mutation_sites(text, names=False) for e in s.edits if e.retyped]
    division = "void main(void)\n{\n  float k = 3 / 4 * 3.14;\n}\n"
    assert [
        e.retyped for s in mutation_sites(division) for e in s.edits if e.said.startswith("3 / 4 ->")
    ] == [True]
    assert not any(
        e.said.startswith("3 / 4 ->") for s in mutation_sites(division, names=False) for e in s.edits
    )


def test_an_output_rescaled_proves_no_line() -> None:
    base = np.linspace(0.1, 1.0, 12).reshape(1, 2, 2, 3)
    other = base.copy()
    other[0, 0, 0, 0] = 5.0
    values = np.concatenate([base, 2.0 * base, base, other])
    assert list(_rescaled(values)) == [False, True, False, False]


def _main(line: int | None) -> Diagnosis:
    found = Diagnosis.of("term_mismatch", "error", Text("a", "b", line))
    return Diagnosis(found.code, found.severity, found.message, found.message_ja, line, lines=())


def _tried(line: int, rescales: bool = False) -> Tried:
    return Tried(Mutant(line, line, Edit("1.0", "0.5 -> 1.0")), 0.0, True, "x", rescales)


def test_no_reader_line_takes_one_proven_line_and_a_rescale_moves_nothing() -> None:
    moved = relocate(_main(None), [_tried(7)], {7, 9})
    assert moved is not None and moved.line == 7 and moved.detail["repair"]["moved_from"] is None
    assert relocate(_main(None), [_tried(7), _tried(9)], {7, 9}) is None  # two lines: no choice
    assert relocate(_main(9), [_tried(7, rescales=True)], {7, 9}) is None


def test_definitions_repaired_in_a_grade(engine) -> None:  # type: ignore[no-untyped-def]
    off = GradeConfig(images=False, strict_compiler=False, repair=False)
    on = GradeConfig(images=False, strict_compiler=False)
    for name, line in (
        ("repair_define_names_wrong_coefficient.vert", 15),
        ("repair_global_table_l22_weight.vert", 14),
    ):
        data = (LOCATED / name).read_bytes()
        with_repair, without = engine.grade(data, name, on).report, engine.grade(data, name, off).report
        assert with_repair.passed == without.passed and with_repair.codes == without.codes
        assert [f.max_abs_error for f in with_repair.frames] == [f.max_abs_error for f in without.frames]
        first = next(d for d in with_repair.diagnoses if d.severity == "error")
        before = next(d for d in without.diagnoses if d.severity == "error")
        assert first.line == line and before.line != line and first.detail["repair"]["passes"]


def test_a_literal_definition_read_on_one_line_is_the_reads_edit() -> None:
    from grader.repair.flow import flow_of

    text = (
        "const float k4 = 0.886227, k5 = 0.247708;\nvoid main(void)\n{\n  vec3 e = k5 * sh[0] - k4 * sh[6];\n"
    )
    text += "  idiff = e;\n}\n"
    exchanged = [
        e for s in mutation_sites(text) for e in s.edits if e.said == "0.886227 and 0.247708 exchanged"
    ]
    assert exchanged and exchanged[0].defines == "k4,k5"
    tried = Tried(Mutant(1, 1, exchanged[0]), 0.0, True, "k4")
    assert relocate(_main(4), [tried], {1, 4, 5}, flow_of(text)) is None
    twice = text.replace(
        "  idiff = e;", "  idiff = e * k4;"
    )  # k4 read on two lines: the definition is common
    moved = relocate(_main(4), [tried], {1, 4, 5}, flow_of(twice))
    assert moved is not None and moved.line == 1
