"""Where the wrong vector becomes the normal (issue 19): a normal built in several
statements (`vec4 p = mw * pv; vec3 n = normalize(p.xyz);`) is wrong where the
statement makes it the normal, not where the data it is made from is defined, which is
right by itself (the position, the light vector)."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.report import Diagnosis
from grader.source.reading import Reading, Write

_NAME = re.compile(r"[A-Za-z_]\w*")
# what makes a vector unit length, by hand or not: a length missing z² is written there
_NORMALIZING = re.compile(r"\b(?:normalize|length|sqrt|inversesqrt)\s*\(")


def normal_made(reading: Reading) -> Write | None:
    """The statement that makes what the formula's x, y, z read: the normal's own write,
    or, where that only passes a name on (a helper's argument `shade(nrm)`), the write
    of that name."""
    normal = reading.normal
    if normal is None:
        return None
    passed = normal.text.strip()
    if _NAME.fullmatch(passed):
        made = next((w for w in reading.normal_chain[1:] if w.variable == passed), None)
        return made or reading.definitions.get(passed) or normal
    return normal


def normal_finding_moved(d: Diagnosis, reading: Reading) -> Diagnosis:
    """A measured normal finding on the statement that makes the vector wrong: the light
    vector where it is used as the normal (the call passing `l`, not l's definition), a
    vector of the wrong length where it is normalized (a hand-made length missing z²),
    not the first statement of its chain."""
    if d.code != "normal_vector" or reading.normal is None:
        return d
    kind = d.detail.get("kind")
    if kind == "light_vector":  # where it is passed on as the normal, unless already among its lines
        made = normal_made(reading)
        from_normal = made is not None and re.search(r"\bnv\b", made.text)  # then the reading is not it
        at: Write | None = reading.normal if reading.normal.line not in d.lines and not from_normal else None
    elif kind == "not_unit":
        at = next((w for w in reading.normal_chain if _NORMALIZING.search(w.text)), None)
    else:
        return d
    if at is None or at.line == d.line:
        return d
    lines = [at.line] + [n for n in d.lines if n != at.line]
    detail = {k: v for k, v in d.detail.items() if k != "expressions"}  # named again on its line
    return replace(d, line=at.line, lines=tuple(lines), detail=detail)
