"""Compile and link a student's shader with the scene's fixed shaders.

The outcome is data, not an exception: compile errors and link errors become
diagnoses on the student's own lines, each with a hint for the common mistakes.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from dataclasses import dataclass, field, replace
from typing import Any

import moderngl

from grader.errors import LinkFailed
from grader.gpu.context import compile_stage, link_program, uncached
from grader.report import Diagnosis
from grader.scenes.model import Scene
from grader.source.compile_hints import (
    explain,
    header_advice,
    portability_warnings,
    version_line,
)
from grader.source.compile_places import same_statement, written_above
from grader.source.decode import ShaderSource, non_ascii_outside_comments
from grader.source.glsl_log import CompilerMessage, parse_log
from grader.source.loops import CUT_OUTPUT, mentions_loops, with_loop_sentinel
from grader.source.paths import Skip, unwritten_path, with_output_sentinel
from grader.source.undefined import undefined_warnings
from grader.text import Text


@dataclass
class CompileResult:
    status: str  # "ok" | "compile_error" | "link_error" | "output_not_written" | "timeout"
    program: moderngl.Program | None = None
    log: str = ""
    messages: list[CompilerMessage] = field(default_factory=list)
    diagnoses: list[Diagnosis] = field(default_factory=list)
    loop_sentinel: bool = False  # the program also writes grader.source.loops.CUT_OUTPUT
    # Where a path may skip writing the output: the linked program first writes
    # grader.source.paths.SENTINEL into it (None: the student's own main is linked).
    output_skip: Skip | None = None


def _hint(text: str) -> Text:
    lowered = text.lower()
    if "'^'" in text or "`^'" in text or ("^" in text and "integer" in lowered):
        return Text(
            " In GLSL '^' is the bitwise XOR of integers, not a power: write x * x.",
            " GLSL の '^' は整数の排他的論理和で、べき乗ではありません。x * x と書いてください。",
        )
    match = re.search(r"[`'\"](\w+)'? undeclared|undeclared identifier.*?[`'\"](\w+)", text)
    name = (match.group(1) or match.group(2)) if match else None
    if name in {"x", "y", "z"}:
        return Text(
            f" '{name}' is not declared: take it from the normal, e.g. float {name} = n.{name};",
            f" '{name}' が宣言されていません。法線から取り出してください（例: float {name} = n.{name};）。",
        )
    if name:
        return Text(f" Declare '{name}' before using it.", f" '{name}' を使う前に宣言してください。")
    return Text("", "")  # "unexpected end of file": compile_hints says it, once in each language


def _compile_diagnosis(
    message: CompilerMessage, source: ShaderSource, also_on: list[int] | None = None
) -> Diagnosis:
    if message.line is not None and not 1 <= message.line <= len(source.lines):
        message = replace(message, line=None, column=None)  # never a line outside the file
    hint = _hint(message.text)
    explained = explain(message.text)
    # Japanese words only: Mesa's English stays in detail.excerpt, the compiler's output
    # the page shows under the message (and the English message).
    reported = "エラー" if message.severity == "error" else "警告"
    said = Text(message.text, f"コンパイラが報告した{reported}（原文は下の出力）")
    if explained is not None:
        translation, explained_hint = explained
        said = Text(message.text, translation)
        if not hint.en:
            hint = Text(" " + explained_hint.en, " " + explained_hint.ja)
    if also_on:
        listed = ", ".join(str(line) for line in also_on)
        hint += Text(
            f" (The same error is on line{'s' if len(also_on) > 1 else ''} {listed}.)",
            f"（同じエラーが {listed} 行目にもあります。）",
        )
    where = (
        Text(f"Line {message.line}", f"{message.line} 行目") if message.line else Text("Shader", "シェーダ")
    )
    if message.column:
        where += Text(f", column {message.column}", f" {message.column} 文字目")
    above = written_above(message.text, message.line, source.lines)
    open_above = above[0] if above else None
    if above is not None:
        hint = above[1]
    line = open_above or message.line
    made = Diagnosis.of(
        "compile_error" if message.severity == "error" else "compiler_warning",
        "error" if message.severity == "error" else "warning",
        Text(f"{where.en}: {said.en}.{hint.en}", f"{where.ja}: {said.ja}。{hint.ja}", line),
        column=None if open_above else message.column,
        detail={"excerpt": message.with_source(source.lines)},
    )
    return replace(made, lines=(open_above, message.line)) if open_above and message.line else made


def _non_ascii_diagnoses(source: ShaderSource) -> list[Diagnosis]:
    found = []
    for line, char in non_ascii_outside_comments(source.text)[:5]:
        found.append(
            Diagnosis.of(
                "non_ascii",
                "error",
                Text(
                    f"Line {line} has the character '{char}' (U+{ord(char):04X}) outside a comment. "
                    "GLSL allows only ASCII: a full-width space or symbol must be replaced.",
                    f"{line} 行目のコメント外に文字 '{char}' (U+{ord(char):04X}) があります。"
                    "GLSL は ASCII のみです。全角の空白や記号を半角に直してください。",
                    line,
                ),
            )
        )
    return found


# Mesa repeats the consequences of one mistake on every enclosing expression.
_CASCADE = ("operands to arithmetic operators must be numeric", "type mismatch")
_MAX_ERRORS = 8


def _root_errors(
    messages: list[CompilerMessage], lines: list[str]
) -> list[tuple[CompilerMessage, list[int]]]:
    """Each distinct error once, with the other lines it recurs on, without the
    follow-on errors Mesa adds for every expression enclosing the first (on the first
    line of a statement whose root error is lines below, `L1m1' undeclared)."""
    errors = [m for m in messages if m.severity == "error"]
    roots: dict[str, tuple[CompilerMessage, list[int]]] = {}
    for message in errors:
        if any(message.text.startswith(c) for c in _CASCADE):
            continue
        if message.text in roots:
            first, others = roots[message.text]
            if message.line and message.line != first.line and message.line not in others:
                others.append(message.line)
        else:
            roots[message.text] = (message, [])
    covered = {m.line for m, others in roots.values()} | {
        line for _, others in roots.values() for line in others
    }
    for message in errors:  # a follow-on error alone on its line is the only clue there
        of_root = any(n and message.line and same_statement(lines, message.line, n) for n in covered)
        if message.line not in covered and not of_root:
            covered.add(message.line)
            roots[f"{message.line}:{message.text}"] = (message, [])
    ordered = sorted(roots.values(), key=lambda item: (item[0].line or 0, item[0].column or 0))
    return ordered[:_MAX_ERRORS]


def _compile_failure(
    log: str, messages: list[CompilerMessage], source: ShaderSource, warnings: list[Diagnosis]
) -> CompileResult:
    """A compile error: each root error once, without what follows from another.

    Mesa's lexer stops at the first non-ASCII character outside a comment and reports
    "unexpected end of file" there: the `non_ascii` error says what is wrong, so the
    compiler's errors from that line on are folded into it (kept in its detail).  A
    variable whose initializer failed to compile is then "used uninitialized": that
    warning is folded into the error on the initializer's line."""
    errors = [_compile_diagnosis(m, source, others) for m, others in _root_errors(messages, source.lines)]
    if not errors:
        errors = [_compile_diagnosis(CompilerMessage("error", log.strip()), source)]
    strange = _non_ascii_diagnoses(source)
    if strange:
        first = min(d.line or 0 for d in strange)
        folded = [d for d in errors if d.line is None or d.line >= first]
        errors = [d for d in errors if d not in folded]
        strange[0] = replace(strange[0], detail={**strange[0].detail, "folded": [d.message for d in folded]})
    if errors:
        errors[0] = _with_advice(errors[0], source)
    else:
        strange[0] = _with_advice(strange[0], source)
    error_lines = {m.line for m in messages if m.severity == "error" and m.line}
    kept = [w for w in warnings if not _follows_from_errors(w, source, error_lines)]
    return CompileResult("compile_error", None, log, messages, strange + errors + kept)


def _follows_from_errors(warning: Diagnosis, source: ShaderSource, error_lines: set[int]) -> bool:
    """Whether a compiler warning is "'name' used uninitialized" for a variable whose
    declaration (its initializer included) spans a line with an error."""
    match = re.search(r"[`'\"](\w+)'? used uninitialized", warning.message)
    if match is None:
        return False
    from grader.source.syntax import parse  # only a failed compile with this warning reads it

    name = match.group(1)
    for node in _declarators(parse(source.compiler_text()).root_node):
        named = node.child_by_field_name("declarator")
        if named is not None and named.text == name.encode():
            span = range(node.start_point[0] + 1, node.end_point[0] + 2)
            if any(line in span for line in error_lines):
                return True
    return False


def _declarators(root: Any) -> list[Any]:
    found, stack = [], [root]
    while stack:
        node = stack.pop()
        if node.type == "init_declarator":
            found.append(node)
        stack.extend(node.children)
    return found


def _ok_warnings(warnings: list[Diagnosis], source: ShaderSource) -> list[Diagnosis]:
    """A program that compiled: the compiler's warnings, what macOS would reject, and
    what GLSL leaves undefined (grader.source.undefined)."""
    return warnings + version_warnings(source) + undefined_warnings(source.compiler_text(), warnings)


def version_warnings(source: ShaderSource) -> list[Diagnosis]:
    """What compiles here but not under macOS's OpenGL 4.1 core profile (compile_hints)."""
    return [Diagnosis.of("portability", "warning", m) for m in portability_warnings(source.text)]


def compile_shader(ctx: moderngl.Context, source: ShaderSource, scene: Scene) -> CompileResult:
    text = uncached(source.compiler_text())
    stage = compile_stage(scene.student_stage, text)
    messages = parse_log(stage.log)
    warnings = [_compile_diagnosis(m, source) for m in messages if m.severity != "error" and m.line]
    if not stage.ok:
        return _compile_failure(stage.log, messages, source, warnings)
    shaders = {name: scene.read_shader(path) for name, path in scene.fixed_shaders.items()}
    shaders[scene.student_stage] = text
    varyings = (scene.output, "gl_Position") if scene.student_stage == "vertex" else ()
    with_sentinel = _link_with_output_sentinel(ctx, source, shaders, scene, varyings)
    if with_sentinel is not None:
        program, skip, loop_sentinel = with_sentinel
        said = _ok_warnings(warnings, source)
        return CompileResult("ok", program, stage.log, messages, said, loop_sentinel, skip)
    sentinel = _link_with_loop_sentinel(ctx, source.compiler_text(), shaders, scene.student_stage, varyings)
    if sentinel is not None:
        return CompileResult(
            "ok", sentinel, stage.log, messages, _ok_warnings(warnings, source), loop_sentinel=True
        )
    try:
        program = link_program(ctx, shaders, varyings)
    except LinkFailed as exc:
        failure = _feedback_failure(ctx, exc, source, shaders)
        if isinstance(failure, list):
            endless = _endless_before(source, scene)
            if endless is not None:  # the cause: nothing after that loop runs
                return CompileResult("timeout", None, exc.log, messages, [endless, *warnings])
            return CompileResult("output_not_written", None, exc.log, messages, [*failure, *warnings])
        linked = _with_advice(_link_diagnosis(failure.log, scene, source.text), source)
        return CompileResult("link_error", None, failure.log, messages, [linked, *warnings])
    return CompileResult("ok", program, stage.log, messages, _ok_warnings(warnings, source))


def _feedback_failure(
    ctx: moderngl.Context, failed: LinkFailed, source: ShaderSource, shaders: dict[str, str]
) -> LinkFailed | list[Diagnosis]:
    """What a link that failed with transform feedback means for the student.

    The grader's capture must never be the student's error: if the program links
    without it, an output it could not find was declared but never written (a graded
    failure, grader.source.outputs), or was not declared (the link error says so);
    if it does not link at all, that link error is the student's.
    """
    # Loaded by the first failed link, not with the engine: a passing grade never reads it.
    from grader.source.outputs import missing_feedback_outputs, output_not_written_diagnosis

    names = missing_feedback_outputs(failed.log)
    if not names:
        return failed
    try:
        link_program(ctx, shaders).release()
    except LinkFailed as plain:
        return plain
    found = [output_not_written_diagnosis(source.text, name) for name in names]
    if any(diagnosis is None for diagnosis in found):
        return failed  # not declared: "the vertex shader has no output ..."
    return [diagnosis for diagnosis in found if diagnosis is not None]


def _endless_before(source: ShaderSource, scene: Scene) -> Diagnosis | None:
    """Where an output is never written because a loop before it never ends, that loop's
    error (grader.source.endless): a loop nothing in which changes its condition, or,
    where every path through main writes the output as written, the first loop that is
    not plainly counted (the driver dropped the write, so it proved that loop endless).
    None where no such loop is found."""
    from grader.source.endless import endless_diagnosis, endless_loops, unproven_loops  # rarely

    text = source.compiler_text()
    lines = endless_loops(text)
    if not lines and unwritten_path(text, scene.output) is None:
        lines = unproven_loops(text)
    return endless_diagnosis(lines[0], scene.output) if lines else None


def _link_with_output_sentinel(
    ctx: moderngl.Context,
    source: ShaderSource,
    shaders: dict[str, str],
    scene: Scene,
    varyings: tuple[str, ...],
) -> tuple[moderngl.Program, Skip, bool] | None:
    """Where the parse tree says a path through main may skip writing the output, the
    program whose main first writes the sentinel into it (grader.source.paths), with the
    loop sentinel too when there are loops: (program, where, carries the loop sentinel).

    None, and the student's own text is linked, where every path writes it, where a local
    hides the output (the failed link says so on the hiding line), where nothing writes it
    at all (the same), or where the variant does not link."""
    text = source.compiler_text()
    if scene.student_stage != "vertex":
        return None
    skip = unwritten_path(text, scene.output)
    if skip is None:
        return None
    from grader.source.outputs import hiding_declarations  # as _feedback_failure: rarely needed

    if hiding_declarations(text, scene.output):
        return None
    if skip.kind == "unseen" and "#define" not in text:
        return None  # never written: the driver drops the output, and the link says so
    variant = with_output_sentinel(text, scene.output)
    if variant is None:
        return None
    looped = _link_with_loop_sentinel(ctx, variant, shaders, scene.student_stage, varyings)
    if looped is not None:
        return looped, skip, True
    try:
        return link_program(ctx, {**shaders, scene.student_stage: uncached(variant)}, varyings), skip, False
    except LinkFailed:
        return None


def _link_with_loop_sentinel(
    ctx: moderngl.Context,
    text: str,
    shaders: dict[str, str],
    stage: str,
    varyings: tuple[str, ...],
) -> moderngl.Program | None:
    """For a student's shader with loops, the program that also reports a loop the driver
    cut (grader.source.loops): a captured output of a vertex shader, a second colour
    output of a fragment shader.  None when there are no loops or that variant does not
    link, and the student's own text is linked instead, so the instrumentation never shows."""
    if stage not in ("vertex", "fragment") or not mentions_loops(text):
        return None
    variant = with_loop_sentinel(text, stage)
    if variant is None:
        return None
    captured = (*varyings, CUT_OUTPUT) if stage == "vertex" else ()
    try:
        return link_program(ctx, {**shaders, stage: uncached(variant)}, captured)
    except LinkFailed:
        return None


def _with_advice(diagnosis: Diagnosis, source: ShaderSource) -> Diagnosis:
    """The first error, with what its #version line (or its lack) has to do with it."""
    advice = header_advice(source.text)
    if advice is None:
        return diagnosis
    version = version_line(source.text)
    kind = "missing_version" if version.number is None else "es_header" if version.es else "version_mismatch"
    advised = diagnosis.with_text(diagnosis.text + Text(f" {advice.en}", f" {advice.ja}"))
    return replace(advised, detail={**diagnosis.detail, "advice": kind, "version_line": advice.line})


def _link_diagnosis(log: str, scene: Scene, text: str) -> Diagnosis:
    body = " ".join(m.text for m in parse_log(log)) or log.strip()
    if f"varying {scene.output} undeclared" in log:
        from grader.source.misnamed_output import misnamed_output  # a failed link only

        renamed = misnamed_output(text, scene.output)
        if renamed is not None:
            return _renamed_output(renamed, scene.output, log)
        return Diagnosis.of(
            "link_error",
            "error",
            Text(
                f"The vertex shader has no output 'out vec3 {scene.output};'. The fixed fragment "
                f"shader reads '{scene.output}': keep its name and type from the template.",
                f"頂点シェーダに出力 'out vec3 {scene.output};' がありません。固定のフラグメント"
                f"シェーダは '{scene.output}' を読みます。テンプレートの名前と型のままにしてください。",
            ),
            detail={"log": log},
        )
    from grader.source.declarations import link_error_at  # a failed link only

    placed = link_error_at(log, text, scene.student_stage)
    if placed is not None:
        return placed
    fixed = Text("vertex", "頂点") if scene.student_stage == "fragment" else Text("fragment", "フラグメント")
    return Diagnosis.of(
        "link_error",
        "error",
        Text(
            f"Linking with the fixed {fixed.en} shader failed: {body}. Keep the template's "
            "inputs and outputs (names and types).",
            f"固定の{fixed.ja}シェーダとのリンクに失敗しました: {body}。テンプレートの"
            "入出力（名前と型）を変えないでください。",
        ),
        detail={"log": log},
    )


def _renamed_output(renamed: tuple[int, str], output: str, log: str) -> Diagnosis:
    """The link error on the declaration of the output named like the expected one."""
    line, name = renamed
    said = Text(
        f"The output is declared as '{name}', but the fixed fragment shader reads "
        f"'{output}' (names are case-sensitive): declare it as 'out vec3 {output};' "
        "and write that name.",
        f"出力が '{name}' と宣言されていますが、固定のフラグメントシェーダは "
        f"'{output}' を読みます（名前は大文字・小文字を区別します）。'out vec3 {output};' "
        "と宣言し、その名前に書き込んでください。",
        line,
    )
    return replace(Diagnosis.of("link_error", "error", said, detail={"log": log}), lines=(line,))


class StrictCheck:
    """glslangValidator (a strict, reference compiler) run beside the driver's compile.

    Students also run the course program on macOS, whose OpenGL stops at 4.1 and whose
    compiler is stricter than Mesa's; what glslang rejects becomes a warning.  It runs
    as a subprocess started before the GL work and collected after it, so it costs
    no wall-clock time of its own.
    """

    def __init__(self, source: ShaderSource, stage: str) -> None:
        self._process: subprocess.Popen[bytes] | None = None
        tool = shutil.which("glslangValidator")
        if tool is None:
            return
        flag = {"vertex": "vert", "fragment": "frag"}[stage]
        try:
            self._process = subprocess.Popen(
                [tool, "--stdin", "-S", flag],
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                stderr=subprocess.DEVNULL,
            )
            assert self._process.stdin is not None
            self._process.stdin.write(source.compiler_text().encode("utf-8"))
            self._process.stdin.close()
            self._process.stdin = None  # so communicate() only collects the output
        except OSError:
            self.cancel()

    def cancel(self) -> None:
        if self._process is not None:
            self._process.kill()
            self._process.communicate()
            self._process = None

    def warnings(self) -> list[Diagnosis]:
        if self._process is None:
            return []
        try:
            stdout, _ = self._process.communicate(timeout=10)
        except (OSError, subprocess.TimeoutExpired):
            self.cancel()
            return []
        if self._process.returncode == 0:
            return []
        found = []
        for message in parse_log(stdout.decode("utf-8", errors="replace")):
            if message.severity != "error" or message.line is None:
                continue
            found.append(
                Diagnosis.of(
                    "portability",
                    "warning",
                    Text(
                        f"Line {message.line}: a strict compiler (glslangValidator) rejects this: "
                        f"{message.text}. It may fail on other drivers, e.g. macOS.",
                        f"{message.line} 行目: 厳格なコンパイラ (glslangValidator) はこれを拒否します: "
                        f"{message.text}。macOS など他のドライバでは失敗するかもしれません。",
                        message.line,
                    ),
                )
            )
        return found
