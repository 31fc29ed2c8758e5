"""Channels exchanged by the index a per-channel computation reads or writes.

A loop over the colour channels that reads `sh[k][ch]` with `int ch = 2 - c;` (or writes
`e[2 - c] = irr(c, n);`) exchanges red and blue: each statement of the terms is right,
the channel index is not (heldout7's ng29).  Where the measured channels are permuted
and the program computes exactly one channel index from another name by arithmetic, in
a subscript of a coefficient's read or of a vector's component write, that statement
is the main line."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.reading import Reading, Write
from grader.text import Text

_NAME = re.compile(r"[A-Za-z_]\w*")
_ARITHMETIC = re.compile(r"^[\w\s().]*[-+*/%][\w\s().+*/%-]*$")


def _subscripts(text: str, uniform: str) -> list[str]:
    """The channel subscripts: the second index of a coefficient read (`sh[8][ch]`) and
    the index of a component written (`e[2 - c] =`)."""
    reads = re.findall(rf"\b{re.escape(uniform)}\s*\[[^\[\]]*\]\s*\[([^\[\]]+)\]", text)
    writes = re.findall(r"\b[A-Za-z_]\w*\s*\[([^\[\]]+)\]\s*(?:[-+*/]?=)(?!=)", text)
    return [s.strip() for s in reads + writes]


def _computed(index: str) -> bool:
    """An index made from a name by arithmetic (`2 - c`, `c + 1`), not a name or a number."""
    return bool(_ARITHMETIC.match(index)) and bool(_NAME.search(index)) and not index.isidentifier()


def _places(reading: Reading, text: str, uniform: str) -> list[tuple[Write, str]]:
    """The statements computing a channel index, each with the index as written."""
    found: list[tuple[Write, str]] = []
    for index in dict.fromkeys(_subscripts(text, uniform)):
        if index.isidentifier():
            made = reading.definitions.get(index)
            value = made.text.split("=", 1)[1].strip() if made is not None and "=" in made.text else ""
            if made is not None and _computed(value):
                found.append((made, made.text))
        elif _computed(index):
            squeezed = re.sub(r"\s+", "", index)
            found += [(w, index) for w in reading.writes if f"[{squeezed}]" in re.sub(r"\s+", "", w.text)]
    return list(dict.fromkeys(found))


def channel_index(d: Diagnosis, reading: Reading, text: str, uniform: str) -> Diagnosis:
    """A permuted-channels finding on the one statement computing a channel index."""
    if d.code != "channel_mismatch" or d.detail.get("kind") == "channel_loop":
        return d
    matrix = d.detail.get("matrix") or []
    if not matrix or any(sorted(round(abs(v)) for v in row) != [0, 0, 1] for row in matrix):
        return d  # not a permutation of the channels
    places = _places(reading, text, uniform)
    lines = {w.line for w, _ in places}
    if len(lines) != 1 or d.line in lines:
        return d
    at, index = places[0]
    said = Text(
        f" Line {at.line} ({index}) computes the channel index: every channel must read the same "
        "channel of the coefficients, so index them by the channel itself.",
        f" {at.line} 行目（{index}）でチャンネルの添字を計算しています。各チャンネルは係数の同じ"
        "チャンネルを読む必要があるので、チャンネルそのもので添字を付けてください。",
    )
    detail = {**d.detail, "expressions": [expression(at.line, at.text)]}
    moved = replace(d, line=at.line, lines=(at.line, *(n for n in d.lines if n != at.line)), detail=detail)
    return moved.with_text(d.text + said)
