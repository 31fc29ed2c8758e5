"""A weight measured wrong that an entry of a constant table gives: the table's definition.

`const float k[5] = float[5](0.429043, 0.743125, 0.511664, ...)` (k2 and k3 in each
other's place) or `const float W[9] = float[9](k4, 2.0 * k2, ...)` (one weight typed
wrong): the measurement finds a term whose weight is an entry of a table the term's line
indexes (the entry itself, or twice it where the slide writes 2·k); the table's
definition is the main line, the term's line after it.  An entry that is the slide's
weight of the term is never blamed: the measured weight must differ from the slide's.

Loaded with `grader.diagnosis.program`, for failing grades only.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from grader.diagnosis.program_index_tables import index_entry
from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.number_macros import fold, number_macros, top_level_parts
from grader.source.reading import Reading
from grader.text import Text

_TABLE = re.compile(
    r"(?:const\s+)?(?:float\s+([A-Za-z_]\w*)\s*\[\s*\d*\s*\]\s*=\s*float\s*\[\s*\d*\s*\]"
    r"|mat3\s+([A-Za-z_]\w*)\s*=\s*mat3)\s*\("
)  # a float array, or a mat3 of nine weights read as W[i / 3][i % 3] (its entries column by column)
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)
_KINDS = ("constant", "factor", "other")
_MATCH = 1e-4


@dataclass(frozen=True)
class Table:
    name: str
    line: int
    text: str  # the declaration as written, on its first line
    values: tuple[float | None, ...]
    rows: tuple[int, ...] = ()  # the line each entry is written on

    def row_of(self, i: int) -> int:
        return self.rows[i] if 0 <= i < len(self.rows) else self.line


def tables(source: str, reading: Reading) -> list[Table]:
    """The float tables a source defines with a constructor, each entry folded (the
    program's constants put in), None where it does not fold."""
    found: list[Table] = []
    macros = {m.name: m.value for m in number_macros(source)}  # `float[9](C1, B, ...)` with #defines
    source = _COMMENT.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), source)
    for match in _TABLE.finditer(source):
        body, depth, end = match.end(), 1, match.end()
        while end < len(source) and depth:
            depth += {"(": 1, ")": -1}.get(source[end], 0)
            end += 1
        written = top_level_parts(source[body : end - 1])
        starts = [body + sum(len(p) + 1 for p in written[:i]) for i in range(len(written))]
        rows = tuple(
            source.count("\n", 0, at + len(p) - len(p.lstrip())) + 1
            for at, p in zip(starts, written, strict=True)
        )
        parts = [_elements(part, found) for part in written]
        values = tuple(_folded(part, reading, macros) for part in parts)
        line = source.count("\n", 0, match.start()) + 1
        row = source.split("\n")[line - 1].strip()
        if match.group(2) is not None and len(values) != 9:
            continue  # mat3(d) or mat3(m4): not nine entries
        found.append(Table(match.group(1) or match.group(2), line, row, values, rows))
    return found


def _elements(part: str, earlier: list[Table]) -> str:
    """An entry with the elements of tables defined above it put in (`2.0 * k[1]` with
    `k[5] = float[5](...)`): a weights table made from a constants table."""
    if "[" not in part:
        return part
    known = {t.name: t.values for t in earlier}

    def value(m: re.Match[str]) -> str:
        values, i = known.get(m.group(1)), int(m.group(2))
        entry = values[i] if values is not None and i < len(values) else None
        return m.group(0) if entry is None else f"({entry!r})"

    return re.sub(r"\b([A-Za-z_]\w*)\s*\[\s*(\d+)\s*\]", value, part)


def _folded(part: str, reading: Reading, macros: dict[str, float] | None = None) -> float | None:
    values = {**(macros or {}), **{n: c.value for n, c in reading.constants.items() if c.value is not None}}
    for name, known in values.items():
        part = re.sub(rf"(?<![\w.]){re.escape(name)}\b", f"({known!r})", part)
    value = fold(part)
    return None if value is None else value[0]


def table_entry(d: Diagnosis, reading: Reading, source: str) -> Diagnosis:
    """A term finding whose wrong weight is an entry of a table its lines index."""
    if d.code != "term_mismatch" or d.detail.get("kind") not in _KINDS or "[" not in source:
        return d
    rows = source.split("\n")
    coefficients = {int(k) for k in d.detail.get("coefficients", [])}
    lines = [int(e["line"]) for e in d.detail.get("expressions", [])] + list(d.lines)
    lines += [t.line for k in sorted(coefficients) for t in reading.terms_of(k)]
    lines += [w.line for w in reading.indexed]  # read by a loop's index: the table may be the loop's
    used = " ".join(rows[n - 1] for n in dict.fromkeys(lines) if 0 < n <= len(rows))
    wrong = [
        t for t in d.detail.get("formula", {}).get("terms", [])
        if t.get("status") == "wrong" and int(t.get("coefficient", -1)) in coefficients
    ]  # fmt: skip
    found = []
    for table in tables(source, reading):
        if table.line in lines or not re.search(rf"\b{re.escape(table.name)}\s*\[", used):
            continue
        for t in wrong:
            student, slide = float(t["student"]), float(t["slide"])
            at = [i for i, v in enumerate(table.values) if v is not None and _gives(v, student, slide)]
            if at and not _slide_entry(table, int(t.get("coefficient", -1)), slide):
                found.append((table, t, at))
    if len({f[0].name for f in found}) != 1:
        return d
    table, term = found[0][0], found[0][1]
    through = index_entry(d, table.name, table.values, int(str(term.get("coefficient", -1))), used, source)
    return through or _on_table(d, found[0], reading)


def _slide_entry(table: Table, k: int, slide: float) -> bool:
    """A table in sh's order whose entry for the coefficient is the slide's weight (or
    half it): that entry is right, whatever else adds to the term (L00 added twice)."""
    value = table.values[k] if len(table.values) == 9 and 0 <= k < 9 else None
    return value is not None and any(abs(m * value - slide) <= _MATCH * abs(slide) for m in (1.0, 2.0))


def _gives(value: float, student: float, slide: float) -> bool:
    """`value` is the measured weight, or half it (the slide's 2·k), and not the slide's
    (a weight off by its sign alone: the entry with that sign, `-1.023328`)."""
    if abs(student - slide) <= _MATCH * abs(slide):
        return False
    if abs(abs(student) - abs(slide)) <= _MATCH * abs(slide):
        return any(abs(m * value - student) <= _MATCH * abs(student) for m in (1.0, 2.0))
    return any(abs(m * abs(value) - abs(student)) <= _MATCH * abs(student) for m in (1.0, 2.0))


def _on_table(d: Diagnosis, found: tuple[Table, dict[str, object], list[int]], reading: Reading) -> Diagnosis:
    table, term, at = found
    k = int(str(term.get("coefficient", -1)))
    at = [k] if k in at and len(table.values) == 9 else at  # a table in sh's order: the coefficient's entry
    entries = ", ".join(f"{table.name}[{i}]" for i in at[:4])
    value = next(v for i, v in enumerate(table.values) if i == at[0])
    student, slide = float(str(term["student"])), float(str(term["slide"]))
    which = f"{term['name']}" if term["term"] == "1" else f"{term['name']}·{term['term']}"
    verb = Text("are each", "がどれも") if len(at) > 1 else Text("is", "が")
    text = d.text + Text(
        f" That weight comes from the table {table.name} (line {table.line}: {table.text}): {entries} "
        f"{verb.en} {value:g}, which gives {which} {student:.4g} where the slide has {slide:.4g}. "
        "Check that entry.",
        f"この重みは表 {table.name}（{table.line} 行目: {table.text}）の値です。{entries} {verb.ja} "
        f"{value:g} で、{which} が {student:.4g} になりますが、スライドでは {slide:.4g} です。"
        "その要素を確かめてください。",
    )
    lines = list(dict.fromkeys([table.line, *d.lines]))
    coefficients = [int(c) for c in d.detail.get("coefficients", [])]
    uses = [t for c in coefficients for t in reading.terms_of(c) if t.line in d.lines]
    named = [expression(table.line, table.text), *(expression(t.line, t.text) for t in uses[:4])]
    detail = {**d.detail, "table": table.name, "expressions": named}
    return replace(d.with_text(text), line=table.line, lines=tuple(lines), detail=detail)


_INT_TABLE = re.compile(
    r"^\s*(?:const\s+)?int\s+([A-Za-z_]\w*)\s*\[\s*\d*\s*\]\s*=\s*int\s*\[\s*\d*\s*\]\s*\(([\d\s,]*)\)\s*;"
)


def index_table_shifted(d: Diagnosis, source: str) -> Diagnosis:
    """Every coefficient read one index too far through an int table of literals every
    read indexes (`sh[idx[k]]`, `idx = int[9](1, 2, ..., 9)`): the table's line first."""
    if d.code != "term_mismatch" or d.detail.get("kind") != "shifted":
        return d
    reads = {
        m for e in d.detail.get("expressions", []) for m in re.findall(r"\[\s*(\w+)\s*\[", str(e["text"]))
    }
    rows = source.split("\n")
    for number, row in enumerate(rows, start=1):
        match = _INT_TABLE.match(row)
        if match is None or reads != {match.group(1)} or number == d.line:
            continue
        entries = [int(x) for x in match.group(2).split(",") if x.strip()]
        if entries != list(range(1, len(entries) + 1)):
            continue  # not the one-too-far table: say nothing of it
        said = d.text + Text(
            f" The indices come from the table {match.group(1)} (line {number}: {row.strip()}), which lists "
            f"1 to {len(entries)}: write 0 to {len(entries) - 1}.",
            f"添字は表 {match.group(1)}（{number} 行目: {row.strip()}）から来ていて、1 から {len(entries)} に"
            f"なっています。0 から {len(entries) - 1} と書いてください。",
        )
        lines = list(dict.fromkeys([number, *d.lines]))
        named = [expression(number, row.strip()), *d.detail.get("expressions", [])]
        return replace(
            d.with_text(said), line=number, lines=tuple(lines), detail={**d.detail, "expressions": named}
        )
    return d
