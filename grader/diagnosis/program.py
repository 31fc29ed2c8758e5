"""Diagnosis = measurement + reading: the measured findings checked against the program.

The transfer model says what the shader computes; `grader.source.reading` says which
expression computes it.  Each measured diagnosis is given the expression(s) it is
about (`detail["expressions"]`, each on the line the diagnosis points at), and where
the program contradicts the cause a measurement alone would state, the program decides:

* a constant measured as 0 (`k2 is 0`) whose value in the program is right: its
  terms are computed but not added to the output, or (where the program says
  neither) "one of these" with each line;
* the output assigned before terms are added to what it reads: the terms after it;
* no measured cause, and the program's constants are the slide's rounded: the
  constants; or its normal is not made from `nv`: the normal's expression.

Loaded with `grader.diagnosis.explain`, for failing grades only.
"""

from __future__ import annotations

import re
from dataclasses import replace
from typing import Any

from grader.diagnosis.observed import located
from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_axes import axes_located
from grader.diagnosis.program_basis import basis_slot, exchanged_slots
from grader.diagnosis.program_causes import (
    BANDS,
    divided_instead,
    index_typo,
    kdiff_twice,
    missing_in_sum,
    pasted,
    permuted,
    precedence,
    shifted,
)
from grader.diagnosis.program_constants import (
    divided_to_zero,
    fold_zero_band,
    off_constant,
    off_constants,
    rounded,
)
from grader.diagnosis.program_definitions import defined_wrong
from grader.diagnosis.program_early import assigned_early
from grader.diagnosis.program_exchanged import exchanged_entries
from grader.diagnosis.program_forms import polynomial_form
from grader.diagnosis.program_holders import holder_typo
from grader.diagnosis.program_loop_reads import loop_decided
from grader.diagnosis.program_loops import k5_beside_loop, loop_past_l22, loop_range
from grader.diagnosis.program_macros import as_written, misnamed
from grader.diagnosis.program_matrix import matrix_entry
from grader.diagnosis.program_matrix_weights import matrix_doubled
from grader.diagnosis.program_normals import (
    made_from,
    normal_finding_moved,
    normal_made,
    passed_normal,
    passing_call,
)
from grader.diagnosis.program_not_added import not_added_diagnosis
from grader.diagnosis.program_output import clamp_located, condition_on_normal, zero_clamp_located
from grader.diagnosis.program_placed import placed
from grader.diagnosis.program_signs import band1_sign
from grader.diagnosis.program_terms import (
    INT_DIVISION,
    MAX_NAMED,
    SLIDE_CONSTANTS,
    SLIDE_TERMS,
    as_floats,
    constant_named,
    divided_terms,
    expression,
    not_added,
    part_not_added,
    slide_term,
    unsummed_targets,
    uses_of,
)
from grader.diagnosis.program_values import kdiff_defined, zero_macros
from grader.diagnosis.program_weight_slots import weight_slot
from grader.diagnosis.program_written import where_written
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.source.reading import Reading, Term, Write, read_program
from grader.source.swizzles import component_letters
from grader.text import Text


def read_into(found: list[Diagnosis], pointers: Pointers) -> list[Diagnosis]:
    """The measured diagnoses, decided and located by the program where it can."""
    try:
        reading = read_program(pointers.text, pointers.uniform, pointers.output)
    except RecursionError:  # a pathologically nested source: the measurement stands alone
        return found
    early = assigned_early(found, reading)
    if early is not None:
        return [early]
    decided: list[Diagnosis] = []
    for d in found:
        decided += _decided(d, reading, pointers)
    decided = fold_zero_band(_fold_not_added(_fold_vector_terms(decided, reading), reading), reading)
    decided = holder_typo(index_typo(decided, reading), reading, pointers.text, pointers.uniform)
    decided = permuted(shifted(precedence(decided, reading), reading))
    decided = matrix_doubled(
        matrix_entry(loop_decided(decided, reading, pointers), pointers), reading, pointers
    )
    decided = [loop_range(misnamed(d, pointers), reading, pointers) for d in zero_macros(decided, pointers)]
    decided = [k5_beside_loop(loop_past_l22(d, pointers), reading, pointers) for d in decided]
    decided = [defined_wrong(d, reading, pointers) for d in where_written(decided, reading, pointers)]
    decided = exchanged_slots(
        [basis_slot(d, reading, pointers.text, pointers.uniform) for d in decided], reading
    )
    decided = weight_slot(exchanged_entries(decided, reading, pointers.text), reading, pointers.text)
    decided = placed(decided, reading, pointers)
    if all(d.code == "wrong_output" for d in decided):
        tested = condition_on_normal(decided[0], reading, pointers.text) if decided else None
        read = rounded(reading, pointers.text) or _normal(reading) or tested
        if read is not None:
            decided = [read]
    return [as_written(_named(d, reading), pointers) for d in decided]


def name_expressions(found: list[Diagnosis], pointers: Pointers) -> list[Diagnosis]:
    """Every error on a line with the expression(s) on that line it is about (those the
    measurement did not reach too: a loop, an unwritten output, gl_Position)."""
    if all(d.severity != "error" or d.line is None or "expressions" in d.detail for d in found):
        return found
    try:
        reading = read_program(pointers.text, pointers.uniform, pointers.output)
    except RecursionError:
        return found
    named = [as_written(_named(d, reading), pointers) for d in found]
    return [replace(d, lines=(d.line,)) if d.line is not None and not d.lines else d for d in named]


def _fold_not_added(found: list[Diagnosis], reading: Reading) -> list[Diagnosis]:
    """Terms not added into the same variable are one mistake, said once."""
    kept: list[Diagnosis] = []
    for d in found:
        index = next(
            (i for i, k in enumerate(kept) if d.detail.get("kind") == "not_added" == k.detail.get("kind")
             and (k.line == d.line or unsummed_targets(k, reading) == unsummed_targets(d, reading))),
            None,
        )  # fmt: skip
        if index is None:
            kept.append(d)
            continue
        both = sorted({int(k) for x in (kept[index], d) for k in x.detail.get("coefficients", [])})
        merged = replace(kept[index], detail={**kept[index].detail, "coefficients": both})
        unsummed = [t for k in both for t in reading.terms_of(k) if not t.summed]
        kept[index] = not_added_diagnosis(merged, unsummed, reading)
    return kept


def _fold_vector_terms(found: list[Diagnosis], reading: Reading) -> list[Diagnosis]:
    """Terms read on a vector other than the normal, once named, are that one cause:
    their other term findings follow from it."""
    vectors = {v for d in found if d.detail.get("kind") == "vector_terms" for v in d.detail["vectors"]}
    if not vectors:
        return found

    def follows(d: Diagnosis) -> bool:
        if d.code != "term_mismatch":
            return False
        terms = [t for k in d.detail.get("coefficients", []) for t in reading.terms_of(int(k)) if t.axes]
        return bool(terms) and all(t.vectors and set(t.vectors) <= vectors for t in terms)

    return [d for d in found if not follows(d)]


def _decided(d: Diagnosis, reading: Reading, pointers: Pointers) -> list[Diagnosis]:
    if d.code == "channel_mismatch" and reading.swizzles:
        picked = [w.line for w in _channel_suspects(d, reading.swizzles)]
        if d.line not in picked:  # the components are picked there, not where the output is written
            ordered = list(dict.fromkeys(picked + list(d.lines)))
            return [replace(d, line=ordered[0], lines=tuple(ordered))]
    if d.code == "ignores_sh":
        return [pasted(d, reading)]
    if d.code == "scale":
        return [kdiff_defined(kdiff_twice(d, reading), reading)]
    if d.code == "nonlinear":
        return [clamp_located(d, reading, pointers.text)]
    if d.code == "clamped":
        return [zero_clamp_located(d, reading, pointers.text)]
    if d.code == "normal_vector":
        signed = band1_sign(d, reading, pointers.text)  # the minus on band 1, not on the normal
        return [signed if signed is not d else axes_located(normal_finding_moved(d, reading), reading)]
    if d.code != "term_mismatch":
        return [d]
    kind = d.detail.get("kind")
    coefficients = [int(k) for k in d.detail.get("coefficients", [])]
    if kind == "constant" and abs(float(d.detail.get("factor", 1.0))) <= 0.02:
        return [_zero_constant(d, reading, coefficients)]
    if kind == "constant":
        return [off_constant(d, reading, coefficients, pointers.text)]
    if kind in _MISSING:
        unsummed = not_added(reading, coefficients) or part_not_added(reading, kind, coefficients)
        if unsummed:
            return [not_added_diagnosis(d, unsummed, reading)]
        terms = [t for k in coefficients for t in reading.terms_of(k)]
        zero = [t for t in terms if t.weight is not None and abs(t.weight) <= 1e-6]
        if zero:  # written, but multiplied by 0
            return [_zero_terms(d, zero, reading)]
        divided = divided_terms(d, terms)
        if divided is not None:  # `(z * z - 1 / 3)`: the part lost is an integer division
            return [divided]
        if not terms:  # never written: the sum it belongs in
            return [missing_in_sum(d, reading)]
    formed = polynomial_form(d, reading, [t for k in coefficients for t in reading.terms_of(k)])
    if formed is not None:  # the constant is right, the polynomial is another form's
        return [formed]
    wrong = [t for k in coefficients for t in reading.terms_of(k) if not slide_term(t)][:MAX_NAMED]
    if wrong and kind in _TERM_KINDS:
        return [_wrong_terms(d, reading, wrong, pointers.text)]
    return [d]


def _wrong_terms(d: Diagnosis, reading: Reading, wrong: list[Term], source: str) -> Diagnosis:
    """A term finding on the terms the program writes unlike the slide: those terms (and
    the constant they are written with, where its value is what is off)."""
    constants = off_constants(reading, wrong, source)
    lines = [w.line for w, _, _ in constants] + [t.line for t in wrong]
    ordered = lines + [n for n in d.lines if n not in lines]
    named = [expression(w.line, w.text) for w, _, _ in constants]
    named += [expression(t.line, t.text) for t in wrong]
    said = d.text
    for w, value, k in constants:  # the program's own name, where its value is written
        said += Text(
            f" The term is written with {w.variable} = {value:.6g} (line {w.line}: {w.text}); "
            f"the slide's {k} is {SLIDE_CONSTANTS[k]:.6g}.",
            f"この項は {w.variable} = {value:.6g}（{w.line} 行目: {w.text}）で書かれていますが、"
            f"スライドの {k} は {SLIDE_CONSTANTS[k]:.6g} です。",
        )
    slips = [p for p in (_precedence(t, reading) or divided_instead(t) for t in wrong) if p is not None]
    if slips:  # the program says why the weight is off: that, not "check its constant"
        said = slips[0]
        for more in slips[1:]:
            said += Text(" ", "") + more
    detail = {**d.detail, "expressions": named}
    moved = replace(d, line=ordered[0], lines=tuple(dict.fromkeys(ordered)), detail=detail)
    return moved.with_text(said)


def _precedence(term: Term, reading: Reading) -> Text | None:
    """A term added with no factor beside one of the same statement that has the factor
    it lacks (`2.0 * k2 * sh[3] * x + sh[1] * y`: * binds before +)."""
    slide = [w for a, w in SLIDE_TERMS.get(term.index, ()) if a == term.axes]
    if term.weight is None or abs(abs(term.weight) - 1.0) > 1e-9 or not slide or abs(slide[0]) == 1.0:
        return None
    beside = [
        t for t in reading.terms
        if t is not term and t.line == term.line and t.target == term.target and slide_term(t)
        and t.weight is not None and abs(abs(t.weight) - abs(slide[0])) <= 1e-6 * abs(slide[0])
    ]  # fmt: skip
    if not beside:
        return None
    other, weight = beside[0], abs(slide[0])
    return Text(
        f"Line {term.line}: {term.text} is added with no factor, while {other.text} on the same line has "
        f"the factor {weight:.6g}: in `a * b + c` the * applies to b only. Put the terms that share the "
        "factor in parentheses after it, as on the slide: factor * (a + b + c).",
        f"{term.line} 行目: {term.text} には係数が掛かっていません。同じ行の {other.text} には係数 "
        f"{weight:.6g} が掛かっています。`a * b + c` の * は b にしか掛かりません。係数を共有する項を"
        "括弧で囲み、スライドの通り 係数 * (a + b + c) としてください。",
    )


_CHANNELS = {"r": 0, "x": 0, "red": 0, "g": 1, "y": 1, "green": 1, "b": 2, "z": 2, "blue": 2}


def _channel_of(written: str) -> int | None:
    """The colour channel a statement writes, by its target: `e.g`, `g`, `green`, `sum_b`."""
    indexed = re.search(r"\[\s*([012])\s*\]\s*$", written)
    if indexed:  # `e[2]`
        return int(indexed.group(1))
    field = written.rsplit(".", 1)[-1] if "." in written else None
    if field is not None:
        return _CHANNELS.get(field) if len(field) == 1 else None
    name = written.lower()
    tail = re.split(r"_", name)[-1] if "_" in name else name
    return {"r": 0, "red": 0, "g": 1, "green": 1, "b": 2, "blue": 2}.get(tail)


def _channel_suspects(d: Diagnosis, swizzles: tuple[Write, ...]) -> list[Write]:
    """The swizzles that make the channels the measurement finds wrong: one component
    picked into a channel of another colour (`g += w * sh[i].r`), or a reordering
    (`.bgr`); all of them where the program does not say which channel each writes."""
    matrix = d.detail.get("matrix") or []
    wrong = {o for o, row in enumerate(matrix) if any(abs(v - (o == i)) > 1e-3 for i, v in enumerate(row))}
    suspects = []
    for w in swizzles:
        letters = component_letters(w.text)
        target = _channel_of(w.variable)
        stray = len(letters) == 1 and target is not None and target in wrong and _CHANNELS[letters] != target
        if stray or len(letters) > 1:
            suspects.append(w)
    return suspects or list(swizzles)


# The term findings whose terms the program can point at, one by one.
_MISSING = ("missing", "k3_missing", "k5_missing")  # term findings of a term measured as absent
_TERM_KINDS = frozenset({"wrong_term", "swapped", "other", "factor", "shifted", "k5_sign", "k3_missing"})


def _zero_constant(d: Diagnosis, reading: Reading, coefficients: list[int]) -> Diagnosis:
    """`k is 0` measured: the program says whether k is 0, or its terms are not added."""
    name = str(d.detail.get("constant", "k?"))
    unsummed = not_added(reading, coefficients)
    if unsummed:
        return not_added_diagnosis(d, unsummed, reading)
    defined = [(w, reading.constants[w.variable].value) for w in constant_named(reading, name)]
    zero = [w for w, value in defined if value is not None and abs(value) <= 1e-6]
    if zero:  # the program agrees: the constant is 0 where it is defined
        return replace(d, detail={**d.detail, "expressions": [expression(w.line, w.text) for w in zero]})
    divided = None if defined else divided_to_zero(d, reading, coefficients)
    if divided is not None:  # no constant of that name: the program's own, made 0 by a division
        return divided
    terms = [t for k in coefficients for t in reading.terms_of(k)]
    zero_terms = [t for t in terms if t.weight is not None and abs(t.weight) <= 1e-6]
    if zero_terms:
        return _zero_terms(d, zero_terms, reading)
    right = [w for w, value in defined if value is not None and abs(value - SLIDE_CONSTANTS[name]) <= 1e-4]
    if right:  # k is right: where it is used beside the terms, and the terms
        used = uses_of(reading, right[0].variable, {t.line for t in terms} | {right[0].line})
        candidates = [(w.line, w.text) for w in used] + [(t.line, t.text) for t in terms]
    else:
        candidates = [(w.line, w.text) for w, _ in defined] + [(t.line, t.text) for t in terms]
    candidates = candidates[:MAX_NAMED]
    if not candidates:
        return d
    where = "; ".join(f"line {n}: {text}" for n, text in candidates)
    said = (
        Text(
            f"{name} is right where it is defined ({right[0].text}), so o",
            f"{name} の定義（{right[0].text}）は正しく、",
        )
        if right
        else Text("O", "")
    )
    which = ", ".join(COEFFICIENT_NAMES[k] for k in coefficients)
    text = Text(
        f"Every term with {name} ({which}) has no effect on the output. {said.en}ne of these is "
        f"wrong: {where}. Check that {name} is not 0 there (an integer division: 1/2 is 0 in GLSL) and "
        "that these terms reach the output.",
        f"{name} を含む項 ({which}) がすべて出力に効いていません。{said.ja}次のどれかが誤りです: {where}。"
        f"そこで {name} が 0 になっていないか（整数の割り算: GLSL では 1/2 は 0）、これらの項が出力に"
        "届いているかを確認してください。",
    )
    detail = {**d.detail, "kind": "one_of", "expressions": [expression(n, t) for n, t in candidates]}
    return located("term_mismatch", text, list(dict.fromkeys(n for n, _ in candidates)), detail)


def _zero_terms(d: Diagnosis, terms: list[Term], reading: Reading) -> Diagnosis:
    """Terms whose factors make 0: the constants among them that are 0 (an integer
    division where they are defined) first."""
    # the factors written beside the terms too: `A1 * 0.488603 * (sh[1] * y + ...)`
    statements = [t.text for t in terms] + [w.text for t in terms for w in reading.writes_on(t.line)]
    names = {n for text in statements for n in re.findall(r"[A-Za-z_]\w*", text)}
    zeros = [c for c in reading.constants.values() if c.name in names and c.value is not None]
    zeros = [c for c in zeros if abs(c.value or 0.0) <= 1e-9]
    parts = [(c.line, c.text) for c in zeros] + [(t.line, t.text) for t in terms]
    where = "; ".join(f"line {n}: {text}" for n, text in parts)
    divided = [c for c in zeros if c.integer_division]
    inline = [(t.line, m.group(0)) for t in terms for m in [INT_DIVISION.search(t.text)] if m]
    found = INT_DIVISION.search(divided[0].text) if divided else None
    division = found.group(0) if found else "1/2"
    why = (
        Text(
            f" {divided[0].name} is 0 because {division} is an integer division: in GLSL 1/2 and 2/3 "
            f"are 0; write {as_floats(division)}.",
            f"{divided[0].name} は {division} が整数の割り算のため 0 です。GLSL では 1/2 も 2/3 も 0 です。"
            f"{as_floats(division)} と書いてください。",
        )
        if divided
        else Text(
            f" Line {inline[0][0]}: {inline[0][1]} divides two integers, which is 0 in GLSL (1/2 and 2/3 "
            f"are 0 too); write {as_floats(inline[0][1])}.",
            f"{inline[0][0]} 行目: {inline[0][1]} は整数どうしの割り算で、GLSL では 0 です（1/2 も 2/3 も"
            f" 0）。{as_floats(inline[0][1])} と書いてください。",
        )
        if inline
        else Text(
            " Check their factors for an integer division: in GLSL 1/2 and 2/3 are 0; write 1.0/2.0.",
            "係数に整数の割り算がないか確認してください。GLSL では 1/2 も 2/3 も 0 です。"
            "1.0/2.0 と書いてください。",
        )
    )
    text = Text(f"These terms are multiplied by 0: {where}.", f"次の項に 0 が掛かっています: {where}。") + why
    if d.detail.get("kind") in _MISSING:  # measured as missing: say so, then why
        text = d.text + Text(" ", "") + text
    detail = {**d.detail, "kind": "zero_factor", "expressions": [expression(n, t) for n, t in parts]}
    return located("term_mismatch", text, list(dict.fromkeys(n for n, _ in parts)), detail)


_NOT_NORMALS = (
    (re.compile(r"\breflect\s*\("), Text("the reflection vector", "反射ベクトル")),
    (re.compile(r"\brefract\s*\("), Text("the refraction vector", "屈折ベクトル")),
    (re.compile(r"\bpv\b"), Text("the vertex position pv", "頂点の位置 pv")),
)


def _normal(reading: Reading) -> Diagnosis | None:
    """The vector whose x, y, z the terms use, when the program makes it from something
    other than the normal attribute (itself, or a vector it is made from)."""
    normal = reading.normal
    if normal is None:
        return None
    chain = list(reading.normal_chain) or [normal]
    made_at = normal_made(reading) or normal  # where it becomes the normal: the main line
    if made_at not in chain:  # a helper's argument: the name passed and what it is made from
        chain += [made_at, *made_from(reading, made_at)]
    made = next(
        ((w, t) for w in chain for pattern, t in _NOT_NORMALS if pattern.search(w.text)), None
    )  # the first step of the chain that is not the normal
    if made is None:
        if any(re.search(r"\bnv\b", w.text) for w in chain):
            return None
        made = (normal, Text(f"'{normal.text}'", f"'{normal.text}'"))
    source, what = made
    via = (
        Text("", "")
        if source == normal
        else Text(
            f", from '{source.text}' (line {source.line})", f"（{source.line} 行目の '{source.text}' から）"
        )
    )
    call = passing_call(reading, normal, made_at)
    if call is not None:  # a helper's parameter passed a name: the call makes it the normal
        return passed_normal(call, normal, [made_at, source], what)
    text = Text(
        f"Your formula's x, y, z are the components of {normal.variable}, made on line {normal.line} as "
        f"'{normal.text}'{via.en}: that is {what.en}, not the surface normal. Use the unit eye-space normal "
        "n = normalize((mg * nv).xyz).",
        f"式の x, y, z は {normal.line} 行目で '{normal.text}' として作った {normal.variable} の成分です"
        f"{via.ja}。これは{what.ja}で、面の法線ではありません。視点座標系の単位法線 "
        "n = normalize((mg * nv).xyz) を使ってください。",
    )
    steps = list(dict.fromkeys([made_at, source, normal]))
    detail = {
        "kind": "program_normal",
        "vector": normal.text,
        "expressions": [expression(w.line, w.text) for w in steps],
    }
    return located("normal_vector", text, list(dict.fromkeys(w.line for w in steps)), detail)


def _named(d: Diagnosis, reading: Reading) -> Diagnosis:
    """The diagnosis with the expression(s) on its line that it is about."""
    if d.severity != "error" or d.line is None or "expressions" in d.detail:
        return d
    expressions = [e for e in _about(d, reading) if e["line"] == d.line]
    if not expressions:  # what the line the measurement points at writes, or its code
        expressions = [expression(w.line, w.text) for w in reading.writes_on(d.line)]
        code = reading.rows.get(d.line, "").strip().rstrip(";").strip()
        expressions = expressions or ([expression(d.line, code)] if code else [])
    if not expressions:
        return d
    return replace(d, detail={**d.detail, "expressions": expressions})


def _about(d: Diagnosis, reading: Reading) -> list[dict[str, Any]]:
    """What on the program a diagnosis of this code is about, wherever it is."""
    coefficients = [int(k) for k in d.detail.get("coefficients", [])]
    if d.code == "term_mismatch" and d.detail.get("kind") == "constant":
        name = str(d.detail.get("constant", ""))
        found = [expression(w.line, w.text) for w in constant_named(reading, name)]
        return found + [expression(t.line, t.text) for k in coefficients for t in reading.terms_of(k)]
    if d.code in ("term_mismatch", "uses_sh9"):
        indices = coefficients or ([9] if d.code == "uses_sh9" else [])
        own = [expression(t.line, t.text) for k in indices for t in reading.terms_of(k)]
        if own or d.code != "term_mismatch":
            return own
        # a term the program never writes: the sum it belongs in (its band's other terms), else the output
        band = {j for k in indices for j in BANDS.get(k, ())} - set(indices)
        beside = [expression(t.line, t.text) for t in reading.terms if t.index in band and t.summed]
        return beside or [expression(w.line, w.text) for w in reading.outputs]
    if d.code == "channel_mismatch":
        return [expression(w.line, w.text) for w in reading.swizzles]
    if d.code in ("normal_vector", "normal_space"):
        return [expression(w.line, w.text) for w in reading.normal_chain]
    if d.code in ("scale", "wrong_output", "template_unchanged", "ignores_sh", "extra_term", "nonlinear"):
        return [expression(w.line, w.text) for w in reading.outputs]
    return []
