"""A coefficient never read, and a holder filled from another one used on its
polynomial: the fill is the index typo (`c.L21 = sh[5];` where the slide's L21 is
sh[7]), not the term that uses the holder, nor the other read of sh[5].

The measurement says coefficient j has no effect and coefficient k drives j's
polynomial too.  `grader.source.holders` reads each holder's uses as terms: where one
holder filled from sh[k] is used on j's polynomial, and every use of it is on j's
polynomials (or its name says j: `L21`, `c.L21`), the holder stands for j and its fill
reads the wrong index: that line, the use after it.  Where the holder is also used on
k's own polynomial, or its name says k, the fill is right and the use is the typo.
The other coefficient's extra term follows from it and is folded in.

Loaded with `grader.diagnosis.program`, for failing grades only.
"""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.linear_messages import SLIDE_TERMS as SLIDE_TEXT
from grader.diagnosis.program_terms import SLIDE_TERMS, expression
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.source.coefficient_macros import named_index
from grader.source.holders import HeldTerm, Holder, held_terms
from grader.source.reading import Reading
from grader.text import Text

_UNREAD = ("missing", "k3_missing")
_READ = range(9)  # sh[9] is no coefficient: a holder of it is the uses_sh9 step's


def _polynomials(k: int) -> set[str]:
    return {a for a, _ in SLIDE_TERMS.get(k, ())}


def holder_typo(found: list[Diagnosis], reading: Reading, text: str, uniform: str) -> list[Diagnosis]:
    """The one holder whose fill reads the wrong coefficient, as one error."""
    unread = [d for d in found if d.code == "term_mismatch" and d.detail.get("kind") in _UNREAD]
    if not unread or f"{uniform}[" not in text:
        return found
    held = held_terms(text, uniform)
    for d in unread:
        j = int(d.detail.get("coefficient", -1))
        unused = [h.holder for h in held if h.term is None and h.holder.index == j]
        if j not in SLIDE_TERMS or len(reading.terms_of(j)) > len(unused):
            continue  # read somewhere else than into a holder nothing uses
        first = SLIDE_TERMS[j][0][0]
        on_j = [h for h in held if h.term is not None and h.term.axes == first and h.holder.index in _READ
                and h.holder.index != j
                and first not in _polynomials(h.holder.index)]  # fmt: skip
        if len({h.holder for h in on_j}) != 1:
            continue
        use = on_j[0]
        axes = [h.term.axes for h in held if h.holder == use.holder and h.term is not None]
        meant = _meant(use.holder.name)
        fill_wrong = meant == j or (meant is None and not unused and all(a in _polynomials(j) for a in axes))
        one = _typo(d, j, use, fill_wrong, unused[0] if len(unused) == 1 else None)
        k = use.holder.index
        follows = [
            e for e in found if e is not d and e.code == "term_mismatch"
            and e.detail.get("kind") in ("other", "wrong_term") and e.detail.get("coefficients") == [k]
        ]  # fmt: skip
        return [one if e is d else e for e in found if e not in follows]
    return found


def _meant(name: str) -> int | None:
    """The coefficient a holder's name says: `L21`, `L[7]`."""
    indexed = re.fullmatch(r"\w+\[(\d)\]", name)
    return int(indexed.group(1)) if indexed else named_index(name)


def _typo(d: Diagnosis, j: int, use: HeldTerm, fill_wrong: bool, unused: Holder | None) -> Diagnosis:
    holder, term = use.holder, use.term
    assert term is not None
    filled = holder.written or holder.name
    k, name, other = holder.index, COEFFICIENT_NAMES[j], COEFFICIENT_NAMES[holder.index]
    fill = Text(
        f"Line {holder.line}: {holder.text} fills {filled} from sh[{k}] ({other}), and {filled} "
        f"is used where the slide has {name} = sh[{j}] ({SLIDE_TEXT[j]}; line {term.line}: {term.text}): "
        f"sh[{j}] ({name}) is not used. Write sh[{j}] there.",
        f"{holder.line} 行目: {holder.text} は {filled} に sh[{k}]（{other}）を入れていますが、"
        f"{filled} はスライドで {name} = sh[{j}] のところ（{SLIDE_TEXT[j]}、{term.line} 行目: "
        f"{term.text}）で使われています。sh[{j}]（{name}）が使われていません。"
        f"そこを sh[{j}] にしてください。",
    )
    meant = (unused.written or unused.name) if unused is not None else name
    used = Text(
        f"Line {term.line}: {term.text} uses {filled}, which holds sh[{k}] ({other}, line "
        f"{holder.line}: {holder.text}), where the slide has {name} = sh[{j}] ({SLIDE_TEXT[j]}): "
        f"sh[{j}] ({name}) is not used. Use {meant} there.",
        f"{term.line} 行目: {term.text} は sh[{k}]（{other}、{holder.line} 行目: {holder.text}）を持つ "
        f"{filled} を使っていますが、スライドではそこは {name} = sh[{j}]（{SLIDE_TEXT[j]}）です。"
        f"sh[{j}]（{name}）が使われていません。そこで {meant} を使ってください。",
    )
    first = [(holder.line, holder.text), (term.line, term.text)]
    named = first if fill_wrong else first[::-1]
    lines = list(dict.fromkeys([n for n, _ in named] + list(d.lines)))
    detail = {
        **d.detail, "kind": "wrong_index", "coefficients": [j, k], "holder": holder.name,
        "expressions": [expression(n, t) for n, t in named],
    }  # fmt: skip
    return replace(
        d.with_text(fill if fill_wrong else used), line=lines[0], lines=tuple(lines), detail=detail
    )
