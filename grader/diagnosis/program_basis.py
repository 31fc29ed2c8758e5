"""A basis polynomial written wrong in its slot, where the term that uses it reads it
by a name, an index or a call: the slot, not the use.

The measurement finds a coefficient on another polynomial than the slide's (`sh[5]`
adds xy where the slide has yz).  Where the program's own term is written out (`sh[5] *
n.x * n.y`), that term is already the line.  Where the polynomial comes from a slot the
term reads, the slot is the error:

* an entry of a basis table indexed beside the coefficient in a loop (`float b[9] =
  float[9](1.0, y, z, x, x * y, x * y, ...)`, `e += w[i] * b[i] * sh[i]`): the row of
  that entry;
* a branch of a basis helper (`if (i == 7) return d.y * d.z;`);
* an object-like macro named as a product whose body is another (`#define YZ (n.x *
  n.y)`), used on the term's line.

Each slot is evaluated at three test normals and must give the polynomial measured (up
to its weight), and not the slide's: a slot that holds the slide's polynomial is never
blamed.  Loaded with `grader.diagnosis.program`, for failing grades only.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from grader.diagnosis.basis_places import component_places, field_places, function_macro_places
from grader.diagnosis.program_terms import expression
from grader.diagnosis.transfer import TERM_NAMES
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.source.number_macros import fold, top_level_parts
from grader.source.reading import Reading
from grader.text import Text

# Unit normals: the measurement sees the polynomials on the sphere (x² + y² is 1 − z² there).
_POINTS = tuple(
    (
        x / (x * x + y * y + z * z) ** 0.5,
        y / (x * x + y * y + z * z) ** 0.5,
        z / (x * x + y * y + z * z) ** 0.5,
    )
    for x, y, z in ((0.3, -0.5, 0.7), (0.6, 0.2, -0.4), (-0.45, 0.75, 0.3), (0.2, 0.9, -0.35))
)
_TABLE = re.compile(r"\bfloat\s+([A-Za-z_]\w*)\s*\[\s*9?\s*\]\s*=\s*float\s*\[\s*9?\s*\]\s*\(")
_BRANCH = re.compile(r"\bif\s*\(\s*\w+\s*==\s*(\d)\s*\)\s*return\s+([^;]+);")
_CASE = re.compile(r"\bcase\s+(\d)\s*:\s*return\s+([^;]+);")
_DEFINE = re.compile(r"^\s*#\s*define\s+([A-Za-z_]\w*)\s+(.+?)\s*(?://.*)?$")
_PRODUCT_NAME = re.compile(r"^(?:Y_?|N_?)?([xyz])_?([xyz]|2)$", re.IGNORECASE)
_COMMENT = re.compile(r"//[^\n]*|/\*.*?\*/", re.DOTALL)
_KINDS = frozenset({"other", "wrong_term"})
_MATCH = 1e-4


@dataclass(frozen=True)
class Slot:
    line: int
    text: str  # what the slot writes, as on its line
    polynomial: str  # the slot's expression
    label: str = ""  # the entry it is (`b[5]`), for a table


def _basis(point: tuple[float, float, float]) -> list[float]:
    x, y, z = point
    return [1.0, y, z, x, x * y, y * z, z * z, x * z, x * x - y * y]


def _components(reading: Reading) -> dict[str, str]:
    """Locals that are one component of a vector (`float x = n.x`): name -> axis."""
    found = {}
    for name, write in reading.definitions.items():
        match = re.fullmatch(r"\s*\w+\s*=\s*[A-Za-z_]\w*\s*\.\s*([xyz])\s*", write.text)
        if match:
            found[name] = match.group(1)
    return found


def values(text: str, reading: Reading) -> list[float] | None:
    """The expression at the test normals, its components put in (None: not a polynomial
    of the normal's components alone)."""
    components = _components(reading)
    out = []
    for point in _POINTS:
        folded = fold(_put(text, dict(zip("xyz", point, strict=True)), components))
        if folded is None:
            return None
        out.append(folded[0])
    return out


def _put(text: str, value: dict[str, float], components: dict[str, str]) -> str:
    """`text` with the normal's components written as their values at one point."""
    put = re.sub(r"\b[A-Za-z_]\w*\s*\.\s*([xyz])\b", lambda m: f"({value[m.group(1)]})", text)
    put = re.sub(
        r"\b[A-Za-z_]\w*\b",
        lambda m: f"({value[components[m.group(0)]]})" if m.group(0) in components else m.group(0),
        put,
    )
    return re.sub(r"\b([xyz])\b", lambda m: f"({value[m.group(1)]})", put)


def _proportional(a: list[float], b: list[float]) -> bool:
    """a = c·b for one c ≠ 0."""
    top = max(abs(v) for v in b)
    if top <= 1e-9 or max(abs(v) for v in a) <= 1e-9:
        return False
    i = max(range(len(b)), key=lambda j: abs(b[j]))
    c = a[i] / b[i]
    return all(abs(x - c * y) <= _MATCH * max(1.0, abs(c) * top) for x, y in zip(a, b, strict=True))


def _measured(d: Diagnosis, k: int) -> tuple[list[float], str] | None:
    """The polynomial the coefficient drives beyond the slide's (its extra terms)."""
    measured, expected = d.detail.get("measured"), d.detail.get("expected")
    if not isinstance(measured, list) or not isinstance(expected, list) or len(measured) != 9:
        return None
    extra = [j for j in range(9) if abs(float(expected[j])) <= 1e-9 and abs(float(measured[j])) > 0.02]
    if extra == [0]:
        return None  # a constant alone: no polynomial put in a slot
    if not extra:
        return None
    curve = [sum(float(measured[j]) * _basis(p)[j] for j in extra) for p in _POINTS]
    first = 1.0 if float(measured[extra[0]]) > 0 else -1.0
    said = TERM_NAMES[extra[0]] + "".join(
        f" {'+' if first * float(measured[j]) > 0 else '−'} {TERM_NAMES[j]}" for j in extra[1:]
    )
    return curve, said


def _slide(k: int) -> list[float]:
    return [_basis(p)[k] for p in _POINTS]


def basis_slot(d: Diagnosis, reading: Reading, source: str, uniform: str = "sh") -> Diagnosis:
    """A term finding whose coefficient's polynomial comes from a slot written wrong."""
    if d.code != "term_mismatch" or d.detail.get("kind") not in _KINDS:
        return d
    k = int(d.detail.get("coefficient", -1))
    got = _measured(d, k) if 1 <= k <= 8 else None
    if got is None:
        return d
    curve, said = got
    slots = [s for s in _slots(k, d, reading, source, uniform) if _wrong_slot(s, k, curve, reading)]
    if len(slots) != 1:
        return d
    return _on_slot(d, slots[0], k, said, source.split("\n"))


def _wrong_slot(slot: Slot, k: int, curve: list[float], reading: Reading) -> bool:
    got = values(slot.polynomial, reading)
    return got is not None and _proportional(got, curve) and not _proportional(got, _slide(k))


def _slots(k: int, d: Diagnosis, reading: Reading, source: str, uniform: str) -> list[Slot]:
    rows = source.split("\n")
    places = [
        *component_places(k, reading), *field_places(k, reading, source),
        *function_macro_places(k, reading, source),
    ]  # fmt: skip
    named = [
        Slot(n, text, p.strip())
        for n, text, p, meant in places
        if meant in (None, k) or _not_named(p, meant, reading)
    ]
    return [
        *_table_slots(k, reading, source, uniform), *_branch_slots(k, rows), *_macro_slots(d, reading, rows),
        *_local_slots(k, reading, source), *named,
    ]  # fmt: skip


def _not_named(polynomial: str, meant: int | None, reading: Reading) -> bool:
    """A place named for another product that does not hold it (`#define XZ(v) v.x * v.y`)."""
    got = values(polynomial, reading)
    return meant is not None and got is not None and not _proportional(got, _slide(meant))


def _table_slots(k: int, reading: Reading, source: str, uniform: str) -> list[Slot]:
    """Entry k of a 9-entry float table indexed beside the coefficient in a loop."""
    blank = _COMMENT.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), source)
    rows = source.split("\n")
    loops = " ".join(rows[w.line - 1] for w in reading.indexed if 0 < w.line <= len(rows))
    found = []
    for match in _TABLE.finditer(blank):
        name = match.group(1)
        # indexed by the same name as the coefficient (`b[i] * sh[i]`): entry k is sh[k]'s
        by = set(re.findall(rf"\b{re.escape(name)}\s*\[\s*(\w+)\s*\]", loops))
        if not any(re.search(rf"\b{re.escape(uniform)}\s*\[\s*{v}\s*\]", loops) for v in by):
            continue
        body, depth, end = match.end(), 1, match.end()
        while end < len(blank) and depth:
            depth += {"(": 1, ")": -1}.get(blank[end], 0)
            end += 1
        parts = top_level_parts(blank[body : end - 1])
        if len(parts) != 9:
            continue
        offset = body + sum(len(p) + 1 for p in parts[:k])
        offset += len(parts[k]) - len(parts[k].lstrip())
        line = blank.count("\n", 0, offset) + 1
        found.append(Slot(line, rows[line - 1].strip(), parts[k].strip(), f"{name}[{k}]"))
    return found


def _branch_slots(k: int, rows: list[str]) -> list[Slot]:
    """`if (i == k) return P;` or `case k: return P;` in a basis helper."""
    found = []
    for number, row in enumerate(rows, start=1):
        code = row.split("//", 1)[0]
        for match in (*_BRANCH.finditer(code), *_CASE.finditer(code)):
            if int(match.group(1)) == k:
                found.append(Slot(number, match.group(0).strip(), match.group(2)))
    return found


def _macro_slots(d: Diagnosis, reading: Reading, rows: list[str]) -> list[Slot]:
    """An object-like macro named as a product, used on a line of the finding's terms."""
    coefficients = [int(c) for c in d.detail.get("coefficients", [])]
    used = " ".join(
        rows[t.line - 1] for c in coefficients for t in reading.terms_of(c) if 0 < t.line <= len(rows)
    )
    found = []
    for number, row in enumerate(rows, start=1):
        match = _DEFINE.match(row)
        if match is None or not re.search(rf"\b{re.escape(match.group(1))}\b", used):
            continue
        named = _PRODUCT_NAME.match(match.group(1))
        if named is None:
            continue
        second = named.group(1) if named.group(2) == "2" else named.group(2)
        index = _INDEX.get("".join(sorted(named.group(1).lower() + second.lower())))
        if index is None:
            continue
        meant = [_basis(p)[index] for p in _POINTS]
        got = values(match.group(2), reading)
        if got is not None and not _proportional(got, meant):  # not the product its name says
            found.append(Slot(number, row.split("//", 1)[0].strip(), match.group(2)))
    return found


def _local_slots(k: int, reading: Reading, source: str) -> list[Slot]:
    """A local the coefficient's term uses (`sh[4] * y4`) that holds a polynomial, numbered
    as the coefficient (`y4`, `b_4`) or used by that term alone."""
    found = []
    for term in reading.terms_of(k):
        for name in dict.fromkeys(re.findall(r"\b[A-Za-z_]\w*\b", term.text)):
            defined = reading.definitions.get(name)
            if defined is None or name in _components(reading) or "=" not in defined.text:
                continue
            numbered = re.fullmatch(r"[A-Za-z]+_?(\d)", name)
            alone = len(re.findall(rf"\b{re.escape(name)}\b", _COMMENT.sub("", source))) == 2
            if (numbered and int(numbered.group(1)) == k) or (alone and not numbered):
                found.append(Slot(defined.line, defined.text, defined.text.split("=", 1)[1].strip()))
    return found


_INDEX = {"xy": 4, "yz": 5, "zz": 6, "xz": 7}


def _written(e: dict[str, object], rows: list[str]) -> bool:
    """An expression as written on its line (a macro's expansion is not)."""
    n = int(str(e["line"]))
    return 0 < n <= len(rows) and re.sub(r"\s+", "", str(e["text"])) in re.sub(r"\s+", "", rows[n - 1])


def _on_slot(d: Diagnosis, slot: Slot, k: int, said: str, rows: list[str]) -> Diagnosis:
    slide = TERM_NAMES[k]
    entry = f"{slot.label} = {slot.polynomial}" if slot.label else slot.polynomial
    text = d.text + Text(
        f" The polynomial is written on line {slot.line} ({slot.text}): {entry} is {said}, "
        f"where the slide has {slide} for this coefficient. Write {slide} there.",
        f"この多項式は {slot.line} 行目（{slot.text}）に書かれています。{entry} は {said} ですが、"
        f"スライドではこの係数の多項式は {slide} です。そこを {slide} にしてください。",
    )
    lines = list(dict.fromkeys([slot.line, *d.lines]))
    before = [e for e in d.detail.get("expressions", []) if e["line"] != slot.line and _written(e, rows)]
    named = [expression(slot.line, slot.text), *before]
    detail = {**d.detail, "slot": slot.polynomial, "slot_text": slot.text, "expressions": named}
    return replace(d.with_text(text), line=slot.line, lines=tuple(lines), detail=detail)


def exchanged_slots(found: list[Diagnosis], reading: Reading) -> list[Diagnosis]:
    """Two slots on one line holding each other's polynomial (`..., x * z, z * z, ...` for
    L20 and L21): one error naming both, the second finding folded in."""
    slotted = [d for d in found if d.code == "term_mismatch" and "slot" in d.detail]
    for i, a in enumerate(slotted):
        for b in slotted[i + 1 :]:
            ka, kb = int(a.detail.get("coefficient", -1)), int(b.detail.get("coefficient", -1))
            va, vb = values(str(a.detail["slot"]), reading), values(str(b.detail["slot"]), reading)
            if a.line != b.line or va is None or vb is None or not (1 <= ka <= 8 and 1 <= kb <= 8):
                continue
            if _proportional(va, _slide(kb)) and _proportional(vb, _slide(ka)):
                return [_both(a, b, ka, kb) if d is a else d for d in found if d is not b]
    return found


def _both(a: Diagnosis, b: Diagnosis, ka: int, kb: int) -> Diagnosis:
    pa, pb = a.detail["slot"], b.detail["slot"]
    na, nb = COEFFICIENT_NAMES[ka], COEFFICIENT_NAMES[kb]
    row = a.detail.get("slot_text", "")
    text = Text(
        f"The polynomials of {na} and {nb} are exchanged on line {a.line} ({row}): {na} gets {pa}, which is "
        f"{TERM_NAMES[kb]} ({nb}'s), and {nb} gets {pb}, which is {TERM_NAMES[ka]} ({na}'s). Exchange them.",
        f"{a.line} 行目（{row}）で {na} と {nb} の多項式が入れ替わっています。{na} には {pa}（{nb} の "
        f"{TERM_NAMES[kb]}）、{nb} には {pb}（{na} の {TERM_NAMES[ka]}）が入っています。入れ替えてください。",
    )
    lines = list(dict.fromkeys([*a.lines, *b.lines]))
    detail = {**a.detail, "kind": "exchanged", "coefficients": sorted((ka, kb)), "folded": [b.code]}
    return replace(a.with_text(text), lines=tuple(lines), detail=detail)
