"""The log parser, on logs produced by the real driver here and on other drivers' forms."""

from __future__ import annotations

from grader.gpu.context import compile_stage, uncached
from grader.source.glsl_log import CompilerMessage, parse_log


def test_real_mesa_errors_and_warnings(engine) -> None:  # type: ignore[no-untyped-def]
    source = """#version 410 core
out vec3 idiff;
void main(void) {
  float q;
  int i = 1.0;
  idiff = vec3(q);
}
"""
    with engine.ctx:  # an engine makes its context current only while it grades
        stage = compile_stage("vertex", source)
    assert not stage.ok
    messages = parse_log(stage.log)
    errors = [m for m in messages if m.severity == "error"]
    assert errors and errors[0].line == 5 and errors[0].column is not None
    assert "int" in errors[0].text


def test_real_mesa_warning_on_a_shader_that_compiles(engine) -> None:  # type: ignore[no-untyped-def]
    source = "#version 410 core\nvoid main(void) { float q; gl_Position = vec4(q); }\n"
    with engine.ctx:
        for _ in range(2):  # the second compile must not come from a cache with an empty log
            stage = compile_stage("vertex", uncached(source))
    assert stage.ok
    (warning,) = parse_log(stage.log)
    assert warning.severity == "warning" and warning.line == 2 and "uninitialized" in warning.text


def test_real_mesa_preprocessor_error_from_a_bom(engine) -> None:  # type: ignore[no-untyped-def]
    with engine.ctx:
        stage = compile_stage("vertex", "\ufeff#version 410 core\nvoid main(void) {}\n")
    (message,) = [m for m in parse_log(stage.log) if m.severity == "error"]
    assert message.line == 1 and "HASH_TOKEN" in message.text and message.text.startswith("preprocessor")


def test_mesa_form() -> None:
    (m,) = parse_log("0:36(25): error: LHS of `^' must be an integer\n")
    assert m == CompilerMessage("error", "LHS of `^' must be an integer", 36, 25)


def test_nvidia_form() -> None:
    log = (
        '0(36) : error C1008: undefined variable "x"\n'
        '0(40) : warning C7050: "v" might be used before being initialized\n'
    )
    first, second = parse_log(log)
    assert (first.severity, first.line, first.column) == ("error", 36, None)
    assert first.text == 'C1008: undefined variable "x"'
    assert (second.severity, second.line) == ("warning", 40)


def test_glslang_and_apple_forms() -> None:
    log = (
        "ERROR: 0:12: 'x' : undeclared identifier\nWARNING: ggsample10.vert:3: '' : extension not supported\n"
    )
    first, second = parse_log(log)
    assert (first.severity, first.line, first.text) == ("error", 12, "'x' : undeclared identifier")
    assert (second.severity, second.line) == ("warning", 3)


def test_banner_lines_dropped_and_free_text_kept() -> None:
    log = "GLSL Linker failed\n\nProgram\n=======\nerror: Transform feedback varying idiff undeclared.\n"
    (m,) = parse_log(log)
    assert m.severity == "error" and m.line is None and "idiff undeclared" in m.text


def test_caret_excerpt() -> None:
    m = CompilerMessage("error", "bad", 2, 5)
    excerpt = m.with_source(["line one", "abc def"]).splitlines()
    assert excerpt[1] == "   2 | abc def"
    assert excerpt[2] == "     |     ^"
