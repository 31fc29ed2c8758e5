"""A right weights table read through an index table whose entry is wrong.

`const float K[5] = float[5](0.429043, 0.511664, 0.743125, 0.886227, 0.247708);` (k1 to
k5, 0-based) read as `K[WHICH[i]]` with `const int WHICH[9] = int[9](4, 1, 1, 1, ...)`:
L00's weight is K[4] = k5, where the slide has k4 = K[3] (heldout6's ng55).  The weights
table holds each slide constant once, right; the index table's entry for the
coefficient is what is off: its line is the main one, the weights table's after."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.program_terms import SLIDE_CONSTANTS, expression
from grader.report import Diagnosis
from grader.text import Text

_MATCH = 1e-4
_INDEX = r"(?:const\s+)?int\s+{name}\s*\[\s*9?\s*\]\s*=\s*int\s*\[\s*9?\s*\]\s*\(([\d\s,]*)\)\s*;"


def _slide_names(values: tuple[float | None, ...]) -> list[str] | None:
    """The slide constant each entry is, all of them distinct; None otherwise."""
    names = []
    for value in values:
        same = [k for k, v in SLIDE_CONSTANTS.items() if value is not None and abs(value - v) <= _MATCH * v]
        name = same[0] if same else None
        if name is None or name in names:
            return None
        names.append(name)
    return names


def index_entry(
    d: Diagnosis, name: str, values: tuple[float | None, ...], k: int, used: str, source: str
) -> Diagnosis | None:
    """The finding on coefficient k on the entry of the index table `name[INDEX[...]]`
    reads it through, where the weights table `name` is the slide's constants."""
    names = _slide_names(values)
    through = re.findall(rf"\b{re.escape(name)}\s*\[\s*([A-Za-z_]\w*)\s*\[", used)
    if names is None or len(set(through)) != 1 or not 0 <= k < 9:
        return None
    index = through[0]
    rows = source.split("\n")
    pattern = re.compile(_INDEX.format(name=re.escape(index)))
    found = [(n, m) for n, row in enumerate(rows, start=1) if (m := pattern.search(row.split("//")[0]))]
    if len(found) != 1:
        return None
    line, match = found[0]
    entries = [int(e) for e in match.group(1).replace(" ", "").split(",") if e]
    if len(entries) != 9 or not 0 <= entries[k] < len(names):
        return None
    picked = names[entries[k]]
    first = ", ".join(f"{name}[{i}] = {n}" for i, n in enumerate(names))
    text = Text(
        f"The weight of sh[{k}] is {name}[{entries[k]}] = {values[entries[k]]:g} (the slide's {picked}): "
        f"line {line} picks it, {index}[{k}] is {entries[k]}. The table {name} is right ({first}); the index "
        "table's entry for this coefficient is wrong.",
        f"sh[{k}] の重みが {name}[{entries[k]}] = {values[entries[k]]:g}（スライドの {picked}）です: "
        f"{line} 行目の {index}[{k}] が {entries[k]} です。表 {name} は正しい値です（{first}）。"
        "この係数の添字の表の要素が誤りです。",
    )
    written = " ".join(rows[line - 1].split("//")[0].split())
    lines = list(dict.fromkeys([line, *d.lines]))
    detail = {**d.detail, "table": index, "expressions": [expression(line, written)]}
    return replace(d.with_text(text), line=line, lines=tuple(lines), detail=detail)
