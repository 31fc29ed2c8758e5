"""Outputs the shader declares but never writes.

The driver removes an output that no path through `main` writes, and then transform
feedback (how the grader reads per-vertex values) cannot find it: Mesa's linker says
"Transform feedback varying idiff undeclared".  That is the grader's setup talking,
not the student's program, which links and runs in the course program with an
undefined colour.  So the student hears what happened in their file: the output is
never written, most often because a local `vec3 idiff` (or a parameter of that name)
hides it, on the line that declares the hiding name.

A scanner over the comment-free code (grader.source.loops's tokens), not a parser: it
needs declarations by name and brace depth, and keeps the file's line numbers.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from grader.report import Diagnosis
from grader.source.loops import blank_comments, code_tokens
from grader.text import Text

_UNDECLARED = re.compile(r"[Tt]ransform feedback varying (\w+) undeclared")
_TYPES = frozenset(
    [
        "float",
        "int",
        "uint",
        "bool",
        "double",
        "vec2",
        "vec3",
        "vec4",
        "ivec2",
        "ivec3",
        "ivec4",
        "uvec2",
        "uvec3",
        "uvec4",
        "bvec2",
        "bvec3",
        "bvec4",
        "dvec2",
        "dvec3",
        "dvec4",
        "mat2",
        "mat3",
        "mat4",
        "mat2x2",
        "mat2x3",
        "mat2x4",
        "mat3x2",
        "mat3x3",
        "mat3x4",
        "mat4x2",
        "mat4x3",
        "mat4x4",
    ]
)
_QUALIFIERS = frozenset(
    ["const", "in", "out", "inout", "highp", "mediump", "lowp", "precise", "invariant", "flat", "smooth"]
)


@dataclass(frozen=True)
class Hiding:
    line: int
    kind: str  # "local" | "parameter"
    function: str


def missing_feedback_outputs(log: str) -> list[str]:
    """The outputs a failed link could not capture by transform feedback."""
    return _UNDECLARED.findall(log)


def _lines(code: str) -> list[int]:
    starts = [0] + [k + 1 for k, c in enumerate(code) if c == "\n"]
    return starts


def _line_at(starts: list[int], offset: int) -> int:
    low, high = 0, len(starts)
    while high - low > 1:
        middle = (low + high) // 2
        if starts[middle] <= offset:
            low = middle
        else:
            high = middle
    return low + 1


def declared_output_line(text: str, name: str) -> int | None:
    """The line of the global `out ... name;` declaration, or None when there is none."""
    code = blank_comments(text)
    tokens = code_tokens(code)
    depth = 0
    statement_start = 0
    for k, (token, offset) in enumerate(tokens):
        if token in "{}":
            depth += 1 if token == "{" else -1
            statement_start = k + 1
        elif token == ";":
            statement_start = k + 1
        elif token == name and depth == 0 and "out" in (t for t, _ in tokens[statement_start:k]):
            return _line_at(_lines(code), offset)
    return None


def hiding_declarations(text: str, name: str) -> list[Hiding]:
    """Locals and parameters named `name` inside functions: each hides the global output."""
    code = blank_comments(text)
    tokens = code_tokens(code)
    starts = _lines(code)
    found: list[Hiding] = []
    depth = parens = 0
    statement_start = 0
    function = ""
    for k, (token, offset) in enumerate(tokens):
        if token == "(":
            if depth == 0 and parens == 0 and k > 0:
                function = tokens[k - 1][0]
            parens += 1
        elif token == ")":
            parens -= 1
        elif token in "{}":
            depth += 1 if token == "{" else -1
            statement_start = k + 1
        elif token == ";":
            statement_start = k + 1
        elif token == name and k > 0 and _declares(tokens, statement_start, k, parens):
            if depth > 0:
                found.append(Hiding(_line_at(starts, offset), "local", function))
            elif parens == 1:
                found.append(Hiding(_line_at(starts, offset), "parameter", function))
    return found


def _declares(tokens: list[tuple[str, int]], start: int, k: int, parens: int) -> bool:
    """Whether tokens[k] is the name being declared: right after a type (`vec3 idiff`,
    `in vec3 idiff`), or after a comma in a declaration (`vec3 a, idiff`)."""
    before = tokens[k - 1][0]
    if before in _TYPES:
        return True
    if before != ",":
        return False
    level = 0
    for j in range(k - 1, start - 1, -1):  # a comma of the declaration itself, not of a call
        level += {")": 1, "(": -1}.get(tokens[j][0], 0)
        if level < 0:
            return False
    words = [t for t, _ in tokens[start:k] if t not in _QUALIFIERS]
    return parens == 0 and bool(words) and words[0] in _TYPES


def output_not_written_diagnosis(text: str, name: str) -> Diagnosis | None:
    """The student's error when the output `name` is never written (None: it is not even
    declared, which the link error already says in the student's terms)."""
    hidden = hiding_declarations(text, name)
    if name == "gl_Position":
        return Diagnosis.of(
            "output_not_written",
            "error",
            Text(
                "gl_Position is never written: the course program would draw nothing. Keep the "
                "template's 'gl_Position = mc * pv;' in main.",
                "gl_Position に値が書き込まれていません。授業のプログラムは何も描きません。"
                "テンプレートの 'gl_Position = mc * pv;' を main に残してください。",
            ),
            detail={"output": name},
        )
    declared = declared_output_line(text, name)
    if declared is None:
        return None
    if hidden:
        first = hidden[0]
        if first.kind == "parameter":
            what = Text("a parameter", "引数")
            fix = Text(
                f"Rename the parameter, and assign the output '{name}' itself.",
                f"引数の名前を変えて、出力 '{name}' そのものに代入してください。",
            )
        else:
            what = Text("a local variable", "ローカル変数")
            fix = Text(
                f"Remove the type in front of '{name}' on line {first.line}, so that it assigns the output.",
                f"{first.line} 行目の '{name}' の前の型を消して、出力に代入してください。",
            )
        return Diagnosis.of(
            "output_not_written",
            "error",
            Text(
                f"Line {first.line} declares {what.en} '{name}' in {first.function}(), which hides the "
                f"output '{name}' of line {declared}: what you assign goes to that "
                f"{'parameter' if first.kind == 'parameter' else 'variable'}, and the output is never "
                f"written (the course program shows an undefined colour). {fix.en}",
                f"{first.line} 行目で {first.function}() の{what.ja} '{name}' を宣言しているため、"
                f"{declared} 行目の出力 '{name}' が隠れています。代入はその{what.ja}に入り、"
                f"出力には何も書き込まれません（授業のプログラムでは色が不定になります）。"
                f"{fix.ja}",
                first.line,
            ),
            detail={"output": name, "declared_on": declared, "hidden_on": [h.line for h in hidden]},
        )
    return Diagnosis.of(
        "output_not_written",
        "error",
        Text(
            f"The output '{name}' declared on line {declared} is never written on the way through "
            "main (the course program shows an undefined colour). Assign it in main.",
            f"{declared} 行目で宣言した出力 '{name}' に、main の中で値が書き込まれていません"
            "（授業のプログラムでは色が不定になります）。main で代入してください。",
            declared,
        ),
        detail={"output": name, "declared_on": declared, "hidden_on": []},
    )
