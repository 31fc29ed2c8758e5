"""Values the program defines wrong, found where the measurement names only their effect.

* The material: the output measured a constant factor off while the program multiplies
  by kdiff once, and kdiff's own definition is that factor times the assignment's
  (`const vec3 kdiff = vec3(1.0);`: 1.25 times): that definition, not the output's line,
  and never "multiply the irradiance by kdiff" where the program does.
* A number macro made 0 by an integer division (`#define K2 (1 / 2 * 1.023328)`), the
  terms on its lines measured multiplied by 0: the #define, not the terms' line.

Loaded with `grader.diagnosis.program`, for failing grades only.
"""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_terms import INT_DIVISION, as_floats, expression
from grader.report import Diagnosis
from grader.source.number_macros import NumberMacro, fold, number_macros, top_level_parts
from grader.source.reading import Reading, Write
from grader.text import Text

_VECTOR = re.compile(r"=\s*(?:vec3\s*\((?P<args>.*)\)|(?P<one>[^;]*?))\s*;?\s*$", re.DOTALL)


def components(write: Write, reading: Reading) -> list[float] | None:
    """The three values a `vec3` (or a scalar) definition gives, constants resolved."""
    match = _VECTOR.search(write.text)
    if match is None:
        return None
    body = match.group("args") if match.group("args") is not None else match.group("one")
    parts = top_level_parts(body)
    values = []
    for part in parts:
        for name, constant in reading.constants.items():
            if constant.value is not None:
                part = re.sub(rf"(?<![\w.]){re.escape(name)}\b", f"({constant.value!r})", part)
        value = fold(part)
        if value is None:
            return None
        values.append(value[0])
    if len(values) == 1:
        return values * 3
    return values if len(values) == 3 else None


def kdiff_defined(d: Diagnosis, reading: Reading, kdiff: float = 0.8) -> Diagnosis:
    """A scale measured where kdiff is multiplied once on the output's path and its
    definition's value is the assignment's times the measured factors: the definition."""
    factors = [float(f) for f in d.detail.get("factors", [d.detail.get("factor", 1.0)] * 3)]
    if d.code != "scale" or d.detail.get("kind") == "one_of" or len(factors) != 3:
        return d
    defined = reading.definitions.get("kdiff")
    path = reading.carrying | {w.variable for w in reading.outputs}
    uses = [w for w in reading.writes if w.variable in path and re.search(r"\bkdiff\b", w.text)]
    if defined is None or len(uses) != 1 or defined in uses:
        return d
    values = components(defined, reading)
    if values is None or all(abs(v - kdiff) <= 1e-6 for v in values):
        return d  # the template's kdiff: not what is off
    if any(abs(v / kdiff - f) > 1e-3 * max(abs(f), 1e-3) for v, f in zip(values, factors, strict=True)):
        return d
    shown = ", ".join(f"{v:g}" for v in values)
    text = Text(
        f"The output is {factors[0]:.4g} times the expected value: kdiff is ({shown}) where it is defined "
        f"(line {defined.line}: {defined.text}), but the material is kdiff = vec3({kdiff:g}, {kdiff:g}, "
        f"{kdiff:g}). Keep the assignment's kdiff.",
        f"出力が期待値の {factors[0]:.4g} 倍です。kdiff の定義（{defined.line} 行目: {defined.text}）が "
        f"({shown}) ですが、材質は kdiff = vec3({kdiff:g}, {kdiff:g}, {kdiff:g}) です。課題の kdiff の"
        "ままにしてください。",
    )
    lines = list(dict.fromkeys([defined.line, *(w.line for w in uses), *d.lines]))
    named = [expression(defined.line, defined.text), expression(uses[0].line, uses[0].text)]
    detail = {**d.detail, "kind": "kdiff_defined", "expressions": named}
    return replace(d.with_text(text), line=lines[0], lines=tuple(lines), detail=detail)


def zero_macros(found: list[Diagnosis], pointers: Pointers) -> list[Diagnosis]:
    """Terms measured multiplied by 0 (or a part of them lost to an integer division)
    where a number macro on their lines is 0 by an integer division (`#define K2 (1 / 2
    * 1.023328)`): that #define, by its name, once for every finding it explains."""
    if "define" not in pointers.text:
        return found
    kept: list[Diagnosis] = []
    made: dict[str, int] = {}  # a macro's name -> its error's place in `kept`
    for d in found:
        m = _zero_macro(d, pointers)
        if m is None:
            kept.append(d)
        elif m.name not in made:
            made[m.name] = len(kept)
            kept.append(_on_macro(d, m, pointers.text.split("\n")))
        else:
            kept[made[m.name]] = _merged(kept[made[m.name]], d)
    return kept


def _zero_macro(d: Diagnosis, pointers: Pointers) -> NumberMacro | None:
    kind = d.detail.get("kind")
    if (
        d.code != "term_mismatch"
        or kind not in ("zero_factor", "integer_division")
        or "zero_constant" in d.detail
    ):
        return None
    rows = pointers.text.split("\n")
    lines = {int(e["line"]) for e in d.detail.get("expressions", [])}
    used = _through_macros(" ".join(rows[n - 1] for n in sorted(lines) if 0 < n <= len(rows)), rows)
    zeros = [
        m for m in number_macros(pointers.text)
        if m.integer_division and abs(m.value) <= 1e-12 and re.search(rf"\b{re.escape(m.name)}\b", used)
    ]  # fmt: skip
    return zeros[0] if zeros else None


def _through_macros(used: str, rows: list[str]) -> str:
    """`used` with the bodies of the macros it names put beside it, those they name in
    turn (`idiff = kdiff * IRRADIANCE;` uses BAND2, which uses K3; `SQUARES(n)` uses C1)."""
    define = re.compile(r"\s*#\s*define\s+(\w+)(?:\([^)]*\))?\s+(.*)")
    bodies = {m.group(1): m.group(2) for r in rows if (m := define.match(r))}
    seen: set[str] = set()
    todo = [used]
    while todo:
        for name in set(re.findall(r"[A-Za-z_]\w*", todo.pop())) & set(bodies) - seen:
            seen.add(name)
            todo.append(bodies[name])
    return " ".join([used, *(bodies[n] for n in sorted(seen))])


def _as_written(e: dict[str, object], rows: list[str]) -> dict[str, object]:
    """An expression on its line as the student wrote it: a macro's expansion (the terms
    of `SQUARES(n)`) is named by the line's code instead."""
    line, text = int(str(e["line"])), re.sub(r"\s+", "", str(e["text"]))
    row = rows[line - 1].split("//")[0] if 0 < line <= len(rows) else ""
    if text[:12] in re.sub(r"\s+", "", row):
        return e
    return expression(line, " ".join(row.split()).rstrip(";"))


def _on_macro(d: Diagnosis, m: NumberMacro, rows: list[str]) -> Diagnosis:
    found = INT_DIVISION.search(m.expansion) or INT_DIVISION.search(m.text)
    division = found.group(0) if found else "1/2"
    text = Text(
        f"{m.name} is 0 (line {m.line}: {m.text}): {division} is an integer division, 0 in GLSL (1/2 and "
        f"2/3 are 0 too), so the terms written with it have no effect. Write {as_floats(division)}.",
        f"{m.name} が 0 です（{m.line} 行目: {m.text}）。{division} は整数の割り算で、GLSL では 0 です"
        f"（1/2 も 2/3 も 0）。そのためこれを使った項が効いていません。"
        f"{as_floats(division)} と書いてください。",
    )
    named = [expression(m.line, m.text), *(_as_written(e, rows) for e in d.detail.get("expressions", []))]
    named = list({(e["line"], e["text"]): e for e in named}.values())
    detail = {**d.detail, "kind": "zero_factor", "zero_constant": m.name, "expressions": named}
    ordered = list(dict.fromkeys([m.line, *d.lines]))
    return replace(d.with_text(text), line=m.line, lines=tuple(ordered), detail=detail)


def _merged(one: Diagnosis, d: Diagnosis) -> Diagnosis:
    """A finding the same zero macro explains, folded into its error."""
    expressions = list(
        {
            (e["line"], e["text"]): e for e in [*one.detail["expressions"], *d.detail.get("expressions", [])]
        }.values()
    )
    coefficients = sorted({int(k) for x in (one, d) for k in x.detail.get("coefficients", [])})
    folded = [*one.detail.get("folded", []), f"{d.code}:{d.detail.get('kind')}"]
    detail = {**one.detail, "expressions": expressions, "coefficients": coefficients, "folded": folded}
    return replace(one, lines=tuple(dict.fromkeys([*one.lines, *d.lines])), detail=detail)
