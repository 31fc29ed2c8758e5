"""Located by repair (grader.repair): the edit sites, the mutant schema, and a grade's
main line moved only where an edit on another line repairs the program."""

from __future__ import annotations

import re
from pathlib import Path

from grader.config import GradeConfig
from grader.repair import sites as repair_sites
from grader.repair.edits import Site
from grader.repair.locate import relocate
from grader.repair.schema import SELECTOR, build_schema
from grader.repair.sites import LECTURE, mutation_sites
from grader.report import Diagnosis
from grader.text import Text

LOCATED = Path(__file__).parent / "located"
CONFIG = GradeConfig(images=False, strict_compiler=False)

PROGRAM = """#version 410 core
uniform vec3 sh[10];
const float k1 = 0.429043;
out vec3 idiff;
float w(int i) { return i <= 4 ? 2.0 * k1 : k1; }
void main(void)
{
  vec3 e = vec3(0.0);
  for (int i = 0; i < 9; i++)
    e += w(i) * sh[i];
  idiff = e - sh[6];
}
"""


def _edits_on(sites: list[Site], line: int) -> list[str]:
    return [e.said for s in sites if s.line == line for e in s.edits]


def test_sites_leave_loop_steps_and_outputs_alone() -> None:
    sites = mutation_sites(PROGRAM)
    assert f"0.429043 -> {LECTURE[1]}" in _edits_on(sites, 3)  # a const global, hoisted into main
    assert "4 -> 3" in _edits_on(sites, 5) and "4 -> 5" in _edits_on(sites, 5)
    assert f"2.0 -> {LECTURE[1]}" in _edits_on(sites, 5)
    loop = _edits_on(sites, 9)
    assert "9 -> 8" in loop and not any("++" in e for e in loop)
    assert "- -> +" in _edits_on(sites, 11)
    assert not any("-> idiff" in e for e in _edits_on(sites, 10))  # an output is never read


def test_the_schema_with_no_mutant_live_is_the_program() -> None:
    program = PROGRAM.replace("const float k1 = 0.429043;", "uniform float k1;")  # nothing hoisted
    sites = mutation_sites(program)
    literals = [s for s in sites if all(re.fullmatch(r"\d+ -> \d+", e.said) for e in s.edits)]
    schema = build_schema(program, literals)
    assert schema is not None and len(schema.mutants) == sum(len(s.edits) for s in literals)
    assert sorted(m.number for m in schema.mutants) == list(range(1, len(schema.mutants) + 1))
    text, last = schema.text, ""
    while text != last:  # instance 0: every choice takes its last branch, the original
        last = text
        text = re.sub(rf"\({SELECTOR} == \d+ \? \d+ : (\(\d+\))\)", r"\1", text)
    assert re.sub(r"\((\d+)\)", r"\1", text) == re.sub(r"\((\d+)\)", r"\1", program)


def test_a_program_with_too_many_edits_is_not_tried() -> None:
    assert build_schema(PROGRAM, limit=3) is None
    assert build_schema("void main(void) { }") is None


def _main(line: int, lines: tuple[int, ...]) -> Diagnosis:
    found = Diagnosis.of("term_mismatch", "error", Text("a", "b", line))
    return Diagnosis(found.code, found.severity, found.message, found.message_ja, line, lines=lines)


def test_a_line_the_repair_agrees_with_or_never_tried_stays() -> None:
    schema = build_schema(PROGRAM)
    assert schema is not None
    from grader.repair.locate import Tried

    on_five = Tried(next(m for m in schema.mutants if m.line == 5), 0.0, True, "i <= 4")
    assert relocate(_main(5, (5,)), [on_five], {5, 9}) is None  # agrees
    assert relocate(_main(3, (3,)), [on_five], {5, 9}) is None  # line 3 holds no edit tried
    moved = relocate(_main(9, (9,)), [on_five], {5, 9})
    assert moved is not None and moved.line == 5 and moved.lines == (5, 9)
    assert moved.detail["repair"]["moved_from"] == 9 and moved.code == "term_mismatch"
    assert moved.detail["expressions"][0] == {"line": 5, "text": "i <= 4"}


def test_repair_changes_no_verdict_no_code_and_no_graded_value(engine) -> None:  # type: ignore[no-untyped-def]
    off = GradeConfig(images=False, strict_compiler=False, repair=False)
    for name in ("repair_ternary_band1_stops_early.vert", "correct_repair_form_rows.vert"):
        data = (LOCATED / name).read_bytes()
        with_repair, without = engine.grade(data, name, CONFIG).report, engine.grade(data, name, off).report
        assert with_repair.passed == without.passed and with_repair.codes == without.codes
        assert [f.max_abs_error for f in with_repair.frames] == [f.max_abs_error for f in without.frames]
        first = next((d for d in with_repair.diagnoses if d.severity == "error"), None)
        if name.startswith("correct_"):
            assert first is None
        else:
            assert first is not None and first.detail["repair"]["passes"]
            assert first.line == 19 and first.detail["repair"]["moved_from"] == 34
            before = next(d for d in without.diagnoses if d.severity == "error")
            assert before.line == 34 and before.message == first.message


def test_lines_the_repair_edits_are_testable_and_constants_an_array_size_needs_are_not() -> None:
    text = "const float k = 1.0;\nvoid main(void)\n{\n  const float c = 2.0;\n  float a = c; // note\n}\n"
    assert repair_sites.testable_lines(text) == {1, 3, 4, 5, 6}
    sized = "const int n = 2;\n#define M 3\nfloat a[n];\nvoid main(void)\n{\n  float b[M];\n"
    sized += "  for (int i = 0; i < n; i++)\n    b[i] = a[i];\n}\n"
    assert repair_sites.testable_lines(sized) == {5, 6, 7, 8, 9}  # i++ and b[M] are tested
    assert not _edits_on(mutation_sites(sized), 1) and not _edits_on(mutation_sites(sized), 2)


def test_a_float_loop_counters_step_is_never_edited() -> None:
    text = "void main(void)\n{\n  float x = 1.0;\n  while (x > 0.0)\n    x -= 0.25;\n}\n"
    sites = mutation_sites(text)
    assert not _edits_on(sites, 5) and _edits_on(sites, 4)


def test_an_exchange_is_one_mutant_in_two_places() -> None:
    text = "void main(void)\n{\n  vec3 n = vec3(1.0);\n  float x = n.x, y = n.z, z = n.y;\n}\n"
    schema = build_schema(text)
    assert schema is not None
    exchanged = [m for m in schema.mutants if m.edit.said == "n.z and n.y exchanged"]
    assert len(exchanged) == 1 and exchanged[0].line == 4
    assert schema.text.count(f"{SELECTOR} == {exchanged[0].number} ?") == 2


def test_a_bypass_of_the_readers_local_is_its_own_chain() -> None:
    from grader.repair.flow import flow_of, same_chain

    text = "void main(void)\n{\n  vec3 grey = vec3(E.r);\n  idiff = grey;\n  int k = 1;\n"
    text += "  idiff = sh[k];\n}\n"
    flow = flow_of(text)
    assert same_chain(flow, 3, 4, "grey", "E")  # grey -> E on the use: the definition is wrong
    assert same_chain(flow, 6, 5, "")  # the index the reader's line reads, re-defined
    assert not same_chain(flow, 5, 4, "grey", "E")
