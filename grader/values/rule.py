"""Where the error starts, from which statements are explained (`grader.values.library`).

A statement reads the statements whose values it uses (`grader.values.probes`), and
the graph runs from the uniforms and inputs (given) to the statement whose value is the
output.  The output statement is explained only when it is the expected output.  A
statement's value is *accounted for* when it is given, explained, or an unexplained
intermediate with at least one explained reader (a derivation step: `a = sqrt(15.0 /
PI)` read by `Y = 0.5 * a * x * y`).  The error starts at a statement that

1. is unexplained and has no explained reader;
2. reads only values accounted for (nothing unknown: a loop's, a macro's, an int's);
3. reaches the output through unexplained statements only (its error is not cancelled
   on the way, nor dead).

A step `v += t` after a wrong `v` whose own `t` is wrong too is a mistake of its own
(it reads the wrong `v`, but its term is judged apart).  Exactly one such statement, on
one line, is decisive, unless something it reads may hold its mistake as well
(`_tied`: a constant read there only, a polynomial under a neutral name), or it is the
output and its value a part of the formula (a term missing: that term may be anywhere),
or its value is not of the formula's kind at all ("unfit": a position, one channel
copied into three, a clamp).
Several statements (two mistakes, or a tie) are "one of these": nothing is decided."""

from __future__ import annotations

from dataclasses import dataclass

from grader.values.library import Verdict
from grader.values.probes import GIVEN, UNKNOWN, Statement


@dataclass(frozen=True)
class Finding:
    lines: tuple[int, ...]  # the candidate lines, first in data-flow order
    statements: tuple[int, ...]  # their statement numbers
    decisive: bool  # one statement on one line
    why: str = ""  # not decisive: "tie" (several lines), "missing" (a term never reached the output), "unfit"


def _readers(statements: tuple[Statement, ...]) -> dict[int, set[int]]:
    readers: dict[int, set[int]] = {s.number: set() for s in statements}
    for s in statements:
        for read in s.reads:
            if read >= 0:
                readers[read].add(s.number)
    return readers


def _reaching(output: int, verdicts: dict[int, Verdict], statements: tuple[Statement, ...]) -> set[int]:
    """The unexplained statements with a path of unexplained statements to the output."""
    reached = {output} if not verdicts[output].explained else set()
    changed = True
    while changed:
        changed = False
        for s in statements:
            if s.number in reached or verdicts[s.number].explained:
                continue
            if any(r.number in reached and s.number in r.reads for r in statements):
                reached.add(s.number)
                changed = True
    return reached


def error_start(
    statements: tuple[Statement, ...],
    verdicts: dict[int, Verdict],
    output: int,
    named: set[int] | None = None,
    steps: set[int] | None = None,
) -> Finding:
    """The statements where the error starts (see the module); `named` are those whose
    name says which polynomial of the normal they hold (checked), `steps` the `v += t`
    whose own term is wrong after a wrong `v` (each a mistake of its own)."""
    readers = _readers(statements)
    named = named or set()

    def step(number: int) -> bool:
        """An unexplained derivation step: read by an explained statement, and not under a
        name that says what it holds (`n` that is not the normal is wrong, not a step)."""
        return number not in named and any(verdicts[r].explained for r in readers[number])

    def accounted(number: int) -> bool:
        if number == GIVEN:
            return True
        if number == UNKNOWN:
            return False
        return verdicts[number].explained or step(number)

    reaching = _reaching(output, verdicts, statements)
    chosen: list[Statement] = []
    for s in statements:
        if verdicts[s.number].explained or s.number not in reaching:
            continue
        if step(s.number):
            continue
        # A step of its own is judged without the wrong value it adds to.
        own = s.reads - {s.previous} if s.number in (steps or set()) else s.reads
        if all(accounted(r) for r in own):
            chosen.append(s)
    found = list(chosen)
    if len(chosen) == 1:
        found = _tied(chosen[0], statements, verdicts, named, readers) + found
    lines = tuple(dict.fromkeys(s.line for s in found))
    kinds = {verdicts[s.number].kind for s in found}
    # A term that never arrived, or a value not of the formula's kind (a channel copied
    # into all three, a clamp): where the mistake is, values cannot say.
    why = (
        "missing" if "missing" in kinds else "unfit" if "unfit" in kinds else "tie" if len(lines) > 1 else ""
    )
    return Finding(lines, tuple(s.number for s in found), not why and len(lines) == 1, why)


def _tied(
    chosen: Statement,
    statements: tuple[Statement, ...],
    verdicts: dict[int, Verdict],
    named: set[int],
    readers: dict[int, set[int]],
) -> list[Statement]:
    """The explained statements the chosen one reads that could hold its mistake as well:
    a constant no other explained statement reads (proven by none), unless the mistake is
    a coefficient on another polynomial ("placed", which no constant makes); a
    polynomial of the normal or a coefficient alone read under a name that does not say
    which one, unless the mistake is a wrong factor; for a wrong factor, a part of the formula whose own
    factor was left for later (`E1 = k2 * (...)`, doubled where it is summed); for a
    value of another kind (a position, a square root of the normal), its readers; for a
    constant, the unexplained constants made from it."""
    kind = verdicts[chosen.number].kind
    if kind == "unfit":  # not the formula's kind of value (a position): its use may be the mistake
        return [s for s in statements if chosen.number in s.reads]
    if kind == "constant":  # a constant made from it (`kdiff = vec3(albedo)`) may hold the mistake
        return [s for s in statements if chosen.number in s.reads and verdicts[s.number].kind == "constant"]
    tied = []
    for r in sorted(n for n in chosen.reads if n >= 0):
        label = verdicts[r].label
        if not verdicts[r].explained or label == "0":
            continue
        constant = label.startswith("constant")
        proven = any(verdicts[o].explained for o in readers[r] if o != chosen.number)
        # A polynomial of the normal, or a coefficient alone, under a name that says nothing
        # (`vec3 c = sh[3];`): the wrong one may have been put there or taken from there.
        geometric = not constant and ("L" not in label or "-coefficient" in label) and r not in named
        # A part with a factor left for later (`E1 = k2 * (...)`): the factor may be missing there.
        deferred = verdicts[r].deferred and kind == "scale"
        if (constant and not proven and kind != "placed") or (geometric and kind != "scale") or deferred:
            tied.append(statements[r])
    return tied
