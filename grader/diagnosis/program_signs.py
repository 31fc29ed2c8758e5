"""Band 1 with the wrong sign, which the measurement reads as the normal negated.

The slide's formula at −n is the formula with its band-1 terms negated (band 0 and band
2 are even), so a shader that writes `-2.0 * k2 * (sh[3] * n.x + ...)` is measured as
"the normal negated".  Where the program makes the normal right and the minus is on
the band-1 terms, the normal is not what is wrong; the error is where the minus is
written:

* the terms themselves carry it (`vec3 t1 = -2.0 * k2 * (...)`, `e -= 1.023328 *
  (...)`, a helper's `return -...`): their statement, or the number macro that holds it
  (`#define B1 (-2.0 * 0.511664)`);
* the terms are the slide's, and the variable or helper they are written into is
  subtracted (`vec3 total = b0 - b1 + b2;`): that sum;
* the weights come from a table read in a loop whose band-1 entries are negative
  (`float[9](0.886227, -1.023328, ...)`): the table.

A normal made with a minus on its chain (`-normalize(...)`) is left to the normal
finding.  Loaded with `grader.diagnosis.program`, for failing grades only.
"""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.program_tables import tables
from grader.diagnosis.program_terms import SLIDE_TERMS, expression
from grader.report import Diagnosis
from grader.source.number_macros import number_macros
from grader.source.reading import Reading, Term, Write
from grader.text import Text

_BAND1 = (1, 2, 3)
NEGATED_AXES = ["-x", "-y", "-z"]  # the normal_vector finding of the formula at -n
_MATCH = 1e-4


def band1_sign(d: Diagnosis, reading: Reading, source: str) -> Diagnosis:
    """The normal measured as −n where the program's minus is on the band-1 terms."""
    if d.code != "normal_vector" or d.detail.get("axes") != NEGATED_AXES:
        return d
    negating = _normal_negated(reading)
    if negating is not None:  # the normal is negated where it is made: that line
        return _on_normal(d, negating)
    terms = [t for k in _BAND1 for t in reading.terms_of(k) if t.summed]
    slide = {k: SLIDE_TERMS[k][0] for k in _BAND1}
    if not terms:  # read in a loop: a table's band-1 entries, else one of the loop's places
        tabled = _from_table(d, reading, source)
        return _one_of(d, reading, []) if tabled is d and reading.indexed else tabled
    if {t.index for t in terms} != set(_BAND1) or any(t.axes not in (slide[t.index][0], None) for t in terms):
        return d
    if all(t.weight is not None and _near(t.weight, -slide[t.index][1]) for t in terms):
        return _on_terms(d, terms, reading, source)
    if all(t.weight is not None and _near(t.weight, slide[t.index][1]) for t in terms):
        return _subtracted(d, terms, reading)
    return _one_of(d, reading, terms) if any(t.weight is None for t in terms) else d


def _near(a: float, b: float) -> bool:
    return abs(a - b) <= _MATCH * abs(b)


def _normal_negated(reading: Reading) -> Write | None:
    """The write on the normal's chain with a minus: `-normalize(...)`, `= -n`, `(mg * -nv)`."""
    chain = [*reading.normal_chain, *([reading.normal] if reading.normal else [])]
    return next(
        (w for w in chain if re.search(r"(?:^|[=(*,/])\s*-\s*[\w(.]", w.text.split("=", 1)[-1])), None
    )


def _on_normal(d: Diagnosis, write: Write) -> Diagnosis:
    if d.line == write.line:
        return d
    said = d.text + Text(
        f" The minus is on line {write.line}: {write.text}.",
        f"マイナスは {write.line} 行目にあります: {write.text}。",
    )
    lines = list(dict.fromkeys([write.line, *d.lines]))
    detail = {**d.detail, "expressions": [expression(write.line, write.text)]}
    return replace(d.with_text(said), line=write.line, lines=tuple(lines), detail=detail)


def _said(d: Diagnosis, where: Text) -> Diagnosis:
    return d.with_text(
        Text(
            "Every band-1 term (L1-1, L10, L11) has the wrong sign: the output is what the slide's formula "
            "gives at −n, but your normal is made right and the minus is on those terms. ",
            "1 次の項（L1-1, L10, L11）の符号がすべて逆です。出力はスライドの式を −n で計算した値ですが、"
            "法線は正しく作られていて、マイナスはこれらの項に付いています。",
        )
        + where
    )


def _located(d: Diagnosis, where: Text, named: list[tuple[int, str]]) -> Diagnosis:
    lines = list(dict.fromkeys([n for n, _ in named]))
    detail = {
        **d.detail, "kind": "band1_sign", "coefficients": list(_BAND1), "folded": ["normal_vector"],
        "expressions": [expression(n, t) for n, t in named],
    }  # fmt: skip
    return replace(_said(d, where), code="term_mismatch", line=lines[0], lines=tuple(lines), detail=detail)


def _on_terms(d: Diagnosis, terms: list[Term], reading: Reading, source: str) -> Diagnosis:
    """The terms carry the minus: the macro holding it, else their statements."""
    rows = source.split("\n")
    used = [rows[t.line - 1] if 0 < t.line <= len(rows) else "" for t in terms]
    macros = [
        m for m in number_macros(source)
        if m.value < 0 and all(re.search(rf"\b{re.escape(m.name)}\b", row) for row in used)
    ]  # fmt: skip
    statements = list(dict.fromkeys(_statement(t, reading) for t in terms))
    named = [(m.line, m.text) for m in macros[:1]] + statements
    where = "; ".join(f"line {n}: {text}" for n, text in named)
    said = Text(
        f"They are written with a minus here: {where}. On the slide band 1 is "
        "+2·k2·(L11·x + L1-1·y + L10·z).",
        f"次のところでマイナスが付いています: {where}。スライドでは 1 次は "
        "+2·k2·(L11·x + L1-1·y + L10·z) です。",
    )
    return _located(d, said, named)


def _statement(term: Term, reading: Reading) -> tuple[int, str]:
    """The first row of the statement a term is written in (the term where none)."""
    spans = [
        w for w in reading.writes
        if w.variable == term.target and w.line <= term.line <= max(w.line, w.end_line)
    ]  # fmt: skip
    if not spans:
        return term.line, term.text
    row = spans[-1].text.split("\n", 1)[0].strip()
    return spans[-1].line, row


def _subtracted(d: Diagnosis, terms: list[Term], reading: Reading) -> Diagnosis:
    """The slide's terms, written into a variable (or a helper) that a sum subtracts."""
    targets = {t.target for t in terms if t.target}
    path = reading.carrying | {w.variable for w in reading.outputs}
    sums: list[Write] = [
        w for w in reading.writes
        if w.variable in path and any(re.search(rf"-\s*{re.escape(v)}\b", w.text) for v in targets)
    ]  # fmt: skip
    if len(sums) != 1 or len(targets) != 1:
        return d
    (name,) = targets
    made = [(t.line, t.text) for t in terms]
    where = Text(
        f"Line {sums[0].line}: {sums[0].text} subtracts {name}, which holds the band-1 terms "
        f"(line {terms[0].line}): add it.",
        f"{sums[0].line} 行目: {sums[0].text} は 1 次の項を持つ {name}（{terms[0].line} 行目）を"
        "引いています。足してください。",
    )
    return _located(d, where, [(sums[0].line, sums[0].text), *made])


def _from_table(d: Diagnosis, reading: Reading, source: str) -> Diagnosis:
    """Weights read from a 9-entry table in a loop whose band-1 entries are negated."""
    rows = source.split("\n")
    loops = " ".join(rows[w.line - 1] for w in reading.indexed if 0 < w.line <= len(rows))
    slide = [w for k in range(9) for _, w in SLIDE_TERMS[k][:1]]
    found = [
        t for t in tables(source, reading)
        if len(t.values) == 9 and re.search(rf"\b{re.escape(t.name)}\s*\[", loops)
        and all(v is not None for v in t.values)
        and all(_near(float(t.values[k] or 0.0), -slide[k]) for k in _BAND1)
        and all(float(t.values[k] or 0.0) > 0 for k in range(9) if k not in _BAND1)
    ]  # fmt: skip
    if len(found) != 1:
        return d
    table = found[0]
    where = Text(
        f"The weights come from the table {table.name} (line {table.line}: {table.text}): "
        f"{table.name}[1], {table.name}[2], {table.name}[3] are negative; write +2·k2 there.",
        f"重みは表 {table.name}（{table.line} 行目: {table.text}）から来ています。{table.name}[1], "
        f"{table.name}[2], {table.name}[3] が負になっています。+2·k2 にしてください。",
    )
    return _located(d, where, [(table.line, table.text)])


_NEGATIVE = re.compile(r"-\s*\d|-\s*\.\d")  # a negative number written (`-1.0`, `- 1.023328`)


def _one_of(d: Diagnosis, reading: Reading, terms: list[Term]) -> Diagnosis:
    """Band 1 negated where the reader cannot follow the weights (a helper's parameter, a
    loop's factors): the places one of which holds the minus, the normal being right."""
    looped = [
        (w.line, w.text.split("\n", 1)[0].strip()) for r in reading.indexed for w in reading.writes_on(r.line)
    ]
    places = [_statement(t, reading) for t in terms] or looped
    helpers = {t.target for t in terms if t.target and t.target not in reading.definitions}
    calls = [
        (w.line, w.text.split("\n", 1)[0].strip()) for w in reading.writes
        if any(re.search(rf"\b{re.escape(h)}\s*\([^;]*{_NEGATIVE.pattern}", w.text) for h in helpers)
    ]  # fmt: skip
    names = {n for _, text in places for n in re.findall(r"\b[A-Za-z_]\w*\b", text)}
    signs = [
        (w.line, w.text.split("\n", 1)[0].strip()) for n in sorted(names)
        if (w := reading.definitions.get(n)) is not None and _NEGATIVE.search(w.text.split("=", 1)[-1])
    ]  # fmt: skip
    named = [(n, t.rstrip(";").strip()) for n, t in dict.fromkeys([*calls, *sorted(signs), *places])][:6]
    if not named:
        return d
    where = "; ".join(f"line {n}: {text}" for n, text in named)
    said = Text(
        f"Where is not clear from the program: the minus is in one of these: {where}.",
        f"どこかはプログラムから決まりません。マイナスは次のどれかにあります: {where}。",
    )
    located = _located(d, said, named)
    return replace(located, detail={**located.detail, "kind": "one_of"})
