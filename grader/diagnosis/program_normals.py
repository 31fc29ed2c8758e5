"""Where the wrong vector becomes the normal (issue 19): a normal built in several
statements (`vec4 p = mw * pv; vec3 n = normalize(p.xyz);`) is wrong where the
statement makes it the normal, not where the data it is made from is defined, which is
right by itself (the position, the light vector)."""

from __future__ import annotations

import re
from dataclasses import replace

from grader.diagnosis.observed import located
from grader.diagnosis.program_terms import expression
from grader.report import Diagnosis
from grader.source.reading import Reading, Write
from grader.text import Text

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


def passing_call(reading: Reading, normal: Write, made: Write) -> Write | None:
    """The statement whose call passes a name as the helper's normal (`vec3 e =
    irradiance(v);`), where that name is made elsewhere (`v = normalize(-p.xyz)`, right
    as a view vector) and the program makes the normal from nv beside it: passing it is
    the mistake.  None where the normal is made in place, or where the vector passed is
    the program's only normal (then making it is the mistake)."""
    if made == normal or not _NAME.fullmatch(normal.text.strip()):
        return None
    chain = {made, *made_from(reading, made)}
    if not any(re.search(r"\bnv\b", w.text) for w in reading.writes if w not in chain):
        return None
    passed = re.compile(rf"\(\s*(?:[^()]*,\s*)?{re.escape(normal.text.strip())}\s*[,)]")
    return next((w for w in reading.writes_on(normal.line) if passed.search(w.text)), None)


def passed_normal(call: Write, normal: Write, made: list[Write], what: Text) -> Diagnosis:
    """normal_vector on the call passing a vector that is not the normal, its making after."""
    name = normal.text.strip()
    source = made[-1]
    via = Text("", "")
    if source != made[0]:
        at = f"'{source.text}'"
        via = Text(f" from {at} (line {source.line})", f"（{source.line} 行目の {at} から）")
    first = f"'{made[0].text}'"
    text = Text(
        f"Line {call.line}: {call.text} passes '{name}' where your formula's helper takes the normal "
        f"('{normal.variable}'). '{name}' is made on line {made[0].line} as {first}{via.en}: that comes "
        f"from {what.en}, not the surface normal. Pass the unit eye-space normal "
        "n = normalize((mg * nv).xyz).",
        f"{call.line} 行目の {call.text} は、法線を受け取るはずの引数（'{normal.variable}'）に "
        f"'{name}' を渡しています。'{name}' は {made[0].line} 行目で {first} として作られています"
        f"{via.ja}。これは{what.ja}から作ったもので、面の法線ではありません。視点座標系の単位法線 "
        "n = normalize((mg * nv).xyz) を渡してください。",
    )
    steps = list(dict.fromkeys([call, *made]))
    detail = {
        "kind": "program_normal",
        "vector": made[0].text,
        "expressions": [expression(w.line, w.text) for w in steps],
    }
    return located("normal_vector", text, list(dict.fromkeys(w.line for w in steps)), detail)


def made_from(reading: Reading, write: Write, depth: int = 3) -> list[Write]:
    """The definitions of what `write` reads, and of what those read, `depth` steps deep
    (`h = normalize(l + v)`: l's and v's, then p's `p = mw * pv`)."""
    found: list[Write] = []
    todo = [write]
    for _ in range(depth):
        names = dict.fromkeys(n for w in todo for n in _NAME.findall(w.text) if n != w.variable)
        todo = [reading.definitions[n] for n in names if n in reading.definitions]
        todo = [w for w in todo if w not in found and w != write]
        found += todo
    return found
