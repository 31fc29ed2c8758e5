"""Every coefficient of a loop read one index off, where part of the formula is written
outside the loop (issue 19, read20b class 5).

`vec3 e = -k5 * sh[6]; for (int i = 0; i < 9; ++i) e += w[i] * b[i] * sh[i + 1];`: the
measurement does not see the clean shift of `grader.diagnosis.linear_mistakes` (the
−k5·L20 written apart stays on sh[6]), so it lists a finding per coefficient and
`uses_sh9` first.  Where the fitted formula has at least `MIN_MOVED` coefficients
each driving the polynomial of the coefficient one index before it (sh[2] on y, L1-1's
polynomial), and one read of the coefficients inside a loop reads every one of them
on its passes, that read is the error, those findings and sh[9] folded in."""

from __future__ import annotations

import re
from dataclasses import replace
from typing import Any

from grader.diagnosis.observed import located
from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_terms import expression
from grader.diagnosis.transfer import TERM_NAMES
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.source.loop_runs import LoopRead, loop_reads
from grader.source.reading import Reading
from grader.text import Text

MIN_MOVED = 4  # coefficients seen on their neighbour's polynomial (the clean shift needs 4 too)


def _moved(found: list[Diagnosis], step: int) -> set[int]:
    """The coefficients k the fit has on the polynomial of k − step."""
    formula = next((d.detail["formula"] for d in found if isinstance(d.detail.get("formula"), dict)), None)
    terms: list[dict[str, Any]] = formula.get("terms", []) if formula else []
    moved = set()
    for t in terms:
        k = int(t.get("coefficient", -1))
        if t.get("status") == "extra" and 0 <= k - step < 9 and t.get("term") == TERM_NAMES[k - step]:
            moved.add(k)
    return moved


def _read(moved: set[int], step: int, reading: Reading, pointers: Pointers) -> LoopRead | None:
    """The loop's read whose passes read every moved coefficient; else (a read in a helper
    the loop calls, which the loop reader does not follow) the program's one read by a
    computed index that adds `step` (`sh[i + 1]`), its passes unknown (loop_line 0)."""
    reads = [r for r in loop_reads(pointers.text, pointers.uniform).reads if not r.literal]
    covering = [r for r in reads if moved <= set(r.indices)]
    if covering:
        return covering[0] if len({(r.line, r.text) for r in covering}) == 1 else None
    offset = r"\+\s*1\s*\]$" if step > 0 else r"-\s*1\s*\]$"
    indexed = {(w.line, w.text) for w in reading.indexed}
    if len(indexed) != 1:
        return None
    line, text = indexed.pop()
    if not re.search(offset, text):
        return None
    passes = tuple(sorted(moved | ({9} if step > 0 else set())))
    return LoopRead(line, text, 0, "", passes, False, True, None)


def _said(read: LoopRead, step: int, sh9: bool) -> Text:
    if not read.loop_line:
        return _said_in_helper(read, step, sh9)
    first, last = min(read.indices), max(read.indices)
    paired = ", ".join(
        f"sh[{k}] with {COEFFICIENT_NAMES[k - step]}'s"
        for k in sorted(set(read.indices))[:2]
        if 0 <= k - step < 9
    )
    which = Text("previous", "1 つ前") if step > 0 else Text("next", "1 つ後")
    end = Text(
        " and the last pass reads sh[9], which is not a coefficient",
        "。最後の回は係数ではない sh[9] を読んでいます",
    )
    end = end if sh9 else Text("", "")
    return Text(
        f"The coefficients in the loop are read one index off: line {read.line}: {read.text} reads "
        f"sh[{first}] to sh[{last}] on the passes of the loop on line {read.loop_line} ({read.header}), "
        "while its other factors are the slide's terms in order, so each coefficient gets the "
        f"{which.en} one's term ({paired}, ...){end.en}. Index the coefficient by the same counter as "
        "its weights (the coefficients are sh[0] = L00 to sh[8] = L22).",
        f"ループの係数の添字が 1 つずれています。{read.line} 行目の {read.text} は "
        f"{read.loop_line} 行目のループ（{read.header}）で sh[{first}] から sh[{last}] を読みますが、"
        "ほかの因子はスライドの項の順なので、"
        f"どの係数にも{which.ja}の係数の項が掛かっています{end.ja}。係数も重みと同じカウンタで添字を"
        "付けてください（係数は sh[0] = L00 から sh[8] = L22）。",
    )


def _said_in_helper(read: LoopRead, step: int, sh9: bool) -> Text:
    off = "sh[k+1]" if step > 0 else "sh[k-1]"
    side = Text("next", "1 つ後") if step > 0 else Text("previous", "1 つ前")
    end = Text(
        " (so it also reads sh[9], which is not a coefficient)",
        "（そのため係数ではない sh[9] も読んでいます）",
    )
    end = end if sh9 else Text("", "")
    return Text(
        f"The coefficients are read one index off: line {read.line}: {read.text} reads {off} (the {side.en} "
        "one) where its "
        f"other factors are the slide's term of L_k{end.en}, so each coefficient is paired with another "
        "one's term. Index the coefficient like its weights (the coefficients are sh[0] = L00 to "
        "sh[8] = L22).",
        f"係数の添字が 1 つずれています。{read.line} 行目の {read.text} は、ほかの因子が L_k の項なのに"
        f"{side.ja}の係数 {off} を読んでいます{end.ja}。係数も重みと同じ添字にしてください"
        "（係数は sh[0] = L00 から sh[8] = L22）。",
    )


def shifted_loop_read(found: list[Diagnosis], reading: Reading, pointers: Pointers) -> list[Diagnosis]:
    """One error on the loop's read that is one index off, the findings it explains folded in."""
    if any(d.detail.get("kind") == "shifted" for d in found):
        return found
    for step in (1, -1):
        moved = _moved(found, step)
        read = _read(moved, step, reading, pointers) if len(moved) >= MIN_MOVED else None
        if read is None:
            continue
        sh9 = (
            step > 0
            and 9 in read.indices
            and (bool(read.loop_line) or any(d.code == "uses_sh9" for d in found))
        )
        explained = set(read.indices) | moved | {k - step for k in moved}
        folded = [
            d for d in found
            if (d.code == "uses_sh9" and sh9)
            or (d.code == "term_mismatch" and {int(k) for k in d.detail.get("coefficients", [])} <= explained)
        ]  # fmt: skip
        lines = [n for n in dict.fromkeys([read.line, read.loop_line]) if n]
        detail = {
            "kind": "shifted",
            "coefficients": sorted(moved),
            "factor": float(step),
            "folded": [d.code for d in folded],
            "expressions": [expression(read.line, read.text)]
            + ([expression(read.loop_line, read.header)] if read.loop_line else []),
        }
        main = located("term_mismatch", _said(read, step, sh9), lines, detail)
        formula = next((d.detail["formula"] for d in found if "formula" in d.detail), None)
        if formula is not None:
            main = replace(main, detail={**main.detail, "formula": formula})
        return [main] + [d for d in found if d not in folded]
    return found
