"""A polynomial local defined wrong (`float zz = z * 2.0;`), and a macro whose body holds
the mistake (`#define AMBIENT (k4 * sh[0] + k5 * sh[6])`, `#define DIFF(a, b) a - b`):
the definition, where the measurement finds the term that uses it.

* A local named as a product of the normal's components (`zz`, `xy`, `nxz`, `z2`) whose
  definition is not that product, used in a term measured on the wrong polynomial: its
  definition.  A local whose value is its name's product is never blamed.
* The sign of k5 wrong where the constant part of L20 is written in an object-like
  macro's body: that #define.
* A precedence slip on a line that calls a function-like macro whose body is a `+` or
  `-` with no parentheses around it: that #define, with the parenthesized body to write.

Loaded with `grader.diagnosis.program`, for failing grades only.
"""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.number_macros import fold
from grader.source.reading import Reading, Term, Write
from grader.text import Text

_PRODUCT = re.compile(r"^n?([xyz])(?:_?([xyz])|_?(?:2|sq))$")
_POINTS = ((0.3, -0.5, 0.7), (0.6, 0.2, -0.4), (-0.45, 0.75, 0.3))
_DEFINE = re.compile(r"^\s*#\s*define\s+([A-Za-z_]\w*)(\([^)]*\))?\s+(.*?)\s*$")


def polynomial_local(d: Diagnosis, reading: Reading, source: str) -> Diagnosis:
    """A term finding whose wrong term uses a local its name calls a product but whose
    definition is not that product: the local's definition."""
    if d.code != "term_mismatch":
        return d
    rows = source.split("\n")
    terms = [t for k in d.detail.get("coefficients", []) for t in reading.terms_of(int(k))]
    found: list[tuple[Write, Term]] = []
    for t in terms:
        row = rows[t.line - 1] if 0 < t.line <= len(rows) else ""
        for name in dict.fromkeys(re.findall(r"\b[A-Za-z_]\w*\b", t.text)):
            defined = reading.definitions.get(name)
            if defined is not None and re.search(rf"\b{name}\b", row) and _not_its_product(name, defined):
                found.append((defined, t))
    if len({w for w, _ in found}) != 1:
        return d
    defined, term = found[0]
    said = d.text + Text(
        f" The term {term.text} (line {term.line}) uses {defined.variable}, which is defined as "
        f"{defined.text} (line {defined.line}): that is not the product its name says.",
        f"{term.line} 行目の項 {term.text} は {defined.variable} を使っていますが、{defined.line} 行目で "
        f"{defined.text} と定義されていて、名前が表す積になっていません。",
    )
    lines = list(dict.fromkeys([defined.line, term.line, *d.lines]))
    named = [expression(defined.line, defined.text), expression(term.line, term.text)]
    detail = {**d.detail, "expressions": named, "defined": defined.variable}
    return replace(d.with_text(said), line=defined.line, lines=tuple(lines), detail=detail)


def _not_its_product(name: str, defined: Write) -> bool:
    """`name` says a product of components and `defined` computes something else."""
    match = _PRODUCT.match(name)
    if match is None or "=" not in defined.text:
        return False
    axes = [match.group(1), match.group(2) or match.group(1)]
    body = defined.text.split("=", 1)[1]
    for point in _POINTS:
        value = dict(zip("xyz", point, strict=True))
        put = _put(r"\b[A-Za-z_]\w*\.([xyz])\b", value, body)
        put = _put(r"\bn?([xyz])\b", value, put)
        folded = fold(put)
        if folded is None:
            return False  # not made of the components alone: say nothing
        if abs(folded[0] - value[axes[0]] * value[axes[1]]) > 1e-6:
            return True
    return False


def _put(pattern: str, value: dict[str, float], text: str) -> str:
    """`text` with each component `pattern` finds written as its value."""
    return re.sub(pattern, lambda m: f"({value[m.group(1)]})", text)


def macro_body(d: Diagnosis, reading: Reading, source: str) -> Diagnosis:
    """k5's sign in an object-like macro's body, or a precedence slip in a function-like
    macro's body, on the #define."""
    rows = source.split("\n")
    defines = [(n, m) for n, row in enumerate(rows, start=1) if (m := _DEFINE.match(row))]
    if not defines:
        return d
    if d.code == "term_mismatch" and d.detail.get("kind") == "k5_sign":
        constant = [t for t in reading.terms_of(6) if not t.vectors]
        for t in constant:
            row = rows[t.line - 1] if 0 < t.line <= len(rows) else ""
            if re.sub(r"\s+", "", t.text) in re.sub(r"\s+", "", row):
                continue  # written on its line: not a macro's
            for n, m in defines:  # the macro on its line whose body reads L20
                # `+ k5 * sh[6]` in its body: the wrong sign is written there (not `sh[6]` alone)
                holds = re.search(r"\+[^+-]*\[\s*6\s*\]", m.group(3))
                if re.search(rf"\b{m.group(1)}\b", row) and holds:
                    return _on_define(d, n, rows[n - 1].strip(), Text("", ""), rows)
    if d.code == "extra_term" and d.detail.get("kind") == "precedence":
        used = " ".join(rows[x - 1] for x in d.lines if 0 < x <= len(rows))
        for n, m in defines:
            if m.group(2) and re.search(rf"\b{m.group(1)}\s*\(", used) and _bare_sum(m.group(3)):
                args = [a.strip() for a in m.group(2)[1:-1].split(",")]
                fixed = re.sub(r"\b(" + "|".join(map(re.escape, args)) + r")\b", r"(\1)", m.group(3))
                better = f"#define {m.group(1)}{m.group(2)} ({fixed})"
                hint = Text(
                    f" The macro's body has no parentheses: write {better}.",
                    f"マクロの本体に括弧がありません。{better} と書いてください。",
                )
                return _on_define(d, n, rows[n - 1].strip(), hint, rows)
    return d


def _bare_sum(body: str) -> bool:
    """A `+` or `-` at the body's top level (not inside parentheses)."""
    depth = 0
    for i, ch in enumerate(body.strip()):
        depth += {"(": 1, ")": -1}.get(ch, 0)
        if ch in "+-" and depth == 0 and i > 0:
            return True
    return False


def _on_define(d: Diagnosis, line: int, text: str, hint: Text, rows: list[str]) -> Diagnosis:
    said = (
        d.text
        + Text(
            f" It is written in the macro on line {line} ({text}).",
            f"これは {line} 行目のマクロ（{text}）に書かれています。",
        )
        + hint
    )
    lines = list(dict.fromkeys([line, *d.lines]))

    def written(e: dict[str, object]) -> bool:  # an expanded macro's text is not on the line using it
        n = int(str(e["line"]))
        return 0 < n <= len(rows) and re.sub(r"\s+", "", str(e["text"])) in re.sub(r"\s+", "", rows[n - 1])

    named = [expression(line, text), *(e for e in d.detail.get("expressions", []) if written(e))]
    detail = {**d.detail, "expressions": named}
    return replace(d.with_text(said), line=line, lines=tuple(lines), detail=detail)
