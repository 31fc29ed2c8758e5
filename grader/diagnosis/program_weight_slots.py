"""A weight written wrong in its slot, where a loop reads the weights by the counter:
an entry assigned on its own line (`w[6] = k1;`) or a helper's branch (`if (i == 0)
return 0.429043;`), not the loop nor the first literal read of the coefficient.

The term finding gives the measured weight of coefficient k; the slot for k must hold
it (or half it, the slide's 2·k) and not the slide's weight.  Two such slots holding
each other's slide weight are one error, both lines named ("exchanged").  A table
written in one constructor is `grader.diagnosis.program_tables`'s.

Loaded with `grader.diagnosis.program`, for failing grades only.
"""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.program_terms import SLIDE_TERMS, expression
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.source.number_macros import fold, number_macros
from grader.source.reading import Reading
from grader.text import Text

_KINDS = frozenset({"constant", "factor", "other"})
_MATCH = 1e-4
_BRANCH = r"\bif\s*\(\s*\w+\s*==\s*{k}\s*\)\s*return\s+([^;]+);|\bcase\s+{k}\s*:\s*return\s+([^;]+);"

Slot = tuple[int, str, float]  # line, the slot as written, its value


def _value(text: str, reading: Reading, source: str) -> float | None:
    known = {m.name: m.value for m in number_macros(source)}
    known.update({n: c.value for n, c in reading.constants.items() if c.value is not None})
    for name, value in known.items():
        text = re.sub(rf"(?<![\w.]){re.escape(name)}\b", f"({value!r})", text)
    folded = fold(text)
    return None if folded is None else folded[0]


def _wrong(d: Diagnosis, k: int) -> tuple[float, float] | None:
    """The measured and the slide's weight of coefficient k's own polynomial."""
    own = SLIDE_TERMS.get(k, ((None, 0.0),))[0][1]
    for t in d.detail.get("formula", {}).get("terms", []):
        if (
            int(t.get("coefficient", -1)) == k
            and t.get("status") == "wrong"
            and abs(float(t["slide"]) - own) < 1e-6
        ):
            return float(t["student"]), float(t["slide"])
    return None


def _slots(k: int, reading: Reading, source: str) -> list[Slot]:
    rows = source.split("\n")
    loops = " ".join(rows[w.line - 1] for w in reading.indexed if 0 < w.line <= len(rows))
    found: list[Slot] = []
    for number, row in enumerate(rows, start=1):
        code = row.split("//", 1)[0]
        for match in re.finditer(rf"\b([A-Za-z_]\w*)\s*\[\s*{k}\s*\]\s*=(?!=)\s*([^;]+);", code):
            value = _value(match.group(2), reading, source)
            if value is not None and re.search(rf"\b{re.escape(match.group(1))}\s*\[", loops):
                found.append((number, match.group(0).strip(), value))
        for match in re.finditer(_BRANCH.format(k=k), code):
            value = _value(match.group(1) or match.group(2), reading, source)
            if value is not None and loops:
                found.append((number, match.group(0).strip(), value))
    return found


def _gives(value: float, student: float, slide: float) -> bool:
    if abs(student - slide) <= _MATCH * abs(slide):
        return False
    return any(abs(m * value - student) <= _MATCH * abs(student) for m in (1.0, 2.0))


def weight_slot(found: list[Diagnosis], reading: Reading, source: str) -> list[Diagnosis]:
    """Each term finding whose wrong weight one slot for its coefficient holds, there;
    two of them holding each other's weight, one error."""
    placed: list[tuple[Diagnosis, int, Slot]] = []
    out = []
    for d in found:
        k = int(d.detail.get("coefficient", -1))
        weights = _wrong(d, k) if d.code == "term_mismatch" and d.detail.get("kind") in _KINDS else None
        slots = (
            [s for s in _slots(k, reading, source) if weights and _gives(s[2], *weights)] if weights else []
        )
        if len(slots) != 1:
            out.append(d)
            continue
        moved = _on_slot(d, slots[0], weights or (0.0, 0.0))
        placed.append((moved, k, slots[0]))
        out.append(moved)
    for i, (a, ka, sa) in enumerate(placed):
        for b, kb, sb in placed[i + 1 :]:
            if _holds(sa[2], kb) and _holds(sb[2], ka):
                return [_exchanged(a, b, (ka, sa), (kb, sb)) if d is a else d for d in out if d is not b]
    return out


def _holds(value: float, k: int) -> bool:
    weight = SLIDE_TERMS[k][0][1]
    return any(abs(m * value - weight) <= _MATCH * abs(weight) for m in (1.0, 2.0))


def _on_slot(d: Diagnosis, slot: Slot, weights: tuple[float, float]) -> Diagnosis:
    line, text, value = slot
    said = d.text + Text(
        f" That weight is written on line {line} ({text}): {value:g}, where the slide has {weights[1]:.6g}.",
        f"この重みは {line} 行目（{text}）に書かれています: {value:g} ですが、"
        f"スライドでは {weights[1]:.6g} です。",
    )
    lines = list(dict.fromkeys([line, *d.lines]))
    detail = {**d.detail, "expressions": [expression(line, text)], "weight_slot": text}
    return replace(d.with_text(said), line=line, lines=tuple(lines), detail=detail)


def _exchanged(a: Diagnosis, b: Diagnosis, first: tuple[int, Slot], second: tuple[int, Slot]) -> Diagnosis:
    (ka, (la, ta, va)), (kb, (lb, tb, vb)) = first, second
    na, nb = COEFFICIENT_NAMES[ka], COEFFICIENT_NAMES[kb]
    text = Text(
        f"The weights of {na} and {nb} are exchanged: line {la} ({ta}) gives {na} {va:g}, the slide's weight "
        f"of {nb}, and line {lb} ({tb}) gives {nb} {vb:g}, that of {na}. Exchange them.",
        f"{na} と {nb} の重みが入れ替わっています。{la} 行目（{ta}）は {na} に {nb} の重み {va:g} を、"
        f"{lb} 行目（{tb}）は {nb} に {na} の重み {vb:g} を与えています。入れ替えてください。",
    )
    lines = list(dict.fromkeys([la, lb, *a.lines, *b.lines]))
    detail = {
        **a.detail, "kind": "exchanged", "coefficients": sorted((ka, kb)), "folded": [b.code],
        "expressions": [expression(la, ta), expression(lb, tb)],
    }  # fmt: skip
    return replace(a.with_text(text), line=lines[0], lines=tuple(lines), detail=detail)
