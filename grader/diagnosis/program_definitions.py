"""A value defined wrong, pointed at its definition where the measurement names only its use.

* sh[9] read through a name (`#define L22 sh[9]`, `vec3 L22 = sh[9];`): that definition,
  the line using the name after it.
* A scale measured where the output is multiplied by a constant made from kdiff
  (`const vec3 albedo = kdiff / PI;`) whose value is the assignment's kdiff
  times that scale: its definition (kdiff itself is `kdiff_defined`'s).
* A scale that a wrong π explains (`const float PI = 3;` with every k made from it: k ∝
  √π, so the output is √(3/π) times the expected): PI's definition, said as the
  constants it makes being off (`term_mismatch`), not as a factor on the output.

Loaded with `grader.diagnosis.program`, for failing grades only.
"""

from __future__ import annotations

import math
import re
from dataclasses import replace

from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_locals import macro_body, polynomial_local
from grader.diagnosis.program_tables import index_table_shifted, table_entry
from grader.diagnosis.program_terms import expression
from grader.diagnosis.program_values import components
from grader.report import Diagnosis
from grader.source.coefficient_aliases import coefficient_aliases
from grader.source.coefficient_macros import CoefficientMacro, coefficient_macros
from grader.source.number_macros import number_macros
from grader.source.reading import Reading, Write
from grader.text import Text

_PI_NAME = re.compile(r"^(?:M_)?PI$|^pi$|^Pi$")
_PI_POWERS = (1.0, -1.0, 0.5, -0.5, 1.5, -1.5, 2.0, -2.0)
_TOLERANCE = 1e-3


def defined_wrong(d: Diagnosis, reading: Reading, pointers: Pointers) -> Diagnosis:
    """`d` on the definition of the value that explains it, where one does."""
    if d.code == "uses_sh9":
        return _sh9_defined(d, pointers)
    if d.code == "scale" and d.detail.get("kind") not in ("one_of", "kdiff_defined"):
        return _pi_defined(d, reading, pointers) or _material_named(d, reading) or d
    if d.code == "extra_term":
        return macro_body(d, reading, pointers.text)
    located = table_entry(index_table_shifted(d, pointers.text), reading, pointers.text)
    if located is d:
        located = polynomial_local(d, reading, pointers.text)
    return macro_body(located, reading, pointers.text) if located is d else located


def _sh9_defined(d: Diagnosis, pointers: Pointers) -> Diagnosis:
    """sh[9] read through a macro or a local that the lines it is found on use."""
    rows = pointers.text.split("\n")
    lines = {int(e["line"]) for e in d.detail.get("expressions", [])} | ({d.line} if d.line else set())
    used = " ".join(rows[n - 1] for n in sorted(lines) if 0 < n <= len(rows))
    names: list[CoefficientMacro] = [
        m for m in (*coefficient_macros(pointers.text, pointers.uniform),
                    *coefficient_aliases(pointers.text, pointers.uniform))
        if m.index >= 9 and m.line not in lines and re.search(rf"\b{re.escape(m.name)}\b", used)
    ]  # fmt: skip
    if len(names) != 1:
        return d
    m, u = names[0], pointers.uniform
    meant = Text("", "")
    if m.meant is not None:
        meant = Text(f" By its name it is {u}[{m.meant}].", f"名前では {u}[{m.meant}] です。")
    said = (
        d.text
        + Text(
            f" {m.name} is {u}[{m.index}] where it is defined (line {m.line}: {m.text}).",
            f"{m.name} は定義（{m.line} 行目: {m.text}）で {u}[{m.index}] になっています。",
        )
        + meant
    )
    ordered = list(dict.fromkeys([m.line, *d.lines]))
    detail = {**d.detail, "expressions": [expression(m.line, m.text), *d.detail.get("expressions", [])]}
    return replace(d.with_text(said), line=m.line, lines=tuple(ordered), detail=detail)


def _factor(d: Diagnosis) -> float | None:
    factors = [float(f) for f in d.detail.get("factors", [d.detail.get("factor", 1.0)] * 3)]
    if len(factors) != 3 or max(factors) - min(factors) > _TOLERANCE * max(abs(factors[0]), 1e-3):
        return None
    return factors[0]


def _material_named(d: Diagnosis, reading: Reading, kdiff: float = 0.8) -> Diagnosis | None:
    """The output multiplied by a constant of the program made from kdiff, whose value
    is the material times the measured factor (`albedo = kdiff / PI`): that definition."""
    factor = _factor(d)
    if factor is None:
        return None
    path = reading.carrying | {w.variable for w in reading.outputs}
    on_path = [w for w in reading.writes if w.variable in path]
    found: list[tuple[Write, Write, list[float]]] = []
    for out in reading.outputs:
        for name in dict.fromkeys(re.findall(r"\b[A-Za-z_]\w*\b", out.text)):
            defined = reading.definitions.get(name)
            uses = [w for w in on_path if re.search(rf"\b{re.escape(name)}\b", w.text)]
            if name == "kdiff" or defined is None or defined.line == out.line or uses != [out]:
                continue
            if not re.search(r"\bkdiff\b", defined.text.split("=", 1)[-1]):
                continue  # not made from the material (the template's ldiff is right as it is)
            values = _valued(defined, reading)
            off = [abs(v / kdiff - factor) for v in values] if values is not None else [1.0]
            if values is not None and max(off) <= _TOLERANCE * abs(factor):
                found.append((defined, out, values))
    if len(found) != 1:
        return None
    defined, out, values = found[0]
    shown = ", ".join(f"{v:g}" for v in values)
    text = Text(
        f"The output is {factor:.4g} times the expected value: {defined.variable} is ({shown}) where it is "
        f"defined (line {defined.line}: {defined.text}), and line {out.line} ({out.text}) multiplies the "
        f"irradiance by it; the material is kdiff = vec3({kdiff:g}, {kdiff:g}, {kdiff:g}). Multiply by the "
        "assignment's kdiff alone.",
        f"出力が期待値の {factor:.4g} 倍です。{defined.variable} は定義（{defined.line} 行目: "
        f"{defined.text}）で ({shown}) になり、{out.line} 行目（{out.text}）で放射照度に掛けられて"
        f"いますが、材質は kdiff = vec3({kdiff:g}, {kdiff:g}, {kdiff:g}) です。"
        "課題の kdiff だけを掛けてください。",
    )
    lines = list(dict.fromkeys([defined.line, out.line, *d.lines]))
    named = [expression(defined.line, defined.text), expression(out.line, out.text)]
    detail = {**d.detail, "kind": "material_defined", "expressions": named}
    return replace(d.with_text(text), line=defined.line, lines=tuple(lines), detail=detail)


def _valued(write: Write, reading: Reading) -> list[float] | None:
    """`components`, the uniform vectors it names (`kdiff / PI`: kdiff is vec3(0.8))
    put in as their one value."""
    values = components(write, reading)
    if values is not None:
        return values
    text = write.text
    for name in dict.fromkeys(re.findall(r"\b[A-Za-z_]\w*\b", write.text.split("=", 1)[-1])):
        other = reading.definitions.get(name)
        inner = components(other, reading) if other is not None and other.line < write.line else None
        if inner is not None and max(inner) - min(inner) <= 1e-9:
            text = re.sub(rf"(?<![\w.]){re.escape(name)}\b", f"({inner[0]!r})", text)
    return components(replace(write, text=text), reading) if text != write.text else None


def _pi_defined(d: Diagnosis, reading: Reading, pointers: Pointers) -> Diagnosis | None:
    """A π of the program's, not π, whose power is the measured factor: its definition."""
    factor = _factor(d)
    if factor is None or factor <= 0:
        return None
    pis = [(c.name, c.value, c.line, c.text) for c in reading.constants.values() if _PI_NAME.match(c.name)]
    pis += [(m.name, m.value, m.line, m.text) for m in number_macros(pointers.text) if _PI_NAME.match(m.name)]
    found = [
        (name, value, line, text) for name, value, line, text in pis
        if value is not None and value > 0 and abs(value - math.pi) > 1e-6
        and len(re.findall(rf"\b{re.escape(name)}\b", pointers.text)) > 2  # defined, and used more than once
        and any(abs((value / math.pi) ** p - factor) <= _TOLERANCE * factor for p in _PI_POWERS)
    ]  # fmt: skip
    if len(found) != 1:
        return None
    name, value, line, text = found[0]
    said = Text(
        f"{name} is {value:g} where it is defined (line {line}: {text}), not π = 3.14159265: every constant "
        f"made from it is off, so the output is {factor:.4g} times the expected value. Write "
        f"{name} = 3.14159265.",
        f"{name} が定義（{line} 行目: {text}）で {value:g} になっていて、π = 3.14159265 ではありません。"
        f"これから作った定数がすべてずれ、出力が期待値の {factor:.4g} 倍になっています。"
        f"{name} = 3.14159265 と書いてください。",
    )
    lines = list(dict.fromkeys([line, *d.lines]))
    detail = {
        **d.detail, "kind": "pi_defined", "folded": ["scale"],
        "expressions": [expression(line, text), *d.detail.get("expressions", [])],
    }  # fmt: skip
    return replace(d.with_text(said), code="term_mismatch", line=line, lines=tuple(lines), detail=detail)
