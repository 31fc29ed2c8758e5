"""Where the student declares what a link error or a uniform's type is about.

Mesa's linker names no line: "vertex shader output `idiff' declared as type `vec4',
but fragment shader input declared as type `vec3'"; feeding `uniform vec4 sh[10]` the
ten vec3 the program uploads fails with "invalid uniform size".  Both name the variable,
and the student's own declaration of it is where the fix goes (`out vec3 idiff;`,
`uniform vec3 sh[10];`).  Read from the student's text, its comments left out, so the
line is the student's own (loaded by a failed link or upload only)."""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from typing import Any

from grader.report import Diagnosis
from grader.text import Text

_COMMENTS = re.compile(r"/\*.*?\*/|//[^\n]*", re.DOTALL)
_TYPES = re.compile(
    r"[`'\"](\w+)' declared as type [`'\"](\w+)', but \w+ shader \w+ declared as type [`'\"](\w+)'"
)
_NAMED = re.compile(r"[`'\"](\w+)'")


@dataclass(frozen=True)
class Declared:
    line: int
    text: str  # the declaration as written on its line, comments left out
    name: str
    type: str  # the type it is declared with


def _without_comments(text: str) -> str:
    """The text with its comments blanked, every line kept where it was."""
    return _COMMENTS.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), text)


def declaration(text: str, qualifier: str, name: str) -> Declared | None:
    """The first declaration of `name` with the storage `qualifier` (`out`, `in`,
    `uniform`), layout and precision qualifiers and a declaration of several names
    (`uniform mat4 mw, mc, mg;`) allowed."""
    pattern = re.compile(
        rf"(?:^|[;\s)}}])(?:layout\s*\([^)]*\)\s*)?(?:\w+\s+)*?{qualifier}\s+(?:(?:highp|mediump|lowp|"
        rf"flat|smooth|noperspective)\s+)*(\w+)\s+(?:\w+\s*(?:\[[^\]]*\])?\s*,\s*)*{re.escape(name)}\b"
        r"\s*(?:\[[^\]]*\])?\s*[,;=]"
    )
    for number, row in enumerate(_without_comments(text).split("\n"), 1):
        match = pattern.search(row)
        if match:
            return Declared(number, row.strip(), name, match.group(1))
    return None


def linked_declaration(log: str, text: str, stage: str) -> tuple[Declared, str | None] | None:
    """The student's declaration a link log is about, and the type the fixed stage
    expects where the log says it (None where it names the variable only)."""
    qualifier = "out" if stage == "vertex" else "in"
    typed = _TYPES.search(log)
    if typed is not None:
        found = declaration(text, qualifier, typed.group(1))
        if found is not None:
            mine, theirs = typed.group(2), typed.group(3)
            return found, theirs if mine == found.type else mine
    for name in dict.fromkeys(_NAMED.findall(log)):
        found = declaration(text, qualifier, name)
        if found is not None:
            return found, None
    return None


def uniform_declaration(message: str, text: str) -> Declared | None:
    """The declaration of the uniform an upload error names (`uniform sh: ...`)."""
    named = re.match(r"uniform (\w+):", message)
    return declaration(text, "uniform", named.group(1)) if named else None


def _on(line: int, text: Text, detail: dict[str, Any]) -> Diagnosis:
    said = Text(text.en, text.ja, line)
    return replace(Diagnosis.of("link_error", "error", said, detail=detail), lines=(line,))


def link_error_at(log: str, text: str, stage: str) -> Diagnosis | None:
    """A failed link on the student's declaration of the variable its log names."""
    found = linked_declaration(log, text, stage)
    if found is None:
        return None
    declared, expected = found
    fixed = Text("fragment", "フラグメント") if stage == "vertex" else Text("vertex", "頂点")
    if expected is not None and expected != declared.type:
        said = Text(
            f"Line {declared.line}: '{declared.text}' declares {declared.name} as {declared.type}, but the "
            f"fixed {fixed.en} shader has it as {expected}: declare it as {expected}, as in the template, "
            f"and compute a {expected} for it.",
            f"{declared.line} 行目の '{declared.text}' は {declared.name} を {declared.type} と宣言して"
            f"いますが、固定の{fixed.ja}シェーダでは {expected} です。"
            f"テンプレートの通り {expected} と宣言し、{expected} の値を計算してください。",
        )
    else:
        said = Text(
            f"Linking with the fixed {fixed.en} shader failed on {declared.name}, declared on line "
            f"{declared.line} ('{declared.text}'): keep it as the template declares it (name, type and "
            "qualifiers).",
            f"固定の{fixed.ja}シェーダとのリンクが {declared.name} で失敗しました（{declared.line} 行目: "
            f"'{declared.text}'）。テンプレートの宣言（名前・型・修飾子）のままにしてください。",
        )
    return _on(declared.line, said, {"log": log, "declared": declared.type, "expected": expected})


def uniform_error_at(message: str, text: str) -> Diagnosis | None:
    """A uniform whose type is not what the program feeds, on its declaration."""
    declared = uniform_declaration(message, text)
    if declared is None:
        return None
    said = Text(
        f"Line {declared.line}: '{declared.text}' declares the uniform {declared.name} as {declared.type}, "
        f"which is not what the program feeds ({message}). Keep the template's declarations: mat4 mw, mc, "
        "mg and vec3 sh[10].",
        f"{declared.line} 行目の '{declared.text}' は uniform {declared.name} を {declared.type} と宣言して"
        f"いますが、プログラムが与える型と違います ({message})。テンプレートの宣言 (mat4 mw, mc, mg と "
        "vec3 sh[10]) のままにしてください。",
    )
    return _on(declared.line, said, {"declared": declared.type})
