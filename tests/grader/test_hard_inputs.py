"""Uploads as students' editors really write them, and uploads that are not shaders."""

from __future__ import annotations

from pathlib import Path

import pytest

from grader.config import GradeConfig
from grader.errors import RejectedSource
from grader.source.decode import decode_shader
from grader.source.reading import _read_or_refusal, read_program
from grader.source.summands import MAX_READS, TooLargeToRead

CORPUS = Path(__file__).parent / "corpus"
CONFIG = GradeConfig(images=False, strict_compiler=False)
CORRECT = (CORPUS / "correct_int_literals.vert").read_text(encoding="utf-8")


def windows_style(text: str) -> bytes:
    """BOM, CRLF line ends and a Shift_JIS comment, as a Windows editor saves it."""
    commented = text.replace("void main(void)", "// 放射照度を計算する\nvoid main(void)")
    return b"\xef\xbb\xbf" + commented.replace("\n", "\r\n").encode("cp932")


def test_bom_crlf_shift_jis_is_graded_and_warned(engine) -> None:  # type: ignore[no-untyped-def]
    data = b"\xef\xbb\xbf" + CORRECT.replace("\n", "\r\n").encode("utf-8")
    report = engine.grade(data, "bom.vert", CONFIG).report
    assert report.status == "graded" and report.passed
    warning = next(d for d in report.diagnoses if d.code == "source_warning")
    assert warning.line == 1 and "BOM" in warning.message and "BOM" in warning.message_ja


def test_shift_jis_comment_keeps_line_numbers(engine) -> None:  # type: ignore[no-untyped-def]
    broken = windows_style(CORRECT.replace("(x * x - y * y)", "(x^2 - y * y)"))
    report = engine.grade(broken[3:], "sjis.vert", CONFIG).report  # no BOM: plain Shift_JIS
    assert report.status == "compile_error"
    error = next(d for d in report.diagnoses if d.code == "compile_error")
    student_lines = broken[3:].decode("cp932").split("\r\n")
    assert "x^2" in student_lines[error.line - 1]
    assert decode_shader(broken[3:], max_bytes=65536).encoding == "cp932"


def test_windows_file_with_everything_passes(engine) -> None:  # type: ignore[no-untyped-def]
    report = engine.grade(windows_style(CORRECT), "win.vert", CONFIG).report
    assert report.passed


@pytest.mark.parametrize(
    ("data", "words"),
    [
        (b"", "empty"),
        (b"  \n\t\r\n  ", "empty"),
        (b"#version 410 core\n\x00\x01\x02binary", "NUL"),
        (b"\x89PNG\r\n\x1a\n\xff\xfe\xfd\xfc\x80\x81", "neither UTF-8 nor Shift_JIS"),
        (b"#version 410 core\n\x07void main(){}", "control character"),
        (b"// x\n" * 20000, "limit"),
    ],
    ids=["empty", "whitespace", "nul", "binary", "control", "oversized"],
)
def test_rejected_uploads(engine, data: bytes, words: str) -> None:  # type: ignore[no-untyped-def]
    report = engine.grade(data, "upload.vert", CONFIG).report
    assert report.status == "rejected"
    assert not report.passed and report.score == 0
    (rejected,) = report.diagnoses
    assert rejected.code == "rejected" and words in rejected.message and rejected.message_ja
    with pytest.raises(RejectedSource):
        decode_shader(data, max_bytes=CONFIG.max_source_bytes)


def test_size_limit_is_configurable(engine) -> None:  # type: ignore[no-untyped-def]
    small = GradeConfig(images=False, max_source_bytes=100)
    assert engine.grade(CORRECT.encode(), "a.vert", small).report.status == "rejected"
    assert engine.grade(CORRECT.encode(), "a.vert", CONFIG).report.status == "graded"


def test_full_width_space_in_code_is_pointed_out(engine) -> None:  # type: ignore[no-untyped-def]
    text = CORRECT.replace("  idiff = kdiff * e;", "  idiff = kdiff\u3000* e;")
    report = engine.grade(text.encode("utf-8"), "fw.vert", CONFIG).report
    assert report.status == "compile_error"
    hint = next(d for d in report.diagnoses if d.code == "non_ascii")
    assert "U+3000" in hint.message and text.split("\n")[hint.line - 1].count("\u3000") == 1


def test_optimizer_removed_uniforms_are_not_errors(engine) -> None:  # type: ignore[no-untyped-def]
    # No mw, no nv use, sh shortened to sh[0]: a constant shader that still links.
    text = """#version 410 core
layout (location = 0) in vec4 pv;
layout (location = 1) in vec4 nv;
uniform mat4 mw;
uniform mat4 mc;
uniform mat4 mg;
uniform vec3 sh[10];
out vec3 idiff;
void main(void) { idiff = 0.8 * 0.886227 * sh[0]; gl_Position = mc * pv; }
"""
    report = engine.grade(text.encode(), "short.vert", CONFIG).report
    assert report.status == "graded"
    assert not report.passed
    assert "term_mismatch" in report.codes  # it is wrong, but graded, not an error


def test_strict_compiler_warns_where_mesa_is_lenient(engine) -> None:  # type: ignore[no-untyped-def]
    # A stray ';' after a function body: Mesa accepts it, glslang (and stricter drivers) do not.
    text = CORRECT.rstrip() + ";\n"
    report = engine.grade(text.encode(), "semi.vert", GradeConfig(images=False)).report
    assert report.passed  # graded as Mesa runs it...
    warning = next(d for d in report.diagnoses if d.code == "portability")
    assert warning.severity == "warning" and warning.line == len(text.rstrip("\n").split("\n"))


def test_version_above_macos_limit_is_a_portability_warning(engine) -> None:  # type: ignore[no-untyped-def]
    text = CORRECT.replace("#version 410 core", "#version 450 core")
    report = engine.grade(text.encode(), "v450.vert", CONFIG).report
    assert report.passed
    (warning,) = [d for d in report.diagnoses if d.code == "portability"]
    assert warning.line == 1 and "410" in warning.message and "macOS" in warning.message_ja


def _long_sum(weight: str, terms: int) -> bytes:
    """A sum of `terms` coefficient reads: a parse tree `terms` deep, past Python's
    recursion limit (1,000), and N² steps for a reader that walks up from each read."""
    junk = " + ".join(f"{weight} * sh[{k % 9}] * x" for k in range(terms))
    summed = f"  vec3 junk = {junk};\n  idiff = kdiff * (e + junk);"
    return CORRECT.replace("  idiff = kdiff * e;", summed).encode()


def test_a_sum_of_1200_terms_is_graded_by_its_values(engine) -> None:  # type: ignore[no-untyped-def]
    """A long but valid shader: its verdict by the numbers, its diagnosis the measurement
    alone (the program is too large to read), never an internal error."""
    assert "  idiff = kdiff * e;" in CORRECT
    zero = engine.grade(_long_sum("0.0", 1200), "long.vert", CONFIG).report
    assert zero.status == "graded" and zero.passed, zero.codes
    wrong = engine.grade(_long_sum("0.001", 1200), "long.vert", CONFIG).report
    assert wrong.status == "graded" and not wrong.passed
    assert "internal_error" not in wrong.codes and wrong.codes, wrong.codes


def test_a_program_too_long_to_read_is_read_once_and_refused_from_the_cache() -> None:
    """Three steps of a failing grade ask for the reading; a refused source is parsed
    once, not three times (the refusal is cached as the reading is), and each asker
    still gets the refusal."""
    text = _long_sum("0.001", MAX_READS + 50).decode()
    before = _read_or_refusal.cache_info()
    for _ in range(3):
        with pytest.raises(TooLargeToRead, match=f"more than {MAX_READS}"):
            read_program(text)
    after = _read_or_refusal.cache_info()
    assert (after.misses - before.misses, after.hits - before.hits) == (1, 2)
