"""The irradiance written as a matrix form nᵀ M n (`grader.source.quadratic_forms`):
an entry of M that reads another coefficient than the slide's matrix has at its place
is where the coefficient is paired with the wrong polynomial.  The term findings that
follow from it (the factor 2 of the right coefficient missing, the wrong one on an
extra polynomial) are that one error, on the entry's line, not on the calls.

Loaded with `grader.diagnosis.program`, for failing grades only.
"""

from __future__ import annotations

from grader.diagnosis.observed import located
from grader.diagnosis.pointers import Pointers
from grader.diagnosis.program_terms import MAX_NAMED, expression
from grader.report import Diagnosis
from grader.scenes.set_rules import COEFFICIENT_NAMES
from grader.source.quadratic_forms import Entry, matrix_entries
from grader.text import Text

# The slide's matrix (Ramamoorthi and Hanrahan's M): the coefficients each place reads.
_SLIDE = {
    "xx": {8}, "yy": {8}, "zz": {6}, "": {0, 6},
    "xy": {4}, "yz": {5}, "xz": {7}, "x": {3}, "y": {1}, "z": {2},
}  # fmt: skip
_POLYNOMIAL = {"xx": "x²", "yy": "y²", "zz": "z²", "": "1"}
_TERM_KINDS = frozenset({"other", "factor", "wrong_term", "swapped", "missing", "k3_missing", "k5_missing"})


def _said(e: Entry) -> str:
    return _POLYNOMIAL.get(e.polynomial, e.polynomial)


def _entry_said(e: Entry, first: bool) -> Text:
    meant = sorted(_SLIDE[e.polynomial])
    name = COEFFICIENT_NAMES[e.coefficient]
    return Text(
        f"{'' if first else '; '}line {e.line}: {e.text} (column {e.column}, row {e.row}: the {_said(e)} "
        f"entry) reads {name} (sh[{e.coefficient}]) where the slide's matrix has "
        + " or ".join(f"{COEFFICIENT_NAMES[k]} (sh[{k}])" for k in meant),
        f"{'' if first else '。'}{e.line} 行目: {e.text}（{e.column} 列 {e.row} 行: {_said(e)} の要素）が "
        f"{name}（sh[{e.coefficient}]）を読んでいますが、スライドの行列では "
        + "・".join(f"{COEFFICIENT_NAMES[k]}（sh[{k}]）" for k in meant)
        + " です",
    )


def matrix_entry(found: list[Diagnosis], pointers: Pointers) -> list[Diagnosis]:
    """The term findings a wrong entry of the program's matrix explains, as one error."""
    if "mat" not in pointers.text or not any(d.code == "term_mismatch" for d in found):
        return found
    entries = matrix_entries(pointers.text, pointers.uniform)
    wrong = [e for e in entries if e.coefficient not in _SLIDE[e.polynomial]]
    if not wrong or len(wrong) * 3 > len(entries):  # mostly the slide's matrix, or not read as one
        return found
    involved = {e.coefficient for e in wrong} | {k for e in wrong for k in _SLIDE[e.polynomial]}
    follows = [
        d for d in found
        if d.code == "term_mismatch" and d.detail.get("kind") in _TERM_KINDS
        and {int(k) for k in d.detail.get("coefficients", [])} <= involved
    ]  # fmt: skip
    if not follows:
        return found
    shown = wrong[:MAX_NAMED]
    text = Text(
        "The matrix M of your nᵀ M n pairs a coefficient with the wrong polynomial: ",
        "nᵀ M n の行列 M で係数と多項式の対応が違います: ",
    )
    for place, e in enumerate(shown):
        text += _entry_said(e, first=place == 0)
    text += Text(
        ". Each entry (column c, row r) multiplies n_r·n_c: put the slide's coefficient there.",
        "。要素（c 列 r 行）は n_r·n_c に掛かります。そこにスライドの係数を置いてください。",
    )
    detail = {
        "kind": "matrix_entry", "coefficients": sorted(involved),
        "folded": [f"{d.code}:{d.detail.get('kind')}" for d in follows],
        "expressions": [expression(e.line, e.text) for e in shown],
    }  # fmt: skip
    one = located("term_mismatch", text, list(dict.fromkeys(e.line for e in shown)), detail)
    first = next(i for i, d in enumerate(found) if d in follows)
    kept = [d for d in found if d not in follows]
    return [*kept[:first], one, *kept[first:]]
