"""A coefficient the measurement finds unused, read by no literal `sh[k]`, and outside
the range of every loop that reads the coefficients by index: the loop's header is
the mistake (`for (int i = 1; i < 9; ++i)` never reads sh[0])."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_loop_reads import written_beside
from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.loop_reads import coefficient_loops
from grader.source.reading import Reading
from grader.text import Text


def loop_range(d: Diagnosis, reading: Reading, pointers: Pointers) -> Diagnosis:
    if d.code != "term_mismatch" or d.detail.get("kind") not in ("missing", "k5_missing", "k3_missing"):
        return d
    coefficients = [int(k) for k in d.detail.get("coefficients", [])]
    loops = coefficient_loops(pointers.text, pointers.uniform)
    if not loops or not coefficients or any(reading.terms_of(k) for k in coefficients):
        return d
    if any(k in loop.reads for loop in loops for k in coefficients):
        return d  # read by a loop: the range is not what is wrong
    if written_beside(d, reading):
        return d  # its band is written out beside the loop: the term belongs in that sum
    u = pointers.uniform
    said = Text("", "")
    unread = ", ".join(f"{u}[{k}]" for k in coefficients)
    for loop in loops:
        reads, i = f"{u}[{loop.first}] to {u}[{loop.last}]", loop.variable
        said += Text(
            f" The loop on line {loop.line} ({loop.header}) reads {reads} only: {unread} is never read. "
            f"Make it run over {u}[0] to {u}[8] ({i} = 0 while {i} < 9).",
            f"{loop.line} 行目のループ（{loop.header}）は {reads} しか読みません。"
            f"{unread} は読まれていません。{u}[0] から {u}[8] まで"
            f"（{i} = 0 から {i} < 9 まで）回してください。",
        )
    lines = list(dict.fromkeys([loop.line for loop in loops] + list(d.lines)))
    detail = {**d.detail, "expressions": [expression(loop.line, loop.header) for loop in loops]}
    return replace(d.with_text(d.text + said), line=lines[0], lines=tuple(lines), detail=detail)


def loop_past_l22(d: Diagnosis, pointers: Pointers) -> Diagnosis:
    """sh[9] measured: the loop that runs its index to 9 (`i < sh.length()`, `i < 10`),
    on its header (the uniform holds ten vec3; sh[9] is no coefficient)."""
    if d.code != "uses_sh9":
        return d
    u = pointers.uniform
    loops = [loop for loop in coefficient_loops(pointers.text, u) if loop.last >= 9]
    if len(loops) != 1 or loops[0].line == d.line:
        return d
    loop, i = loops[0], loops[0].variable
    said = Text(
        f" The loop on line {loop.line} ({loop.header}) runs {i} up to {loop.last}: {u}[9] is read with "
        f"the terms. Stop it at {u}[8] ({i} < 9): the uniform has ten vec3, only nine are coefficients.",
        f" {loop.line} 行目のループ（{loop.header}）は {i} を {loop.last} まで回すので、{u}[9] も項として"
        f"読まれます。{u}[8] で止めてください（{i} < 9）。uniform は vec3 が 10 個ですが、係数は 9 個です。",
    )
    lines = list(dict.fromkeys([loop.line, *d.lines]))
    detail = {**d.detail, "expressions": [expression(loop.line, loop.header)]}
    return replace(d.with_text(d.text + said), line=loop.line, lines=tuple(lines), detail=detail)


def k5_beside_loop(d: Diagnosis, reading: Reading, pointers: Pointers) -> Diagnosis:
    """−k5·L20 missing where one loop adds all nine coefficients' terms into a sum: the
    constant part belongs beside the loop, where that sum starts (`vec3 e = vec3(0.0);`
    before `for (...) e += W[i] * B[i] * sh[i];`)."""
    if d.code != "term_mismatch" or d.detail.get("kind") != "k5_missing" or not reading.indexed:
        return d
    loops = [loop for loop in coefficient_loops(pointers.text, pointers.uniform) if loop.reads == range(9)]
    if len(loops) != 1 or any(t.index == 6 and t.axes == "" for t in reading.terms):
        return d
    rows = pointers.text.split("\n")
    sums = {
        m.group(1) for w in reading.indexed if 0 < w.line <= len(rows)
        for m in [re.search(r"([A-Za-z_]\w*)\s*\+=", rows[w.line - 1])] if m is not None
    }  # fmt: skip
    start = reading.definitions.get(next(iter(sums))) if len(sums) == 1 else None
    if start is None or start.line >= loops[0].line or start.line == d.line:
        return d
    said = Text(
        f" The loop on line {loops[0].line} adds the nine terms into {start.variable}, which starts on line "
        f"{start.line} ({start.text}): the constant part −k5·L20 goes there, outside the loop.",
        f" {loops[0].line} 行目のループは 9 つの項を {start.variable} に足します。{start.variable} は "
        f"{start.line} 行目（{start.text}）で始まります。定数の部分 −k5·L20 はループの外のそこに書きます。",
    )
    lines = list(dict.fromkeys([start.line, *d.lines]))
    detail = {**d.detail, "expressions": [expression(start.line, start.text)]}
    return replace(d.with_text(d.text + said), line=start.line, lines=tuple(lines), detail=detail)
