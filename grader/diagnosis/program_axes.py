"""Where a wrong component of the normal is written (issue 19).

The measurement says which of n's components the formula's x, y, z are (`axes`: ["x",
"y", "x"] for `float z = n.x;`, ["x", "y", "w"] for `(mg * nv).xyw`, ["x", "-y", "z"]
for a sign); the program says which statement picks them: a component copied line by
line and not edited (`float z = n.x;`, `N.z = m.y;`), a swizzle (`.xyw`, `.yxz`) or a
constructor (`vec3(m.x, m.y, m.y)`) on the normal's chain.  The error is on that
statement, and only where the program's pick is the one measured: a cause the program
contradicts is not stated there."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.program_normals import made_from, normal_made
from grader.diagnosis.program_terms import MAX_NAMED, SLIDE_TERMS, expression
from grader.report import Diagnosis
from grader.source.reading import Reading, Term, Write
from grader.text import Text

_AXES = "xyz"
_COLOURS = str.maketrans("rgba", "xyzw")
# `z = n.x`, `N.z = -m.y` (an init_declarator or an assignment, as the reader keeps them)
_COMPONENT = re.compile(r"^\s*(\w+)(?:\s*\.\s*([xyz]))?\s*=\s*(-)?\s*(\w+)\s*\.\s*([xyzw])\s*;?\s*$")
_NAMED_AXIS = re.compile(r"[A-Za-z]*?_?([xyz])")
_SWIZZLE = re.compile(r"\.\s*([xyzw]{3,4}|[rgba]{3,4})\b")
_PICK = r"(-?)\s*[A-Za-z_]\w*\s*\.\s*([xyzw])"
_CONSTRUCTOR = re.compile(rf"\bvec3\s*\(\s*{_PICK}\s*,\s*{_PICK}\s*,\s*{_PICK}\s*\)")


def _component_writes(reading: Reading, vectors: set[str], wrong: dict[int, str]) -> list[Write]:
    """`float z = n.x;`: the writes of the wrong components, where each picks what was measured."""
    found = []
    for write in reading.writes:
        match = _COMPONENT.match(write.text)
        if match is None or match.group(4) not in vectors:
            continue
        named = match.group(2) or (m.group(1) if (m := _NAMED_AXIS.fullmatch(match.group(1))) else None)
        picked = (match.group(3) or "") + match.group(5)
        if named is not None and wrong.get(_AXES.index(named)) == picked:
            found.append(write)
    return found


def _picks(write: Write) -> list[str] | None:
    """The three components a swizzle or a constructor on this write picks."""
    constructed = _CONSTRUCTOR.search(write.text)
    if constructed is not None:
        groups = constructed.groups()
        return [groups[i] + groups[i + 1] for i in range(0, 6, 2)]
    for match in _SWIZZLE.finditer(write.text):
        letters = match.group(1).translate(_COLOURS)[:3]
        if letters != _AXES:
            return list(letters)
    return None


def _chain(reading: Reading) -> list[Write]:
    """The normal's write and what it is made from, through a name passed to a helper."""
    made = normal_made(reading)
    passed = [made, *made_from(reading, made)] if made is not None and made != reading.normal else []
    own = [reading.normal] if reading.normal else []
    return list(dict.fromkeys([*reading.normal_chain, *own, *passed]))


def _chain_picks(chain: list[Write], wrong: dict[int, str]) -> list[Write]:
    for write in chain:
        picks = _picks(write)
        if picks is not None and all(picks[i] == a for i, a in wrong.items()):
            return [write]
    return []


def _mapped(axes: str, wrong: dict[int, str]) -> str:
    """The polynomial `axes` of the slide with each wrong axis replaced by what is read."""
    return "-".join("".join(sorted(wrong.get(_AXES.index(c), c) for c in part)) for part in axes.split("-"))


def _terms_reading(reading: Reading, wrong: dict[int, str]) -> list[Term]:
    """The terms that read the measured component in place of the slide's (`sh[2] * n.x`
    with n right): the terms are wrong, not the normal."""
    if any(not a.isalpha() or a == "w" for a in wrong.values()):
        return []
    found = []
    for term in reading.terms:
        slide = [axes for axes, _ in SLIDE_TERMS.get(term.index, ()) if axes]
        if term.axes and term.axes not in slide and any(_mapped(a, wrong) == term.axes for a in slide):
            found.append(term)
    return found[:MAX_NAMED]


def _in_terms(d: Diagnosis, terms: list[Term], wrong: dict[int, str]) -> Diagnosis:
    reads = Text(
        ", ".join(f"n.{a} where the slide has {_AXES[i]}" for i, a in wrong.items()),
        "、".join(f"スライドの {_AXES[i]} の代わりに n.{a}" for i, a in wrong.items()),
    )
    where = "; ".join(f"line {t.line}: {t.text}" for t in terms)
    said = Text(
        f"Your formula reads {reads.en}, in these terms: {where}. Write the slide's component there.",
        f"式が {reads.ja} を読んでいます。次の項です: {where}。そこにスライドの成分を書いてください。",
    )
    lines = list(dict.fromkeys(t.line for t in terms))
    detail = {**d.detail, "in_terms": True, "expressions": [expression(t.line, t.text) for t in terms]}
    return replace(d.with_text(said), line=lines[0], lines=tuple(lines), detail=detail)


def axes_located(d: Diagnosis, reading: Reading) -> Diagnosis:
    """A measured pick of n's components on the statement that picks them."""
    axes = d.detail.get("axes")
    if d.code != "normal_vector" or not isinstance(axes, list) or len(axes) != 3 or reading.normal is None:
        return d
    wrong = {i: str(a) for i, a in enumerate(axes) if a != _AXES[i]}
    if not wrong:
        return d
    chain = _chain(reading)
    vectors = {w.variable for w in chain}
    found = _component_writes(reading, vectors, wrong) or _chain_picks(chain, wrong)
    if not found:
        terms = _terms_reading(reading, wrong)
        return _in_terms(d, terms, wrong) if terms else d
    lines = list(dict.fromkeys([w.line for w in found] + list(d.lines)))
    where = "; ".join(f"line {w.line}: {w.text}" for w in found)
    wrong_said = ", ".join(
        f"{_AXES[i]} takes " + ("the w component" if a == "w" else f"{a[:-1]}n.{a[-1]}")
        for i, a in wrong.items()
    )
    said = d.text + Text(
        f" The program picks them there ({wrong_said}): {where}.",
        f" 成分はここで選ばれています（{wrong_said.replace(' takes ', ' ← ')}）: {where}。",
    )
    detail = {**d.detail, "expressions": [expression(w.line, w.text) for w in found]}
    return replace(d.with_text(said), line=lines[0], lines=tuple(lines), detail=detail)
