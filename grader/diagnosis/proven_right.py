"""Never a main line the program proves right.

The measured finding lists several lines (`lines`) and the reader puts one first; where
that first line only copies coefficients into locals named after them (`vec3 L00 = sh[0],
L1m1 = sh[1];`) or only defines the slide's constants under their own names (`float c1 =
0.429043, c3 = 0.743125;`), the line is right as written, and the student would be sent
after a mistake it does not hold (heldout7's ng07, ng14, ng32: "check its constant" on
c3's correct definition, "the factor 2 is missing" on `vec3 L2m2 = sh[4];`). The next
listed line that is not such a line goes first; the others stay listed.
"""

from __future__ import annotations

import re
from dataclasses import replace

from grader.report import Diagnosis
from grader.sh.slide import K1, K2, K3, K4, K5
from grader.source.number_macros import top_level_parts

# The assignment's order of the coefficients (sh[0] = L00 ... sh[8] = L22), by the names
# students give their copies, lower case without '_'.
_HOLDER_INDEX = {"l00": 0, "l1m1": 1, "l10": 2, "l11": 3, "l2m2": 4, "l2m1": 5, "l20": 6, "l21": 7, "l22": 8}
_CONSTANTS = {f"{p}{k + 1}": v for p in ("k", "c") for k, v in enumerate((K1, K2, K3, K4, K5))}
_DECLARATION = re.compile(r"^(?:const\s+)?(?:vec3|float)\s+(.+);$")
_COPY = re.compile(r"^sh\s*\[\s*(\d)\s*\]$")
_NUMBER = re.compile(r"^\d*\.\d+(?:[eE][-+]?\d+)?[fF]?$")
_MOVED = frozenset({"term_mismatch", "extra_term", "scale", "wrong_output"})


def proven_right(row: str) -> bool:
    """True for a line that only declares coefficient copies and slide constants, each
    under the name of what it holds."""
    code = row.split("//")[0].strip()
    declared = _DECLARATION.match(code)
    if declared is None:
        return False
    for part in top_level_parts(declared.group(1)):
        name, _, value = (p.strip() for p in part.partition("="))
        if not _right_value(name.lower().replace("_", ""), value):
            return False
    return True


def _right_value(name: str, value: str) -> bool:
    copy = _COPY.match(value)
    if copy is not None:
        return _HOLDER_INDEX.get(name) == int(copy.group(1))
    if _NUMBER.match(value) and name in _CONSTANTS:
        return abs(float(value.rstrip("fF")) - _CONSTANTS[name]) <= 5e-6
    return False


def off_proven_lines(diagnoses: list[Diagnosis], text: str) -> list[Diagnosis]:
    """The main error on its first listed line that the program does not prove right."""
    main_at = next((i for i, d in enumerate(diagnoses) if d.severity == "error"), None)
    if main_at is None:
        return diagnoses
    main = diagnoses[main_at]
    rows = text.splitlines()
    if main.code not in _MOVED or main.line is None or len(main.lines) < 2:
        return diagnoses
    if not 1 <= main.line <= len(rows) or not proven_right(rows[main.line - 1]):
        return diagnoses
    others = [n for n in main.lines if n != main.line and 1 <= n <= len(rows)]
    chosen = next((n for n in others if not proven_right(rows[n - 1])), None)
    if chosen is None:
        return diagnoses
    lines = (chosen, *(n for n in main.lines if n != chosen))
    expressions = list(main.detail.get("expressions", []))
    if not any(int(e["line"]) == chosen for e in expressions):
        expressions.insert(0, {"line": chosen, "text": " ".join(rows[chosen - 1].split("//")[0].split())})
    detail = {**main.detail, "expressions": expressions, "proven_right": main.line}
    moved = replace(main, line=chosen, lines=lines, detail=detail)
    return [moved if i == main_at else d for i, d in enumerate(diagnoses)]
