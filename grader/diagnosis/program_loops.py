"""A coefficient the measurement finds unused, read by no literal `sh[k]`, and outside
the range of every loop that reads the coefficients by index: the loop's header is
the mistake (`for (int i = 1; i < 9; ++i)` never reads sh[0])."""

from __future__ import annotations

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
