"""Causes the program names where the measurement alone names a consequence.

* A sum with a part no coefficient drives beside a term that lacks that part
  (`k1 * sh[8] * x * x - y * y`: `*` binds before `-`): one precedence slip, on that
  line, where the measurement sees an added term and a wrong L22 term.  Another part
  no coefficient drives is where an added term is written.
* Coefficients read one index off (`sh[i + 1]`, a loop from 1 to 9): the reads that
  shift, first; sh[9] being read follows from it.
* A term the program never writes: the sum it belongs in (its band's other terms'
  statement, from its first line).
* The coefficients pasted as colours (`const vec3 L[9] = vec3[](...)`): those
  declarations, where the output stays the same whatever `sh` holds.

Loaded with `grader.diagnosis.program`, for failing grades only.
"""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.linear_messages import SLIDE_TERMS as SLIDE_TEXT
from grader.diagnosis.program_terms import MAX_NAMED, expression, named_lines
from grader.diagnosis.program_terms import SLIDE_TERMS as SLIDE_WEIGHTS
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.source.reading import Reading, Term, Write
from grader.text import Text

# The terms written together on the slide: a missing one belongs in their sum.
BANDS = {0: (0,), 1: (1, 2, 3), 2: (1, 2, 3), 3: (1, 2, 3), 4: (4, 5, 7), 5: (4, 5, 7), 7: (4, 5, 7),
         6: (6, 8), 8: (6, 8)}  # fmt: skip


def _statement_of(reading: Reading, variable: str | None, line: int) -> Write | None:
    """The statement writing `variable` that spans the student's line `line`."""
    spans = [
        w for w in reading.writes if w.variable == variable and w.line <= line <= max(w.line, w.end_line)
    ]
    return spans[-1] if spans else None


def _in(term: Term, write: Write) -> bool:
    return term.target == write.variable and write.line <= term.line <= max(write.line, write.end_line)


def _first_row(write: Write) -> str:
    return write.text.split("\n", 1)[0].strip()


def _short(write: Write) -> str:
    """A statement's first row, cut to what a message can show."""
    row = _first_row(write)
    return row if len(row) <= 60 else row[:57].rstrip() + "..."


def precedence(found: list[Diagnosis], reading: Reading) -> list[Diagnosis]:
    """An added part measured (extra_term) that the program writes as a part of a sum
    no coefficient drives: on its line; beside a term of a coefficient measured wrong
    in the same statement, a precedence slip, said once for both."""
    extra = next(
        (d for d in found if d.code == "extra_term" and d.detail.get("kind") in ("other", "constant")), None
    )
    if extra is None or not reading.free:
        return found
    # A part lost from a term: the term measured as lacking something, not a sign or a swap.
    wrong = {
        int(k) for d in found if d.code == "term_mismatch" and d.detail.get("kind") in _LACKING
        for k in d.detail.get("coefficients", [])
    }  # fmt: skip
    constant = extra.detail.get("kind") == "constant"
    parts = [f for f in reading.free if _constant_part(f, reading) == constant]
    for part in parts:
        statement = _statement_of(reading, part.variable, part.line)
        beside = [
            t for t in reading.terms if statement is not None and _in(t, statement)
            and t.index in wrong and _next_to(t, part, statement)
        ]  # fmt: skip
        if beside:
            return _slip(found, extra, part, beside, constant)
    missing = [d for d in found if d.code == "term_mismatch" and d.detail.get("kind") == "missing"]
    if constant and parts and len(missing) == 1:  # `k4 * L00`, L00 a colour typed in: one term pasted
        return _pasted_term(found, extra, parts[0], missing[0], reading)
    if not parts or extra.line in {p.line for p in parts}:
        return found
    named = [expression(p.line, p.text) for p in parts[:MAX_NAMED]]
    lines = list(dict.fromkeys([p.line for p in parts] + list(extra.lines)))
    at, shown = named_lines([p.line for p in parts[:3]]), "; ".join(p.text for p in parts[:3])
    where = Text(f" It is added on {at.en}: {shown}.", f"{at.ja}で足されています: {shown}。")
    moved = replace(extra.with_text(extra.text + where), line=lines[0], lines=tuple(lines))
    moved = replace(moved, detail={**extra.detail, "expressions": named})
    return [moved if d is extra else d for d in found]


_LACKING = frozenset({"other", "wrong_term", "missing", "k3_missing", "k5_missing"})


def _next_to(term: Term, part: Write, statement: Write) -> bool:
    """Whether the free part is written right beside the term's product, joined by + or -
    (`k1 * sh[8] * x * x - y * y`, `x * x - y * y * k1 * sh[8]`)."""
    whole, a, b = (re.sub(r"[\s()]+", "", x) for x in (statement.text, term.text, part.text))
    return any(f"{a}{op}{b}" in whole or f"{b}{op}{a}" in whole for op in "+-")


def _literal(reading: Reading, name: str) -> Write | None:
    """The definition of a variable made of number literals only (`vec3(0.79, 0.44, 0.54)`)."""
    w = reading.definitions.get(name)
    value = w.text.split("=", 1)[-1] if w is not None else ""
    return (
        w if w is not None and re.fullmatch(r"[\s\d.eE+\-,()]*", re.sub(r"\bvec[34]\b", "", value)) else None
    )


def _constant_part(part: Write, reading: Reading) -> bool:
    """Whether a free part is a constant (literals and constants only): an ambient term."""
    names = set(re.findall(r"[A-Za-z_]\w*", part.text)) - {"vec3", "vec4", "float"}
    return all(n in reading.constants or _literal(reading, n) is not None for n in names)


def _pasted_term(
    found: list[Diagnosis], extra: Diagnosis, part: Write, missing: Diagnosis, reading: Reading
) -> list[Diagnosis]:
    """A coefficient typed in for one term: the output adds that constant whatever sh
    holds, and the coefficient is never read; one error, on the term."""
    k = int(missing.detail.get("coefficient", -1))
    names = re.findall(r"[A-Za-z_]\w*", part.text)
    typed = [w for n in names for w in [_literal(reading, n)] if w is not None and "vec" in w.text]
    made = Text("", "")
    if typed:
        value = typed[0].text.split("=", 1)[-1].strip()
        made = Text(
            f" ({typed[0].variable} is the constant {value}, line {typed[0].line})",
            f"（{typed[0].variable} は {typed[0].line} 行目の定数 {value}）",
        )
    name = COEFFICIENT_NAMES[k]
    text = Text(
        f"Line {part.line}: {part.text} reads no coefficient{made.en}: it adds the same colour whatever sh "
        f"holds, and sh[{k}] ({name}) is not used. On the slide it is {SLIDE_TEXT[k]}: read sh[{k}] there.",
        f"{part.line} 行目: {part.text} は係数を読んでいません{made.ja}。sh によらず同じ色を足し、sh[{k}] "
        f"（{name}）が使われていません。スライドでは {SLIDE_TEXT[k]} です。そこで sh[{k}] を読んでください。",
    )
    named = [expression(part.line, part.text)] + [expression(w.line, w.text) for w in typed[:1]]
    lines = list(dict.fromkeys([part.line] + [w.line for w in typed[:1]]))
    detail = {**extra.detail, "kind": "pasted", "coefficients": [k], "folded": ["term_mismatch"]}
    one = replace(
        extra.with_text(text), line=lines[0], lines=tuple(lines), detail={**detail, "expressions": named}
    )
    return [one] + [d for d in found if d is not extra and d is not missing]


def _slip(
    found: list[Diagnosis], extra: Diagnosis, part: Write, beside: list[Term], constant: bool
) -> list[Diagnosis]:
    term = beside[0]
    k = term.index
    name = COEFFICIENT_NAMES[k]
    forgot = Text(
        f"Line {part.line}: {part.text} is added with no coefficient: on the slide it is multiplied by "
        f"{name} ({SLIDE_TEXT[k]}), so the output gets {part.text} whatever the coefficients are. Write "
        f"{part.text} * sh[{k}].",
        f"{part.line} 行目: {part.text} に係数が掛かっていません。スライドでは {name} が掛かります"
        f"（{SLIDE_TEXT[k]}）。そのため係数によらず {part.text} が出力に入ります。{part.text} * sh[{k}] と"
        "書いてください。",
    )
    slip = Text(
        f"Line {part.line}: {part.text} is not multiplied by the coefficient {name}: in `a * b - c * d` "
        f"the * binds before the -, so {part.text} enters the output whatever the coefficients are, and "
        f"{name} multiplies only {term.text}. Put the polynomial in parentheses, as on the slide: "
        f"{SLIDE_TEXT[k]}.",
        f"{part.line} 行目: {part.text} に係数 {name} が掛かっていません。`a * b - c * d` では * が - "
        f"より先に計算されるため、{part.text} は係数によらず出力に足され、{name} は {term.text} にしか"
        f"掛かりません。スライドの通り多項式を括弧で囲んでください: {SLIDE_TEXT[k]}。",
    )
    text = forgot if constant else slip
    folded = [d for d in found if d.code == "term_mismatch" and set(d.detail.get("coefficients", [])) <= {k}]
    detail = {
        **extra.detail,
        "kind": "no_coefficient" if constant else "precedence",
        "coefficients": [k],
        "folded": [d.code for d in folded],
        "expressions": [expression(part.line, part.text), expression(term.line, term.text)],
    }
    lines = list(dict.fromkeys([part.line, term.line]))
    one = replace(extra.with_text(text), line=lines[0], lines=tuple(lines), detail=detail)
    return [one] + [d for d in found if d is not extra and d not in folded]


def shifted(found: list[Diagnosis], reading: Reading) -> list[Diagnosis]:
    """Every coefficient read one index too far: the reads first (by a computed index,
    where the program has them), and sh[9] read is folded into it."""
    shift = next((d for d in found if d.code == "term_mismatch" and d.detail.get("kind") == "shifted"), None)
    if shift is None:
        return found
    sh9 = [d for d in found if d.code == "uses_sh9"]
    reads = [w for w in reading.indexed][:MAX_NAMED]
    if reads:
        lines = list(dict.fromkeys([w.line for w in reads] + list(shift.lines)))
        named = [expression(w.line, w.text) for w in reads]
        shift = replace(
            shift, line=lines[0], lines=tuple(lines), detail={**shift.detail, "expressions": named}
        )
    if sh9 and float(shift.detail.get("factor", 1.0)) > 0:
        shift = shift.with_text(
            shift.text
            + Text(
                " So the last one reads sh[9], which is not a coefficient.",
                "そのため最後は係数ではない sh[9] を読んでいます。",
            )
        )
        shift = replace(shift, detail={**shift.detail, "folded": ["uses_sh9"]})
        return [shift] + [d for d in found if d.code != "uses_sh9" and d.detail.get("kind") != "shifted"]
    return [shift if d.detail.get("kind") == "shifted" and d.code == "term_mismatch" else d for d in found]


def missing_in_sum(d: Diagnosis, reading: Reading) -> Diagnosis:
    """A term the program never writes, measured as missing: the statement summing its
    band's other terms (or, with none, the most terms), from its first line."""
    coefficients = [int(k) for k in d.detail.get("coefficients", [])]
    if reading.indexed or any(reading.terms_of(k) for k in coefficients):
        return d  # read by a computed index, or written: not "never written"
    if any(_typos(reading, k) for k in coefficients):
        return d  # its polynomial is written with another index: index_typo says so
    band = {j for k in coefficients for j in BANDS.get(k, ())} - set(coefficients)
    summed = [t for t in reading.terms if t.summed]
    statements = [w for w in reading.writes if any(_in(t, w) for t in summed)]
    if not statements:
        return d

    def score(w: Write) -> tuple[int, int]:
        return (sum(_in(t, w) for t in summed if t.index in band), sum(_in(t, w) for t in summed))

    best = max(statements, key=score)
    first = _first_row(best)
    names = ", ".join(COEFFICIENT_NAMES[k] for k in coefficients)
    text = d.text + Text(
        f" It belongs in the sum on line {best.line} ({first}): add the term of {names} there.",
        f"{best.line} 行目の和（{first}）に入るべき項です。そこに {names} の項を足してください。",
    )
    lines = list(dict.fromkeys([best.line, *d.lines]))
    detail = {**d.detail, "expressions": [expression(best.line, first)]}
    return replace(d.with_text(text), line=lines[0], lines=tuple(lines), detail=detail)


def pasted(d: Diagnosis, reading: Reading) -> Diagnosis:
    """The output does not follow sh, and the program types the coefficients in as
    colours: those declarations, first."""
    if d.code != "ignores_sh" or not reading.pasted:
        return d
    shown = list(reading.pasted[:MAX_NAMED])
    first = shown[0]
    at, row = named_lines([w.line for w in shown[:3]]), _first_row(first)[:60]
    text = d.text + Text(
        f" The coefficients are typed in on {at.en} ({row}...): use sh[0] to sh[8] where those are read.",
        f"係数が{at.ja}に直接書かれています（{row}...）。"
        "それを読んでいるところで sh[0]〜sh[8] を使ってください。",
    )
    lines = list(dict.fromkeys([w.line for w in shown] + list(d.lines)))
    detail = {**d.detail, "expressions": [expression(w.line, w.text) for w in shown]}
    return replace(d.with_text(text), line=lines[0], lines=tuple(lines), detail=detail)


_SLIDE_POLYNOMIAL = {1: "y", 2: "z", 3: "x", 4: "xy", 5: "yz", 7: "xz"}
_PERMUTED = ("wrong_term", "swapped")


def permuted(found: list[Diagnosis]) -> list[Diagnosis]:
    """The coefficients of one band on each other's polynomials (`sh[1] * x + sh[2] * y
    + sh[3] * z`): one mix-up of that band's indices, said once with every term."""
    for band, name in (((1, 2, 3), "band-1"), ((4, 5, 7), "cross")):
        mixed = [
            d for d in found if d.code == "term_mismatch" and d.detail.get("kind") in _PERMUTED
            and set(d.detail.get("coefficients", [])) <= set(band)
        ]  # fmt: skip
        coefficients = sorted({int(k) for d in mixed for k in d.detail.get("coefficients", [])})
        if len(mixed) < 2 or len(coefficients) < 2:
            continue
        drives = {k: _drives(k, mixed) for k in coefficients}
        said = ", ".join(f"sh[{k}] ({COEFFICIENT_NAMES[k]}) drives {drives[k]}" for k in coefficients)
        slide = ", ".join(f"sh[{k}] with {_SLIDE_POLYNOMIAL[k]}" for k in coefficients)
        text = Text(
            f"The {name} terms read the coefficients in the wrong order: {said}. On the slide, {slide}.",
            f"{name} の項で係数の順番が違います: {said}。スライドでは {slide} です。",
        )
        lines = list(dict.fromkeys(n for d in mixed for n in d.lines))
        named = list(
            {(e["line"], e["text"]): e for d in mixed for e in d.detail.get("expressions", [])}.values()
        )
        first = mixed[0]
        detail = {**first.detail, "kind": "permuted", "coefficients": coefficients, "expressions": named}
        merged = replace(first.with_text(text), lines=tuple(lines), detail=detail)
        found = [merged if d is first else d for d in found if d is first or d not in mixed]
    return found


def _drives(k: int, mixed: list[Diagnosis]) -> str:
    """The polynomial coefficient k drives most, as measured (its main channel's weights)."""
    from grader.diagnosis.transfer import TERM_NAMES

    for d in mixed:
        measured = d.detail.get("measured") if int(d.detail.get("coefficient", -1)) == k else None
        if measured:
            return TERM_NAMES[max(range(len(measured)), key=lambda i: abs(measured[i]))]
    return "another term"


def divided_instead(term: Term) -> Text | None:
    """A term divided by the slide's constant where it multiplies (`sh[0] / k4`)."""
    slide = [w for a, w in SLIDE_WEIGHTS.get(term.index, ()) if a == term.axes]
    if term.weight is None or not slide or "/" not in term.text or abs(term.weight * slide[0] - 1.0) > 1e-4:
        return None
    return Text(
        f"Line {term.line}: {term.text} divides by the constant where the slide multiplies: its weight is "
        f"{term.weight:.6g}, the slide's {slide[0]:.6g}. Write * instead of /.",
        f"{term.line} 行目: {term.text} はスライドで掛ける定数で割っています。重みが {term.weight:.6g} で、"
        f"スライドは {slide[0]:.6g} です。/ ではなく * と書いてください。",
    )


def _typos(reading: Reading, k: int, polynomial: str | None = None) -> list[Term]:
    """The summed terms on coefficient k's polynomial that read another coefficient,
    one whose own polynomial that is not (`sh[7] * y * z` where the slide has sh[5])."""
    polynomials = [polynomial] if polynomial is not None else [a for a, _ in SLIDE_WEIGHTS.get(k, ())]
    if not polynomials:
        return []
    own = {j: {a for a, _ in SLIDE_WEIGHTS.get(j, ())} for j in range(10)}
    return [t for t in reading.terms if t.summed and t.axes == polynomials[0] and t.axes not in own[t.index]]


def _lacking(d: Diagnosis, reading: Reading) -> tuple[int, list[Term], bool]:
    """The coefficient a finding measures as missing, the terms that read another index
    on its polynomial, and whether the coefficient is read nowhere (else only its
    z² term is missing: `k3 * sh[7] * z * z` beside `- k5 * sh[6]`)."""
    if d.detail.get("kind") == "k3_missing":
        written = any(t.index == 6 and t.axes == "zz" and t.summed for t in reading.terms)
        return 6, [] if written else _typos(reading, 6, "zz"), not reading.terms_of(6)
    k = int(d.detail.get("coefficient", -1))
    return k, [] if reading.terms_of(k) else _typos(reading, k), True


def index_typo(found: list[Diagnosis], reading: Reading) -> list[Diagnosis]:
    """A coefficient never read, and another one read on its polynomial: one index
    typo, on that term; with several such terms, one of these, each with its line. The
    other coefficients' extra terms follow from it and are folded in."""
    for d in [
        d for d in found if d.code == "term_mismatch" and d.detail.get("kind") in ("missing", "k3_missing")
    ]:
        k, typos, unread = _lacking(d, reading)
        if not typos:
            continue
        follows = [
            e for e in found if e.code == "term_mismatch" and e.detail.get("kind") in ("other", "wrong_term")
            and [int(c) for c in e.detail.get("coefficients", [])] in [[u.index] for u in typos]
        ]  # fmt: skip
        rest = [e for e in found if e is not d and e not in follows]
        if len(typos) > 1:
            return [_typo_one_of(d, k, typos), *rest]
        t = typos[0]
        name = COEFFICIENT_NAMES[k]
        unused = (
            Text(f"sh[{k}] ({name}) is not used", f"sh[{k}]（{name}）が使われていません")
            if unread
            else Text(
                f"sh[{k}] ({name}) is read only in −k5·{name}, not in its z² term",
                f"sh[{k}]（{name}）は −k5·{name} でしか読まれず、z² の項で読まれていません",
            )
        )
        text = Text(
            f"Line {t.line}: {t.text} reads sh[{t.index}] where the slide has {name} = sh[{k}] "
            f"({SLIDE_TEXT[k]}): {unused.en}. Write sh[{k}] there.",
            f"{t.line} 行目: {t.text} はスライドで {name} = sh[{k}] のところで sh[{t.index}] を読んでいます"
            f"（{SLIDE_TEXT[k]}）。{unused.ja}。そこを sh[{k}] にしてください。",
        )
        lines = list(dict.fromkeys([t.line, *d.lines]))
        detail = {**d.detail, "kind": "wrong_index", "coefficients": [k, t.index]}
        typo = replace(d.with_text(text), line=lines[0], lines=tuple(lines), detail=detail)
        typo = replace(typo, detail={**typo.detail, "expressions": [expression(t.line, t.text)]})
        return [typo if e is d else e for e in found if e not in follows]
    return found


# kdiff as students write it: the template's name, or its value typed in.
_KDIFF = re.compile(
    r"\bkdiff\b|\bvec3\s*\(\s*0\.80*\s*(?:,\s*0\.80*\s*,\s*0\.80*\s*)?\)|(?<![\w.])0\.80*(?![\d.])"
)


def kdiff_twice(d: Diagnosis, reading: Reading, kdiff: float = 0.8) -> Diagnosis:
    """The output kdiff times too bright (kdiff multiplied twice) where the program
    multiplies by kdiff in two statements on the output's path: either one is one too
    many, and the program cannot say which, so both, as one of these."""
    if d.code != "scale" or abs(float(d.detail.get("factor", 0.0)) - kdiff) > 1e-3:
        return d
    path = reading.carrying | {w.variable for w in reading.outputs}
    places = [w for w in reading.writes if w.variable in path and _KDIFF.search(w.text)]
    if len(places) < 2:
        return d
    # the bench counts one main line: the later statement on the output's path, the one that
    # multiplies it again (the template's `idiff = ... kdiff ...` kept after a helper's)
    outputs = {w.variable for w in reading.outputs}
    last = next((w for w in reversed(places) if w.variable in outputs), places[-1])
    shown = [last, *[w for w in places if w is not last][: MAX_NAMED - 1]]
    where = "; ".join(f"line {w.line}: {_short(w)}" for w in sorted(shown, key=lambda w: w.line))
    text = d.text + Text(
        f" kdiff is multiplied in {len(places)} places, so one of these is one too many: {where}. "
        "Keep one of them.",
        f"kdiff を {len(places)} か所で掛けているので、次のどれかが余分です: {where}。"
        "1 か所だけにしてください。",
    )
    named = [expression(w.line, _first_row(w)[:60]) for w in shown]  # as written, cut
    detail = {**d.detail, "kind": "one_of", "expressions": named}
    lines = list(dict.fromkeys([w.line for w in shown] + list(d.lines)))
    return replace(d.with_text(text), line=lines[0], lines=tuple(lines), detail=detail)


def _typo_one_of(d: Diagnosis, k: int, typos: list[Term]) -> Diagnosis:
    """A coefficient never read, and several terms on its polynomial reading others:
    any of them may be the one meant to read it."""
    shown = typos[:MAX_NAMED]
    name, where = COEFFICIENT_NAMES[k], "; ".join(f"line {t.line}: {t.text}" for t in shown)
    text = d.text + Text(
        f" These terms are on its polynomial but read other coefficients, so one of these should read "
        f"sh[{k}]: {where}.",
        f"次の項は {name} の多項式にありますが別の係数を読んでいます。"
        f"どれかが sh[{k}] を読むはずです: {where}。",
    )
    lines = list(dict.fromkeys([t.line for t in shown] + list(d.lines)))
    detail = {**d.detail, "kind": "one_of", "expressions": [expression(t.line, t.text) for t in shown]}
    return replace(d.with_text(text), line=lines[0], lines=tuple(lines), detail=detail)
