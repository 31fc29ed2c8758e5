"""Coefficients that reach the terms through a loop, checked against the loop's run
(`grader.source.loop_runs`): where the measurement names a consequence, the expression
that pairs a coefficient with the wrong term is named instead.

* A literal index in a loop whose other factors change with the counter (`e += A[i] *
  Y[i] * sh[0]`): that read, once, with the coefficients it leaves unread folded in
  (not "k1 has no effect: one of these: the weights array").
* An int table the index reads (`sh[index[t]]`) that lists one coefficient twice or
  leaves one out: the table's line.
* Coefficients measured missing (or "k1 is 0") that no literal read and no pass of the
  loops reaches, the loops reading by a computed index (`for (int l = 0; l < 2; ++l)`
  over the bands): the loop's header, never "check for an integer division" where the
  program has none.

Each runs only where the loops could be run to the end (else the program cannot say
what is never read).  Loaded with `grader.diagnosis.program`, for failing grades only.
"""

from __future__ import annotations

from dataclasses import replace

from grader.diagnosis.observed import located
from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_causes import missing_in_sum
from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.source.loop_runs import LoopReads, loop_reads
from grader.source.reading import Reading
from grader.text import Text

_UNREAD = frozenset({"missing", "k3_missing", "k5_missing"})


def _coefficients(d: Diagnosis) -> set[int]:
    return {int(k) for k in d.detail.get("coefficients", [])}


def _unread_finding(d: Diagnosis) -> bool:
    """A term finding that says coefficients have no effect (missing, or k is 0)."""
    if d.code != "term_mismatch":
        return False
    kind = d.detail.get("kind")
    zero = kind == "constant" and abs(float(d.detail.get("factor", 1.0))) <= 0.02
    return kind in _UNREAD or zero or (kind == "one_of" and "has no effect" in d.message)


def _unreached(d: Diagnosis, reading: Reading, looped: set[int]) -> bool:
    """Whether every coefficient an unread finding names is read by no pass of a loop
    and by no literal read that could give it its term (L20's z² term for k3_missing)."""
    kind = d.detail.get("kind")
    for k in _coefficients(d):
        if k in looped:
            return False
        terms = [t for t in reading.terms_of(k) if t.summed]
        if kind == "k3_missing":
            terms = [t for t in terms if t.axes in ("zz", None)]
        elif kind == "k5_missing":
            terms = [t for t in terms if t.axes in ("", None)]
        if terms:
            return False
    return bool(_coefficients(d))


_BAND = {0: 0, 1: 1, 2: 1, 3: 1, 4: 2, 5: 2, 6: 2, 7: 2, 8: 2}


def written_beside(d: Diagnosis, reading: Reading) -> bool:
    """Whether the band of a coefficient measured unused has terms written out by
    literal reads (`sh[4] * x * y` beside a loop over bands 0 and 1): a term left out
    there belongs in that sum, not in the loop."""
    bands = {_BAND.get(k) for k in _coefficients(d)}
    return any(t.summed and t.axes and _BAND.get(t.index) in bands for t in reading.terms)


def _span(indices: set[int]) -> str:
    """`sh[1] to sh[8]` for a run of indices, else each of them."""
    ordered = sorted(indices)
    if len(ordered) > 2 and ordered == list(range(ordered[0], ordered[-1] + 1)):
        return f"sh[{ordered[0]}] to sh[{ordered[-1]}]"
    return ", ".join(f"sh[{k}]" for k in ordered)


def _names(coefficients: set[int]) -> str:
    return ", ".join(f"sh[{k}] ({COEFFICIENT_NAMES[k]})" for k in sorted(coefficients))


def loop_decided(found: list[Diagnosis], reading: Reading, pointers: Pointers) -> list[Diagnosis]:
    """The term findings a loop's run explains, as one error on the deciding expression."""
    if not any(d.code == "term_mismatch" for d in found) or "for" not in pointers.text:
        return found
    runs = loop_reads(pointers.text, pointers.uniform)
    if not runs.complete or not runs.reads:
        return found
    return _bound(_table(_literal(found, reading, runs), reading, runs), reading, runs)


def _fold(found: list[Diagnosis], one: Diagnosis, folded: list[Diagnosis]) -> list[Diagnosis]:
    first = next(i for i, d in enumerate(found) if d in folded)
    kept = [d for d in found if d not in folded]
    codes = [f"{d.code}:{d.detail.get('kind')}" for d in folded]
    one = replace(one, detail={**one.detail, "folded": codes})
    return [*kept[:first], one, *kept[first:]]


def _literal(found: list[Diagnosis], reading: Reading, runs: LoopReads) -> list[Diagnosis]:
    """`A[i] * Y[i] * sh[0]` in a loop: the coefficient read on every pass."""
    looped = {k for r in runs.reads if not r.literal for k in r.indices}
    for read in (r for r in runs.reads if r.literal and r.varying and len(r.indices) > 1):
        k = read.indices[0]
        own = [
            d
            for d in found
            if d.code == "term_mismatch" and k in _coefficients(d) and len(_coefficients(d)) == 1
        ]
        if not any(d.detail.get("kind") in ("other", "wrong_term", "factor") for d in own):
            continue
        unread = [d for d in found if _unread_finding(d) and _unreached(d, reading, looped)]
        terms = [t for t in reading.terms_of(k) if t.line == read.line][:1]
        shown = terms[0].text if terms else read.text
        left = set(range(9)) - {k} - {t.index for t in reading.terms} - looped
        never = Text(
            f", and {_names(left)} are never read" if left else "",
            f"。{_names(left)} は読まれていません" if left else "",
        )
        text = Text(
            f"Line {read.line}: {shown} is in the loop on line {read.loop_line} ({read.header}) but reads "
            f"sh[{k}] on every pass ({len(read.indices)} times) while its other factors change with the "
            f"counter: {COEFFICIENT_NAMES[k]} is multiplied by every term's weight and polynomial{never.en}. "
            "Index the coefficient by the loop's counter, as the other factors are.",
            f"{read.line} 行目: {shown} は {read.loop_line} 行目のループ（{read.header}）の中にありますが、"
            f"毎回（{len(read.indices)} 回）sh[{k}] を読んでいます。ほかの因子はカウンタとともに変わるため、"
            f"{COEFFICIENT_NAMES[k]} にすべての項の重みと多項式が掛かっています{never.ja}。"
            "係数もほかの因子と同じくループのカウンタで添字を付けてください。",
        )
        detail = {
            "kind": "loop_literal_index", "coefficients": [k],
            "expressions": [expression(read.line, shown), expression(read.loop_line, read.header)],
        }  # fmt: skip
        one = located("term_mismatch", text, [read.line, read.loop_line], detail)
        return _fold(found, one, own + unread)
    return found


def _table(found: list[Diagnosis], reading: Reading, runs: LoopReads) -> list[Diagnosis]:
    """`sh[index[t]]`, the table listing a coefficient twice and another never."""
    for read in (r for r in runs.reads if r.table is not None and not r.literal):
        table = read.table
        assert table is not None
        counts = {k: read.indices.count(k) for k in set(read.indices)}
        twice = {k for k, c in counts.items() if c > 1}
        others = {k for r in runs.reads if r is not read for k in r.indices}
        absent = set(range(9)) - set(read.indices) - others - {t.index for t in reading.terms}
        wrong = [
            d
            for d in found
            if d.code == "term_mismatch" and _coefficients(d) and _coefficients(d) <= twice | absent
        ]
        if not wrong or not (twice or absent):
            continue
        places = "; ".join(
            f"{k} twice (positions {', '.join(str(i) for i, v in enumerate(table.values) if v == k)})"
            for k in sorted(twice)
        )
        listed = Text(f" It lists {places}", f"{places} と重複しています") if twice else Text("", "")
        left = ", ".join(str(k) for k in sorted(absent))
        never = (
            Text(
                f"{' and' if twice else ' It lists'} never {left} ({_names(absent)})",
                f"。{left} がありません",
            )
            if absent
            else Text("", "")
        )
        text = Text(
            f"The index table on line {table.line} ({table.text}) pairs the coefficients with the terms "
            f"(line {read.line}: {read.text}), and it is not a permutation of 0 to 8.{listed.en}{never.en}: "
            "one of its entries reads the wrong coefficient. Write each index 0 to 8 once, at its term's "
            "position.",
            f"{table.line} 行目の添字の表（{table.text}）が係数と項を対応させています（{read.line} 行目: "
            f"{read.text}）が、0〜8 の並べ替えになっていません。{listed.ja}{never.ja}。"
            "どれかの要素が違う係数を読んでいます。0〜8 をそれぞれ一度ずつ、その項の位置に書いてください。",
        )
        detail = {
            "kind": "index_table", "coefficients": sorted(twice | absent),
            "expressions": [expression(table.line, table.text), expression(read.line, read.text)],
        }  # fmt: skip
        one = located("term_mismatch", text, [table.line, read.line], detail)
        return _fold(found, one, wrong)
    return found


def _bound(found: list[Diagnosis], reading: Reading, runs: LoopReads) -> list[Diagnosis]:
    """Coefficients measured unused that no pass of the loops reaches: the loop's header."""
    computed = [r for r in runs.reads if not r.literal]
    looped = {k for r in computed for k in r.indices}
    if not computed or looped >= set(range(9)):
        return found
    never = [d for d in found if _unread_finding(d) and _unreached(d, reading, looped)]
    unread = [d for d in never if not written_beside(d, reading)]
    if len(unread) < len(never):  # its band written out beside the loops: the sum it belongs in
        plain = replace(reading, indexed=())  # the loops' reads are known: none of them is it
        found = [missing_in_sum(d, plain) if d in never and d not in unread else d for d in found]
    if not unread:
        return found
    left = set().union(*(_coefficients(d) for d in unread))
    loops = list({(r.loop_line, r.header): r for r in computed}.values())
    reached = _span(looped)
    loop = loops[0]
    text = Text(
        f"The loop on line {loop.loop_line} ({loop.header}) reads {reached} only (line {loop.line}: "
        f"{loop.text}), so the terms of {_names(left)} are left out of the sum: they have no effect on the "
        "output. Make the loop run over every coefficient it should add.",
        f"{loop.loop_line} 行目のループ（{loop.header}）は {reached} しか読みません（{loop.line} 行目: "
        f"{loop.text}）。そのため {_names(left)} の項が和に入らず、出力に効いていません。"
        "足すべき係数すべてについてループを回してください。",
    )
    named = [expression(r.loop_line, r.header) for r in loops] + [expression(loop.line, loop.text)]
    detail = {"kind": "loop_range", "coefficients": sorted(left), "expressions": named}
    one = located("term_mismatch", text, [r.loop_line for r in loops] + [loop.line], detail)
    return _fold(found, one, unread)
