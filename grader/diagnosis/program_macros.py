"""Coefficients read through macros (`#define L21 sh[7]`) or locals (`float L20 =
sh[7][c];`): one whose name says another coefficient than its value is named as the
mistake, and expressions read in the expanded code are given back in the macro's name
where the student's line uses it."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.coefficient_aliases import coefficient_aliases
from grader.source.coefficient_macros import CoefficientMacro, coefficient_macros
from grader.source.number_macros import number_macros
from grader.text import Text

_SUM = re.compile(r"(?: It belongs in the sum on line \d+ |\d+ 行目の和（).*$", re.DOTALL)  # missing_in_sum's


def misnamed(d: Diagnosis, pointers: Pointers) -> Diagnosis:
    """A term finding on a coefficient read through a macro whose name says another
    one (`#define L21 sh[5]`, `float L20 = sh[7][c];`): that definition is what is
    wrong, named first."""
    if d.code != "term_mismatch":
        return d
    coefficients = {int(k) for k in d.detail.get("coefficients", [])}
    wrong = [
        m for m in (*coefficient_macros(pointers.text, pointers.uniform),
                    *coefficient_aliases(pointers.text, pointers.uniform))
        if m.meant is not None and m.meant != m.index and {m.meant, m.index} & coefficients
    ]  # fmt: skip
    if not wrong:
        return d
    u = pointers.uniform
    said = Text("", "")
    for m in wrong:
        said += Text(
            f" {m.name} is {u}[{m.meant}] by its name, but line {m.line} defines it as {u}[{m.index}] "
            f"({m.text}).",
            f"{m.name} は名前では {u}[{m.meant}] ですが、{m.line} 行目で {u}[{m.index}] と定義されています"
            f"（{m.text}）。",
        )
    lines = list(dict.fromkeys([m.line for m in wrong] + list(d.lines)))
    before, measured = list(d.detail.get("expressions", [])), d.text
    if d.detail.get("kind") == "missing":  # read under the wrong name, not left out of a sum
        before, measured = [], Text(_SUM.sub("", measured.en), _SUM.sub("", measured.ja))
    expressions = [expression(m.line, m.text) for m in wrong] + before
    detail = {**d.detail, "expressions": expressions}
    return replace(d.with_text(measured + said), line=lines[0], lines=tuple(lines), detail=detail)


def as_written(d: Diagnosis, pointers: Pointers) -> Diagnosis:
    """Expressions read through a coefficient's macro, in the macro's name where the
    student's line uses it (`sh[1] * z` on a line that says `L1m1 * z`)."""
    expressions = d.detail.get("expressions")
    macros = coefficient_macros(pointers.text, pointers.uniform)
    rows = pointers.text.split("\n")
    numbers = sorted(
        ((m.name, m.expansion) for m in number_macros(pointers.text)), key=lambda pair: -len(pair[1])
    )  # the longest first: `sqrt(3.14159)` is K4 before 3.14159 is PI
    if not expressions or not (macros or numbers):
        return d
    written = []
    for e in expressions:
        row = rows[e["line"] - 1] if 0 < e["line"] <= len(rows) else ""
        on_row = [m for m in macros if re.search(rf"\b{re.escape(m.name)}\b", row)]
        named = [(n, v) for n, v in numbers if re.search(rf"\b{re.escape(n)}\b", row)]
        written.append({**e, "text": _in_names(e["text"], row, on_row, pointers.uniform, named)})
    said = d.text
    for before, after in zip(expressions, written, strict=True):  # the message quotes them as written too
        if (
            before["text"] != after["text"] and f"{pointers.uniform}[" in before["text"]
        ):  # a term, not a number
            said = Text(
                said.en.replace(before["text"], after["text"]), said.ja.replace(before["text"], after["text"])
            )
    return replace(d.with_text(said), detail={**d.detail, "expressions": written})


def _numbers_named(text: str, numbers: list[tuple[str, str]]) -> str:
    """`text` with each number macro's expansion (`0.743125`, `(0.743125 / 2.0)`) put
    back as the macro's name, spaces inside it as they come."""
    for name, expansion in numbers:
        spaced = r"\s*".join(re.escape(token) for token in re.findall(r"\w+(?:\.\w*)?|\.\w+|\S", expansion))
        text = re.sub(rf"(?<![\w.]){spaced}(?![\w.])", name, text)
    return text


def _squeezed(text: str) -> str:
    return re.sub(r"\s+", "", text)


def _in_names(
    text: str, row: str, macros: list[CoefficientMacro], uniform: str, numbers: list[tuple[str, str]]
) -> str:
    """`text` with `uniform[k]` put back as the macro the row uses for it: one macro,
    or one per index, whichever gives text that is on the row (the row's number macros
    put back too: `K3 * sh[6]` for `0.743125 * sh[6]`); else `text` as it is."""
    if _squeezed(text) in _squeezed(row) or text.lstrip().startswith("#"):
        return text

    def named(chosen: list[CoefficientMacro]) -> str:
        out = text
        for m in chosen:
            out = re.sub(rf"\b{re.escape(uniform)}\s*\[\s*{m.index}\s*\]", m.name, out)
        return out

    first_per_index = list({m.index: m for m in reversed(macros)}.values())
    for chosen in [[], *([m] for m in macros), first_per_index]:
        for candidate in (named(chosen), _numbers_named(named(chosen), numbers)):
            if _squeezed(candidate) in _squeezed(row):
                return candidate
    return text
